// vgpu's JSON values read and written by nlohmann-json (RFC 8259): this file only converts
// between the two. Bytes that are not UTF-8 are written as U+FFFD rather than refused.
#include "vgpu/json.h"

#include <cmath>
#include <nlohmann/json.hpp>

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

namespace {

using Tree = nlohmann::ordered_json;
constexpr int kMaxDepth = 512;  // DAP messages nest a few levels; deeper input is refused

Tree toTree(const Json& j) {
  switch (j.kind()) {
    case Json::Kind::Null: return nullptr;
    case Json::Kind::Bool: return j.asBool();
    case Json::Kind::Number: {
      double n = j.asNumber();
      if (!std::isfinite(n)) return nullptr;
      if (n == std::floor(n) && std::fabs(n) < 1e15) return int64_t(n);  // 3, not 3.0
      return n;
    }
    case Json::Kind::String: return j.asString();
    case Json::Kind::Array: {
      Tree t = Tree::array();
      for (const Json& v : j.items()) t.push_back(toTree(v));
      return t;
    }
    case Json::Kind::Object: {
      Tree t = Tree::object();
      for (const auto& [k, v] : j.members()) t[k] = toTree(v);
      return t;
    }
  }
  return nullptr;
}

bool fromTree(const Tree& t, Json* out, int depth) {
  if (depth > kMaxDepth) return false;
  switch (t.type()) {
    case Tree::value_t::null: *out = Json(); return true;
    case Tree::value_t::boolean: *out = Json(t.get<bool>()); return true;
    case Tree::value_t::number_integer:
    case Tree::value_t::number_unsigned:
    case Tree::value_t::number_float: *out = Json(t.get<double>()); return true;
    case Tree::value_t::string: *out = Json(t.get<std::string>()); return true;
    case Tree::value_t::array:
      *out = Json::array();
      for (const Tree& v : t) {
        Json item;
        if (!fromTree(v, &item, depth + 1)) return false;
        out->push(std::move(item));
      }
      return true;
    case Tree::value_t::object:
      *out = Json::object();
      for (auto it = t.begin(); it != t.end(); ++it) {
        Json item;
        if (!fromTree(it.value(), &item, depth + 1)) return false;
        out->set(it.key(), std::move(item));
      }
      return true;
    default: return false;  // binary values do not come from text
  }
}

}  // namespace

std::string jsonQuote(const std::string& s) { return Tree(s).dump(-1, ' ', false, Tree::error_handler_t::replace); }

std::string Json::dump() const { return toTree(*this).dump(-1, ' ', false, Tree::error_handler_t::replace); }

bool Json::parse(const std::string& text, Json* out, std::string* error) {
  Tree t;
  try {
    t = Tree::parse(text);
  } catch (const Tree::parse_error& e) {
    // "[json.exception.parse_error.101] parse error at line 1, column 4: syntax error ..."
    std::string what = e.what();
    size_t colon = what.find(": ");
    *error = "offset " + std::to_string(e.byte ? e.byte - 1 : 0) + ": " +
             (colon == std::string::npos ? what : what.substr(colon + 2));
    return false;
  }
  if (!fromTree(t, out, 0)) {
    *error = "offset 0: the value nests deeper than " + std::to_string(kMaxDepth) + " levels";
    return false;
  }
  return true;
}

}  // namespace vgpu
