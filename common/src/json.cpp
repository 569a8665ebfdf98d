// JSON reading and writing (RFC 8259), enough for DAP messages: UTF-8 passes through unchanged,
// \uXXXX escapes (with surrogate pairs) become UTF-8.
#include "vgpu/json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace vgpu {

namespace {
const Json kNull;
}

const Json& Json::operator[](const std::string& key) const {
  if (kind_ != Kind::Object) return kNull;
  for (const auto& [k, v] : members_)
    if (k == key) return v;
  return kNull;
}

bool Json::has(const std::string& key) const {
  if (kind_ != Kind::Object) return false;
  for (const auto& m : members_)
    if (m.first == key) return true;
  return false;
}

Json& Json::set(const std::string& key, Json value) {
  kind_ = Kind::Object;
  for (auto& m : members_)
    if (m.first == key) {
      m.second = std::move(value);
      return *this;
    }
  members_.emplace_back(key, std::move(value));
  return *this;
}

Json& Json::push(Json value) {
  kind_ = Kind::Array;
  items_.push_back(std::move(value));
  return *this;
}

std::string jsonQuote(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += char(c);
        }
    }
  }
  return out + "\"";
}

std::string Json::dump() const {
  switch (kind_) {
    case Kind::Null: return "null";
    case Kind::Bool: return bool_ ? "true" : "false";
    case Kind::Number: {
      if (!std::isfinite(number_)) return "null";
      char buf[32];
      if (number_ == std::floor(number_) && std::fabs(number_) < 1e15)
        std::snprintf(buf, sizeof buf, "%.0f", number_);
      else
        std::snprintf(buf, sizeof buf, "%.17g", number_);
      return buf;
    }
    case Kind::String: return jsonQuote(string_);
    case Kind::Array: {
      std::string out = "[";
      for (size_t i = 0; i < items_.size(); ++i) {
        if (i) out += ",";
        out += items_[i].dump();
      }
      return out + "]";
    }
    case Kind::Object: {
      std::string out = "{";
      for (size_t i = 0; i < members_.size(); ++i) {
        if (i) out += ",";
        out += jsonQuote(members_[i].first) + ":" + members_[i].second.dump();
      }
      return out + "}";
    }
  }
  return "null";
}

class JsonParser {
 public:
  explicit JsonParser(const std::string& t) : t_(t) {}

  bool document(Json* out, std::string* error) {
    bool ok = value(out, 0) && (ws(), p_ == t_.size() || fail("end of input"));
    if (!ok) *error = "offset " + std::to_string(p_) + ": expected " + expected_;
    return ok;
  }

 private:
  const std::string& t_;
  size_t p_ = 0;
  std::string expected_;

  bool fail(const char* what) {
    if (expected_.empty()) expected_ = what;
    return false;
  }
  void ws() {
    while (p_ < t_.size() && (t_[p_] == ' ' || t_[p_] == '\t' || t_[p_] == '\n' || t_[p_] == '\r')) ++p_;
  }
  bool word(const char* w) {
    size_t n = std::char_traits<char>::length(w);
    if (t_.compare(p_, n, w) != 0) return false;
    p_ += n;
    return true;
  }

  bool value(Json* out, int depth) {
    if (depth > 200) return fail("less nesting");
    ws();
    if (p_ >= t_.size()) return fail("a value");
    char c = t_[p_];
    if (c == '{') return object(out, depth);
    if (c == '[') return array(out, depth);
    if (c == '"') {
      out->kind_ = Json::Kind::String;
      return string(&out->string_);
    }
    if (word("true")) { *out = Json(true); return true; }
    if (word("false")) { *out = Json(false); return true; }
    if (word("null")) { *out = Json(); return true; }
    if (c == '-' || (c >= '0' && c <= '9')) {
      const char* begin = t_.c_str() + p_;
      char* end = nullptr;
      double d = std::strtod(begin, &end);
      if (end == begin) return fail("a number");
      p_ += size_t(end - begin);
      *out = Json(d);
      return true;
    }
    return fail("a value");
  }

  bool object(Json* out, int depth) {
    *out = Json::object();
    ++p_;
    ws();
    if (p_ < t_.size() && t_[p_] == '}') { ++p_; return true; }
    for (;;) {
      ws();
      std::string key;
      if (p_ >= t_.size() || t_[p_] != '"') return fail("a member name");
      if (!string(&key)) return false;
      ws();
      if (p_ >= t_.size() || t_[p_] != ':') return fail("':'");
      ++p_;
      Json v;
      if (!value(&v, depth + 1)) return false;
      out->members_.emplace_back(std::move(key), std::move(v));
      ws();
      if (p_ < t_.size() && t_[p_] == ',') { ++p_; continue; }
      if (p_ < t_.size() && t_[p_] == '}') { ++p_; return true; }
      return fail("',' or '}'");
    }
  }

  bool array(Json* out, int depth) {
    *out = Json::array();
    ++p_;
    ws();
    if (p_ < t_.size() && t_[p_] == ']') { ++p_; return true; }
    for (;;) {
      Json v;
      if (!value(&v, depth + 1)) return false;
      out->items_.push_back(std::move(v));
      ws();
      if (p_ < t_.size() && t_[p_] == ',') { ++p_; continue; }
      if (p_ < t_.size() && t_[p_] == ']') { ++p_; return true; }
      return fail("',' or ']'");
    }
  }

  bool hex4(unsigned* v) {
    if (p_ + 4 > t_.size()) return fail("4 hex digits");
    *v = 0;
    for (int i = 0; i < 4; ++i) {
      char c = t_[p_++];
      int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
      if (d < 0) return fail("4 hex digits");
      *v = *v * 16 + unsigned(d);
    }
    return true;
  }

  static void utf8(unsigned cp, std::string* s) {
    if (cp < 0x80) {
      *s += char(cp);
    } else if (cp < 0x800) {
      *s += char(0xC0 | (cp >> 6));
      *s += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      *s += char(0xE0 | (cp >> 12));
      *s += char(0x80 | ((cp >> 6) & 0x3F));
      *s += char(0x80 | (cp & 0x3F));
    } else {
      *s += char(0xF0 | (cp >> 18));
      *s += char(0x80 | ((cp >> 12) & 0x3F));
      *s += char(0x80 | ((cp >> 6) & 0x3F));
      *s += char(0x80 | (cp & 0x3F));
    }
  }

  bool string(std::string* s) {
    ++p_;  // opening quote
    while (p_ < t_.size()) {
      char c = t_[p_++];
      if (c == '"') return true;
      if (c != '\\') {
        *s += c;
        continue;
      }
      if (p_ >= t_.size()) break;
      char e = t_[p_++];
      switch (e) {
        case '"': *s += '"'; break;
        case '\\': *s += '\\'; break;
        case '/': *s += '/'; break;
        case 'b': *s += '\b'; break;
        case 'f': *s += '\f'; break;
        case 'n': *s += '\n'; break;
        case 'r': *s += '\r'; break;
        case 't': *s += '\t'; break;
        case 'u': {
          unsigned cp = 0;
          if (!hex4(&cp)) return false;
          if (cp >= 0xD800 && cp < 0xDC00 && t_.compare(p_, 2, "\\u") == 0) {
            p_ += 2;
            unsigned lo = 0;
            if (!hex4(&lo)) return false;
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          }
          utf8(cp, s);
          break;
        }
        default: return fail("a valid escape");
      }
    }
    return fail("a closing '\"'");
  }
};

bool Json::parse(const std::string& text, Json* out, std::string* error) {
  JsonParser p(text);
  return p.document(out, error);
}

}  // namespace vgpu
