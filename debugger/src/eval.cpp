// print's expressions (NAME, .member, .xyzw/.rgba/.stpq swizzles, [index]) over a recorded step,
// and values in GLSL notation: vec3(0, 0.707107, 0.707107), matrices column by column.
#include <cctype>
#include <cstdio>
#include <cstring>

#include "session.h"

namespace vgpu::debugger {

using Kind = vm::TypeInfo::Kind;

namespace {

int component(char c) {
  const char* sets[] = {"xyzw", "rgba", "stpq"};
  for (const char* s : sets)
    if (const char* p = std::strchr(s, c); p && c) return int(p - s);
  return -1;
}

bool scalarKind(Kind k) { return k == Kind::Float || k == Kind::Int || k == Kind::UInt || k == Kind::Bool; }

}  // namespace

static std::string typeName(const vm::Program& p, uint32_t type) {
  if (type >= p.types().size()) return "?";
  const vm::TypeInfo& t = p.types()[type];
  auto prefix = [&](uint32_t elem) {
    Kind k = elem < p.types().size() ? p.types()[elem].kind : Kind::Float;
    return std::string(k == Kind::Int ? "ivec" : k == Kind::UInt ? "uvec" : k == Kind::Bool ? "bvec" : "vec");
  };
  switch (t.kind) {
    case Kind::Float: return "float";
    case Kind::Int: return "int";
    case Kind::UInt: return "uint";
    case Kind::Bool: return "bool";
    case Kind::Vector: return prefix(t.element) + std::to_string(t.count);
    case Kind::Matrix: {
      uint32_t rows = t.element < p.types().size() ? p.types()[t.element].count : 0;
      return rows == t.count ? "mat" + std::to_string(t.count) : "mat" + std::to_string(t.count) + "x" + std::to_string(rows);
    }
    case Kind::Array: return typeName(p, t.element) + "[" + std::to_string(t.count) + "]";
    case Kind::Struct: return t.name.empty() ? "struct" : t.name;
    case Kind::Image: case Kind::Sampler: case Kind::SampledImage: return "sampler";
    default: return "?";
  }
}

static std::string scalarText(Kind k, uint32_t w, int precision) {
  char buf[48];
  switch (k) {
    case Kind::Float: {
      float f;
      std::memcpy(&f, &w, 4);
      std::snprintf(buf, sizeof buf, "%.*g", precision, double(f));
      return buf;
    }
    case Kind::Int: return std::to_string(int32_t(w));
    case Kind::UInt: return std::to_string(w) + "u";
    case Kind::Bool: return w ? "true" : "false";
    default: return std::to_string(int32_t(w));
  }
}

namespace {

struct Formatter {
  const vm::Program& p;
  const Evaluated& v;
  int lane, precision;
  size_t cursor = 0;

  std::string next(Kind k) { return scalarText(k, v.word(cursor++, lane), precision); }

  std::string value(uint32_t type) {
    const vm::TypeInfo& t = p.types()[type];
    switch (t.kind) {
      case Kind::Float: case Kind::Int: case Kind::UInt: case Kind::Bool: return next(t.kind);
      case Kind::Image: case Kind::Sampler: case Kind::SampledImage:
        return "sampler(unit " + std::to_string(int32_t(v.word(cursor++, lane))) + ")";
      case Kind::Vector: case Kind::Matrix: case Kind::Array: {
        std::string out = typeName(p, type) + "(";
        for (uint32_t i = 0; i < t.count; ++i) out += (i ? ", " : "") + value(t.element);
        return out + ")";
      }
      case Kind::Struct: {
        std::string out = "{";
        for (size_t i = 0; i < t.members.size(); ++i) {
          std::string name = i < t.memberNames.size() && !t.memberNames[i].empty() ? t.memberNames[i] : "_" + std::to_string(i);
          out += (i ? ", " : "") + name + " = " + value(t.members[i]);
        }
        return out + "}";
      }
      default: cursor += t.scalars; return "?";
    }
  }
};

}  // namespace

std::string Session::format(const Evaluated& v, int lane) const {
  if (!v.ok()) return v.error;
  const vm::Program& p = program();
  Formatter f{p, v, lane, precision_};
  if (v.swizzle > 0) {
    Kind k = p.types()[v.type].kind;
    std::string prefix = k == Kind::Int ? "ivec" : k == Kind::UInt ? "uvec" : k == Kind::Bool ? "bvec" : "vec";
    std::string out = prefix + std::to_string(v.swizzle) + "(";
    for (int i = 0; i < v.swizzle; ++i) out += (i ? ", " : "") + f.next(k);
    return out + ")";
  }
  return f.value(v.type);
}

std::string Session::formatValue(const vm::TraceStep::Value& tv, int lane) const {
  Evaluated e;
  e.type = tv.type;
  e.words = tv.words;
  e.stride = tv.stride;
  uint32_t n = tv.type < program().types().size() ? program().types()[tv.type].scalars : 0;
  if (tv.stride && tv.words.size() < size_t(n) * tv.stride) n = uint32_t(tv.words.size() / tv.stride);
  if (!tv.stride && tv.words.size() < n) n = uint32_t(tv.words.size());
  for (uint32_t i = 0; i < n; ++i) e.scalars.push_back(i);
  if (n < (tv.type < program().types().size() ? program().types()[tv.type].scalars : 0)) return "<no value>";
  return format(e, lane);
}

Evaluated Session::evaluate(const std::string& exprIn, size_t stepIndex) const {
  Evaluated r;
  std::string expr;
  for (char c : exprIn)
    if (!std::isspace(static_cast<unsigned char>(c))) expr += c;
  auto fail = [&](std::string msg) {
    r.error = "error: " + msg;
    return r;
  };
  if (steps_.empty()) return fail("the invocation executed no source line");
  if (stepIndex >= steps_.size()) stepIndex = final_.empty() ? steps_.size() - 1 : steps_.size();
  const vm::Program& p = program();
  size_t i = 0;
  auto ident = [&]() {
    size_t b = i;
    while (i < expr.size() && (std::isalnum(static_cast<unsigned char>(expr[i])) || expr[i] == '_')) ++i;
    return expr.substr(b, i - b);
  };
  if (expr.empty()) return fail("print needs an expression (a variable, swizzle, array element or member)");
  if (!(std::isalpha(static_cast<unsigned char>(expr[0])) || expr[0] == '_'))
    return fail("expected a variable name at '" + expr + "'");
  std::string name = ident();
  const vm::TraceStep::Value* found = nullptr;
  for (const auto* v : values(stepIndex))
    if (v->name == name) {
      found = v;
      break;
    }
  if (!found) {
    if (name.rfind("gl_", 0) == 0)
      return fail("'" + name + "' is not used by this shader, so it has no value" +
                  (fragment() ? " (the pixel is (" + std::to_string(target_.x) + ", " + std::to_string(target_.y) + "))" : ""));
    return fail("no variable '" + name + "' in the current scope");
  }
  if (found->type >= p.types().size()) return fail("'" + name + "' has no value here");
  r.type = found->type;
  r.words = found->words;
  r.stride = found->stride;
  for (uint32_t s = 0; s < p.types()[r.type].scalars; ++s) r.scalars.push_back(s);
  if (r.stride ? found->words.size() < r.scalars.size() * r.stride : found->words.size() < r.scalars.size())
    return fail("'" + name + "' has no value here");
  std::string shown = name;

  while (i < expr.size()) {
    const vm::TypeInfo& t = p.types()[r.type];
    if (expr[i] == '.') {
      ++i;
      std::string field = ident();
      if (field.empty()) return fail("expected a member or swizzle after '" + shown + ".'");
      if (r.swizzle > 0 || t.kind == Kind::Vector) {
        int n = r.swizzle > 0 ? r.swizzle : int(t.count);
        uint32_t elem = r.swizzle > 0 ? r.type : t.element;
        if (field.size() > 4) return fail("swizzle '." + field + "' has more than 4 components");
        std::vector<uint32_t> picked;
        for (char c : field) {
          int k = component(c);
          if (k < 0 || k >= n) return fail("'" + shown + "' (" + std::to_string(n) + " components) has no component '" + c + "'");
          picked.push_back(r.scalars[size_t(k)]);
        }
        r.scalars = picked;
        r.type = elem;
        r.swizzle = field.size() == 1 ? 0 : int(field.size());
      } else if (t.kind == Kind::Struct) {
        size_t m = 0;
        uint32_t offset = 0;
        for (; m < t.members.size(); ++m) {
          if (m < t.memberNames.size() && t.memberNames[m] == field) break;
          offset += p.types()[t.members[m]].scalars;
        }
        if (m == t.members.size()) return fail("'" + shown + "' (" + typeName(p, r.type) + ") has no member '" + field + "'");
        uint32_t n = p.types()[t.members[m]].scalars;
        r.scalars = std::vector<uint32_t>(r.scalars.begin() + offset, r.scalars.begin() + offset + n);
        r.type = t.members[m];
      } else {
        return fail("'" + shown + "' is a " + typeName(p, r.type) + ", which has no members");
      }
      shown += "." + field;
    } else if (expr[i] == '[') {
      ++i;
      size_t close = expr.find(']', i);
      if (close == std::string::npos) return fail("missing ']' in '" + exprIn + "'");
      std::string idx = expr.substr(i, close - i);
      i = close + 1;
      long index = 0;
      if (!idx.empty() && std::isdigit(static_cast<unsigned char>(idx[0]))) {
        for (char c : idx) {
          if (!std::isdigit(static_cast<unsigned char>(c))) return fail("bad index '" + idx + "'");
          index = index * 10 + (c - '0');
          if (index > 1 << 20) return fail("index " + idx + " is out of range");
        }
      } else {
        Evaluated iv = evaluate(idx, stepIndex);
        if (!iv.ok()) return iv;
        const vm::TypeInfo& it = p.types()[iv.type];
        if (iv.swizzle || iv.scalars.size() != 1 || (it.kind != Kind::Int && it.kind != Kind::UInt))
          return fail("index '" + idx + "' is not an integer");
        index = int32_t(iv.word(0, lane_));
      }
      uint32_t n = 0, elem = 0;
      if (r.swizzle > 0) {
        n = uint32_t(r.swizzle);
        elem = r.type;
      } else if (t.kind == Kind::Array || t.kind == Kind::Matrix || t.kind == Kind::Vector) {
        n = t.count;
        elem = t.element;
      } else {
        return fail("'" + shown + "' is a " + typeName(p, r.type) + ", which cannot be indexed");
      }
      if (index < 0 || uint32_t(index) >= n)
        return fail("index " + std::to_string(index) + " is out of range for '" + shown + "' (" + std::to_string(n) + " elements)");
      uint32_t es = r.swizzle > 0 ? 1 : p.types()[elem].scalars;
      r.scalars = std::vector<uint32_t>(r.scalars.begin() + uint32_t(index) * es, r.scalars.begin() + (uint32_t(index) + 1) * es);
      r.type = elem;
      r.swizzle = 0;
      shown += "[" + idx + "]";
    } else {
      return fail("unexpected '" + expr.substr(i) + "' in '" + exprIn + "'");
    }
  }
  (void)scalarKind;
  return r;
}

std::vector<const vm::TraceStep::Value*> Session::scope(size_t stepIndex, Scope which) const {
  std::vector<const vm::TraceStep::Value*> out;
  if (steps_.empty()) return out;
  if (stepIndex >= steps_.size()) stepIndex = final_.empty() ? steps_.size() - 1 : steps_.size();
  const vm::Program& p = program();
  int fn = stepIndex == steps_.size() || steps_[stepIndex]->callStack.empty() ? p.entryFunction()
                                                                              : steps_[stepIndex]->callStack.back();
  const auto& params = p.functions()[size_t(fn)].parameters;
  for (const auto* vp : values(stepIndex)) {
    const auto& v = *vp;
    bool param = false;
    for (uint32_t id : params) param = param || id == v.id;
    int var = p.variableById(v.id);
    const vm::Variable* vd = var >= 0 ? &p.variables()[size_t(var)] : nullptr;
    bool match = false;
    switch (which) {
      case Scope::Args: match = param; break;
      case Scope::Locals: match = !param && vd && vd->function >= 0; break;
      case Scope::Uniforms: match = vd && vd->function < 0 && vd->storage == vm::Storage::Uniform; break;
      case Scope::Inputs: match = vd && vd->function < 0 && vd->storage == vm::Storage::Input; break;
      case Scope::Outputs: match = vd && vd->function < 0 && vd->storage == vm::Storage::Output; break;
      case Scope::Globals: match = vd && vd->function < 0 && vd->storage == vm::Storage::Private; break;
    }
    if (match) out.push_back(vp);
  }
  return out;
}

}  // namespace vgpu::debugger
