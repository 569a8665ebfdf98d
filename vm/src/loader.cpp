// Module-level decoding: header, capabilities, debug names, decorations, types,
// constants and variables; register assignment for every function-level id.
#define SPV_ENABLE_UTILITY_CODE
#include <spirv/unified1/spirv.hpp>

#include <spirv-tools/libspirv.hpp>

#include <algorithm>
#include <cstdlib>

#include "loader.h"

namespace vgpu::vm {

namespace {

std::string literalString(const uint32_t* w, uint32_t n) {
  std::string s;
  for (uint32_t i = 0; i < n; i++)
    for (int b = 0; b < 4; b++) {
      char c = char((w[i] >> (8 * b)) & 0xff);
      if (!c) return s;
      s += c;
    }
  return s;
}

bool capabilitySupported(uint32_t c) {
  switch (spv::Capability(c)) {
    case spv::CapabilityMatrix: case spv::CapabilityShader: case spv::CapabilitySampled1D:
    case spv::CapabilityImage1D: case spv::CapabilitySampledRect: case spv::CapabilityImageRect:
    case spv::CapabilitySampledBuffer: case spv::CapabilityImageBuffer: case spv::CapabilityImageQuery:
    case spv::CapabilityDerivativeControl: case spv::CapabilityInterpolationFunction:
    case spv::CapabilityClipDistance: case spv::CapabilityCullDistance: case spv::CapabilitySampledCubeArray:
    case spv::CapabilityImageCubeArray: case spv::CapabilityLinkage:
      return true;
    default:
      return false;
  }
}

// OpSpecConstantOp on scalar constants folds at load (array lengths may depend on
// it) by running the instruction's own handler on one set of operands.
bool foldSpecOp(const Lowerer& lw, const SpvInst& in, uint32_t& out) {
  const uint32_t* w = in.w;
  uint32_t a[3] = {0, 0, 0};
  uint32_t n = in.n - 4;
  if (n > 3) return false;
  for (uint32_t k = 0; k < n; k++)
    if (!lw.constU32(w[4 + k], a[k])) return false;
  Route r = spirvRoute(w[3]);
  uint32_t need = r.lowering == Lowering::Un ? 1 : r.lowering == Lowering::Bin ? 2
                : r.lowering == Lowering::Tern || r.lowering == Lowering::Select ? 3 : 0;
  if (need == 0 || need != n || (r.family != Family::Arith && r.family != Family::Composite)) return false;
  out = evalScalar(r.handler, a, n);
  return true;
}

}  // namespace

void Lowerer::error(const std::string& msg) {
  std::string s;
  if (curLoc && curLoc < m.locs.size() && m.locs[curLoc].line) {
    const Loc& l = m.locs[curLoc];
    s = (m.files[l.file].empty() ? "<shader>" : m.files[l.file]) + ":" + std::to_string(l.line) + ": ";
  }
  s += "error: ";
  if (curOp) s += std::string(opName(curOp)) + ": ";
  errors.push_back(s + msg);
}

void Lowerer::unsupportedOp(const std::string& what) {
  if (std::find(unsupported.begin(), unsupported.end(), what) == unsupported.end()) unsupported.push_back(what);
}

ScalarKind Lowerer::scalarKind(uint32_t t) const {
  for (;;) {
    const TypeInfo& ti = m.types[t];
    switch (ti.kind) {
      case TypeInfo::Kind::Bool: return ScalarKind::Bool;
      case TypeInfo::Kind::Int: return ScalarKind::Int;
      case TypeInfo::Kind::UInt: return ScalarKind::UInt;
      case TypeInfo::Kind::Float: return ScalarKind::Float;
      case TypeInfo::Kind::Vector: case TypeInfo::Kind::Matrix: case TypeInfo::Kind::Array: t = ti.element; break;
      case TypeInfo::Kind::Struct: if (ti.members.empty()) return ScalarKind::UInt; t = ti.members[0]; break;
      default: return ScalarKind::Int;  // images/samplers hold a unit
    }
  }
}

bool Lowerer::constU32(uint32_t id, uint32_t& v) const {
  auto it = constWords.find(id);
  if (it == constWords.end() || it->second.size() != 1) return false;
  v = it->second[0];
  return true;
}

uint32_t Loader::locIndex(uint32_t file, uint32_t line, uint32_t col) {
  Module& m = *mod;
  if (!m.locs.empty()) {
    const Loc& b = m.locs.back();
    if (b.file == file && b.line == line && b.column == col) return uint32_t(m.locs.size() - 1);
  }
  m.locs.push_back({file, line, col});
  return uint32_t(m.locs.size() - 1);
}

void Loader::flatten(uint32_t t, std::vector<ScalarKind>& out) const {
  const TypeInfo& ti = mod->types[t];
  switch (ti.kind) {
    case TypeInfo::Kind::Bool: out.push_back(ScalarKind::Bool); break;
    case TypeInfo::Kind::Int: out.push_back(ScalarKind::Int); break;
    case TypeInfo::Kind::UInt: out.push_back(ScalarKind::UInt); break;
    case TypeInfo::Kind::Float: out.push_back(ScalarKind::Float); break;
    case TypeInfo::Kind::Vector: case TypeInfo::Kind::Matrix: case TypeInfo::Kind::Array: {
      // The first element, then copies of it: linear in the scalars, whatever the nesting.
      const size_t first = out.size();
      if (ti.count) flatten(ti.element, out);
      const size_t n = out.size() - first;
      out.reserve(first + n * ti.count);
      for (uint32_t i = 1; i < ti.count; i++)
        for (size_t k = 0; k < n; k++) out.push_back(out[first + k]);
      break;
    }
    case TypeInfo::Kind::Struct:
      for (uint32_t mt : ti.members) flatten(mt, out);
      break;
    case TypeInfo::Kind::Image: case TypeInfo::Kind::Sampler: case TypeInfo::Kind::SampledImage:
      out.push_back(ScalarKind::Int);
      break;
    default: break;
  }
}

namespace {

// SPIRV-Tools' binary parser decodes every instruction by the SPIR-V grammar (the operands each
// opcode has, masks with their parameters, extended instruction sets): an instruction with fewer
// words than its operands need, or more than they take, is refused there; this callback refuses
// an id operand past the module's bound (and refuses 0 itself). What the loader reads after it can trust
// both, whatever the instruction.
struct GrammarCheck {
  uint32_t bound = 0;
  std::string error;
  uint32_t opcode = 0;  // of the instruction refused for an id
  size_t next = 5;      // the word where the next instruction starts (the one a decoding error is in)
  uint32_t maxId = 0;   // the largest id any operand names
};

spv_result_t checkIds(void* user, const spv_parsed_instruction_t* inst) {
  auto* c = static_cast<GrammarCheck*>(user);
  c->next += inst->num_words;
  for (uint16_t k = 0; k < inst->num_operands; ++k) {
    const spv_parsed_operand_t& o = inst->operands[k];
    switch (o.type) {
      case SPV_OPERAND_TYPE_ID: case SPV_OPERAND_TYPE_TYPE_ID: case SPV_OPERAND_TYPE_RESULT_ID:
      case SPV_OPERAND_TYPE_MEMORY_SEMANTICS_ID: case SPV_OPERAND_TYPE_SCOPE_ID: {
        const uint32_t id = inst->words[o.offset];
        c->maxId = std::max(c->maxId, id);
        if (id >= c->bound) {  // (0 the parser refuses itself)
          c->opcode = inst->opcode;
          c->error = "operand " + std::to_string(k) + " names id " + std::to_string(id) +
                     ", past the module's bound of " + std::to_string(c->bound);
          return SPV_ERROR_INVALID_ID;
        }
        break;
      }
      default: break;
    }
  }
  return SPV_SUCCESS;
}

}  // namespace

bool Loader::parse(std::span<const uint32_t> words) {
  if (words.size() < 5 || words[0] != 0x07230203u) {
    L->error("not a SPIR-V module (bad magic number)");
    return false;
  }
  uint32_t bound = words[3];
  if (bound > (1u << 22)) {
    L->error("SPIR-V id bound too large");
    return false;
  }
  mod->bound = bound;
  {
    GrammarCheck check;
    check.bound = bound;
    spv_context ctx = spvContextCreate(SPV_ENV_UNIVERSAL_1_6);
    spv_diagnostic diag = nullptr;
    const spv_result_t ok = spvBinaryParse(ctx, &check, words.data(), words.size(), nullptr, checkIds, &diag);
    if (ok != SPV_SUCCESS) {
      std::string what = !check.error.empty() ? check.error : diag && diag->error ? diag->error : "cannot be decoded";
      if (check.error.empty() && check.next < words.size()) {
        check.opcode = words[check.next] & 0xffff;
        what += " (the instruction at word " + std::to_string(check.next) + ")";
      }
      L->curOp = check.opcode;
      L->error("invalid SPIR-V: " + what);
      L->curOp = 0;
    }
    spvDiagnosticDestroy(diag);
    spvContextDestroy(ctx);
    if (ok != SPV_SUCCESS) return false;
    // The tables indexed by id need only the ids the module uses (its header may claim millions).
    bound = check.maxId + 1;
    mod->bound = bound;
  }
  for (size_t i = 5; i < words.size();) {
    uint32_t n = words[i] >> 16, op = words[i] & 0xffff;
    if (n == 0 || i + n > words.size()) {
      L->error("truncated SPIR-V instruction at word " + std::to_string(i));
      return false;
    }
    insts.push_back({op, &words[i], n});
    i += n;
  }
  // Every id operand we index with is checked against the bound once, here.
  for (const SpvInst& in : insts) {
    bool hasRes = false, hasType = false;
    spv::HasResultAndType(spv::Op(in.op), &hasRes, &hasType);
    uint32_t need = 1 + (hasType ? 1 : 0) + (hasRes ? 1 : 0);
    L->curOp = in.op;
    if (in.n < need) {
      L->error("too few operands");
      return false;
    }
    if ((hasType && in.w[1] >= bound) || (hasRes && in.w[hasType ? 2 : 1] >= bound)) {
      L->error("an id beyond the bound");
      return false;
    }
  }
  Module& m = *mod;
  m.regOf.assign(bound, kNone);
  m.typeOfId.assign(bound, kNone);
  m.typeIndexOfId.assign(bound, kNone);
  m.names.assign(bound, {});
  m.varOfId.assign(bound, kNone);
  m.funcOfId.assign(bound, -1);
  m.ptrs.assign(bound, Ptr{});
  builtInOf.assign(bound, -1);
  locationOf.assign(bound, -1);
  flatOf.assign(bound, 0);
  noPerspOf.assign(bound, 0);
  centroidOf.assign(bound, 0);
  m.files.push_back("");
  m.locs.push_back({0, 0, 0});
  return true;
}

uint32_t Loader::newVariable(uint32_t id, uint32_t ptrType, Storage st, int function) {
  Module& m = *mod;
  Variable v;
  v.id = id;
  v.name = m.names[id];
  v.storage = st;
  v.builtIn = BuiltIn(builtInOf[id]);
  v.location = locationOf[id];
  v.flat = flatOf[id];
  v.noPerspective = noPerspOf[id];
  v.centroid = centroidOf[id];
  uint32_t pt = ptrType < m.typeIndexOfId.size() ? m.typeIndexOfId[ptrType] : kNone;
  if (pt == kNone) {
    L->error("variable " + std::to_string(id) + " has no pointer type");
    if (m.types.empty()) m.types.push_back({});
  }
  v.type = pt == kNone ? 0 : m.types[pt].element;
  v.scalars = m.types[v.type].scalars;
  flatten(v.type, v.kinds);
  v.function = function;
  uint32_t idx = uint32_t(m.vars.size());
  m.vars.push_back(std::move(v));
  m.varOfId[id] = idx;
  m.varInit.push_back(kNone);
  Ptr& p = m.ptrs[id];
  p.kind = Ptr::Static;
  p.var = int32_t(idx);
  p.off = 0;
  p.pointee = m.vars[idx].type;
  p.uniform = st == Storage::Uniform;
  return idx;
}

static bool storageOf(uint32_t sc, Storage& st) {
  switch (spv::StorageClass(sc)) {
    case spv::StorageClassInput: st = Storage::Input; return true;
    case spv::StorageClassOutput: st = Storage::Output; return true;
    case spv::StorageClassUniformConstant: st = Storage::Uniform; return true;
    case spv::StorageClassPrivate: st = Storage::Private; return true;
    case spv::StorageClassFunction: st = Storage::Function; return true;
    default: return false;
  }
}

void Loader::moduleLevel() {
  Module& m = *mod;
  Lowerer& lw = *L;
  auto addType = [&](uint32_t id, TypeInfo t) {
    t.id = id;
    t.name = m.names[id];
    m.typeIndexOfId[id] = uint32_t(m.types.size());
    m.types.push_back(std::move(t));
  };
  auto ti = [&](uint32_t id) -> uint32_t {
    uint32_t t = id < m.typeIndexOfId.size() ? m.typeIndexOfId[id] : kNone;
    if (t == kNone) {
      lw.error("id " + std::to_string(id) + " is not a type");
      // The load fails; type 0 stands in meanwhile, so it must exist (a module without types).
      if (m.types.empty()) m.types.push_back({});
      return 0;
    }
    return t;
  };
  std::vector<std::vector<std::string>> memberNames(m.bound);
  int fdepth = 0;
  bool haveEntry = false;
  for (const SpvInst& in : insts) {
    const uint32_t* w = in.w;
    lw.curOp = in.op;
    {
      // The result type and result ids every later step indexes by: an instruction too short to
      // hold them, or naming an id past the bound, is refused here once for all.
      bool res = false, type = false;
      spv::HasResultAndType(spv::Op(in.op), &res, &type);
      const uint32_t need = 1 + (type ? 1u : 0u) + (res ? 1u : 0u);
      if (in.n < need || (type && w[1] >= m.bound) || (res && w[type ? 2 : 1] >= m.bound)) {
        lw.error("an instruction's result or result type id is past the module's bound, or missing");
        continue;
      }
    }
    switch (spv::Op(in.op)) {
      case spv::OpCapability:
        if (in.n >= 2 && !capabilitySupported(w[1])) lw.unsupportedOp(std::string("Capability") + capabilityName(w[1]));
        break;
      case spv::OpExtension: {
        std::string e = literalString(w + 1, in.n - 1);
        if (e != "SPV_KHR_non_semantic_info" && e != "SPV_KHR_terminate_invocation") lw.unsupportedOp("extension " + e);
        break;
      }
      case spv::OpExtInstImport: {
        std::string e = literalString(w + 2, in.n - 2);
        if (e == "GLSL.std.450") lw.glslSet = w[1];
        else if (e == "NonSemantic.Shader.DebugInfo.100") nonSemanticSet = w[1];
        else if (e.rfind("NonSemantic.", 0) != 0) lw.unsupportedOp("extended instruction set " + e);
        break;
      }
      case spv::OpEntryPoint:
        if (!haveEntry && (w[1] == spv::ExecutionModelVertex || w[1] == spv::ExecutionModelFragment)) {
          haveEntry = true;
          m.stage = w[1] == spv::ExecutionModelVertex ? Stage::Vertex : Stage::Fragment;
          entryId = w[2];
        }
        break;
      case spv::OpString:
        strings[w[1]] = uint32_t(m.files.size());
        m.files.push_back(literalString(w + 2, in.n - 2));
        break;
      case spv::OpName:
        if (in.n >= 3 && w[1] < m.bound) m.names[w[1]] = literalString(w + 2, in.n - 2);
        break;
      case spv::OpMemberName:
        // A struct has fewer members than an instruction has words (65535), so a larger member
        // index names no member: the name is dropped rather than grown into.
        if (in.n >= 4 && w[1] < m.bound && w[2] < 0xFFFFu) {
          auto& v = memberNames[w[1]];
          if (v.size() <= w[2]) v.resize(w[2] + 1);
          v[w[2]] = literalString(w + 3, in.n - 3);
        }
        break;
      case spv::OpDecorate:
        if (in.n >= 3 && w[1] < m.bound) {
          switch (spv::Decoration(w[2])) {
            case spv::DecorationBuiltIn: if (in.n >= 4) builtInOf[w[1]] = int32_t(w[3]); break;
            case spv::DecorationLocation: if (in.n >= 4) locationOf[w[1]] = int32_t(w[3]); break;
            case spv::DecorationFlat: flatOf[w[1]] = 1; break;
            case spv::DecorationNoPerspective: noPerspOf[w[1]] = 1; break;
            case spv::DecorationCentroid: centroidOf[w[1]] = 1; break;
            default: break;
          }
        }
        break;
      case spv::OpTypeVoid: addType(w[1], {.kind = TypeInfo::Kind::Void}); break;
      case spv::OpTypeBool: addType(w[1], {.kind = TypeInfo::Kind::Bool, .scalars = 1}); break;
      case spv::OpTypeInt:
        if (w[2] != 32) lw.unsupportedOp("OpTypeInt " + std::to_string(w[2]));
        addType(w[1], {.kind = w[3] ? TypeInfo::Kind::Int : TypeInfo::Kind::UInt, .scalars = 1});
        break;
      case spv::OpTypeFloat:
        if (w[2] != 32) lw.unsupportedOp("OpTypeFloat " + std::to_string(w[2]));
        addType(w[1], {.kind = TypeInfo::Kind::Float, .scalars = 1});
        break;
      case spv::OpTypeVector: {
        uint32_t e = ti(w[2]), n = w[3];
        // An unvalidated module may give any count; the VM runs 2 to 4 components.
        if (n < 2 || n > 4 || m.types[e].scalars != 1) { lw.error("bad vector type"); n = 0; }
        addType(w[1], {.kind = TypeInfo::Kind::Vector, .element = e, .count = n, .scalars = n});
        break;
      }
      case spv::OpTypeMatrix: {
        uint32_t e = ti(w[2]), n = w[3];
        if (n < 2 || n > 4 || m.types[e].kind != TypeInfo::Kind::Vector) { lw.error("bad matrix type"); n = 0; }
        addType(w[1], {.kind = TypeInfo::Kind::Matrix, .element = e, .count = n, .scalars = n * m.types[e].scalars});
        break;
      }
      case spv::OpTypeArray: {
        uint32_t e = ti(w[2]), len = 0;
        if (!lw.constU32(w[3], len) || len == 0) lw.error("array length is not a positive constant");
        uint64_t sc = uint64_t(len) * m.types[e].scalars;
        if (sc > (1u << 20) || sc == 0) {
          lw.error(sc ? "array too large" : "array of a type without a value");
          sc = 0;
          len = 0;
        }
        addType(w[1], {.kind = TypeInfo::Kind::Array, .element = e, .count = len, .scalars = uint32_t(sc)});
        break;
      }
      case spv::OpTypeRuntimeArray: lw.unsupportedOp("OpTypeRuntimeArray"); addType(w[1], {.kind = TypeInfo::Kind::Array}); break;
      case spv::OpTypeStruct: {
        TypeInfo t{.kind = TypeInfo::Kind::Struct};
        uint64_t sc = 0;
        for (uint32_t k = 2; k < in.n; k++) {
          uint32_t e = ti(w[k]);
          t.members.push_back(e);
          sc += m.types[e].scalars;
        }
        if (sc > (1u << 20)) {
          lw.error("struct too large");
          t.members.clear();
          sc = 0;
        }
        t.scalars = uint32_t(sc);
        t.memberNames = memberNames[w[1]];
        t.memberNames.resize(t.members.size());
        addType(w[1], std::move(t));
        break;
      }
      case spv::OpTypePointer: {
        Storage st;
        if (!storageOf(w[2], st)) lw.unsupportedOp("storage class " + std::to_string(w[2]));
        addType(w[1], {.kind = TypeInfo::Kind::Pointer, .element = ti(w[3])});
        break;
      }
      case spv::OpTypeFunction: addType(w[1], {.kind = TypeInfo::Kind::Function}); break;
      case spv::OpTypeSampler: addType(w[1], {.kind = TypeInfo::Kind::Sampler, .scalars = 1}); break;
      case spv::OpTypeImage: {
        TypeInfo t{.kind = TypeInfo::Kind::Image, .scalars = 1};
        const TypeInfo& st = m.types[ti(w[2])];
        t.sampled = st.kind == TypeInfo::Kind::Int ? ScalarKind::Int : st.kind == TypeInfo::Kind::UInt ? ScalarKind::UInt : ScalarKind::Float;
        switch (spv::Dim(w[3])) {
          case spv::Dim1D: t.dim = ImageDim::Dim1D; break;
          case spv::Dim2D: t.dim = ImageDim::Dim2D; break;
          case spv::Dim3D: t.dim = ImageDim::Dim3D; break;
          case spv::DimCube: t.dim = ImageDim::Cube; break;
          case spv::DimRect: t.dim = ImageDim::Rect; break;
          case spv::DimBuffer: t.dim = ImageDim::Buffer; break;
          default: lw.unsupportedOp("image dimension " + std::to_string(w[3]));
        }
        t.depth = w[4] == 1;
        t.arrayed = w[5] != 0;
        t.multisampled = w[6] != 0;
        if (t.multisampled) lw.unsupportedOp("multisampled images");
        if (w[7] == 2) lw.unsupportedOp("storage images");
        addType(w[1], std::move(t));
        break;
      }
      case spv::OpTypeSampledImage: {
        TypeInfo t = m.types[ti(w[2])];
        t.kind = TypeInfo::Kind::SampledImage;
        t.element = ti(w[2]);
        addType(w[1], std::move(t));
        break;
      }
      case spv::OpConstantTrue: case spv::OpConstantFalse: case spv::OpSpecConstantTrue: case spv::OpSpecConstantFalse:
        lw.constWords[w[2]] = {in.op == spv::OpConstantTrue || in.op == spv::OpSpecConstantTrue ? 1u : 0u};
        break;
      case spv::OpConstant: case spv::OpSpecConstant:
        if (in.n < 4) { lw.error("no value"); break; }
        lw.constWords[w[2]] = {w[3]};
        break;
      case spv::OpConstantComposite: case spv::OpSpecConstantComposite: {
        std::vector<uint32_t> v;
        for (uint32_t k = 3; k < in.n; k++) {
          auto it = lw.constWords.find(w[k]);
          if (it == lw.constWords.end()) { lw.error("composite constant of a non-constant"); break; }
          v.insert(v.end(), it->second.begin(), it->second.end());
        }
        if (uint32_t want = m.types[ti(w[1])].scalars; v.size() != want) {
          lw.error("the constituents have " + std::to_string(v.size()) + " components, not the type's " +
                   std::to_string(want));
          break;
        }
        lw.constWords[w[2]] = std::move(v);
        break;
      }
      case spv::OpSpecConstantOp: {
        // Fold scalar integer/bool operations now: array lengths may depend on them.
        uint32_t v;
        if (in.n >= 5 && foldSpecOp(lw, in, v)) lw.constWords[w[2]] = {v};
        break;
      }
      case spv::OpConstantNull: case spv::OpUndef:
        if (fdepth == 0) lw.constWords[w[2]] = std::vector<uint32_t>(m.types[ti(w[1])].scalars, 0u);
        break;
      case spv::OpVariable:
        if (fdepth == 0) {
          Storage st;
          if (in.n < 4) { lw.error("a variable without a storage class"); break; }
          if (!storageOf(w[3], st)) { lw.unsupportedOp("storage class " + std::to_string(w[3])); break; }
          newVariable(w[2], w[1], st, -1);
        }
        break;
      case spv::OpExtInst:
        if (fdepth == 0 && in.n >= 6 && w[3] == nonSemanticSet && w[4] == 35 /* DebugSource */) {
          auto f = strings.find(w[5]);
          if (f != strings.end()) debugSources[w[2]] = f->second;
        }
        break;
      case spv::OpFunction: fdepth = 1; break;
      case spv::OpFunctionEnd: fdepth = 0; break;
      default: break;
    }
    bool hasRes = false, hasType = false;
    spv::HasResultAndType(spv::Op(in.op), &hasRes, &hasType);
    if (hasRes && hasType && m.typeIndexOfId[w[1]] != kNone) m.typeOfId[w[2]] = m.typeIndexOfId[w[1]];
  }
  lw.curOp = 0;
  if (!haveEntry) lw.error("the module has no Vertex or Fragment entry point");
  if (!lw.errors.empty()) return;  // what follows trusts the ids checked above
  for (auto& [id, words] : lw.constWords) {
    m.regOf[id] = m.regWords;
    m.consts.push_back({uint32_t(m.regWords), words});  // (past kMaxStateWords: refused at the end)
    m.regWords += uint32_t(std::max<size_t>(words.size(), 1)) * W;
  }
  // Global variable initializers are constants (or OpConstantNull).
  for (const SpvInst& in : insts)
    if (in.op == spv::OpVariable && in.n >= 5 && in.w[4] < m.bound && m.varOfId[in.w[2]] != kNone &&
        m.vars[m.varOfId[in.w[2]]].function < 0)
      m.varInit[m.varOfId[in.w[2]]] = m.regOf[in.w[4]];
}

void Loader::assignRegisters() {
  Module& m = *mod;
  RawFunc* f = nullptr;
  RawBlock* b = nullptr;
  for (size_t i = 0; i < insts.size(); i++) {
    const SpvInst& in = insts[i];
    const uint32_t* w = in.w;
    L->curOp = in.op;
    switch (spv::Op(in.op)) {
      case spv::OpFunction:
        funcs.push_back({});
        f = &funcs.back();
        f->id = w[2];
        f->resultType = w[1];
        m.funcOfId[w[2]] = int32_t(funcs.size() - 1);
        continue;
      case spv::OpFunctionEnd:
        f = nullptr;
        b = nullptr;
        continue;
      case spv::OpLabel:
        if (!f) break;
        f->blocks.push_back({});
        b = &f->blocks.back();
        b->label = w[1];
        b->begin = i + 1;
        continue;
      case spv::OpSelectionMerge: if (b) b->merge = w[1]; break;
      case spv::OpLoopMerge: if (b && in.n >= 3) { b->merge = w[1]; b->cont = w[2]; } break;
      case spv::OpBranch: if (b) b->succ = {w[1]}; break;
      case spv::OpBranchConditional: if (b && in.n >= 4) b->succ = {w[2], w[3]}; break;
      case spv::OpSwitch:
        if (b && in.n >= 3) {
          b->succ = {w[2]};
          for (uint32_t k = 4; k < in.n; k += 2) b->succ.push_back(w[k]);
        }
        break;
      default: break;
    }
    if (!f) continue;
    switch (spv::Op(in.op)) {
      case spv::OpBranch: case spv::OpBranchConditional: case spv::OpSwitch: case spv::OpReturn:
      case spv::OpReturnValue: case spv::OpKill: case spv::OpUnreachable: case spv::OpTerminateInvocation:
        if (b) b->end = i;
        b = nullptr;
        continue;
      default: break;
    }
    bool hasRes = false, hasType = false;
    spv::HasResultAndType(spv::Op(in.op), &hasRes, &hasType);
    if (!hasRes || !hasType) continue;
    uint32_t id = w[2], t = m.typeIndexOfId[w[1]];
    if (t == kNone) continue;
    const TypeInfo& ty = m.types[t];
    if (in.op == spv::OpFunctionParameter) f->params.push_back(id);
    if (ty.kind == TypeInfo::Kind::Pointer) {
      if (in.op == spv::OpVariable) {
        Storage st;
        if (in.n < 4 || (in.n >= 5 && w[4] >= m.bound)) {
          L->error("a variable without a storage class, or with an initializer past the module's bound");
          continue;
        }
        if (!storageOf(w[3], st) || st != Storage::Function) {
          L->error("a function-scope variable must have Function storage");
          continue;
        }
        uint32_t v = newVariable(id, w[1], st, int(funcs.size() - 1));
        if (in.n >= 5) m.varInit[v] = m.regOf[w[4]];  // resolved later if not a constant
      } else if (in.op == spv::OpFunctionParameter) {
        Ptr& p = m.ptrs[id];
        p.kind = Ptr::Param;
        p.var = int32_t(m.paramSlots++);
        p.offReg = m.regWords;
        p.pointee = ty.element;
        m.regWords += W;
      }
      continue;
    }
    if (ty.scalars == 0 || m.regOf[id] != kNone) continue;
    m.regOf[id] = m.regWords;
    // A depth comparison's register holds the whole texel the Environment returns (GL's
    // depth texture mode), so legacy shadow*() results read as vec4 (see lowerComposite).
    const bool dref = in.op == spv::OpImageSampleDrefImplicitLod || in.op == spv::OpImageSampleDrefExplicitLod ||
                      in.op == spv::OpImageSampleProjDrefImplicitLod || in.op == spv::OpImageSampleProjDrefExplicitLod;
    if (dref && ty.scalars == 1) m.shadowTexel.insert(id);
    m.regWords += (dref && ty.scalars == 1 ? 4 : ty.scalars) * W;
  }
}

Isa resolveIsa(Isa requested) {
  const bool avx2 = __builtin_cpu_supports("avx2");
  const bool avx512 = avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                      __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq");
  if (requested == Isa::Auto) {
    requested = Isa::Avx512;
    if (const char* e = std::getenv("VGPU_ISA")) {
      const std::string v = e;
      if (v == "baseline") requested = Isa::Baseline;
      else if (v == "avx2") requested = Isa::Avx2;
    }
  }
  if (requested == Isa::Avx512 && !avx512) requested = Isa::Avx2;
  if (requested == Isa::Avx2 && !avx2) requested = Isa::Baseline;
  return requested;
}

LoadResult Program::load(std::span<const uint32_t> spirv, const LoadOptions& options) {
  LoadResult r;
  if (options.validate) {
    spvtools::SpirvTools tools(SPV_ENV_OPENGL_4_5);
    std::string msg;
    tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t& pos, const char* m) {
      if (msg.empty()) msg = "error: invalid SPIR-V (word " + std::to_string(pos.index) + "): " + m;
    });
    if (!tools.Validate(spirv.data(), spirv.size())) {
      r.error = msg.empty() ? "error: invalid SPIR-V" : msg;
      return r;
    }
  }
  Loader ld;
  ld.mod = std::make_unique<Program::Impl>();
  ld.L = std::make_unique<Lowerer>(Lowerer{*ld.mod, &ld.mod->code});
  ld.mod->isa = resolveIsa(options.isa);
  ld.L->dispatch = dispatchFor(ld.mod->isa);
  ld.L->forwardLoads = options.forwardLoads;
  if (ld.parse(spirv)) {
    ld.moduleLevel();
    if (ld.L->errors.empty()) {
      ld.assignRegisters();
      if (ld.L->errors.empty()) ld.lowerFunctions();
      if (ld.L->errors.empty() && ld.L->unsupported.empty() && verifyCode(*ld.L) && options.traceUniformFlow)
        buildTrace(*ld.mod);
    }
  }
  if (ld.L->errors.empty() && ld.L->unsupported.empty()) {
    const uint64_t words = batchWords(*ld.mod);
    if (words > kMaxStateWords)
      ld.L->error("the shader's values and variables need " + std::to_string(words * 4 >> 20) +
                  " MiB for a batch of " + std::to_string(W) + " lanes, past the limit of " +
                  std::to_string(kMaxStateWords * 4 >> 20) + " MiB");
  }
  r.unsupported = ld.L->unsupported;
  if (!ld.L->unsupported.empty()) {
    r.error = "unsupported: " + ld.L->unsupported[0];
    for (size_t i = 1; i < ld.L->unsupported.size(); i++) r.error += ", " + ld.L->unsupported[i];
    return r;
  }
  if (!ld.L->errors.empty()) {
    r.error = ld.L->errors[0];
    return r;
  }
  r.program = std::make_shared<Program>(std::move(ld.mod));
  return r;
}

}  // namespace vgpu::vm
