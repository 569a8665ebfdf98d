// The Composite family (handlers.def): construct/extract/insert/shuffle over the
// flattened component layout, dynamic vector indexing (clamped), matrix products.
#include <spirv/unified1/spirv.hpp>

#include <algorithm>

#include "internal.h"

namespace vgpu::vm {

namespace {

using u32 = uint32_t;

void hCopy(State& s, const Insn& i) { copyMasked(s, R<u32>(s, i.d), R<u32>(s, i.a), i.n); }

// aux: [pieces, (src, n)...]: concatenates pieces into d.
void hConstruct(State& s, const Insn& i) {
  const u32* aux = &s.m->aux[i.aux];
  u32 pieces = aux[0], at = 0;
  for (u32 p = 0; p < pieces; p++) {
    u32 src = aux[1 + 2 * p], n = aux[2 + 2 * p];
    copyMasked(s, R<u32>(s, i.d + at * W), R<u32>(s, src), n);
    at += n;
  }
}

// d = b (composite of n) with object a (aux components) at component c.
void hInsert(State& s, const Insn& i) {
  copyMasked(s, R<u32>(s, i.d), R<u32>(s, i.b), i.n);
  copyMasked(s, R<u32>(s, i.d + i.c * W), R<u32>(s, i.a), i.aux);
}

inline u32 clampIndex(u32 idx, u32 n) { return int32_t(idx) < 0 ? 0 : (idx >= n ? n - 1 : idx); }

void hExtractDyn(State& s, const Insn& i) {
  const u32* v = R<u32>(s, i.a);
  const u32* idx = R<u32>(s, i.b);
  apply(s, R<u32>(s, i.d), 1, [&](size_t l) { return v[clampIndex(idx[l], i.n) * W + l]; });
}

void hInsertDyn(State& s, const Insn& i) {
  const u32* v = R<u32>(s, i.a);
  const u32* comp = R<u32>(s, i.b);
  const u32* idx = R<u32>(s, i.c);
  apply(s, R<u32>(s, i.d), i.n, [&](size_t k, size_t l) {
    return clampIndex(idx[l], i.n) == k / W ? comp[l] : v[k];
  });
}

void hTranspose(State& s, const Insn& i) {  // a: n columns of aux rows
  const u32* a = R<u32>(s, i.a);
  u32 C = i.n, Rr = i.aux;
  u32* t = s.tmp;
  for (size_t c = 0; c < C; c++)
    for (size_t r = 0; r < Rr; r++)
      for (size_t l = 0; l < W; l++) t[(r * C + c) * W + l] = a[(c * Rr + r) * W + l];
  copyMasked(s, R<u32>(s, i.d), t, C * Rr);
}

void hDot(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  const float* b = R<float>(s, i.b);
  float acc[W];
  for (size_t l = 0; l < W; l++) acc[l] = a[l] * b[l];
  for (size_t c = 1; c < i.n; c++)
    for (size_t l = 0; l < W; l++) acc[l] += a[c * W + l] * b[c * W + l];
  apply(s, R<float>(s, i.d), 1, [&](size_t l) { return acc[l]; });
}

// Generic product: d[c*Rr + r] = sum_k A[k*Rr + r] * B[c*K + k]   (A: K cols of Rr rows, B: C cols of K rows)
void product(State& s, const Insn& i, const float* A, const float* B, u32 Rr, u32 K, u32 C) {
  float* t = reinterpret_cast<float*>(s.tmp);
  for (size_t c = 0; c < C; c++)
    for (size_t r = 0; r < Rr; r++) {
      float* out = t + (c * Rr + r) * W;
      for (size_t l = 0; l < W; l++) out[l] = A[r * W + l] * B[(c * K) * W + l];
      for (size_t k = 1; k < K; k++)
        for (size_t l = 0; l < W; l++) out[l] += A[(k * Rr + r) * W + l] * B[(c * K + k) * W + l];
    }
  copyMasked(s, R<u32>(s, i.d), s.tmp, C * Rr);
}

// Matrix (K columns of Rr rows) times vector (K): aux = Rr.
void hMxV(State& s, const Insn& i) { product(s, i, R<float>(s, i.a), R<float>(s, i.b), i.aux, i.n, 1); }
// Vector (Rr) times matrix (C columns of Rr rows) = for each column c: dot(v, M[c]).
void hVxM(State& s, const Insn& i) { product(s, i, R<float>(s, i.a), R<float>(s, i.b), 1, i.aux, i.n); }
// aux: [Rr, K, C]
void hMxM(State& s, const Insn& i) {
  const u32* aux = &s.m->aux[i.aux];
  product(s, i, R<float>(s, i.a), R<float>(s, i.b), aux[0], aux[1], aux[2]);
}
// Outer product: a column vector (Rr = aux) times b row vector (C = n).
void hOuter(State& s, const Insn& i) { product(s, i, R<float>(s, i.a), R<float>(s, i.b), i.aux, 1, i.n); }

// Flattened offset and type after walking literal indices into a composite type.
bool walkLiterals(Lowerer& L, uint32_t type, const uint32_t* idx, uint32_t count, uint32_t& off, uint32_t& outType) {
  off = 0;
  if (type >= L.m.types.size()) return false;  // the composite has no type (a module the loader must not trust)
  for (uint32_t k = 0; k < count; k++) {
    const TypeInfo& t = L.type(type);
    if (t.kind == TypeInfo::Kind::Struct) {
      if (idx[k] >= t.members.size()) return false;
      for (uint32_t m = 0; m < idx[k]; m++) off += L.type(t.members[m]).scalars;
      type = t.members[idx[k]];
    } else if (t.kind == TypeInfo::Kind::Vector || t.kind == TypeInfo::Kind::Matrix || t.kind == TypeInfo::Kind::Array) {
      if (idx[k] >= t.count) return false;
      off += idx[k] * L.type(t.element).scalars;
      type = t.element;
    } else {
      return false;
    }
  }
  outType = type;
  return true;
}

// Pieces (register, components) of a result, adjacent ones merged: one piece is a
// Copy, more a Construct.
void emitPieces(Lowerer& L, uint32_t d, const std::vector<uint32_t>& pieces) {
  if (pieces.size() == 2) {
    L.emit(HandlerId::Copy, d, pieces[0], 0, 0, pieces[1]);
    return;
  }
  uint32_t at = uint32_t(L.m.aux.size());
  L.m.aux.push_back(uint32_t(pieces.size() / 2));
  L.m.aux.insert(L.m.aux.end(), pieces.begin(), pieces.end());
  L.emit(HandlerId::Construct, d, 0, 0, 0, 0, at);
}

void addPiece(std::vector<uint32_t>& pieces, uint32_t src, uint32_t n) {
  if (!pieces.empty() && pieces[pieces.size() - 2] + pieces.back() * W == src) pieces.back() += n;
  else { pieces.push_back(src); pieces.push_back(n); }
}

}  // namespace

VGPU_RUN(Copy, hCopy)
VGPU_RUN(Construct, hConstruct)
VGPU_RUN(Insert, hInsert)
VGPU_RUN(ExtractDynamic, hExtractDyn)
VGPU_RUN(InsertDynamic, hInsertDyn)
VGPU_RUN(Transpose, hTranspose)
VGPU_RUN(Dot, hDot)
VGPU_RUN(MatrixTimesVector, hMxV)
VGPU_RUN(VectorTimesMatrix, hVxM)
VGPU_RUN(MatrixTimesMatrix, hMxM)
VGPU_RUN(OuterProduct, hOuter)

#ifndef VGPU_HANDLERS_ONLY  // the lowering is compiled once (handlers.h)

bool lowerConstruct(Lowerer& L, const SpvInst& in, HandlerId) {
  const uint32_t* w = in.w;
  // glslang spells GLSL 1.10's vec4 shadow*() as the scalar comparison repeated four
  // times; the comparison's register has the texel GL's depth texture mode gives.
  if (in.n == 7 && w[3] == w[4] && w[3] == w[5] && w[3] == w[6] && L.m.shadowTexel.count(w[3]) &&
      L.typeOfId(w[2]).scalars == 4) {
    L.emit(HandlerId::Copy, L.r(w[2]), L.r(w[3]), 0, 0, 4);
    return true;
  }
  uint32_t want = L.typeOfId(w[2]).scalars;
  if (in.n >= 5 && in.n - 3 == want && w[2] < L.useCount.size() && L.useCount[w[2]] == 1 &&
      L.lastUse[w[2]] == (uint32_t(spv::OpFDiv) << 16 | 4) && L.typeOfId(w[3]).scalars == 1 &&
      std::all_of(w + 4, w + in.n, [&](uint32_t id) { return id == w[3]; })) {
    L.splatOf[w[2]] = L.r(w[3]);  // lowerDivide's
    return true;
  }
  std::vector<uint32_t> pieces;
  uint32_t total = 0;
  for (uint32_t k = 3; k < in.n; k++) {
    uint32_t n = L.typeOfId(w[k]).scalars;
    addPiece(pieces, L.r(w[k]), n);
    total += n;
    if (total > want) break;
  }
  if (total != want) {
    L.error("the constituents have " + std::to_string(total) + (total > want ? " or more" : "") +
            " components, not the result type's " + std::to_string(want));
    return true;
  }
  emitPieces(L, L.r(w[2]), pieces);
  return true;
}

bool lowerShuffle(Lowerer& L, const SpvInst& in, HandlerId) {
  const uint32_t* w = in.w;
  if (in.n < 5) {
    L.error("OpVectorShuffle has too few operands");
    return true;
  }
  uint32_t n1 = L.typeOfId(w[3]).scalars, n2 = L.typeOfId(w[4]).scalars, v1 = L.r(w[3]), v2 = L.r(w[4]);
  if (in.n - 5 != L.typeOfId(w[2]).scalars) {
    L.error("the result type has " + std::to_string(L.typeOfId(w[2]).scalars) + " components, not the " +
            std::to_string(in.n - 5) + " the shuffle selects");
    return true;
  }
  std::vector<uint32_t> pieces;
  uint32_t zero = kNone;
  for (uint32_t k = 5; k < in.n; k++) {
    uint32_t c = w[k], src;
    if (c == 0xffffffffu) {
      if (zero == kNone) zero = L.newReg(1);  // registers start zeroed and are never written
      src = zero;
    } else if (c >= uint64_t(n1) + n2) {
      L.error("component " + std::to_string(c) + " is past the " + std::to_string(n1 + n2) +
              " components of the two vectors");
      return true;
    } else {
      src = c < n1 ? v1 + c * W : v2 + (c - n1) * W;
    }
    addPiece(pieces, src, 1);
  }
  emitPieces(L, L.r(w[2]), pieces);
  return true;
}

namespace {

// The type index of the value `id`, kNone when it has none.
uint32_t valueType(const Lowerer& L, uint32_t id) { return id < L.m.typeOfId.size() ? L.m.typeOfId[id] : kNone; }

}  // namespace

bool lowerExtract(Lowerer& L, const SpvInst& in, HandlerId h) {
  const uint32_t* w = in.w;
  uint32_t off, t;
  if (in.n < 4) {
    L.error("OpCompositeExtract has too few operands");
    return true;
  }
  if (!walkLiterals(L, valueType(L, w[3]), w + 4, in.n - 4, off, t)) {
    L.error("index out of range");
    return true;
  }
  if (!L.hasComponents(w[2], L.type(t).scalars, "the result")) return true;
  L.emit(h, L.r(w[2]), L.r(w[3]) + off * W, 0, 0, L.type(t).scalars);
  return true;
}

bool lowerInsert(Lowerer& L, const SpvInst& in, HandlerId h) {
  const uint32_t* w = in.w;
  uint32_t off, t;
  if (in.n < 5) {
    L.error("OpCompositeInsert has too few operands");
    return true;
  }
  if (!walkLiterals(L, valueType(L, w[4]), w + 5, in.n - 5, off, t)) {
    L.error("index out of range");
    return true;
  }
  if (!L.hasComponents(w[3], L.type(t).scalars, "the object") ||
      !L.hasComponents(w[4], L.typeOfId(w[2]).scalars, "the composite"))
    return true;
  L.emit(h, L.r(w[2]), L.r(w[3]), L.r(w[4]), off, L.typeOfId(w[2]).scalars, L.type(t).scalars);
  return true;
}

bool lowerTranspose(Lowerer& L, const SpvInst& in, HandlerId h) {
  const TypeInfo& t = L.typeOfId(in.w[3]);
  if (!L.isMatrix(in.w[3], "the operand") || !L.hasComponents(in.w[2], t.scalars, "the result")) return true;
  L.emit(h, L.r(in.w[2]), L.r(in.w[3]), 0, 0, t.count, t.count ? t.scalars / t.count : 0);
  return true;
}

bool lowerMatrixTimesVector(Lowerer& L, const SpvInst& in, HandlerId h) {
  const TypeInfo& m = L.typeOfId(in.w[3]);
  if (!L.isMatrix(in.w[3], "the matrix") || !L.hasComponents(in.w[4], m.count, "the vector") ||
      !L.hasComponents(in.w[2], m.scalars / m.count, "the result"))
    return true;
  L.emit(h, L.r(in.w[2]), L.r(in.w[3]), L.r(in.w[4]), 0, m.count, m.count ? m.scalars / m.count : 0);
  return true;
}

bool lowerVectorTimesMatrix(Lowerer& L, const SpvInst& in, HandlerId h) {
  const TypeInfo& m = L.typeOfId(in.w[4]);
  if (!L.isMatrix(in.w[4], "the matrix") || !L.hasComponents(in.w[3], m.scalars / m.count, "the vector") ||
      !L.hasComponents(in.w[2], m.count, "the result"))
    return true;
  L.emit(h, L.r(in.w[2]), L.r(in.w[3]), L.r(in.w[4]), 0, m.count, m.count ? m.scalars / m.count : 0);
  return true;
}

bool lowerMatrixTimesMatrix(Lowerer& L, const SpvInst& in, HandlerId h) {
  const TypeInfo& a = L.typeOfId(in.w[3]);
  const TypeInfo& b = L.typeOfId(in.w[4]);
  if (!L.isMatrix(in.w[3], "the left matrix") || !L.isMatrix(in.w[4], "the right matrix")) return true;
  uint32_t Rr = a.scalars / a.count;
  if (b.scalars / b.count != a.count) {
    L.error("the right matrix has " + std::to_string(b.scalars / b.count) + " rows, not the left's " +
            std::to_string(a.count) + " columns");
    return true;
  }
  if (!L.hasComponents(in.w[2], Rr * b.count, "the result")) return true;
  L.emit(h, L.r(in.w[2]), L.r(in.w[3]), L.r(in.w[4]), 0, 0, L.auxPush({Rr, a.count, b.count}));
  return true;
}

bool lowerOuterProduct(Lowerer& L, const SpvInst& in, HandlerId h) {
  if (L.typeOfId(in.w[3]).kind != TypeInfo::Kind::Vector || L.typeOfId(in.w[4]).kind != TypeInfo::Kind::Vector) {
    L.error("the operands are not vectors");
    return true;
  }
  if (!L.hasComponents(in.w[2], L.typeOfId(in.w[3]).scalars * L.typeOfId(in.w[4]).scalars, "the result")) return true;
  L.emit(h, L.r(in.w[2]), L.r(in.w[3]), L.r(in.w[4]), 0, L.typeOfId(in.w[4]).scalars, L.typeOfId(in.w[3]).scalars);
  return true;
}

#endif  // VGPU_HANDLERS_ONLY

}  // namespace vgpu::vm
