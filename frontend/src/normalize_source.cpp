// Two spellings Mesa accepts in GLSL 1.10/1.20 that glslang refuses there:
// backslash line continuations and the `f` suffix on float literals. Both are
// rewritten away, keeping every line where it was so locations stay right.
#include <cctype>
#include <regex>

#include "passes.h"

namespace vgpu::frontend {

namespace {

bool identChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Joins "\\\n" continuations; the removed newlines are emitted after the joined line.
std::string joinContinuations(const std::string& in) {
  if (in.find("\\\n") == std::string::npos && in.find("\\\r\n") == std::string::npos) return in;
  std::string out;
  out.reserve(in.size());
  int pending = 0;
  for (size_t i = 0; i < in.size(); ++i) {
    if (in[i] == '\\' && i + 1 < in.size() && (in[i + 1] == '\n' || (in[i + 1] == '\r' && i + 2 < in.size() && in[i + 2] == '\n'))) {
      i += in[i + 1] == '\r' ? 2 : 1;
      ++pending;
      continue;
    }
    out.push_back(in[i]);
    if (in[i] == '\n') {
      out.append(size_t(pending), '\n');
      pending = 0;
    }
  }
  out.append(size_t(pending), '\n');
  return out;
}

// Drops the f/F suffix of float literals (1.0f, 2e3F, .5f) outside comments.
std::string dropFloatSuffixes(const std::string& in) {
  std::string out;
  out.reserve(in.size());
  size_t i = 0;
  const size_t n = in.size();
  while (i < n) {
    char c = in[i];
    if (c == '/' && i + 1 < n && in[i + 1] == '/') {
      size_t end = in.find('\n', i);
      if (end == std::string::npos) end = n;
      out.append(in, i, end - i);
      i = end;
      continue;
    }
    if (c == '/' && i + 1 < n && in[i + 1] == '*') {
      size_t end = in.find("*/", i + 2);
      end = end == std::string::npos ? n : end + 2;
      out.append(in, i, end - i);
      i = end;
      continue;
    }
    if (identChar(c) && !std::isdigit(static_cast<unsigned char>(c))) {
      while (i < n && identChar(in[i])) out.push_back(in[i++]);
      continue;
    }
    bool number = std::isdigit(static_cast<unsigned char>(c)) ||
                  (c == '.' && i + 1 < n && std::isdigit(static_cast<unsigned char>(in[i + 1])));
    if (!number) {
      out.push_back(c);
      ++i;
      continue;
    }
    size_t start = i;
    if (c == '0' && i + 1 < n && (in[i + 1] == 'x' || in[i + 1] == 'X')) {
      i += 2;
      while (i < n && std::isxdigit(static_cast<unsigned char>(in[i]))) ++i;
      while (i < n && (in[i] == 'u' || in[i] == 'U')) ++i;
      out.append(in, start, i - start);
      continue;
    }
    bool isFloat = false;
    while (i < n && (std::isdigit(static_cast<unsigned char>(in[i])) || in[i] == '.')) isFloat |= in[i++] == '.';
    if (i < n && (in[i] == 'e' || in[i] == 'E')) {
      size_t e = i + 1;
      if (e < n && (in[e] == '+' || in[e] == '-')) ++e;
      if (e < n && std::isdigit(static_cast<unsigned char>(in[e]))) {
        isFloat = true;
        i = e;
        while (i < n && std::isdigit(static_cast<unsigned char>(in[i]))) ++i;
      }
    }
    out.append(in, start, i - start);
    if (isFloat && i < n && (in[i] == 'f' || in[i] == 'F') && (i + 1 >= n || !identChar(in[i + 1]))) ++i;
  }
  return out;
}

int declaredVersion(const std::string& text) {
  static const std::regex version(R"(^\s*#\s*version\s+(\d+))");
  std::smatch m;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (std::regex_search(line, m, version)) return std::stoi(m[1]);
    start = end + 1;
  }
  return 0;
}

}  // namespace

std::string normalizeSource(const std::string& text, int defaultVersion) {
  std::string out = joinContinuations(text);
  int version = declaredVersion(out);
  if (!version) version = defaultVersion;
  if (version < 120) out = dropFloatSuffixes(out);
  return out;
}

}  // namespace vgpu::frontend
