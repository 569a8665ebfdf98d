// Value constructors, numeric views and dump-style formatting.
#include <vgpu/trace.h>

#include <cinttypes>
#include <cmath>
#include <cstring>

namespace vgpu::trace {

Value Value::boolean(bool b) {
  Value v;
  v.type = b ? Type::True : Type::False;
  return v;
}
Value Value::sint(int64_t x) {
  Value v;
  v.type = x < 0 ? Type::SInt : Type::UInt;
  v.i = x;
  return v;
}
Value Value::uint(uint64_t x) {
  Value v;
  v.type = Type::UInt;
  v.u = x;
  return v;
}
Value Value::real(float x) {
  Value v;
  v.type = Type::Float;
  v.f = x;
  return v;
}
Value Value::real(double x) {
  Value v;
  v.type = Type::Double;
  v.d = x;
  return v;
}
Value Value::string(const std::string& s) {
  Value v;
  v.type = Type::String;
  v.bytes = s;
  return v;
}
Value Value::blob(const void* data, size_t size) {
  Value v;
  if (!data) return v;
  v.type = Type::Blob;
  v.bytes.assign(static_cast<const char*>(data), size);
  return v;
}
Value Value::enumeration(const EnumSig* sig, int64_t x) {
  Value v;
  v.type = Type::Enum;
  v.enumSig = sig;
  v.i = x;
  return v;
}
Value Value::bitmask(const BitmaskSig* sig, uint64_t x) {
  Value v;
  v.type = Type::Bitmask;
  v.bitmaskSig = sig;
  v.u = x;
  return v;
}
Value Value::array(std::vector<Value> items) {
  Value v;
  v.type = Type::Array;
  v.items = std::move(items);
  return v;
}
Value Value::structure(const StructSig* sig, std::vector<Value> members) {
  Value v;
  v.type = Type::Struct;
  v.structSig = sig;
  v.items = std::move(members);
  return v;
}
Value Value::pointer(uint64_t address) {
  Value v;
  if (!address) return v;
  v.type = Type::Opaque;
  v.u = address;
  return v;
}

const Value& Value::machine() const {
  return type == Type::Repr && items.size() == 2 ? items[1] : *this;
}

bool Value::isNumeric() const {
  switch (machine().type) {
    case Type::False: case Type::True: case Type::SInt: case Type::UInt: case Type::Float: case Type::Double:
    case Type::Enum: case Type::Bitmask:
      return true;
    default: return false;
  }
}

int64_t Value::toSInt() const {
  const Value& v = machine();
  switch (v.type) {
    case Type::True: return 1;
    case Type::SInt: case Type::Enum: return v.i;
    case Type::UInt: case Type::Bitmask: return int64_t(v.u);
    case Type::Float: return std::isfinite(v.f) && std::fabs(v.f) < 9.2e18f ? int64_t(v.f) : 0;
    case Type::Double: return std::isfinite(v.d) && std::fabs(v.d) < 9.2e18 ? int64_t(v.d) : 0;
    default: return 0;
  }
}
uint64_t Value::toUInt() const {
  const Value& v = machine();
  if (v.type == Type::Opaque) return v.u;
  return uint64_t(v.toSInt());
}
double Value::toDouble() const {
  const Value& v = machine();
  switch (v.type) {
    case Type::Float: return v.f;
    case Type::Double: return v.d;
    case Type::UInt: case Type::Bitmask: return double(v.u);
    default: return double(v.toSInt());
  }
}
uint64_t Value::address() const {
  const Value& v = machine();
  return v.type == Type::Opaque ? v.u : 0;
}

namespace {

std::string real(double d, int digits) {
  char buf[64];
  snprintf(buf, sizeof buf, "%.*g", digits, d);
  return buf;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += char(c);
    } else if (c == '\n') {
      out += "\\n";
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      snprintf(buf, sizeof buf, "\\%03o", c);
      out += buf;
    } else {
      out += char(c);
    }
  }
  return out + "\"";
}

}  // namespace

std::string format(const Value& v) {
  switch (v.type) {
    case Type::Null: return "NULL";
    case Type::False: return "false";
    case Type::True: return "true";
    case Type::SInt: return std::to_string(v.i);
    case Type::UInt: return std::to_string(v.u);
    case Type::Float: return real(v.f, 7);
    case Type::Double: return real(v.d, 17);
    case Type::String: return quoted(v.bytes);
    case Type::Blob: return "blob(" + std::to_string(v.bytes.size()) + ")";
    case Type::Enum: {
      const std::string* name = v.enumSig ? v.enumSig->nameOf(v.i) : nullptr;
      return name ? *name : std::to_string(v.i);
    }
    case Type::Bitmask: {
      std::string out;
      uint64_t rest = v.u;
      if (v.bitmaskSig)
        for (auto& [name, bits] : v.bitmaskSig->flags) {
          if (bits == 0 ? v.u == 0 : (rest & bits) == bits && bits) {
            if (!out.empty()) out += " | ";
            out += name;
            rest &= ~bits;
          }
        }
      if (rest || out.empty()) {
        char buf[32];
        snprintf(buf, sizeof buf, "0x%" PRIx64, rest);
        if (!out.empty()) out += " | ";
        out += buf;
      }
      return out;
    }
    case Type::Array: {
      std::string out = "{";
      for (size_t i = 0; i < v.items.size(); ++i) out += (i ? ", " : "") + format(v.items[i]);
      return out + "}";
    }
    case Type::Struct: {
      std::string out = "{";
      for (size_t i = 0; i < v.items.size(); ++i) {
        if (i) out += ", ";
        if (v.structSig && i < v.structSig->members.size()) out += v.structSig->members[i] + " = ";
        out += format(v.items[i]);
      }
      return out + "}";
    }
    case Type::Opaque: {
      char buf[32];
      snprintf(buf, sizeof buf, "0x%" PRIx64, v.u);
      return buf;
    }
    case Type::Repr: return v.items.empty() ? "?" : format(v.items[0]);
    case Type::WString: {
      std::string s;
      for (auto& c : v.items) s += c.u < 0x80 ? char(c.u) : '?';
      return "L" + quoted(s);
    }
  }
  return "?";
}

std::string format(const Call& call) {
  std::string out = std::to_string(call.no) + " " + call.name() + "(";
  for (size_t i = 0; i < call.args.size(); ++i) {
    if (i) out += ", ";
    if (call.sig && i < call.sig->args.size()) out += call.sig->args[i] + " = ";
    out += format(call.args[i]);
  }
  out += ")";
  if (call.hasRet) out += " = " + format(call.ret);
  if (call.flags & kFake) out += " // fake";
  if (call.flags & kIncomplete) out += " // incomplete";
  return out;
}

}  // namespace vgpu::trace
