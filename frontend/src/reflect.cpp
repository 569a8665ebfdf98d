// Reflection from the SPIR-V module: what GL calls the active attributes,
// varyings and uniforms, with GL-style names and the flattened scalar layout
// (see frontend.h) that the VM uses for the same variables.
#include <algorithm>
#include <cstring>
#include <map>
#include <set>

#include "passes.h"

namespace vgpu::frontend {

namespace {

using spirv::Inst;
using spirv::Module;

BaseType samplerBase(const Module& m, const Inst& image) {
  // OpTypeImage: result, sampled type, dim, depth, arrayed, ms, sampled, format
  const Inst* sampled = m.def(image.operand(1));
  int kind = 0;  // 0 float, 1 int, 2 uint
  if (sampled && sampled->op == spv::OpTypeInt) kind = sampled->operand(2) ? 1 : 2;
  const auto dim = spv::Dim(image.operand(2));
  const bool depth = image.operand(3) == 1, arrayed = image.operand(4) == 1;
  static const BaseType floatTable[][2] = {
      {BaseType::Sampler1D, BaseType::Sampler1DArray}, {BaseType::Sampler2D, BaseType::Sampler2DArray},
      {BaseType::Sampler3D, BaseType::Sampler3D},      {BaseType::SamplerCube, BaseType::SamplerCube},
      {BaseType::Sampler2DRect, BaseType::Sampler2DRect}, {BaseType::SamplerBuffer, BaseType::SamplerBuffer}};
  static const BaseType shadowTable[][2] = {
      {BaseType::Sampler1DShadow, BaseType::Sampler1DArrayShadow},
      {BaseType::Sampler2DShadow, BaseType::Sampler2DArrayShadow},
      {BaseType::Sampler3D, BaseType::Sampler3D},
      {BaseType::SamplerCubeShadow, BaseType::SamplerCubeShadow},
      {BaseType::Sampler2DRectShadow, BaseType::Sampler2DRectShadow},
      {BaseType::SamplerBuffer, BaseType::SamplerBuffer}};
  static const BaseType intTable[][2] = {
      {BaseType::ISampler1D, BaseType::ISampler1DArray}, {BaseType::ISampler2D, BaseType::ISampler2DArray},
      {BaseType::ISampler3D, BaseType::ISampler3D},      {BaseType::ISamplerCube, BaseType::ISamplerCube},
      {BaseType::ISampler2DRect, BaseType::ISampler2DRect}, {BaseType::SamplerBuffer, BaseType::SamplerBuffer}};
  static const BaseType uintTable[][2] = {
      {BaseType::USampler1D, BaseType::USampler1DArray}, {BaseType::USampler2D, BaseType::USampler2DArray},
      {BaseType::USampler3D, BaseType::USampler3D},      {BaseType::USamplerCube, BaseType::USamplerCube},
      {BaseType::USampler2DRect, BaseType::USampler2DRect}, {BaseType::SamplerBuffer, BaseType::SamplerBuffer}};
  int d = dim == spv::Dim1D ? 0 : dim == spv::Dim2D ? 1 : dim == spv::Dim3D ? 2 : dim == spv::DimCube ? 3
          : dim == spv::DimRect ? 4 : 5;
  if (kind == 1) return intTable[d][arrayed];
  if (kind == 2) return uintTable[d][arrayed];
  return depth ? shadowTable[d][arrayed] : floatTable[d][arrayed];
}

// Type of a non-aggregate SPIR-V type (scalar, vector, matrix, sampler).
bool leafType(const Module& m, uint32_t typeId, Type* out) {
  const Inst* t = m.def(typeId);
  if (!t) return false;
  switch (t->op) {
    case spv::OpTypeFloat: *out = {BaseType::Float, 1, 1}; return true;
    case spv::OpTypeInt: *out = {t->operand(2) ? BaseType::Int : BaseType::UInt, 1, 1}; return true;
    case spv::OpTypeBool: *out = {BaseType::Bool, 1, 1}; return true;
    case spv::OpTypeVector: {
      Type e;
      if (!leafType(m, t->operand(1), &e)) return false;
      *out = {e.base, 1, int(t->operand(2))};
      return true;
    }
    case spv::OpTypeMatrix: {
      Type col;
      if (!leafType(m, t->operand(1), &col)) return false;
      *out = {col.base, int(t->operand(2)), col.rows};
      return true;
    }
    case spv::OpTypeSampledImage: {
      const Inst* img = m.def(t->operand(1));
      if (!img) return false;
      *out = {samplerBase(m, *img), 1, 1};
      return true;
    }
    case spv::OpTypeImage: *out = {samplerBase(m, *t), 1, 1}; return true;
    case spv::OpTypeSampler: *out = {BaseType::Sampler2D, 1, 1}; return true;
    default: return false;
  }
}

uint32_t scalarCount(const Module& m, uint32_t typeId) {
  const Inst* t = m.def(typeId);
  if (!t) return 0;
  switch (t->op) {
    case spv::OpTypeVector: return t->operand(2) * scalarCount(m, t->operand(1));
    case spv::OpTypeMatrix: return t->operand(2) * scalarCount(m, t->operand(1));
    case spv::OpTypeArray: return m.constantValue(t->operand(2)) * scalarCount(m, t->operand(1));
    case spv::OpTypeStruct: {
      uint32_t n = 0;
      for (size_t i = 1; i < t->operandCount(); ++i) n += scalarCount(m, t->operand(i));
      return n;
    }
    default: return 1;
  }
}

void flattenConstant(const Module& m, uint32_t id, std::vector<double>* out) {
  const Inst* c = m.def(id);
  if (!c) return;
  const Inst* type = m.def(c->operand(0));
  switch (c->op) {
    case spv::OpConstantTrue: out->push_back(1); break;
    case spv::OpConstantFalse: out->push_back(0); break;
    case spv::OpConstant: {
      uint32_t bits = c->operand(2);
      if (type && type->op == spv::OpTypeFloat) {
        float f;
        std::memcpy(&f, &bits, 4);
        out->push_back(f);
      } else if (type && type->op == spv::OpTypeInt && type->operand(2)) {
        out->push_back(double(int32_t(bits)));
      } else {
        out->push_back(double(bits));
      }
      break;
    }
    case spv::OpConstantComposite:
      for (size_t i = 2; i < c->operandCount(); ++i) flattenConstant(m, c->operand(i), out);
      break;
    case spv::OpConstantNull:
      out->insert(out->end(), scalarCount(m, c->operand(0)), 0.0);
      break;
    default: break;
  }
}

void uniformLeaves(const Module& m, uint32_t typeId, const std::string& name, uint32_t offset,
                   const Uniform& proto, std::vector<Uniform>* out) {
  const Inst* t = m.def(typeId);
  if (!t) return;
  if (t->op == spv::OpTypeStruct) {
    uint32_t off = offset;
    for (size_t i = 1; i < t->operandCount(); ++i) {
      auto mn = m.memberNames.find({typeId, uint32_t(i - 1)});
      std::string member = mn != m.memberNames.end() ? mn->second : "_" + std::to_string(i - 1);
      uniformLeaves(m, t->operand(i), name + "." + member, off, proto, out);
      off += scalarCount(m, t->operand(i));
    }
    return;
  }
  if (t->op == spv::OpTypeArray) {
    uint32_t n = m.constantValue(t->operand(2));
    uint32_t elem = t->operand(1);
    Type leaf;
    if (leafType(m, elem, &leaf)) {
      Uniform u = proto;
      u.name = name + "[0]";
      u.type = leaf;
      u.arraySize = int(n);
      u.scalarOffset = offset;
      u.elementStride = uint32_t(leaf.components());
      out->push_back(u);
      return;
    }
    uint32_t stride = scalarCount(m, elem);
    for (uint32_t i = 0; i < n; ++i)
      uniformLeaves(m, elem, name + "[" + std::to_string(i) + "]", offset + i * stride, proto, out);
    return;
  }
  Type leaf;
  if (!leafType(m, typeId, &leaf)) return;
  Uniform u = proto;
  u.name = name;
  u.type = leaf;
  u.scalarOffset = offset;
  u.elementStride = uint32_t(leaf.components());
  out->push_back(u);
}

void addVariable(const Module& m, uint32_t id, uint32_t pointee, const std::string& name, bool builtin,
                 std::vector<Variable>* out) {
  Variable v;
  v.name = name;
  v.variableId = id;
  v.builtin = builtin;
  v.flat = m.hasDecoration(id, spv::DecorationFlat);
  v.invariant = m.hasDecoration(id, spv::DecorationInvariant);
  const Inst* t = m.def(pointee);
  if (t && t->op == spv::OpTypeArray) {
    v.arraySize = int(m.constantValue(t->operand(2)));
    pointee = t->operand(1);
  }
  if (!leafType(m, pointee, &v.type)) v.type = {BaseType::Struct, 1, 1};
  out->push_back(v);
}

// Variables some instruction stores to / loads from (through any access chain).
std::set<uint32_t> accessedVariables(const Module& m, bool stores) {
  std::map<uint32_t, uint32_t> root;  // pointer id -> variable id
  std::set<uint32_t> stored;
  for (const Inst& in : m.insts) {
    if (in.op == spv::OpVariable) root[in.operand(1)] = in.operand(1);
    if ((in.op == spv::OpAccessChain || in.op == spv::OpInBoundsAccessChain) && root.count(in.operand(2)))
      root[in.operand(1)] = root[in.operand(2)];
    if (stores && (in.op == spv::OpStore || in.op == spv::OpCopyMemory) && root.count(in.operand(0)))
      stored.insert(root[in.operand(0)]);
    if (!stores && in.op == spv::OpLoad && root.count(in.operand(2))) stored.insert(root[in.operand(2)]);
    if (!stores && in.op == spv::OpCopyMemory && root.count(in.operand(1))) stored.insert(root[in.operand(1)]);
  }
  return stored;
}

}  // namespace

void reflect(const Module& m, Stage stage, Interface* iface) {
  (void)stage;
  const std::set<uint32_t> stored = accessedVariables(m, true);
  const std::set<uint32_t> loaded = accessedVariables(m, false);
  std::set<std::string> read, written;
  for (const Inst& in : m.insts) {
    if (in.op == spv::OpKill) iface->usesDiscard = true;
    if (in.op != spv::OpVariable) continue;
    const auto storage = spv::StorageClass(in.operand(2));
    const uint32_t id = in.operand(1);
    const Inst* ptr = m.def(in.operand(0));
    if (!ptr) continue;
    const uint32_t pointee = ptr->operand(2);
    const std::string name = m.name(id);
    const bool builtin = name.rfind("gl_", 0) == 0 || m.hasDecoration(id, spv::DecorationBuiltIn);
    if (storage == spv::StorageClassUniformConstant) {
      Uniform proto;
      proto.variable = name;
      proto.variableId = id;
      proto.builtin = builtin;
      size_t first = iface->uniforms.size();
      uniformLeaves(m, pointee, name, 0, proto, &iface->uniforms);
      if (in.operandCount() >= 4) {
        std::vector<double> init;
        flattenConstant(m, in.operand(3), &init);
        for (size_t k = first; k < iface->uniforms.size(); ++k) {
          Uniform& u = iface->uniforms[k];
          size_t count = size_t(u.elementStride) * size_t(u.arraySize);
          if (u.scalarOffset + count <= init.size())
            u.initializer.assign(init.begin() + u.scalarOffset, init.begin() + long(u.scalarOffset + count));
        }
      }
      if (builtin) read.insert(name);
      continue;
    }
    if (storage != spv::StorageClassInput && storage != spv::StorageClassOutput) continue;
    std::vector<Variable>* list = storage == spv::StorageClassInput ? &iface->inputs : &iface->outputs;
    std::set<std::string>& used = storage == spv::StorageClassInput ? read : written;
    const Inst* t = m.def(pointee);
    if (t && t->op == spv::OpTypeStruct && m.hasDecoration(pointee, spv::DecorationBlock)) {
      // gl_PerVertex-style blocks: each member is its own built-in variable.
      for (size_t i = 1; i < t->operandCount(); ++i) {
        auto mn = m.memberNames.find({pointee, uint32_t(i - 1)});
        std::string member = mn != m.memberNames.end() ? mn->second : name + "." + std::to_string(i - 1);
        addVariable(m, id, t->operand(i), member, true, list);
        list->back().written = stored.count(id) > 0;
        list->back().read = loaded.count(id) > 0;
        if (member.rfind("gl_", 0) == 0 && (storage == spv::StorageClassInput || stored.count(id)))
          used.insert(member);
      }
      continue;
    }
    addVariable(m, id, pointee, name, builtin, list);
    list->back().written = stored.count(id) > 0;
    list->back().read = loaded.count(id) > 0;
    if (builtin && (storage == spv::StorageClassInput || stored.count(id))) used.insert(name);
    uint32_t b = 0;
    if (m.hasDecoration(id, spv::DecorationBuiltIn, &b) && b == spv::BuiltInFragDepth) iface->writesDepth = true;
  }
  iface->builtinsRead.assign(read.begin(), read.end());
  iface->builtinsWritten.assign(written.begin(), written.end());
}

}  // namespace vgpu::frontend
