// Bad input is refused before glslang sees it, with a message and a line:
// glslang's own errors for these cases are unclear ("memory exhausted") or
// missing (bytes that are not text), and some would take minutes.
#include "passes.h"

#include <cctype>
#include <cstdio>
#include <string_view>

namespace vgpu::frontend {

namespace {

Diagnostic error(const Source& s, int line, std::string message) {
  Diagnostic d;
  d.kind = Diagnostic::Kind::Error;
  d.file = s.name;
  d.line = line;
  d.message = std::move(message);
  return d;
}

// Length of the UTF-8 sequence starting at p (0 when invalid).
size_t utf8Length(const unsigned char* p, size_t left) {
  unsigned char c = p[0];
  size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
  if (n == 0 || n > left) return 0;
  for (size_t i = 1; i < n; ++i)
    if ((p[i] & 0xc0) != 0x80) return 0;
  if (n == 2 && c < 0xc2) return 0;                          // overlong
  if (n == 3 && c == 0xe0 && p[1] < 0xa0) return 0;          // overlong
  if (n == 3 && c == 0xed && p[1] >= 0xa0) return 0;         // surrogates
  if (n == 4 && (c > 0xf4 || (c == 0xf0 && p[1] < 0x90) || (c == 0xf4 && p[1] >= 0x90))) return 0;
  return n;
}

}  // namespace

bool checkSource(const Source& s, std::vector<Diagnostic>* diagnostics) {
  const Limits& lim = limits();
  if (s.text.size() > size_t(lim.maxSourceBytes)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "source is %.1f MiB; vgpu accepts at most %d MiB per shader",
                  double(s.text.size()) / (1 << 20), lim.maxSourceBytes >> 20);
    diagnostics->push_back(error(s, 0, buf));
    return false;
  }
  const auto* p = reinterpret_cast<const unsigned char*>(s.text.data());
  size_t n = s.text.size();
  int line = 1, depth = 0, loops = 0, branches = 0;
  bool lineComment = false, blockComment = false, directive = false, lineStart = true;
  // Counts a control-flow construct; false (with an error) past the limits.
  auto construct = [&](bool loop) {
    loops += loop;
    ++branches;
    if (loops > lim.maxLoops) {
      diagnostics->push_back(error(s, line, "more than " + std::to_string(lim.maxLoops) +
                                                " loops; vgpu accepts at most that many per shader"));
      return false;
    }
    if (branches > lim.maxBranches) {
      diagnostics->push_back(error(s, line, "more than " + std::to_string(lim.maxBranches) +
                                                " branches (if, ?:, &&, || and loops); vgpu accepts at most that "
                                                "many per shader"));
      return false;
    }
    return true;
  };
  for (size_t i = 0; i < n;) {
    unsigned char c = p[i];
    if (c == '\n') {
      ++line;
      lineComment = false;
      directive = false;
      lineStart = true;
      ++i;
      continue;
    }
    if (c >= 0x80) {
      size_t len = utf8Length(p + i, n - i);
      if (!len) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "invalid UTF-8 (byte 0x%02x); GLSL source must be text", c);
        diagnostics->push_back(error(s, line, buf));
        return false;
      }
      if (!lineComment && !blockComment) {
        diagnostics->push_back(error(s, line, "non-ASCII character outside a comment"));
        return false;
      }
      i += len;
      continue;
    }
    if (c < 0x20 && c != '\t' && c != '\r' && c != '\v' && c != '\f') {
      char buf[96];
      std::snprintf(buf, sizeof buf, "unexpected control byte 0x%02x: this is not GLSL text", c);
      diagnostics->push_back(error(s, line, buf));
      return false;
    }
    if (!lineComment && !blockComment) {
      if (c == '/' && i + 1 < n && p[i + 1] == '/') { lineComment = true; i += 2; continue; }
      if (c == '/' && i + 1 < n && p[i + 1] == '*') { blockComment = true; i += 2; continue; }
      if (c == '#' && lineStart) directive = true;
      if (c != ' ' && c != '\t') lineStart = false;
      if (std::isalpha(c) || c == '_') {
        size_t j = i;
        while (j < n && (std::isalnum(p[j]) || p[j] == '_')) ++j;
        const std::string_view word(s.text.data() + i, j - i);
        if (!directive && (word == "for" || word == "while" || word == "if") && !construct(word != "if"))
          return false;
        i = j;
        continue;
      }
      if (std::isdigit(c)) {  // numbers (1e5, 0x1f) are not words
        while (i < n && (std::isalnum(p[i]) || p[i] == '.')) ++i;
        continue;
      }
      if (!directive && (c == '?' || ((c == '&' || c == '|') && i + 1 < n && p[i + 1] == c))) {
        if (!construct(false)) return false;
        if (c != '?') ++i;
      }
      if (c == '(' || c == '[' || c == '{') {
        if (++depth > lim.maxNesting) {
          diagnostics->push_back(error(s, line, "brackets nested more than " + std::to_string(lim.maxNesting) +
                                                    " deep; vgpu refuses deeper nesting"));
          return false;
        }
      } else if (c == ')' || c == ']' || c == '}') {
        if (depth > 0) --depth;
      }
    } else if (blockComment && c == '*' && i + 1 < n && p[i + 1] == '/') {
      blockComment = false;
      i += 2;
      continue;
    }
    ++i;
  }
  return true;
}

}  // namespace vgpu::frontend
