// Bool uniforms: glslang declares them as OpTypeBool in UniformConstant, which
// SPIR-V forbids for externally visible storage. This pass gives each such
// variable the same type with bool replaced by uint (one 32-bit scalar, as the
// flattened layout already counts a bool), and converts every load back to
// bool with OpINotEqual against zero, so the rest of the module is unchanged.
#include "passes.h"

#include <algorithm>
#include <iterator>

namespace vgpu::frontend {

using spirv::Inst;
using spirv::makeInst;
using spirv::Module;

namespace {

class BoolLowering {
 public:
  explicit BoolLowering(Module& m) : m_(m) {}

  bool run(std::string* error) {
    // Pass 1: find UniformConstant variables whose pointee contains bool.
    std::vector<uint32_t> vars;
    for (const Inst& in : m_.insts) {
      if (in.op != spv::OpVariable || spv::StorageClass(in.operand(2)) != spv::StorageClassUniformConstant) continue;
      uint32_t pointee = pointeeOf(in.operand(0));
      if (pointee && containsBool(pointee)) vars.push_back(in.operand(1));
    }
    if (vars.empty()) return true;
    // New declarations, and the lowered variables after them, go at the end of the
    // global section, where every type they use is already declared.
    std::vector<Inst> decls;
    std::vector<Inst> movedVars;
    for (uint32_t var : vars) {
      Inst v = *m_.def(var);
      v.words[1] = mapPointer(v.operand(0), &decls);
      if (v.operandCount() >= 4) v.words[4] = mapConstant(v.operand(3), &decls);
      lowered_[var] = v.operand(0);
      movedVars.push_back(v);
    }
    {
      std::vector<Inst> rebuilt;
      bool inserted = false;
      for (const Inst& in : m_.insts) {
        if (in.op == spv::OpFunction && !inserted) {
          rebuilt.insert(rebuilt.end(), decls.begin(), decls.end());
          rebuilt.insert(rebuilt.end(), movedVars.begin(), movedVars.end());
          inserted = true;
        }
        if (in.op == spv::OpVariable && lowered_.count(in.operand(1))) continue;
        rebuilt.push_back(in);
      }
      m_.insts = std::move(rebuilt);
      m_.index();
    }
    // Pass 2: rewrite access chains and loads inside functions.
    std::vector<Inst> out;
    out.reserve(m_.insts.size());
    for (size_t k = 0; k < m_.insts.size(); ++k) {
      Inst in = m_.insts[k];
      if ((in.op == spv::OpAccessChain || in.op == spv::OpInBoundsAccessChain) && lowered_.count(in.operand(2))) {
        // A member without bools (s.f) keeps its pointer type: loads from it need no conversion.
        if (!containsBool(pointeeOf(in.operand(0)))) {
          out.push_back(in);
          continue;
        }
        uint32_t newPtr = mappedPointers_.count(in.operand(0)) ? mappedPointers_[in.operand(0)] : 0;
        if (!newPtr) {
          *error = "bool uniform lowering: access chain result type has no lowered form";
          return false;
        }
        in.words[1] = newPtr;
        lowered_[in.operand(1)] = newPtr;
        out.push_back(in);
        continue;
      }
      if (in.op == spv::OpLoad && lowered_.count(in.operand(2))) {
        uint32_t boolType = in.operand(0), result = in.operand(1);
        uint32_t uintType = mapped_.count(boolType) ? mapped_[boolType] : boolType;
        uint32_t loaded = m_.newId();
        Inst load = in;
        load.words[1] = uintType;
        load.words[2] = loaded;
        out.push_back(load);
        convert(boolType, uintType, loaded, result, &out);
        continue;
      }
      // Any other use of a lowered pointer would see the new type: refuse rather than miscompile.
      static const spv::Op pointerUsers[] = {spv::OpFunctionCall, spv::OpCopyMemory, spv::OpCopyMemorySized,
                                             spv::OpCopyObject, spv::OpStore, spv::OpPhi, spv::OpSelect,
                                             spv::OpPtrAccessChain};
      if (std::find(std::begin(pointerUsers), std::end(pointerUsers), in.op) != std::end(pointerUsers)) {
        for (size_t i = 1; i < in.words.size(); ++i) {
          if (lowered_.count(in.words[i])) {
            *error = std::string("bool uniform lowering: unsupported use of a bool uniform by ") +
                     ("opcode " + std::to_string(int(in.op)));
            return false;
          }
        }
      }
      out.push_back(in);
    }
    // Globals declared for conversions (null constants) go before the first function.
    size_t firstFn = 0;
    while (firstFn < out.size() && out[firstFn].op != spv::OpFunction) ++firstFn;
    out.insert(out.begin() + long(firstFn), pendingGlobals_.begin(), pendingGlobals_.end());
    // The lowered structs keep their names and member names, for the debugger.
    std::vector<Inst> names;
    for (auto [from, to] : nameCopies_) {
      for (const Inst& in : out) {
        if ((in.op == spv::OpName || in.op == spv::OpMemberName) && in.operand(0) == from) {
          Inst copy = in;
          copy.words[1] = to;
          names.push_back(copy);
        }
      }
    }
    size_t lastName = 0;
    for (size_t k = 0; k < out.size(); ++k)
      if (out[k].op == spv::OpName || out[k].op == spv::OpMemberName) lastName = k + 1;
    out.insert(out.begin() + long(lastName), names.begin(), names.end());
    m_.insts = std::move(out);
    m_.index();
    return true;
  }

 private:
  uint32_t pointeeOf(uint32_t ptrType) {
    const Inst* p = m_.def(ptrType);
    return p && p->op == spv::OpTypePointer ? p->operand(2) : 0;
  }

  bool containsBool(uint32_t type) {
    const Inst* t = m_.def(type);
    if (!t) return false;
    switch (t->op) {
      case spv::OpTypeBool: return true;
      case spv::OpTypeVector:
      case spv::OpTypeArray:
      case spv::OpTypeRuntimeArray: return containsBool(t->operand(1));
      case spv::OpTypeStruct:
        for (size_t i = 1; i < t->operandCount(); ++i)
          if (containsBool(t->operand(i))) return true;
        return false;
      default: return false;
    }
  }

  // Finds an existing declaration with these exact operands (types must be unique) or adds one.
  uint32_t findOrAdd(spv::Op op, std::vector<uint32_t> operandsAfterResult, std::vector<Inst>* decls,
                     bool aggregate = false) {
    if (!aggregate) {
      for (const Inst& in : m_.insts) {
        if (in.op != op || in.operandCount() != operandsAfterResult.size() + 1) continue;
        if (std::equal(operandsAfterResult.begin(), operandsAfterResult.end(), in.words.begin() + 2))
          return in.operand(0);
      }
      for (const Inst& in : *decls) {
        if (in.op != op || in.operandCount() != operandsAfterResult.size() + 1) continue;
        if (std::equal(operandsAfterResult.begin(), operandsAfterResult.end(), in.words.begin() + 2))
          return in.operand(0);
      }
    }
    uint32_t id = m_.newId();
    std::vector<uint32_t> ops{id};
    ops.insert(ops.end(), operandsAfterResult.begin(), operandsAfterResult.end());
    decls->push_back(makeInst(op, ops));
    return id;
  }

  uint32_t mapType(uint32_t type, std::vector<Inst>* decls) {
    if (!containsBool(type)) return type;
    auto it = mapped_.find(type);
    if (it != mapped_.end()) return it->second;
    const Inst t = *m_.def(type);
    uint32_t out = 0;
    switch (t.op) {
      case spv::OpTypeBool: out = findOrAdd(spv::OpTypeInt, {32, 0}, decls); break;
      case spv::OpTypeVector: out = findOrAdd(spv::OpTypeVector, {mapType(t.operand(1), decls), t.operand(2)}, decls); break;
      case spv::OpTypeArray:
        out = findOrAdd(spv::OpTypeArray, {mapType(t.operand(1), decls), t.operand(2)}, decls, true);
        copyNamesAndDecorations(type, out, decls);
        break;
      case spv::OpTypeStruct: {
        std::vector<uint32_t> members;
        for (size_t i = 1; i < t.operandCount(); ++i) members.push_back(mapType(t.operand(i), decls));
        out = findOrAdd(spv::OpTypeStruct, members, decls, true);
        copyNamesAndDecorations(type, out, decls);
        break;
      }
      default: out = type; break;
    }
    mapped_[type] = out;
    // Every sub-object may be the target of an access chain: give it a lowered pointer type.
    uint32_t oldPtr = findOrAdd(spv::OpTypePointer, {spv::StorageClassUniformConstant, type}, decls);
    uint32_t newPtr = findOrAdd(spv::OpTypePointer, {spv::StorageClassUniformConstant, out}, decls);
    mappedPointers_[oldPtr] = newPtr;
    return out;
  }

  void copyNamesAndDecorations(uint32_t from, uint32_t to, std::vector<Inst>*) { nameCopies_.push_back({from, to}); }

  uint32_t mapPointer(uint32_t ptrType, std::vector<Inst>* decls) {
    uint32_t pointee = pointeeOf(ptrType);
    mapType(pointee, decls);
    return mappedPointers_.at(ptrType);
  }

  uint32_t mapConstant(uint32_t c, std::vector<Inst>* decls) {
    const Inst k = *m_.def(c);
    uint32_t type = k.operand(0);
    uint32_t nt = mapType(type, decls);
    switch (k.op) {
      case spv::OpConstantTrue: return addConstant(spv::OpConstant, nt, {1}, decls);
      case spv::OpConstantFalse: return addConstant(spv::OpConstant, nt, {0}, decls);
      case spv::OpConstantComposite: {
        std::vector<uint32_t> parts;
        for (size_t i = 2; i < k.operandCount(); ++i) parts.push_back(mapConstant(k.operand(i), decls));
        return addConstant(spv::OpConstantComposite, nt, parts, decls);
      }
      case spv::OpConstantNull: return addConstant(spv::OpConstantNull, nt, {}, decls);
      default: return c;
    }
  }

  // Constants take <result type> <result id> operands (types take only the id).
  uint32_t addConstant(spv::Op op, uint32_t type, const std::vector<uint32_t>& values, std::vector<Inst>* decls) {
    uint32_t id = m_.newId();
    std::vector<uint32_t> ops{type, id};
    ops.insert(ops.end(), values.begin(), values.end());
    decls->push_back(makeInst(op, ops));
    return id;
  }

  uint32_t nullOf(uint32_t type) {
    auto it = nulls_.find(type);
    if (it != nulls_.end()) return it->second;
    uint32_t id = m_.newId();
    pendingGlobals_.push_back(makeInst(spv::OpConstantNull, {type, id}));
    nulls_[type] = id;
    return id;
  }

  // Emits instructions computing `result` (of boolType) from `value` (of the lowered type).
  void convert(uint32_t boolType, uint32_t uintType, uint32_t value, uint32_t result, std::vector<Inst>* out) {
    const Inst t = *m_.def(boolType);
    if (t.op == spv::OpTypeBool || t.op == spv::OpTypeVector) {
      out->push_back(makeInst(spv::OpINotEqual, {boolType, result, value, nullOf(uintType)}));
      return;
    }
    if (!containsBool(boolType)) {
      out->push_back(makeInst(spv::OpCopyObject, {boolType, result, value}));
      return;
    }
    std::vector<uint32_t> parts;
    const Inst ut = *m_.def(uintType);
    uint32_t count = t.op == spv::OpTypeArray ? m_.constantValue(t.operand(2)) : uint32_t(t.operandCount() - 1);
    for (uint32_t i = 0; i < count; ++i) {
      uint32_t eb = t.op == spv::OpTypeArray ? t.operand(1) : t.operand(1 + i);
      uint32_t eu = ut.op == spv::OpTypeArray ? ut.operand(1) : ut.operand(1 + i);
      uint32_t extracted = m_.newId(), converted = m_.newId();
      out->push_back(makeInst(spv::OpCompositeExtract, {eu, extracted, value, i}));
      convert(eb, eu, extracted, converted, out);
      parts.push_back(converted);
    }
    std::vector<uint32_t> ops{boolType, result};
    ops.insert(ops.end(), parts.begin(), parts.end());
    out->push_back(makeInst(spv::OpCompositeConstruct, ops));
  }

  Module& m_;
  std::map<uint32_t, uint32_t> mapped_;          // type -> lowered type
  std::map<uint32_t, uint32_t> mappedPointers_;  // UniformConstant pointer -> lowered pointer
  std::map<uint32_t, uint32_t> lowered_;         // id of a lowered pointer value -> its new type
  std::map<uint32_t, uint32_t> nulls_;
  std::vector<Inst> pendingGlobals_;
  std::vector<std::pair<uint32_t, uint32_t>> nameCopies_;
};

}  // namespace

bool lowerBoolUniforms(spirv::Module& module, std::string* error) {
  BoolLowering pass(module);
  return pass.run(error);
}

}  // namespace vgpu::frontend
