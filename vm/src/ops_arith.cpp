// Arithmetic, comparison, logical, conversion and bit instructions: element-wise
// handlers over n*W lanes, specialised by scalar type at load.
#include <spirv/unified1/spirv.hpp>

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

template <class D, class A, class B, class Op>
void hBin(State& s, const Insn& i) {
  const A* __restrict a = R<A>(s, i.a);
  const B* __restrict b = R<B>(s, i.b);
  apply(s, R<D>(s, i.d), i.n, [&](u32 k) { return Op::f(a[k], b[k]); });
}

// Second operand is a scalar per lane (OpVectorTimesScalar, OpMatrixTimesScalar).
template <class T, class Op>
void hBinScalar(State& s, const Insn& i) {
  const T* __restrict a = R<T>(s, i.a);
  const T* __restrict b = R<T>(s, i.b);
  apply(s, R<T>(s, i.d), i.n, [&](u32 k, u32 l) { return Op::f(a[k], b[l]); });
}

template <class D, class A, class Op>
void hUn(State& s, const Insn& i) {
  const A* __restrict a = R<A>(s, i.a);
  apply(s, R<D>(s, i.d), i.n, [&](u32 k) { return Op::f(a[k]); });
}

// Element-wise select; c = 1 component broadcasts the condition.
template <bool ScalarCond>
void hSelect(State& s, const Insn& i) {
  const u32* __restrict c = R<u32>(s, i.a);
  const u32* __restrict x = R<u32>(s, i.b);
  const u32* __restrict y = R<u32>(s, i.c);
  apply(s, R<u32>(s, i.d), i.n, [&](u32 k, u32 l) { return c[ScalarCond ? l : k] ? x[k] : y[k]; });
}

template <bool All>
void hAnyAll(State& s, const Insn& i) {
  const u32* __restrict a = R<u32>(s, i.a);
  u32 t[W];
  for (u32 l = 0; l < W; l++) t[l] = All ? 1 : 0;
  for (u32 c = 0; c < i.n; c++)
    for (u32 l = 0; l < W; l++) t[l] = All ? (t[l] & (a[c * W + l] != 0)) : (t[l] | (a[c * W + l] != 0));
  apply(s, R<u32>(s, i.d), 1, [&](u32 k) { return t[k]; });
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
OP1(Copy, u32, u32, x)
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
  apply(s, R<u32>(s, i.d), i.n, [&](u32 k, u32 l) {
    u32 o = offs[l] & 31, c = cnts[l];
    if (c == 0 || o + c > 32) return c == 0 ? base[k] : base[k];
    u32 mask = (c == 32 ? ~0u : ((1u << c) - 1)) << o;
    return (base[k] & ~mask) | ((ins[k] << o) & mask);
  });
}

template <bool Signed>
void hBitFieldExtract(State& s, const Insn& i) {
  const u32* base = R<u32>(s, i.a);
  const u32* offs = R<u32>(s, i.b);
  const u32* cnts = R<u32>(s, i.c);
  apply(s, R<u32>(s, i.d), i.n, [&](u32 k, u32 l) {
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

bool lowerArith(Lowerer& L, const SpvInst& in) {
  const uint32_t* w = in.w;
  using namespace spv;
  auto res = [&]() { return L.r(w[2]); };
  auto n = [&]() { return L.typeOfId(w[2]).scalars; };
  auto bin = [&](Handler h) {
    L.emit(h, res(), L.r(w[3]), L.r(w[4]), 0, n());
    return true;
  };
  auto un = [&](Handler h) {
    L.emit(h, res(), L.r(w[3]), 0, 0, n());
    return true;
  };
  switch (Op(in.op)) {
    case OpFAdd: return bin(hBin<float, float, float, FAdd>);
    case OpFSub: return bin(hBin<float, float, float, FSub>);
    case OpFMul: return bin(hBin<float, float, float, FMul>);
    case OpFDiv: return bin(hBin<float, float, float, FDiv>);
    case OpFRem: return bin(hBin<float, float, float, FRem>);
    case OpFMod: return bin(hBin<float, float, float, FMod>);
    case OpFNegate: return un(hUn<float, float, FNeg>);
    case OpIAdd: return bin(hBin<u32, u32, u32, IAdd>);
    case OpISub: return bin(hBin<u32, u32, u32, ISub>);
    case OpIMul: return bin(hBin<u32, u32, u32, IMul>);
    case OpUDiv: return bin(hBin<u32, u32, u32, UDiv>);
    case OpUMod: return bin(hBin<u32, u32, u32, UMod>);
    case OpSDiv: return bin(hBin<i32, i32, i32, SDiv>);
    case OpSRem: return bin(hBin<i32, i32, i32, SRem>);
    case OpSMod: return bin(hBin<i32, i32, i32, SMod>);
    case OpSNegate: return un(hUn<u32, u32, SNeg>);
    case OpVectorTimesScalar: case OpMatrixTimesScalar: return bin(hBinScalar<float, FMul>);
    case OpShiftLeftLogical: return bin(hBin<u32, u32, u32, Shl>);
    case OpShiftRightLogical: return bin(hBin<u32, u32, u32, Shr>);
    case OpShiftRightArithmetic: return bin(hBin<i32, i32, i32, Sar>);
    case OpBitwiseAnd: return bin(hBin<u32, u32, u32, And>);
    case OpBitwiseOr: return bin(hBin<u32, u32, u32, Or>);
    case OpBitwiseXor: return bin(hBin<u32, u32, u32, Xor>);
    case OpNot: return un(hUn<u32, u32, BNot>);
    case OpBitCount: return un(hUn<u32, u32, BitCount>);
    case OpBitReverse: return un(hUn<u32, u32, BitRev>);
    case OpLogicalAnd: return bin(hBin<u32, u32, u32, LAnd>);
    case OpLogicalOr: return bin(hBin<u32, u32, u32, LOr>);
    case OpLogicalEqual: return bin(hBin<u32, u32, u32, LEq>);
    case OpLogicalNotEqual: return bin(hBin<u32, u32, u32, LNe>);
    case OpLogicalNot: return un(hUn<u32, u32, LNot>);
    case OpIEqual: return bin(hBin<u32, u32, u32, IEq>);
    case OpINotEqual: return bin(hBin<u32, u32, u32, INe>);
    case OpUGreaterThan: return bin(hBin<u32, u32, u32, UGt>);
    case OpUGreaterThanEqual: return bin(hBin<u32, u32, u32, UGe>);
    case OpULessThan: return bin(hBin<u32, u32, u32, ULt>);
    case OpULessThanEqual: return bin(hBin<u32, u32, u32, ULe>);
    case OpSGreaterThan: return bin(hBin<u32, i32, i32, SGt>);
    case OpSGreaterThanEqual: return bin(hBin<u32, i32, i32, SGe>);
    case OpSLessThan: return bin(hBin<u32, i32, i32, SLt>);
    case OpSLessThanEqual: return bin(hBin<u32, i32, i32, SLe>);
    case OpFOrdEqual: return bin(hBin<u32, float, float, FOEq>);
    case OpFOrdNotEqual: return bin(hBin<u32, float, float, FONe>);
    case OpFOrdLessThan: return bin(hBin<u32, float, float, FOLt>);
    case OpFOrdGreaterThan: return bin(hBin<u32, float, float, FOGt>);
    case OpFOrdLessThanEqual: return bin(hBin<u32, float, float, FOLe>);
    case OpFOrdGreaterThanEqual: return bin(hBin<u32, float, float, FOGe>);
    case OpFUnordEqual: return bin(hBin<u32, float, float, FUEq>);
    case OpFUnordNotEqual: return bin(hBin<u32, float, float, FUNe>);
    case OpFUnordLessThan: return bin(hBin<u32, float, float, FULt>);
    case OpFUnordGreaterThan: return bin(hBin<u32, float, float, FUGt>);
    case OpFUnordLessThanEqual: return bin(hBin<u32, float, float, FULe>);
    case OpFUnordGreaterThanEqual: return bin(hBin<u32, float, float, FUGe>);
    case OpOrdered: return bin(hBin<u32, float, float, FOrd>);
    case OpUnordered: return bin(hBin<u32, float, float, FUnord>);
    case OpIsNan: return un(hUn<u32, float, IsNan>);
    case OpIsInf: return un(hUn<u32, float, IsInf>);
    case OpIsFinite: return un(hUn<u32, float, IsFinite>);
    case OpIsNormal: return un(hUn<u32, float, IsNormal>);
    case OpSignBitSet: return un(hUn<u32, float, SignBit>);
    case OpConvertFToS: return un(hUn<i32, float, FToS>);
    case OpConvertFToU: return un(hUn<u32, float, FToU>);
    case OpConvertSToF: return un(hUn<float, i32, SToF>);
    case OpConvertUToF: return un(hUn<float, u32, UToF>);
    case OpUConvert: case OpSConvert: case OpFConvert: case OpBitcast: case OpCopyObject: case OpCopyLogical:
      return un(hUn<u32, u32, Copy>);
    case OpQuantizeToF16: return un(hUn<float, float, QuantizeF16>);
    case OpSelect: {
      uint32_t cn = L.typeOfId(w[3]).scalars;
      L.emit(cn == 1 && n() > 1 ? hSelect<true> : hSelect<false>, res(), L.r(w[3]), L.r(w[4]), L.r(w[5]), n());
      return true;
    }
    case OpAny: case OpAll:
      L.emit(in.op == OpAll ? hAnyAll<true> : hAnyAll<false>, res(), L.r(w[3]), 0, 0, L.typeOfId(w[3]).scalars);
      return true;
    case OpBitFieldInsert:
      L.emit(hBitFieldInsert, res(), L.r(w[3]), L.r(w[4]), L.r(w[5]), n(), L.auxPush({L.r(w[6])}));
      return true;
    case OpBitFieldSExtract: case OpBitFieldUExtract:
      L.emit(in.op == OpBitFieldSExtract ? hBitFieldExtract<true> : hBitFieldExtract<false>, res(), L.r(w[3]),
             L.r(w[4]), L.r(w[5]), n());
      return true;
    case OpIAddCarry: case OpISubBorrow: case OpUMulExtended: case OpSMulExtended: {
      Handler h = in.op == OpIAddCarry ? hExtended<0> : in.op == OpISubBorrow ? hExtended<1>
                : in.op == OpUMulExtended ? hExtended<2> : hExtended<3>;
      L.emit(h, res(), L.r(w[3]), L.r(w[4]), 0, L.typeOfId(w[3]).scalars);
      return true;
    }
    default: return false;
  }
}

}  // namespace vgpu::vm
