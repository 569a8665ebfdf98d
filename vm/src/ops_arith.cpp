// The Arith family (handlers.def): arithmetic, comparison, logical, conversion and
// bit instructions, element-wise over n*W lanes and specialised by scalar type.
#include <cmath>
#include <limits>

#include "internal.h"

namespace vgpu::vm {

namespace {

using i32 = int32_t;
using u32 = uint32_t;

inline u32 bitReverse(u32 x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
  return (x >> 16) | (x << 16);
}

// Second operand is one component for all n (OpVectorTimesScalar, OpMatrixTimesScalar).
template <class T, class Op>
void timesScalar(State& s, const Insn& i) {
  const T* __restrict a = R<T>(s, i.a);
  const T* __restrict b = R<T>(s, i.b);
  apply(s, R<T>(s, i.d), i.n, [&](size_t k, size_t l) { return Op::f(a[k], b[l]); });
}

// Element-wise select; c = 1 component broadcasts the condition.
template <bool ScalarCond>
void hSelect(State& s, const Insn& i) {
  const u32* __restrict c = R<u32>(s, i.a);
  const u32* __restrict x = R<u32>(s, i.b);
  const u32* __restrict y = R<u32>(s, i.c);
  apply(s, R<u32>(s, i.d), i.n, [&](size_t k, size_t l) { return c[ScalarCond ? l : k] ? x[k] : y[k]; });
}

template <bool All>
void hAnyAll(State& s, const Insn& i) {
  const u32* __restrict a = R<u32>(s, i.a);
  u32 t[W];
  for (size_t l = 0; l < W; l++) t[l] = All ? 1 : 0;
  for (size_t c = 0; c < i.n; c++)
    for (size_t l = 0; l < W; l++) t[l] = All ? (t[l] & (a[c * W + l] != 0)) : (t[l] | (a[c * W + l] != 0));
  apply(s, R<u32>(s, i.d), 1, [&](size_t k) { return t[k]; });
}

#define OP2(name, T, expr) \
  struct name {            \
    static T f(T x, T y) { return expr; } \
  };
#define CMP(name, T, expr) \
  struct name {            \
    static u32 f(T x, T y) { return (expr) ? 1u : 0u; } \
  };
#define OP1(name, R_, T, expr) \
  struct name {                \
    static R_ f(T x) { return expr; } \
  };

OP2(FAdd, float, x + y)
OP2(FSub, float, x - y)
OP2(FMul, float, x* y)
OP2(FDiv, float, x / y)
OP2(FRem, float, std::fmod(x, y))
OP2(FMod, float, x - y * std::floor(x / y))
OP2(IAdd, u32, x + y)
OP2(ISub, u32, x - y)
OP2(IMul, u32, x* y)
OP2(UDiv, u32, y ? x / y : 0u)
OP2(UMod, u32, y ? x % y : x)
OP2(SDiv, i32, y == 0 ? 0 : (y == -1 ? i32(0u - u32(x)) : x / y))
OP2(SRem, i32, y == 0 ? x : (y == -1 ? 0 : x % y))
// SMod: the result takes the divisor's sign.
OP2(SMod, i32, y == 0 ? x : (y == -1 ? 0 : ((x % y != 0 && ((x % y < 0) != (y < 0))) ? x % y + y : x % y)))
OP2(Shl, u32, x << (y & 31))
OP2(Shr, u32, x >> (y & 31))
OP2(Sar, i32, x >> (y & 31))
OP2(And, u32, x& y)
OP2(Or, u32, x | y)
OP2(Xor, u32, x ^ y)
OP2(LAnd, u32, u32((x != 0) & (y != 0)))
OP2(LOr, u32, u32((x != 0) | (y != 0)))
OP2(LEq, u32, u32((x != 0) == (y != 0)))
OP2(LNe, u32, u32((x != 0) != (y != 0)))
CMP(IEq, u32, x == y)
CMP(INe, u32, x != y)
CMP(UGt, u32, x > y)
CMP(UGe, u32, x >= y)
CMP(ULt, u32, x < y)
CMP(ULe, u32, x <= y)
CMP(SGt, i32, x > y)
CMP(SGe, i32, x >= y)
CMP(SLt, i32, x < y)
CMP(SLe, i32, x <= y)
CMP(FOEq, float, x == y)
CMP(FONe, float, x < y || x > y)
CMP(FOLt, float, x < y)
CMP(FOGt, float, x > y)
CMP(FOLe, float, x <= y)
CMP(FOGe, float, x >= y)
CMP(FUEq, float, !(x < y || x > y))
CMP(FUNe, float, !(x == y))
CMP(FULt, float, !(x >= y))
CMP(FUGt, float, !(x <= y))
CMP(FULe, float, !(x > y))
CMP(FUGe, float, !(x < y))
CMP(FOrd, float, x == x && y == y)
CMP(FUnord, float, x != x || y != y)
OP1(FNeg, float, float, -x)
OP1(SNeg, u32, u32, 0u - x)
OP1(BNot, u32, u32, ~x)
OP1(LNot, u32, u32, u32(x == 0))
OP1(IsNan, u32, float, u32(std::isnan(x)))
OP1(IsInf, u32, float, u32(std::isinf(x)))
OP1(IsFinite, u32, float, u32(std::isfinite(x)))
OP1(IsNormal, u32, float, u32(std::isnormal(x)))
OP1(SignBit, u32, float, u32(std::signbit(x)))
OP1(SToF, float, i32, float(x))
OP1(UToF, float, u32, float(x))
OP1(BitCount, u32, u32, u32(std::popcount(x)))
OP1(BitRev, u32, u32, bitReverse(x))

// Saturating conversions: out-of-range values clamp, NaN gives 0 (never UB).
struct FToS {
  static i32 f(float x) {
    if (!(x == x)) return 0;
    if (x >= 2147483647.0f) return std::numeric_limits<i32>::max();
    if (x <= -2147483648.0f) return std::numeric_limits<i32>::min();
    return i32(x);
  }
};
struct FToU {
  static u32 f(float x) {
    if (!(x == x) || x <= 0.0f) return 0;
    if (x >= 4294967295.0f) return std::numeric_limits<u32>::max();
    return u32(x);
  }
};
struct QuantizeF16 {
  static float f(float x) {
    if (!(x == x)) return x;
    float a = std::fabs(x);
    if (a >= 65520.0f) return std::copysign(std::numeric_limits<float>::infinity(), x);
    if (a < 6.103515625e-05f) return std::copysign(0.0f, x);  // denormal halves flush to zero
    // Round to 10 mantissa bits, nearest even.
    u32 b = std::bit_cast<u32>(x);
    u32 lsb = (b >> 13) & 1;
    b += 0xfff + lsb;
    b &= ~0x1fffu;
    return std::bit_cast<float>(b);
  }
};

void hBitFieldInsert(State& s, const Insn& i) {
  const u32* base = R<u32>(s, i.a);
  const u32* ins = R<u32>(s, i.b);
  const u32* offs = R<u32>(s, i.c);
  const u32* cnts = R<u32>(s, s.m->aux[i.aux]);
  apply(s, R<u32>(s, i.d), i.n, [&](size_t k, size_t l) {
    u32 o = offs[l] & 31, c = cnts[l];
    if (c == 0 || o + c > 32) return base[k];
    u32 mask = (c == 32 ? ~0u : ((1u << c) - 1)) << o;
    return (base[k] & ~mask) | ((ins[k] << o) & mask);
  });
}

template <bool Signed>
void hBitFieldExtract(State& s, const Insn& i) {
  const u32* base = R<u32>(s, i.a);
  const u32* offs = R<u32>(s, i.b);
  const u32* cnts = R<u32>(s, i.c);
  apply(s, R<u32>(s, i.d), i.n, [&](size_t k, size_t l) {
    u32 o = offs[l], c = cnts[l];
    if (c == 0 || o > 31 || o + c > 32) return 0u;
    u32 v = (base[k] >> o) & (c == 32 ? ~0u : ((1u << c) - 1));
    if (Signed && c < 32 && (v >> (c - 1) & 1)) v |= ~0u << c;
    return v;
  });
}

// Struct results {lo, hi} / {result, carry}: d holds 2*n components.
template <int Kind>
void hExtended(State& s, const Insn& i) {
  const u32* a = R<u32>(s, i.a);
  const u32* b = R<u32>(s, i.b);
  u32* d = R<u32>(s, i.d);
  u32 n = i.n;
  for (u32 k = 0; k < n * W; k++) {
    if (s.lm[k % W] == 0 && !s.full) continue;
    u32 lo, hi;
    if (Kind == 0) { lo = a[k] + b[k]; hi = lo < a[k]; }                 // IAddCarry
    else if (Kind == 1) { lo = a[k] - b[k]; hi = b[k] > a[k]; }          // ISubBorrow
    else if (Kind == 2) { uint64_t p = uint64_t(a[k]) * b[k]; lo = u32(p); hi = u32(p >> 32); }
    else { int64_t p = int64_t(i32(a[k])) * i32(b[k]); lo = u32(uint64_t(p)); hi = u32(uint64_t(p) >> 32); }
    d[k] = lo;
    d[n * W + k] = hi;
  }
}

}  // namespace

VGPU_RUN(FAdd, binary<float, float, float, FAdd>)
VGPU_RUN(FSub, binary<float, float, float, FSub>)
VGPU_RUN(FMul, binary<float, float, float, FMul>)
VGPU_RUN(FDiv, binary<float, float, float, FDiv>)
VGPU_RUN(FRem, binary<float, float, float, FRem>)
VGPU_RUN(FMod, binary<float, float, float, FMod>)
VGPU_RUN(FNegate, unary<float, float, FNeg>)
VGPU_RUN(IAdd, binary<u32, u32, u32, IAdd>)
VGPU_RUN(ISub, binary<u32, u32, u32, ISub>)
VGPU_RUN(IMul, binary<u32, u32, u32, IMul>)
VGPU_RUN(UDiv, binary<u32, u32, u32, UDiv>)
VGPU_RUN(UMod, binary<u32, u32, u32, UMod>)
VGPU_RUN(SDiv, binary<i32, i32, i32, SDiv>)
VGPU_RUN(SRem, binary<i32, i32, i32, SRem>)
VGPU_RUN(SMod, binary<i32, i32, i32, SMod>)
VGPU_RUN(SNegate, unary<u32, u32, SNeg>)
VGPU_RUN(VectorTimesScalar, timesScalar<float, FMul>)
VGPU_RUN(VectorDivScalar, timesScalar<float, FDiv>)
VGPU_RUN(ShiftLeft, binary<u32, u32, u32, Shl>)
VGPU_RUN(ShiftRight, binary<u32, u32, u32, Shr>)
VGPU_RUN(ShiftRightArith, binary<i32, i32, i32, Sar>)
VGPU_RUN(BitAnd, binary<u32, u32, u32, And>)
VGPU_RUN(BitOr, binary<u32, u32, u32, Or>)
VGPU_RUN(BitXor, binary<u32, u32, u32, Xor>)
VGPU_RUN(BitNot, unary<u32, u32, BNot>)
VGPU_RUN(BitCount, unary<u32, u32, BitCount>)
VGPU_RUN(BitReverse, unary<u32, u32, BitRev>)
VGPU_RUN(LogicalAnd, binary<u32, u32, u32, LAnd>)
VGPU_RUN(LogicalOr, binary<u32, u32, u32, LOr>)
VGPU_RUN(LogicalEqual, binary<u32, u32, u32, LEq>)
VGPU_RUN(LogicalNotEqual, binary<u32, u32, u32, LNe>)
VGPU_RUN(LogicalNot, unary<u32, u32, LNot>)
VGPU_RUN(IEqual, binary<u32, u32, u32, IEq>)
VGPU_RUN(INotEqual, binary<u32, u32, u32, INe>)
VGPU_RUN(UGreater, binary<u32, u32, u32, UGt>)
VGPU_RUN(UGreaterEqual, binary<u32, u32, u32, UGe>)
VGPU_RUN(ULess, binary<u32, u32, u32, ULt>)
VGPU_RUN(ULessEqual, binary<u32, u32, u32, ULe>)
VGPU_RUN(SGreater, binary<u32, i32, i32, SGt>)
VGPU_RUN(SGreaterEqual, binary<u32, i32, i32, SGe>)
VGPU_RUN(SLess, binary<u32, i32, i32, SLt>)
VGPU_RUN(SLessEqual, binary<u32, i32, i32, SLe>)
VGPU_RUN(FOrdEqual, binary<u32, float, float, FOEq>)
VGPU_RUN(FOrdNotEqual, binary<u32, float, float, FONe>)
VGPU_RUN(FOrdLess, binary<u32, float, float, FOLt>)
VGPU_RUN(FOrdGreater, binary<u32, float, float, FOGt>)
VGPU_RUN(FOrdLessEqual, binary<u32, float, float, FOLe>)
VGPU_RUN(FOrdGreaterEqual, binary<u32, float, float, FOGe>)
VGPU_RUN(FUnordEqual, binary<u32, float, float, FUEq>)
VGPU_RUN(FUnordNotEqual, binary<u32, float, float, FUNe>)
VGPU_RUN(FUnordLess, binary<u32, float, float, FULt>)
VGPU_RUN(FUnordGreater, binary<u32, float, float, FUGt>)
VGPU_RUN(FUnordLessEqual, binary<u32, float, float, FULe>)
VGPU_RUN(FUnordGreaterEqual, binary<u32, float, float, FUGe>)
VGPU_RUN(Ordered, binary<u32, float, float, FOrd>)
VGPU_RUN(Unordered, binary<u32, float, float, FUnord>)
VGPU_RUN(IsNan, unary<u32, float, IsNan>)
VGPU_RUN(IsInf, unary<u32, float, IsInf>)
VGPU_RUN(IsFinite, unary<u32, float, IsFinite>)
VGPU_RUN(IsNormal, unary<u32, float, IsNormal>)
VGPU_RUN(SignBitSet, unary<u32, float, SignBit>)
VGPU_RUN(ConvertFToS, unary<i32, float, FToS>)
VGPU_RUN(ConvertFToU, unary<u32, float, FToU>)
VGPU_RUN(ConvertSToF, unary<float, i32, SToF>)
VGPU_RUN(ConvertUToF, unary<float, u32, UToF>)
VGPU_RUN(QuantizeToF16, unary<float, float, QuantizeF16>)
VGPU_RUN(Select, hSelect<false>)
VGPU_RUN(SelectScalar, hSelect<true>)
VGPU_RUN(Any, hAnyAll<false>)
VGPU_RUN(All, hAnyAll<true>)
VGPU_RUN(BitFieldInsert, hBitFieldInsert)
VGPU_RUN(BitFieldSExtract, hBitFieldExtract<true>)
VGPU_RUN(BitFieldUExtract, hBitFieldExtract<false>)
VGPU_RUN(IAddCarry, hExtended<0>)
VGPU_RUN(ISubBorrow, hExtended<1>)
VGPU_RUN(UMulExtended, hExtended<2>)
VGPU_RUN(SMulExtended, hExtended<3>)

#ifndef VGPU_HANDLERS_ONLY  // the lowering is compiled once (handlers.h)

bool lowerDivide(Lowerer& L, const SpvInst& in, HandlerId h) {
  const uint32_t* w = in.w;
  if (in.n == 5) {
    const auto it = L.splatOf.find(w[4]);
    if (it != L.splatOf.end()) {
      // The divisor is one scalar repeated (lowerConstruct did not build it).
      const uint32_t n = L.typeOfId(w[2]).scalars;
      if (L.hasComponents(w[3], n, "the dividend") && L.hasComponents(w[4], n, "the divisor"))
        L.emit(HandlerId::VectorDivScalar, L.r(w[2]), L.r(w[3]), it->second, 0, n);
      return true;
    }
  }
  return lowerRouted(L, in, Route{Family::Arith, h, Lowering::Bin});
}

bool lowerSelect(Lowerer& L, const SpvInst& in, HandlerId) {
  const uint32_t* w = in.w;
  uint32_t n = L.typeOfId(w[2]).scalars, cn = L.typeOfId(w[3]).scalars;
  if (cn != 1 && cn != n) {
    L.error("the condition has " + std::to_string(cn) + " components, not 1 or the result's " + std::to_string(n));
    return true;
  }
  if (!L.hasComponents(w[4], n, "the first object") || !L.hasComponents(w[5], n, "the second object")) return true;
  L.emit(cn == 1 && n > 1 ? HandlerId::SelectScalar : HandlerId::Select, L.r(w[2]), L.r(w[3]), L.r(w[4]), L.r(w[5]), n);
  return true;
}

bool lowerBitFieldInsert(Lowerer& L, const SpvInst& in, HandlerId h) {
  const uint32_t* w = in.w;
  const uint32_t n = L.typeOfId(w[2]).scalars;
  if (!L.hasComponents(w[3], n, "the base") || !L.hasComponents(w[4], n, "the insert") ||
      !L.hasComponents(w[5], 1, "the offset") || !L.hasComponents(w[6], 1, "the count"))
    return true;
  L.emit(h, L.r(w[2]), L.r(w[3]), L.r(w[4]), L.r(w[5]), L.typeOfId(w[2]).scalars, L.auxPush({L.r(w[6])}));
  return true;
}

#endif  // VGPU_HANDLERS_ONLY

}  // namespace vgpu::vm
