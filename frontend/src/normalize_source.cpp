// Spellings and meanings on which Mesa and glslang part ways in GLSL
// 1.10/1.20, rewritten so glslang compiles what Mesa compiles. Every rewrite
// keeps each token on its line, so locations stay right:
// - backslash line continuations (joined, the newlines kept after the line);
// - the `f` suffix on float literals, which glslang refuses before 1.20;
// - float literals are given their single-precision value: glslang keeps
//   literals and folds constants in double, so `int(degrees(3.1415926535))`
//   would fold to 179 where GLSL (and Mesa) give 180;
// - `defined __VERSION__` (and __LINE__, __FILE__) is true, as GLSL's
//   preprocessor defines them; glslang's `defined` sees only #define'd names;
// - a do-while body that is a single statement gets braces, because glslang
//   lets a declaration in it shadow names in the `while` condition, which
//   GLSL scopes outside the body.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <vector>

#include "passes.h"

namespace vgpu::frontend {

namespace {

bool identChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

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

}  // namespace

std::vector<SourceToken> lexSource(const std::string& in) {
  using Token = SourceToken;
  std::vector<Token> out;
  const size_t n = in.size();
  size_t i = 0;
  bool lineStart = true, directive = false;
  while (i < n) {
    const size_t start = i;
    const char c = in[i];
    Token t{Token::Punct, start, start + 1};
    if (c == '\n') {
      lineStart = true;
      directive = false;
      t.kind = Token::Blank;
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      t.kind = Token::Blank;
      ++i;
    } else if (c == '/' && i + 1 < n && in[i + 1] == '/') {
      i = in.find('\n', i);
      if (i == std::string::npos) i = n;
      t.kind = Token::Blank;
    } else if (c == '/' && i + 1 < n && in[i + 1] == '*') {
      size_t end = in.find("*/", i + 2);
      i = end == std::string::npos ? n : end + 2;
      t.kind = Token::Blank;
    } else if (identChar(c) && !digit(c)) {
      while (i < n && identChar(in[i])) ++i;
      t.kind = Token::Ident;
    } else if (digit(c) || (c == '.' && i + 1 < n && digit(in[i + 1]))) {
      t.kind = Token::Int;
      if (c == '0' && i + 1 < n && (in[i + 1] == 'x' || in[i + 1] == 'X')) {
        i += 2;
        while (i < n && std::isxdigit(static_cast<unsigned char>(in[i]))) ++i;
      } else {
        while (i < n && (digit(in[i]) || in[i] == '.')) {
          if (in[i] == '.') t.kind = Token::Float;
          ++i;
        }
        if (i < n && (in[i] == 'e' || in[i] == 'E')) {
          size_t e = i + 1;
          if (e < n && (in[e] == '+' || in[e] == '-')) ++e;
          if (e < n && digit(in[e])) {
            t.kind = Token::Float;
            i = e;
            while (i < n && digit(in[i])) ++i;
          }
        }
      }
      t.end = i;
      if (t.kind == Token::Float && i < n && (in[i] == 'f' || in[i] == 'F') && (i + 1 >= n || !identChar(in[i + 1]))) {
        t.suffix = 1;
        ++i;
      } else if (i < n && identChar(in[i])) {
        while (i < n && identChar(in[i])) ++i;  // u/lf suffixes and malformed numbers stay as they are
        t.kind = Token::Int;
      }
    } else {
      if (c == '#' && lineStart) directive = true;
      ++i;
    }
    if (t.kind != Token::Blank) lineStart = false;
    if (t.kind != Token::Float) t.end = i;
    t.directive = directive;
    out.push_back(t);
  }
  return out;
}

namespace {

using Token = SourceToken;

// The literal spelled so that a double-precision reader gets its float value,
// or empty when it already does (or does not fit a float).
std::string singlePrecision(const std::string& literal) {
  const double d = std::strtod(literal.c_str(), nullptr);
  const float f = std::strtof(literal.c_str(), nullptr);
  if (!std::isfinite(f) || static_cast<double>(f) == d) return {};
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", static_cast<double>(f));
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

struct Edit {
  size_t at, length;
  std::string text;
};

// `do STATEMENT; while` → `do { STATEMENT; } while`, for a simple statement that
// holds no other do-while and lies outside preprocessor lines.
void braceDoWhileBodies(const std::string& in, const std::vector<Token>& toks, std::vector<Edit>* edits) {
  auto text = [&](const Token& t) { return in.substr(t.begin, t.end - t.begin); };
  std::vector<size_t> sig;  // indices of significant tokens
  for (size_t k = 0; k < toks.size(); ++k)
    if (toks[k].kind != Token::Blank) sig.push_back(k);
  for (size_t s = 0; s + 1 < sig.size(); ++s) {
    const Token& d = toks[sig[s]];
    if (d.kind != Token::Ident || d.directive || text(d) != "do") continue;
    const Token& first = toks[sig[s + 1]];
    if (first.directive || (first.kind == Token::Punct && in[first.begin] == '{') ||
        (first.kind == Token::Ident && text(first) == "do"))
      continue;
    int depth = 0;
    size_t e = s + 1;
    bool ok = false;
    for (; e < sig.size(); ++e) {
      const Token& t = toks[sig[e]];
      if (t.directive) break;
      // A nested do-while is left alone; stopping here also keeps the scan linear.
      if (t.kind == Token::Ident && text(t) == "do") break;
      if (t.kind != Token::Punct) continue;
      const char c = in[t.begin];
      if (c == '(' || c == '[') ++depth;
      if (c == ')' || c == ']') --depth;
      if (c == '{' || c == '}' || depth < 0) break;
      if (c == ';' && depth == 0) {
        ok = e + 1 < sig.size() && toks[sig[e + 1]].kind == Token::Ident && !toks[sig[e + 1]].directive &&
             text(toks[sig[e + 1]]) == "while";
        break;
      }
    }
    if (!ok) continue;
    edits->push_back({d.end, 0, " {"});
    edits->push_back({toks[sig[e]].end, 0, " }"});
  }
}

}  // namespace

int sourceVersion(const std::string& text, int defaultVersion) {
  static const std::regex version(R"(^\s*#\s*version\s+(\d+))");
  std::smatch m;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (std::regex_search(line, m, version)) {
      const std::string digits = m[1];
      return digits.size() > 6 ? 999999 : std::stoi(digits);  // no such version: glslang says so
    }
    start = end + 1;
  }
  return defaultVersion;
}

std::string normalizeSource(const std::string& text, int defaultVersion) {
  std::string in = joinContinuations(text);
  const int version = sourceVersion(in, defaultVersion);
  const std::vector<Token> toks = lexSource(in);
  std::vector<Edit> edits;
  for (const Token& t : toks) {
    if (t.kind != Token::Float) continue;
    std::string exact = singlePrecision(in.substr(t.begin, t.end - t.begin));
    if (!exact.empty()) edits.push_back({t.begin, t.end - t.begin, exact});
    if (t.suffix && version < 120) edits.push_back({t.end, t.suffix, ""});
  }
  braceDoWhileBodies(in, toks, &edits);
  // glslang's `defined` knows only macros #defined in the text, not __VERSION__, __LINE__
  // or __FILE__, which GLSL's preprocessor defines.
  for (size_t k = 0; k < toks.size(); ++k) {
    if (!toks[k].directive || toks[k].kind != Token::Ident || in.compare(toks[k].begin, 7, "defined") != 0 ||
        toks[k].end - toks[k].begin != 7)
      continue;
    size_t j = k + 1, last;
    auto skipBlank = [&] {
      while (j < toks.size() && toks[j].kind == Token::Blank && toks[j].directive && in[toks[j].begin] != '\n') ++j;
    };
    skipBlank();
    bool paren = j < toks.size() && toks[j].directive && in[toks[j].begin] == '(' && toks[j].kind == Token::Punct;
    if (paren) {
      ++j;
      skipBlank();
    }
    if (j >= toks.size() || toks[j].kind != Token::Ident || !toks[j].directive) continue;
    const std::string name = in.substr(toks[j].begin, toks[j].end - toks[j].begin);
    if (name != "__VERSION__" && name != "__LINE__" && name != "__FILE__") continue;
    last = j;
    if (paren) {
      ++j;
      skipBlank();
      if (j >= toks.size() || in[toks[j].begin] != ')') continue;
      last = j;
    }
    edits.push_back({toks[k].begin, toks[last].end - toks[k].begin, "1"});
    k = last;
  }
  if (edits.empty()) return in;
  std::stable_sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) { return a.at < b.at; });
  std::string out;
  out.reserve(in.size() + edits.size() * 8);
  size_t pos = 0;
  for (const Edit& e : edits) {
    out.append(in, pos, e.at - pos);
    out += e.text;
    pos = e.at + e.length;
  }
  out.append(in, pos, std::string::npos);
  return out;
}

}  // namespace vgpu::frontend
