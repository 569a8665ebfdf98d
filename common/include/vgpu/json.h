// A small JSON value for the debugger's --json events and the Debug Adapter Protocol, built with
// chained set()/push() calls; nlohmann-json reads and writes it (json.cpp converts).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace vgpu {

class Json {
 public:
  enum class Kind { Null, Bool, Number, String, Array, Object };

  Json() = default;
  Json(std::nullptr_t) {}
  Json(bool b) : kind_(Kind::Bool), bool_(b) {}
  Json(int n) : kind_(Kind::Number), number_(n) {}
  Json(long n) : kind_(Kind::Number), number_(double(n)) {}
  Json(long long n) : kind_(Kind::Number), number_(double(n)) {}
  Json(unsigned n) : kind_(Kind::Number), number_(n) {}
  Json(unsigned long n) : kind_(Kind::Number), number_(double(n)) {}
  Json(double n) : kind_(Kind::Number), number_(n) {}
  Json(const char* s) : kind_(Kind::String), string_(s) {}
  Json(std::string s) : kind_(Kind::String), string_(std::move(s)) {}
  static Json array() { Json j; j.kind_ = Kind::Array; return j; }
  static Json object() { Json j; j.kind_ = Kind::Object; return j; }

  Kind kind() const { return kind_; }
  bool isNull() const { return kind_ == Kind::Null; }
  bool isNumber() const { return kind_ == Kind::Number; }
  bool isString() const { return kind_ == Kind::String; }
  bool isArray() const { return kind_ == Kind::Array; }
  bool isObject() const { return kind_ == Kind::Object; }
  bool asBool(bool fallback = false) const { return kind_ == Kind::Bool ? bool_ : fallback; }
  double asNumber(double fallback = 0) const { return kind_ == Kind::Number ? number_ : fallback; }
  const std::string& asString() const { return string_; }
  const std::vector<Json>& items() const { return items_; }
  const std::vector<std::pair<std::string, Json>>& members() const { return members_; }

  // Object member (null when absent or not an object).
  const Json& operator[](const std::string& key) const;
  bool has(const std::string& key) const;
  // Sets (or replaces) an object member; returns *this for chaining.
  Json& set(const std::string& key, Json value);
  Json& push(Json value);

  std::string dump() const;  // compact, members in insertion order

  // Parses one JSON text; on failure returns false with "offset N: what is wrong" in *error.
  static bool parse(const std::string& text, Json* out, std::string* error);

 private:
  Kind kind_ = Kind::Null;
  bool bool_ = false;
  double number_ = 0;
  std::string string_;
  std::vector<Json> items_;
  std::vector<std::pair<std::string, Json>> members_;
};

// A string as a JSON string literal, quotes included.
std::string jsonQuote(const std::string& s);

}  // namespace vgpu
