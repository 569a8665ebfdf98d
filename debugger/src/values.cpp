// Values in GLSL notation (vec3(0, 0.707107, 0.707107), matrices column by column, structs as
// {member = value}) and the named values of a step grouped by scope.
#include <cstdio>
#include <cstring>

#include "session.h"

namespace vgpu::debugger {

using Kind = vm::TypeInfo::Kind;

static std::string glslTypeName(const vm::Program& p, uint32_t type) {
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
    case Kind::Array: return glslTypeName(p, t.element) + "[" + std::to_string(t.count) + "]";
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
  const std::vector<uint32_t>& words;
  int precision;
  size_t cursor = 0;

  uint32_t word() { return cursor < words.size() ? words[cursor++] : 0; }
  std::string next(Kind k) { return scalarText(k, word(), precision); }

  std::string value(uint32_t type) {
    const vm::TypeInfo& t = p.types()[type];
    switch (t.kind) {
      case Kind::Float: case Kind::Int: case Kind::UInt: case Kind::Bool: return next(t.kind);
      case Kind::Image: case Kind::Sampler: case Kind::SampledImage:
        return "sampler(unit " + std::to_string(int32_t(word())) + ")";
      case Kind::Vector: case Kind::Matrix: case Kind::Array: {
        std::string out = glslTypeName(p, type) + "(";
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

std::string Session::format(const Evaluated& v) const {
  if (!v.ok()) return v.error;
  if (!v.program || v.type >= v.program->types().size()) return "?";
  Formatter f{*v.program, v.words, precision_};
  return f.value(v.type);
}

std::string Session::typeName(const Evaluated& v) const {
  return v.program ? glslTypeName(*v.program, v.type) : "";
}

std::string Session::typeName(uint32_t type) const { return glslTypeName(program(), type); }

std::string Session::formatValue(const vm::TraceStep::Value& tv, int lane) const {
  uint32_t n = tv.type < program().types().size() ? program().types()[tv.type].scalars : 0;
  if (tv.stride ? tv.words.size() < size_t(n) * tv.stride : tv.words.size() < n) return "<no value>";
  std::vector<uint32_t> words(n);
  for (uint32_t i = 0; i < n; ++i) words[i] = tv.stride ? tv.words[size_t(i) * tv.stride + size_t(lane)] : tv.words[i];
  Formatter f{program(), words, precision_};
  return f.value(tv.type);
}

std::vector<const vm::TraceStep::Value*> Session::scope(size_t stepIndex, Scope which) const {
  std::vector<const vm::TraceStep::Value*> out;
  if (t_->steps.empty()) return out;
  if (stepIndex >= t_->steps.size()) stepIndex = t_->final.empty() ? t_->steps.size() - 1 : t_->steps.size();
  const vm::Program& p = program();
  int fn = stepIndex == t_->steps.size() || t_->steps[stepIndex]->callStack.empty() ? p.entryFunction()
                                                                              : t_->steps[stepIndex]->callStack.back();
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
