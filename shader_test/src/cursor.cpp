#include "vgpu/shader_test.h"

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace vgpu::shader_test {

void Cursor::skipBlanks() {
  while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\r')) ++pos_;
}

bool Cursor::literal(std::string_view lit) {
  skipBlanks();
  if (s_.substr(pos_, lit.size()) != lit) return false;
  pos_ += lit.size();
  return true;
}

bool Cursor::keyword(std::string_view lit) {
  skipBlanks();
  if (s_.substr(pos_, lit.size()) != lit) return false;
  size_t end = pos_ + lit.size();
  if (end < s_.size() && s_[end] != ' ' && s_[end] != '\t' && s_[end] != '\r') return false;
  pos_ = end;
  return true;
}

bool Cursor::word(std::string* out) {
  skipBlanks();
  size_t start = pos_;
  while (pos_ < s_.size() && s_[pos_] != ' ' && s_[pos_] != '\t' && s_[pos_] != '\r') ++pos_;
  *out = std::string(s_.substr(start, pos_ - start));
  return pos_ > start;
}

void Cursor::skipTuplePunctuation() {
  while (pos_ < s_.size() && std::strchr(" \t\r(),", s_[pos_])) ++pos_;
}

std::string Cursor::token() {
  skipBlanks();
  size_t end = pos_;
  while (end < s_.size() && !std::strchr(" \t\r(),;", s_[end])) ++end;
  return std::string(s_.substr(pos_, end - pos_));
}

bool Cursor::parseFloat(float* v) {
  std::string t = token();
  if (t.empty()) return false;
  const char* b = t.c_str();
  char* e = nullptr;
  if (t.rfind("0x", 0) == 0 || t.rfind("0X", 0) == 0) {
    errno = 0;
    unsigned long bits = std::strtoul(b, &e, 16);
    if (e == b || errno || bits > 0xFFFFFFFFul) return false;
    uint32_t u = static_cast<uint32_t>(bits);
    std::memcpy(v, &u, 4);
  } else {
    double d = std::strtod(b, &e);
    if (e == b) return false;
    *v = static_cast<float>(d);
  }
  // A number must end at a separator: "1.0f" or "1x" is not a number here.
  if (*e != '\0') return false;
  pos_ += t.size();
  return true;
}

bool Cursor::parseDouble(double* v) {
  std::string t = token();
  if (t.empty()) return false;
  const char* b = t.c_str();
  char* e = nullptr;
  if (t.rfind("0x", 0) == 0 || t.rfind("0X", 0) == 0) {
    errno = 0;
    unsigned long long bits = std::strtoull(b, &e, 16);
    if (e == b || errno) return false;
    std::memcpy(v, &bits, 8);
  } else {
    *v = std::strtod(b, &e);
    if (e == b) return false;
  }
  if (*e != '\0') return false;
  pos_ += t.size();
  return true;
}

bool Cursor::parseInt(int* v) {
  std::string t = token();
  if (t.empty()) return false;
  char* e = nullptr;
  errno = 0;
  long long x = std::strtoll(t.c_str(), &e, 0);
  if (e == t.c_str() || *e != '\0') return false;
  if (errno == ERANGE) x = static_cast<long long>(std::strtoull(t.c_str(), nullptr, 0));
  *v = static_cast<int>(static_cast<uint32_t>(x));
  pos_ += t.size();
  return true;
}

bool Cursor::parseUint(unsigned* v) {
  std::string t = token();
  if (t.empty()) return false;
  char* e = nullptr;
  unsigned long long x = std::strtoull(t.c_str(), &e, 0);
  if (e == t.c_str() || *e != '\0') return false;
  *v = static_cast<unsigned>(x);
  pos_ += t.size();
  return true;
}

bool Cursor::atEnd() {
  skipBlanks();
  return pos_ >= s_.size();
}

}  // namespace vgpu::shader_test
