// The last check of a lowered module: every instruction's registers, variable accesses, aux
// descriptors and scratch space lie inside what an executor allocates for it. The lowerings
// refuse operands of the wrong size or type with their own messages; this pass refuses whatever
// one of them let through, so that no module, however it was made, can have a handler read or
// write outside a batch's state.
#include <spirv/unified1/GLSL.std.450.h>

#include <algorithm>
#include <functional>
#include <string>
#include <unordered_map>

#include "internal.h"

namespace vgpu::vm {

namespace {

using u32 = uint32_t;
using u64 = uint64_t;

// The scratch space a handler may use (State::tmp), in components of W lanes.
constexpr u64 kTmpComponents = sizeof(State::tmp) / sizeof(uint32_t) / W;

struct Checker {
  const Module& m;
  std::string why;
  // The largest scalar offset an offsets register can hold (from the access chains that write
  // it), above its base: the variable's start for a Dynamic pointer, the pointer parameter's
  // for a Param one.
  std::unordered_map<u32, u64> maxOffset;
  std::vector<u64> slotScalars;  // pointer parameter slot -> its pointee's components

  bool fail(std::string w) {
    if (why.empty()) why = std::move(w);
    return false;
  }

  // Told of every register operand when set (registerOperands): written is true for a result.
  const std::function<void(u32 r, u64 n, bool written)>* visit = nullptr;

  // n components from register word offset r, which the instruction reads (or writes: res).
  bool reg(u32 r, u64 n, const char* what, bool written = false) {
    if (n == 0) return true;
    if (visit) (*visit)(r, n, written);
    if (r == kNone || r % W || u64(r) + n * W > m.regWords)
      return fail(std::string(what) + " spans " + std::to_string(n) + " components past the module's values");
    return true;
  }

  // n components the instruction writes from register word offset r.
  bool res(u32 r, u64 n, const char* what = "the result") { return reg(r, n, what, true); }

  bool aux(u32 at, u64 count) {
    if (u64(at) + count > m.aux.size()) return fail("its operand list is past the module's");
    return true;
  }

  bool scratch(u64 n) {
    if (n > kTmpComponents)
      return fail("it needs " + std::to_string(n) + " components of scratch space, past the " +
                  std::to_string(kTmpComponents) + " a batch has");
    return true;
  }

  u64 varScalars(u32 v) const { return m.vars[v].scalars; }

  // A load or store of n components at a constant offset of variable v.
  bool staticAccess(u32 v, u64 off, u64 n) {
    if (v >= m.vars.size()) return fail("it names no variable of the module");
    if (off + n > varScalars(v))
      return fail("it moves components " + std::to_string(off) + " to " + std::to_string(off + n) +
                  " of a variable of " + std::to_string(varScalars(v)));
    return true;
  }

  // n components at the per-lane offsets of register r, within `extent` components.
  bool dynamicAccess(u32 r, u64 n, u64 extent) {
    if (!reg(r, 1, "the offsets")) return false;
    auto it = maxOffset.find(r);
    const u64 top = it == maxOffset.end() ? 0 : it->second;
    if (top + n > extent)
      return fail("its offsets reach component " + std::to_string(top + n) + " of an object of " + std::to_string(extent));
    return true;
  }

  bool slot(u32 s) {
    if (s >= slotScalars.size()) return fail("it names no pointer parameter");
    return true;
  }

  bool insn(const Insn& i);
  bool image(const Insn& i);
  bool call(const CallInfo& c);
};

bool Checker::image(const Insn& i) {
  enum : u32 { kOp, kDim, kArrayed, kShadow, kKind, kCoordN, kProj, kCoord, kDref, kLod, kGradX, kGradY,
               kOffset, kOffsetN, kResultN, kImplicit, kFields };  // ops_image.cpp's descriptor
  if (!aux(i.aux, kFields)) return false;
  const u32* a = &m.aux[i.aux];
  const u32 derivs = ImageDim(a[kDim]) == ImageDim::Dim1D || ImageDim(a[kDim]) == ImageDim::Buffer ? 1
                     : ImageDim(a[kDim]) == ImageDim::Dim2D || ImageDim(a[kDim]) == ImageDim::Rect ? 2 : 3;
  if (a[kResultN] > 4) return fail("its result is wider than a texel");
  if (a[kCoord] != kNone && a[kCoordN] == 0) return fail("its coordinate has no components");
  return res(i.d, a[kResultN]) && reg(i.a, 1, "the image") &&
         (a[kCoord] == kNone || reg(a[kCoord], a[kCoordN], "the coordinate")) &&
         (a[kDref] == kNone || reg(a[kDref], 1, "the depth reference")) &&
         (a[kLod] == kNone || reg(a[kLod], 1, "the level of detail")) &&
         (a[kGradX] == kNone || reg(a[kGradX], derivs, "the x gradient")) &&
         (a[kGradY] == kNone || reg(a[kGradY], derivs, "the y gradient")) &&
         (a[kOffset] == kNone || reg(a[kOffset], a[kOffsetN], "the offset"));
}

bool Checker::insn(const Insn& i) {
  const u64 n = i.n;
  switch (i.op) {
    // Operands of one component, or of another count than n.
    case HandlerId::VectorTimesScalar: case HandlerId::VectorDivScalar: return res(i.d, n) && reg(i.a, n, "operand a") && reg(i.b, 1, "operand b");
    case HandlerId::SelectScalar:
      return res(i.d, n) && reg(i.a, 1, "the condition") && reg(i.b, n, "operand b") && reg(i.c, n, "operand c");
    case HandlerId::Any: case HandlerId::All: case HandlerId::Length:
      return res(i.d, 1) && reg(i.a, n, "the operand");
    case HandlerId::Dot: case HandlerId::Distance:
      return res(i.d, 1) && reg(i.a, n, "operand a") && reg(i.b, n, "operand b");
    case HandlerId::BitFieldInsert:
      return aux(i.aux, 1) && res(i.d, n) && reg(i.a, n, "the base") && reg(i.b, n, "the insert") &&
             reg(i.c, 1, "the offset") && reg(m.aux[i.aux], 1, "the count");
    case HandlerId::BitFieldSExtract: case HandlerId::BitFieldUExtract:
      return res(i.d, n) && reg(i.a, n, "the base") && reg(i.b, 1, "the offset") && reg(i.c, 1, "the count");
    case HandlerId::IAddCarry: case HandlerId::ISubBorrow: case HandlerId::UMulExtended: case HandlerId::SMulExtended:
      return res(i.d, 2 * n) && reg(i.a, n, "operand a") && reg(i.b, n, "operand b");
    case HandlerId::Construct: {
      if (!aux(i.aux, 1) || !aux(i.aux + 1, u64(m.aux[i.aux]) * 2)) return false;
      u64 at = 0;
      for (u32 p = 0; p < m.aux[i.aux]; p++) {
        const u32 src = m.aux[i.aux + 1 + 2 * p], k = m.aux[i.aux + 2 + 2 * p];
        if (!reg(src, k, "a constituent")) return false;
        at += k;
      }
      return res(i.d, at);
    }
    case HandlerId::Insert:
      return res(i.d, std::max<u64>(n, u64(i.c) + i.aux)) && reg(i.b, n, "the composite") &&
             reg(i.a, i.aux, "the object") && (u64(i.c) + i.aux <= n || fail("the object lies past the composite"));
    case HandlerId::ExtractDynamic: return res(i.d, 1) && reg(i.a, n, "the vector") && reg(i.b, 1, "the index");
    case HandlerId::InsertDynamic:
      return res(i.d, n) && reg(i.a, n, "the vector") && reg(i.b, 1, "the component") && reg(i.c, 1, "the index");
    case HandlerId::Transpose:
      return scratch(n * i.aux) && res(i.d, n * i.aux) && reg(i.a, n * i.aux, "the matrix");
    case HandlerId::MatrixTimesVector:
      return scratch(i.aux) && res(i.d, i.aux) && reg(i.a, n * i.aux, "the matrix") && reg(i.b, n, "the vector");
    case HandlerId::VectorTimesMatrix:
      return scratch(n) && res(i.d, n) && reg(i.a, i.aux, "the vector") && reg(i.b, n * i.aux, "the matrix");
    case HandlerId::MatrixTimesMatrix: {
      if (!aux(i.aux, 3)) return false;
      const u64 rows = m.aux[i.aux], inner = m.aux[i.aux + 1], cols = m.aux[i.aux + 2];
      return scratch(rows * cols) && res(i.d, rows * cols) && reg(i.a, rows * inner, "the left matrix") &&
             reg(i.b, inner * cols, "the right matrix");
    }
    case HandlerId::OuterProduct:
      return scratch(n * i.aux) && res(i.d, n * i.aux) && reg(i.a, i.aux, "the column") && reg(i.b, n, "the row");
    case HandlerId::LoadStatic: return res(i.d, n) && staticAccess(i.a, i.b, n);
    case HandlerId::LoadUniform:
      return res(i.d, n) && staticAccess(i.a, i.b, n) &&
             (m.vars[i.a].storage == Storage::Uniform || fail("it reads a per-lane variable as a uniform"));
    case HandlerId::StoreStatic:
      return reg(i.c, n, "the value") && staticAccess(i.a, i.b, n) &&
             (m.vars[i.a].storage != Storage::Uniform || fail("it writes a uniform"));
    case HandlerId::LoadDynamic: case HandlerId::StoreDynamic:
      if (i.a >= m.vars.size()) return fail("it names no variable of the module");
      return reg(i.op == HandlerId::LoadDynamic ? i.d : i.c, n, i.op == HandlerId::LoadDynamic ? "the result" : "the value",
                 i.op == HandlerId::LoadDynamic) &&
             dynamicAccess(i.b, n, varScalars(i.a));
    case HandlerId::LoadParam: case HandlerId::StoreParam:
      return slot(i.a) &&
             reg(i.op == HandlerId::LoadParam ? i.d : i.c, n, i.op == HandlerId::LoadParam ? "the result" : "the value",
                 i.op == HandlerId::LoadParam) &&
             dynamicAccess(i.b, n, slotScalars[i.a]);
    case HandlerId::AccessChain: {
      if (!aux(i.aux, 1) || !aux(i.aux + 1, u64(m.aux[i.aux]) * 3) || !res(i.d, 1)) return false;
      u64 top = i.c;
      if (i.a != kNone) {
        if (!reg(i.a, 1, "the base")) return false;
        auto it = maxOffset.find(i.a);
        top += it == maxOffset.end() ? 0 : it->second;
      }
      for (u32 k = 0; k < m.aux[i.aux]; k++) {
        const u32* e = &m.aux[i.aux + 1 + 3 * k];
        if (!reg(e[0], 1, "an index")) return false;
        if (e[1] == 0) return fail("it indexes an object of no elements");
        top += u64(e[1] - 1) * e[2];
      }
      u64& mx = maxOffset[i.d];
      mx = std::max(mx, top);
      return true;
    }
    case HandlerId::Determinant:
      return (n >= 1 && n <= 4 ? true : fail("its matrix is not of 1 to 4 columns")) && res(i.d, 1) &&
             reg(i.a, n * n, "the matrix");
    case HandlerId::MatrixInverse:
      return (n >= 1 && n <= 4 ? true : fail("its matrix is not of 1 to 4 columns")) && res(i.d, n * n) &&
             reg(i.a, n * n, "the matrix");
    case HandlerId::Pack: {
      const u64 k = i.aux == GLSLstd450PackSnorm4x8 || i.aux == GLSLstd450PackUnorm4x8 ? 4 : 2;
      return res(i.d, 1) && reg(i.a, k, "the operand");
    }
    case HandlerId::Unpack: return scratch(n) && res(i.d, n) && reg(i.a, 1, "the operand");
    case HandlerId::Cross: return res(i.d, 3) && reg(i.a, 3, "operand a") && reg(i.b, 3, "operand b");
    case HandlerId::Refract:
      return res(i.d, n) && reg(i.a, n, "the incident") && reg(i.b, n, "the normal") && reg(i.c, 1, "the ratio");
    case HandlerId::Modf: case HandlerId::Frexp:
      return res(i.d, n) && reg(i.a, n, "the operand") && res(i.c, n, "the second result");
    case HandlerId::InterpolateAtOffset:
      return res(i.d, n) && reg(i.a, n, "the value") && reg(i.b, 2, "the offset");
    case HandlerId::Image: return image(i);
    default: break;
  }
  // The rest read and write n components of each register their row in handlers.def names.
  const std::string ops = kHandlerInfo[u32(i.op)].operands;
  size_t from = 0;
  while (from < ops.size()) {
    size_t to = ops.find(' ', from);
    if (to == std::string::npos) to = ops.size();
    const std::string t = ops.substr(from, to - from);
    from = to + 1;
    if (t == "d" && !res(i.d, n)) return false;
    if (t == "a" && !reg(i.a, n, "operand a")) return false;
    if (t == "b" && !reg(i.b, n, "operand b")) return false;
    if (t == "c" && !reg(i.c, n, "operand c")) return false;
  }
  return true;
}

bool Checker::call(const CallInfo& c) {
  if (c.function >= m.funcs.size()) return fail("it calls no function of the module");
  const Function& g = m.funcs[c.function];
  if (c.result != kNone && (c.resultN > g.retN || !res(c.result, c.resultN)))
    return fail("its result has " + std::to_string(c.resultN) + " components, the callee returns " + std::to_string(g.retN));
  if (g.retN && !reg(g.retReg, g.retN, "the callee's return value")) return false;
  for (const CallInfo::Arg& a : c.args) {
    if (!a.pointer) {
      if (!reg(a.src, a.n, "an argument") || !reg(a.paramReg, a.n, "a parameter")) return false;
      continue;
    }
    if (!slot(a.paramSlot) || !reg(a.paramReg, 1, "a parameter's offsets")) return false;
    if (a.ptr >= m.ptrs.size() || m.ptrs[a.ptr].var < 0) return fail("a pointer argument points nowhere");
    const Ptr& p = m.ptrs[a.ptr];
    const u64 need = slotScalars[a.paramSlot];
    if (p.kind == Ptr::Static) {
      if (!staticAccess(u32(p.var), p.off, need)) return false;
    } else if (p.kind == Ptr::Dynamic) {
      if (u32(p.var) >= m.vars.size()) return fail("it names no variable of the module");
      if (!dynamicAccess(p.offReg, need, varScalars(u32(p.var)))) return false;
    } else {
      if (!slot(u32(p.var)) || !dynamicAccess(p.offReg, need, slotScalars[u32(p.var)])) return false;
    }
  }
  return true;
}

}  // namespace

void registerOperands(const Module& m, const Insn& i, const std::function<void(uint32_t r, uint64_t n, bool written)>& f) {
  Checker c{m, {}, {}, {}, &f};
  c.slotScalars.assign(m.paramSlots, ~u64(0));  // (only the registers are of interest)
  if (i.fn && u32(i.op) < u32(HandlerId::Count)) c.insn(i);
}

bool verifyCode(Lowerer& L) {
  const Module& m = L.m;
  Checker c{m, {}, {}, {}, nullptr};
  c.slotScalars.assign(m.paramSlots, 0);
  for (const Function& f : m.funcs)  // (a pointer derived from a parameter shares its slot)
    for (u32 id : f.params)
      if (id < m.ptrs.size()) {
        const Ptr& p = m.ptrs[id];
        if (p.kind == Ptr::Param && p.var >= 0 && u32(p.var) < m.paramSlots && p.pointee < m.types.size())
          c.slotScalars[u32(p.var)] = m.types[p.pointee].scalars;
      }
  auto report = [&](const Insn& i) {
    const SrcInfo s = i.src < m.srcs.size() ? m.srcs[i.src] : SrcInfo{};
    L.curOp = s.opcode;
    L.curLoc = s.loc;
    L.error("the instruction cannot run: " + c.why);
    L.curOp = 0;
    L.curLoc = 0;
    return false;
  };
  // The largest offsets of the access chains come first: a chain may feed a load in a block
  // placed before its own, or a chain placed before it (each writes a register of its own, so
  // the chains form no cycle and this settles within as many rounds as there are chains).
  size_t chains = 0;
  for (const Insn& i : m.code) chains += i.fn && i.op == HandlerId::AccessChain;
  for (size_t round = 0;; round++) {
    const auto before = c.maxOffset;
    for (const std::vector<Insn>* code : {&m.initCode, &m.code})
      for (const Insn& i : *code)
        if (i.fn && i.op == HandlerId::AccessChain && !c.insn(i)) return report(i);
    if (c.maxOffset == before) break;
    if (round > chains) {
      c.why = "its access chains do not settle";
      return report(Insn{});
    }
  }
  for (const std::vector<Insn>* code : {&m.initCode, &m.code})
    for (const Insn& i : *code) {
      if (!i.fn) {
        if (i.aux >= m.calls.size()) c.fail("it calls nothing");
        else c.call(m.calls[i.aux]);
      } else if (u32(i.op) >= u32(HandlerId::Count)) {
        c.fail("it has no handler");
      } else {
        c.insn(i);
      }
      if (!c.why.empty()) return report(i);
    }
  auto where = [&](uint32_t src, const std::string& why) {
    Insn i;
    i.src = src;
    c.why = why;
    return report(i);
  };
  for (const Block& b : m.blocks) {
    const bool valued = b.term == Term::Cond || b.term == Term::Switch;
    if (valued && !c.reg(b.cond, 1, "the condition")) return where(b.src, c.why);
    for (u32 e = 0; e < (b.term == Term::Cond ? 2u : b.term == Term::Branch || b.term == Term::Switch ? 1u : 0u); e++)
      if (b.edges[e] >= m.edges.size()) return where(b.src, "it branches to no edge");
    if (b.term == Term::Switch)
      for (u32 k = b.caseBegin; k < b.caseEnd; k++)
        if (k >= m.cases.size() || m.cases[k].edge >= m.edges.size()) return where(b.src, "a case branches to no edge");
  }
  for (const Function& f : m.funcs) {
    if (f.retN && !c.reg(f.retReg, f.retN, "the return value")) return where(0, c.why);
    for (u32 b = f.blockBegin; b < f.blockEnd; b++)
      if (m.blocks[b].term == Term::ReturnValue && !c.reg(m.blocks[b].cond, f.retN, "the returned value"))
        return where(m.blocks[b].src, c.why);
  }
  for (const Edge& e : m.edges)
    for (u32 k = e.copyBegin; k < e.copyEnd; k++) {
      if (k >= m.phiCopies.size()) return where(0, "a branch copies no phi");
      const PhiCopy& p = m.phiCopies[k];
      if (!c.reg(p.dst, p.n, "a phi") || !c.reg(p.src, p.n, "a phi operand")) return where(0, c.why);
    }
  for (u32 v = 0; v < m.vars.size(); v++)
    if (v < m.varInit.size() && m.varInit[v] != kNone && !c.reg(m.varInit[v], m.vars[v].scalars, "an initializer"))
      return where(0, c.why);
  return true;
}

}  // namespace vgpu::vm
