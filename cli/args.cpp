#include "args.h"

#include <cstdio>
#include <cstdlib>

namespace vgpu::cli {

bool Args::next() {
  if (failed_ || i_ + 1 >= argc_) return false;
  arg_ = argv_[++i_];
  return true;
}

bool Args::help() {
  if (arg_ != "--help" && arg_ != "-h") return false;
  std::fputs(usage_, stdout);
  return true;
}

bool Args::value(const char* name, std::string* out) {
  const std::string n = name;
  if (arg_ == n) {
    if (i_ + 1 >= argc_) {
      fail(n + " needs a value");
      return true;
    }
    *out = argv_[++i_];
    return true;
  }
  if (arg_.rfind(n + "=", 0) == 0) {
    *out = arg_.substr(n.size() + 1);
    return true;
  }
  if (n.size() == 2 && n[0] == '-' && arg_.size() > 2 && arg_.rfind(n, 0) == 0) {  // -j4
    *out = arg_.substr(2);
    return true;
  }
  return false;
}

bool Args::integer(const char* name, int min, int* out) {
  std::string v;
  if (!value(name, &v)) return false;
  if (failed_) return true;
  char* end = nullptr;
  long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || n < min || n > 1000000000L)
    fail(std::string(name) + " takes a whole number" + (min > 0 ? " of at least " + std::to_string(min) : "") +
         ", not '" + v + "'");
  else
    *out = int(n);
  return true;
}

void Args::fail(const std::string& message, bool withUsage) {
  std::fprintf(stderr, "vgpu %s: %s\n%s", command_.c_str(), message.c_str(), withUsage ? usage_ : "");
  failed_ = true;
}

void Args::unknown() {
  fail(std::string(operand() ? "unexpected argument '" : "unknown option '") + arg_ + "'", true);
}

int Args::usageError() const {
  std::fputs(usage_, stderr);
  return 2;
}

}  // namespace vgpu::cli
