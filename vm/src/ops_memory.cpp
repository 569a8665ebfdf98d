// The Memory family (handlers.def): loads and stores through pointers resolved at load
// (static offsets), per-lane offsets (dynamic access chains, clamped into the
// object) or pointer parameters; uniforms are lane-uniform flat words.
#include "internal.h"

namespace vgpu::vm {

namespace {

using u32 = uint32_t;
using i32 = int32_t;

// Static: a = variable, b = scalar offset.
void hLoadS(State& s, const Insn& i) { copyMasked(s, R<u32>(s, i.d), s.varMem[i.a] + i.b * W, i.n); }

void hLoadSU(State& s, const Insn& i) { broadcastMasked(s, R<u32>(s, i.d), s.uniMem[i.a] + i.b, i.n); }

// Whether the active lanes of x hold one value (a loop counter's, say), and which.
bool laneUniform(const State& s, const i32* x, i32* value) {
  const i32 x0 = x[std::countr_zero(s.mask | (LaneMask(1) << (W - 1)))];
  i32 diff = 0;
  if (s.full)
    for (u32 l = 0; l < W; l++) diff |= x[l] ^ x0;
  else
    for (u32 l = 0; l < W; l++) diff |= (x[l] ^ x0) & s.lm[l];
  *value = x0;
  return !diff;
}

void gather(State& s, const Insn& i, i32 var, const i32* off) {
  u32* d = R<u32>(s, i.d);
  if (s.m->vars[var].storage == Storage::Uniform) {
    const u32* u = s.uniMem[var];
    // Indices into uniforms are usually lane-uniform (loop counters): broadcast then.
    i32 o0;
    if (laneUniform(s, off, &o0)) {
      broadcastMasked(s, d, u + o0, i.n);
      return;
    }
    apply(s, d, i.n, [&](size_t k, size_t l) { return u[u32(off[l]) + k / W]; });
  } else {
    const u32* mem = s.varMem[var];
    apply(s, d, i.n, [&](size_t k, size_t l) { return mem[(u32(off[l]) + k / W) * W + l]; });
  }
}

// Dynamic: a = variable, b = offsets register.
void hLoadD(State& s, const Insn& i) { gather(s, i, i32(i.a), R<i32>(s, i.b)); }
// Param: a = parameter slot, b = offsets register.
void hLoadP(State& s, const Insn& i) { gather(s, i, s.paramVar[i.a], R<i32>(s, i.b)); }

// Stores: a = variable / slot, b = offset / offsets register, c = value.
void hStoreS(State& s, const Insn& i) { copyMasked(s, s.varMem[i.a] + i.b * W, R<u32>(s, i.c), i.n); }

void scatter(State& s, const Insn& i, i32 var, const i32* off) {
  if (s.m->vars[var].storage == Storage::Uniform) return;  // the validator forbids it; never write
  u32* mem = s.varMem[var];
  const u32* v = R<u32>(s, i.c);
  for (u32 l = 0; l < W; l++) {
    if (!(s.mask >> l & 1)) continue;
    u32 base = u32(off[l]);
    for (u32 c = 0; c < i.n; c++) mem[(base + c) * W + l] = v[c * W + l];
  }
}

void hStoreD(State& s, const Insn& i) { scatter(s, i, i32(i.a), R<i32>(s, i.b)); }
void hStoreP(State& s, const Insn& i) { scatter(s, i, s.paramVar[i.a], R<i32>(s, i.b)); }

// Offsets: d = base offsets (a, or constant c when a == kNone) + sum of clamped indices.
// aux: [count, (index register, length, stride)...]
void hChain(State& s, const Insn& i) {
  const u32* aux = &s.m->aux[i.aux];
  i32* d = R<i32>(s, i.d);
  // Lane-uniform indices: the clamped sum once, the same value in every lane.
  i32 sum = i32(i.c);
  bool uniform = true;
  for (u32 k = 0; uniform && k < aux[0]; k++) {
    i32 x;
    uniform = laneUniform(s, R<i32>(s, aux[1 + 3 * k]), &x);
    const i32 len = i32(aux[2 + 3 * k]), stride = i32(aux[3 + 3 * k]);
    sum += (x < 0 ? 0 : (x >= len ? len - 1 : x)) * stride;
  }
  if (uniform) {
    if (i.a != kNone) {
      const i32* base = R<i32>(s, i.a);
      apply(s, d, 1, [&](size_t l) { return base[l] + sum; });
    } else {
      apply(s, d, 1, [&](size_t) { return sum; });
    }
    return;
  }
  i32 t[W];
  if (i.a != kNone) {
    const i32* base = R<i32>(s, i.a);
    for (u32 l = 0; l < W; l++) t[l] = base[l] + i32(i.c);
  } else {
    for (u32 l = 0; l < W; l++) t[l] = i32(i.c);
  }
  for (u32 k = 0; k < aux[0]; k++) {
    const i32* idx = R<i32>(s, aux[1 + 3 * k]);
    i32 len = i32(aux[2 + 3 * k]), stride = i32(aux[3 + 3 * k]);
    for (u32 l = 0; l < W; l++) {
      i32 x = idx[l] < 0 ? 0 : (idx[l] >= len ? len - 1 : idx[l]);
      t[l] += x * stride;
    }
  }
  apply(s, d, 1, [&](size_t l) { return t[l]; });
}

}  // namespace

VGPU_RUN(LoadStatic, hLoadS)
VGPU_RUN(LoadUniform, hLoadSU)
VGPU_RUN(LoadDynamic, hLoadD)
VGPU_RUN(LoadParam, hLoadP)
VGPU_RUN(StoreStatic, hStoreS)
VGPU_RUN(StoreDynamic, hStoreD)
VGPU_RUN(StoreParam, hStoreP)
VGPU_RUN(AccessChain, hChain)

#ifndef VGPU_HANDLERS_ONLY  // the lowering is compiled once (handlers.h)

bool emitLoad(Lowerer& L, uint32_t ptr, uint32_t d) {
  if (ptr >= L.m.ptrs.size() || L.m.ptrs[ptr].var < 0) return false;
  const Ptr& p = L.m.ptrs[ptr];
  uint32_t n = L.type(p.pointee).scalars;
  if (p.kind == Ptr::Static) L.emit(p.uniform ? HandlerId::LoadUniform : HandlerId::LoadStatic, d, uint32_t(p.var), p.off, 0, n);
  else L.emit(p.kind == Ptr::Dynamic ? HandlerId::LoadDynamic : HandlerId::LoadParam, d, uint32_t(p.var), p.offReg, 0, n);
  return true;
}

bool emitStore(Lowerer& L, uint32_t ptr, uint32_t v) {
  if (ptr >= L.m.ptrs.size() || L.m.ptrs[ptr].var < 0 || L.m.ptrs[ptr].uniform) return false;
  const Ptr& p = L.m.ptrs[ptr];
  uint32_t n = L.type(p.pointee).scalars;
  if (p.kind == Ptr::Param) {
    L.fwd.clear();  // the variable is only known at run time
  } else {
    L.forgetVar(p.var);
    if (p.kind == Ptr::Static) L.fwd[{p.var, p.off, n}] = v;
    if (p.kind == Ptr::Static && L.inEntry && size_t(p.var) < L.storedOnce.size() && L.storedOnce[size_t(p.var)])
      L.entryFwd[p.var] = {{p.off, n, v}};
  }
  if (p.kind == Ptr::Static) L.emit(HandlerId::StoreStatic, 0, uint32_t(p.var), p.off, v, n);
  else L.emit(p.kind == Ptr::Dynamic ? HandlerId::StoreDynamic : HandlerId::StoreParam, 0, uint32_t(p.var), p.offReg, v, n);
  return true;
}

namespace {

const Ptr* pointer(Lowerer& L, uint32_t id) {
  if (id >= L.m.ptrs.size() || L.m.ptrs[id].var < 0) {
    L.error("id " + std::to_string(id) + " is not a pointer the VM can follow");
    return nullptr;
  }
  return &L.m.ptrs[id];
}

}  // namespace

bool lowerLoad(Lowerer& L, const SpvInst& in, HandlerId) {
  const uint32_t* w = in.w;
  const Ptr* p = pointer(L, w[3]);
  if (!p || !L.fitsPointee(*p, L.typeOfId(w[2]).scalars, "the result")) return true;
  if (p->kind == Ptr::Static) {
    auto key = std::make_tuple(p->var, p->off, L.type(p->pointee).scalars);
    if (const uint32_t e = L.entryValue(p->var, p->off, std::get<2>(key)); L.forwardLoads && e != kNone && w[2] < L.m.regOf.size()) {
      L.m.regOf[w[2]] = e;
      return true;
    }
    auto it = L.fwd.find(key);
    if (L.forwardLoads && it != L.fwd.end() && w[2] < L.blockLocal.size() && L.blockLocal[w[2]]) {
      L.m.regOf[w[2]] = it->second;
    } else {
      emitLoad(L, w[3], L.r(w[2]));
      L.fwd[key] = L.r(w[2]);
    }
    const Storage st = L.m.vars[size_t(p->var)].storage;
    if (L.inEntry && (st == Storage::Input || st == Storage::Uniform)) L.entryFwd[p->var].push_back({p->off, std::get<2>(key), L.r(w[2])});
    return true;
  }
  emitLoad(L, w[3], L.r(w[2]));
  return true;
}

bool lowerStore(Lowerer& L, const SpvInst& in, HandlerId) {
  const uint32_t* w = in.w;
  const Ptr* p = pointer(L, w[1]);
  if (!p) return true;
  if (p->uniform) {
    L.error("a store to a uniform");
    return true;
  }
  if (!L.fitsPointee(*p, L.typeOfId(w[2]).scalars, "the object")) return true;
  if (p->kind != Ptr::Param && L.m.vars[p->var].builtIn == BuiltIn::FragDepth) L.m.writesDepth = true;
  emitStore(L, w[1], L.r(w[2]));
  return true;
}

bool lowerCopyMemory(Lowerer& L, const SpvInst& in, HandlerId) {
  const uint32_t* w = in.w;
  const Ptr* dst = pointer(L, w[1]);
  const Ptr* src = pointer(L, w[2]);
  if (!dst || !src || !L.fitsPointee(*dst, L.type(src->pointee).scalars, "the source")) return true;
  uint32_t t = L.newReg(L.type(src->pointee).scalars);
  emitLoad(L, w[2], t);
  if (!emitStore(L, w[1], t)) L.error("a copy to a uniform");
  return true;
}

bool lowerAccessChain(Lowerer& L, const SpvInst& in, HandlerId h) {
  const uint32_t* w = in.w;
  Module& m = L.m;
  const Ptr* bp = pointer(L, w[3]);
  if (!bp) return true;
  Ptr p = *bp;
  uint32_t type = p.pointee, constOff = 0;
  std::vector<uint32_t> dyn;
  for (uint32_t k = 4; k < in.n; k++) {
    const TypeInfo& t = L.type(type);
    uint32_t idx;
    bool isConst = L.constU32(w[k], idx);
    if (t.kind == TypeInfo::Kind::Struct) {
      if (!isConst || idx >= t.members.size()) {
        L.error("struct index must be a constant in range");
        return true;
      }
      for (uint32_t mb = 0; mb < idx; mb++) constOff += L.type(t.members[mb]).scalars;
      type = t.members[idx];
    } else if (t.kind == TypeInfo::Kind::Vector || t.kind == TypeInfo::Kind::Matrix || t.kind == TypeInfo::Kind::Array) {
      uint32_t stride = L.type(t.element).scalars;
      if (isConst) {
        uint32_t c = int32_t(idx) < 0 ? 0 : (idx >= t.count ? t.count - 1 : idx);  // clamped, as at run time
        constOff += c * stride;
      } else {
        dyn.insert(dyn.end(), {L.r(w[k]), t.count, stride});
      }
      type = t.element;
    } else {
      L.error("indexes a non-composite");
      return true;
    }
  }
  Ptr& out = m.ptrs[w[2]];
  out = p;
  out.pointee = type;
  if (p.kind == Ptr::Static && dyn.empty()) {
    out.off = p.off + constOff;
    return true;
  }
  uint32_t at = uint32_t(m.aux.size());
  m.aux.push_back(uint32_t(dyn.size() / 3));
  m.aux.insert(m.aux.end(), dyn.begin(), dyn.end());
  out.offReg = L.newReg(1);
  if (p.kind == Ptr::Static) {
    out.kind = Ptr::Dynamic;
    L.emit(h, out.offReg, kNone, 0, p.off + constOff, 0, at);
  } else {
    L.emit(h, out.offReg, p.offReg, 0, constOff, 0, at);
  }
  return true;
}

#endif  // VGPU_HANDLERS_ONLY

}  // namespace vgpu::vm
