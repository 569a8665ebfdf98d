// GLSL.std.450: every instruction GLSL can reach, in float32 with at least the
// precision GLSL 4.x specifies (the C++ library's float functions; pow/exp/log are
// correctly rounded or within 1-2 ulp there, well inside GLSL's bounds).
#include <spirv/unified1/GLSL.std.450.h>
#include <spirv/unified1/spirv.hpp>

#include <cmath>
#include <limits>

#include "internal.h"

namespace vgpu::vm {

namespace {

using u32 = uint32_t;
using i32 = int32_t;

template <class D, class A, class Op>
void hUn(State& s, const Insn& i) {
  const A* __restrict a = R<A>(s, i.a);
  apply(s, R<D>(s, i.d), i.n, [&](u32 k) { return Op::f(a[k]); });
}
template <class T, class B, class Op>
void hBin(State& s, const Insn& i) {
  const T* __restrict a = R<T>(s, i.a);
  const B* __restrict b = R<B>(s, i.b);
  apply(s, R<T>(s, i.d), i.n, [&](u32 k) { return Op::f(a[k], b[k]); });
}
template <class T, class Op>
void hTern(State& s, const Insn& i) {
  const T* __restrict a = R<T>(s, i.a);
  const T* __restrict b = R<T>(s, i.b);
  const T* __restrict c = R<T>(s, i.c);
  apply(s, R<T>(s, i.d), i.n, [&](u32 k) { return Op::f(a[k], b[k], c[k]); });
}

inline float smooth(float e0, float e1, float x) {
  float t = (x - e0) / (e1 - e0);
  t = t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t);
  return t * t * (3.0f - 2.0f * t);
}

inline u32 findSMsb(u32 x) {
  u32 v = int32_t(x) < 0 ? ~x : x;
  return v ? 31u - u32(std::countl_zero(v)) : ~0u;
}

#define F1(name, expr) struct name { static float f(float x) { return expr; } };
#define F2(name, expr) struct name { static float f(float x, float y) { return expr; } };
#define F3(name, expr) struct name { static float f(float x, float y, float z) { return expr; } };
#define I1(name, T, expr) struct name { static T f(T x) { return expr; } };
#define I2(name, T, expr) struct name { static T f(T x, T y) { return expr; } };
#define I3(name, T, expr) struct name { static T f(T x, T y, T z) { return expr; } };

F1(Round, std::round(x))
F1(RoundEven, std::nearbyint(x))
F1(Trunc, std::trunc(x))
F1(FAbs, std::fabs(x))
F1(FSign, x > 0.0f ? 1.0f : (x < 0.0f ? -1.0f : x))
F1(Floor, std::floor(x))
F1(Ceil, std::ceil(x))
F1(Fract, x - std::floor(x))
F1(Radians, x * 0.017453292519943295f)
F1(Degrees, x * 57.29577951308232f)
F1(Sin, std::sin(x))
F1(Cos, std::cos(x))
F1(Tan, std::tan(x))
F1(Asin, std::asin(x))
F1(Acos, std::acos(x))
F1(Atan, std::atan(x))
F1(Sinh, std::sinh(x))
F1(Cosh, std::cosh(x))
F1(Tanh, std::tanh(x))
F1(Asinh, std::asinh(x))
F1(Acosh, std::acosh(x))
F1(Atanh, std::atanh(x))
F1(Exp, std::exp(x))
F1(Log, std::log(x))
F1(Exp2, std::exp2(x))
F1(Log2, std::log2(x))
F1(Sqrt, std::sqrt(x))
F1(InvSqrt, 1.0f / std::sqrt(x))
F2(Atan2, std::atan2(x, y))
F2(Pow, std::pow(x, y))
// min/max return the operand that is a number when the other is NaN, as Mesa does
// (GLSL leaves NaN undefined; piglit's nan-builtin tests expect this).
F2(FMin, (y < x || x != x) ? y : x)
F2(FMax, (x < y || x != x) ? y : x)
F2(NMin, std::fmin(x, y))
F2(NMax, std::fmax(x, y))
F2(Step, y < x ? 0.0f : 1.0f)
F3(FClamp, std::fmin(std::fmax(x, y), z))
F3(NClamp, std::fmin(std::fmax(x, y), z))
F3(FMix, x * (1.0f - z) + y * z)
F3(Fma, std::fma(x, y, z))
F3(SmoothStep, smooth(x, y, z))
I1(SAbs, i32, x < 0 ? i32(0u - u32(x)) : x)
I1(SSign, i32, x > 0 ? 1 : (x < 0 ? -1 : 0))
I2(UMin, u32, y < x ? y : x)
I2(UMax, u32, x < y ? y : x)
I2(SMin, i32, y < x ? y : x)
I2(SMax, i32, x < y ? y : x)
I3(UClamp, u32, x < y ? y : (x > z ? z : x))
I3(SClamp, i32, x < y ? y : (x > z ? z : x))
I1(FindILsb, u32, x ? u32(std::countr_zero(x)) : ~0u)
I1(FindUMsb, u32, x ? 31u - u32(std::countl_zero(x)) : ~0u)
I1(FindSMsb, u32, findSMsb(x))

void hLength(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  float acc[W];
  for (u32 l = 0; l < W; l++) acc[l] = a[l] * a[l];
  for (u32 c = 1; c < i.n; c++)
    for (u32 l = 0; l < W; l++) acc[l] += a[c * W + l] * a[c * W + l];
  apply(s, R<float>(s, i.d), 1, [&](u32 l) { return std::sqrt(acc[l]); });
}

void hDistance(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  const float* b = R<float>(s, i.b);
  float acc[W];
  for (u32 l = 0; l < W; l++) acc[l] = (a[l] - b[l]) * (a[l] - b[l]);
  for (u32 c = 1; c < i.n; c++)
    for (u32 l = 0; l < W; l++) {
      float t = a[c * W + l] - b[c * W + l];
      acc[l] += t * t;
    }
  apply(s, R<float>(s, i.d), 1, [&](u32 l) { return std::sqrt(acc[l]); });
}

void hNormalize(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  float inv[W];
  for (u32 l = 0; l < W; l++) inv[l] = a[l] * a[l];
  for (u32 c = 1; c < i.n; c++)
    for (u32 l = 0; l < W; l++) inv[l] += a[c * W + l] * a[c * W + l];
  for (u32 l = 0; l < W; l++) inv[l] = 1.0f / std::sqrt(inv[l]);
  apply(s, R<float>(s, i.d), i.n, [&](u32 k, u32 l) { return a[k] * inv[l]; });
}

void hCross(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  const float* b = R<float>(s, i.b);
  float* t = reinterpret_cast<float*>(s.tmp);
  for (u32 l = 0; l < W; l++) {
    float ax = a[l], ay = a[W + l], az = a[2 * W + l], bx = b[l], by = b[W + l], bz = b[2 * W + l];
    t[l] = ay * bz - by * az;
    t[W + l] = az * bx - bz * ax;
    t[2 * W + l] = ax * by - bx * ay;
  }
  copyMasked(s, R<u32>(s, i.d), s.tmp, 3);
}

// reflect(I, N) = I - 2 dot(N, I) N
void hReflect(State& s, const Insn& i) {
  const float* I = R<float>(s, i.a);
  const float* N = R<float>(s, i.b);
  float d[W];
  for (u32 l = 0; l < W; l++) d[l] = N[l] * I[l];
  for (u32 c = 1; c < i.n; c++)
    for (u32 l = 0; l < W; l++) d[l] += N[c * W + l] * I[c * W + l];
  apply(s, R<float>(s, i.d), i.n, [&](u32 k, u32 l) { return I[k] - 2.0f * d[l] * N[k]; });
}

void hRefract(State& s, const Insn& i) {
  const float* I = R<float>(s, i.a);
  const float* N = R<float>(s, i.b);
  const float* eta = R<float>(s, i.c);
  float d[W], kk[W], f[W];
  for (u32 l = 0; l < W; l++) d[l] = N[l] * I[l];
  for (u32 c = 1; c < i.n; c++)
    for (u32 l = 0; l < W; l++) d[l] += N[c * W + l] * I[c * W + l];
  for (u32 l = 0; l < W; l++) {
    kk[l] = 1.0f - eta[l] * eta[l] * (1.0f - d[l] * d[l]);
    f[l] = kk[l] < 0.0f ? 0.0f : eta[l] * d[l] + std::sqrt(kk[l]);
  }
  apply(s, R<float>(s, i.d), i.n, [&](u32 k, u32 l) {
    return kk[l] < 0.0f ? 0.0f : eta[l] * I[k] - f[l] * N[k];
  });
}

void hFaceForward(State& s, const Insn& i) {
  const float* N = R<float>(s, i.a);
  const float* I = R<float>(s, i.b);
  const float* Nr = R<float>(s, i.c);
  float d[W];
  for (u32 l = 0; l < W; l++) d[l] = Nr[l] * I[l];
  for (u32 c = 1; c < i.n; c++)
    for (u32 l = 0; l < W; l++) d[l] += Nr[c * W + l] * I[c * W + l];
  apply(s, R<float>(s, i.d), i.n, [&](u32 k, u32 l) { return d[l] < 0.0f ? N[k] : -N[k]; });
}

// Fract part into d, whole part into register c (then stored or placed in the struct).
void hModf(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  float* whole = R<float>(s, i.c);
  apply(s, whole, i.n, [&](u32 k) { return std::trunc(a[k]); });
  apply(s, R<float>(s, i.d), i.n, [&](u32 k) { return std::isinf(a[k]) ? std::copysign(0.0f, a[k]) : a[k] - std::trunc(a[k]); });
}

void hFrexp(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  i32* e = R<i32>(s, i.c);
  apply(s, e, i.n, [&](u32 k) {
    int x = 0;
    if (std::isfinite(a[k])) std::frexp(a[k], &x);
    return i32(x);
  });
  apply(s, R<float>(s, i.d), i.n, [&](u32 k) {
    int x;
    return std::isfinite(a[k]) ? std::frexp(a[k], &x) : a[k];
  });
}

void hLdexp(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  const i32* e = R<i32>(s, i.b);
  apply(s, R<float>(s, i.d), i.n, [&](u32 k) { return std::ldexp(a[k], e[k] < -300 ? -300 : (e[k] > 300 ? 300 : e[k])); });
}

// Cofactor-based determinant of an n x n column-major matrix for one lane.
float detN(const float* m, u32 l, u32 n, const u32* cols, const u32* rows) {
  auto at = [&](u32 c, u32 r) { return m[(cols[c] * 4 + rows[r]) * W + l]; };
  if (n == 1) return at(0, 0);
  if (n == 2) return at(0, 0) * at(1, 1) - at(1, 0) * at(0, 1);
  float sum = 0.0f;
  for (u32 c = 0; c < n; c++) {
    u32 sub[4], k = 0;
    for (u32 j = 0; j < n; j++)
      if (j != c) sub[k++] = cols[j];
    float minor = detN(m, l, n - 1, sub, rows + 1);
    sum += (c % 2 ? -1.0f : 1.0f) * at(c, 0) * minor;
  }
  return sum;
}

// Expands an n x n matrix into a 4-row scratch layout so detN can index it uniformly.
void toScratch(const float* a, u32 n, float* t) {
  for (u32 c = 0; c < n; c++)
    for (u32 r = 0; r < n; r++)
      for (u32 l = 0; l < W; l++) t[(c * 4 + r) * W + l] = a[(c * n + r) * W + l];
}

void hDeterminant(State& s, const Insn& i) {
  float* t = reinterpret_cast<float*>(s.tmp);
  toScratch(R<float>(s, i.a), i.n, t);
  const u32 idx[4] = {0, 1, 2, 3};
  float out[W];
  for (u32 l = 0; l < W; l++) out[l] = detN(t, l, i.n, idx, idx);
  apply(s, R<float>(s, i.d), 1, [&](u32 l) { return out[l]; });
}

void hInverse(State& s, const Insn& i) {
  float* t = reinterpret_cast<float*>(s.tmp);
  u32 n = i.n;
  toScratch(R<float>(s, i.a), n, t);
  float* res = t + 16 * W;
  const u32 idx[4] = {0, 1, 2, 3};
  for (u32 l = 0; l < W; l++) {
    float det = detN(t, l, n, idx, idx);
    for (u32 c = 0; c < n; c++)
      for (u32 r = 0; r < n; r++) {
        // inverse[c][r] = cofactor(r, c) / det: remove column r and row c.
        u32 cols[4], rows[4], kc = 0, kr = 0;
        for (u32 j = 0; j < n; j++) {
          if (j != r) cols[kc++] = j;
          if (j != c) rows[kr++] = j;
        }
        float minor = n == 1 ? 1.0f : detN(t, l, n - 1, cols, rows);
        float cof = ((r + c) % 2 ? -1.0f : 1.0f) * minor;
        res[(c * n + r) * W + l] = cof / det;
      }
  }
  copyMasked(s, R<u32>(s, i.d), reinterpret_cast<u32*>(res), n * n);
}

float halfToFloat(u32 h) {
  u32 sign = (h >> 15) & 1, e = (h >> 10) & 31, m = h & 1023;
  float v;
  if (e == 0) v = std::ldexp(float(m), -24);
  else if (e == 31) v = m ? std::numeric_limits<float>::quiet_NaN() : std::numeric_limits<float>::infinity();
  else v = std::ldexp(float(m | 1024), int(e) - 25);
  return sign ? -v : v;
}

u32 floatToHalf(float f) {
  u32 b = std::bit_cast<u32>(f), sign = (b >> 16) & 0x8000;
  float a = std::fabs(f);
  if (a != a) return sign | 0x7e00;
  if (a >= 65520.0f) return sign | 0x7c00;
  if (a < 6.103515625e-05f) return sign | u32(std::nearbyint(a * 16777216.0f));  // denormal
  int e;
  float m = std::frexp(a, &e);  // a = m * 2^e, m in [0.5, 1)
  u32 mant = u32(std::nearbyint((m * 2.0f - 1.0f) * 1024.0f));
  u32 ex = u32(e - 1 + 15);
  if (mant == 1024) { mant = 0; ex++; }
  return sign | (ex << 10) | mant;
}

// aux selects the pack/unpack variant (the GLSL.std.450 instruction number).
void hPack(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  u32 kind = i.aux;
  apply(s, R<u32>(s, i.d), 1, [&](u32 l) {
    auto c = [&](u32 k) { return a[k * W + l]; };
    auto cl = [](float x, float lo, float hi) { return x < lo ? lo : (x > hi ? hi : x); };
    switch (kind) {
      case GLSLstd450PackSnorm4x8: {
        u32 r = 0;
        for (u32 k = 0; k < 4; k++) r |= (u32(i32(std::round(cl(c(k), -1, 1) * 127.0f))) & 0xff) << (8 * k);
        return r;
      }
      case GLSLstd450PackUnorm4x8: {
        u32 r = 0;
        for (u32 k = 0; k < 4; k++) r |= u32(std::round(cl(c(k), 0, 1) * 255.0f)) << (8 * k);
        return r;
      }
      case GLSLstd450PackSnorm2x16:
        return (u32(i32(std::round(cl(c(0), -1, 1) * 32767.0f))) & 0xffff) |
               ((u32(i32(std::round(cl(c(1), -1, 1) * 32767.0f))) & 0xffff) << 16);
      case GLSLstd450PackUnorm2x16:
        return u32(std::round(cl(c(0), 0, 1) * 65535.0f)) | (u32(std::round(cl(c(1), 0, 1) * 65535.0f)) << 16);
      default:  // PackHalf2x16
        return floatToHalf(c(0)) | (floatToHalf(c(1)) << 16);
    }
  });
}

void hUnpack(State& s, const Insn& i) {
  const u32* a = R<u32>(s, i.a);
  u32 kind = i.aux;
  float* t = reinterpret_cast<float*>(s.tmp);
  for (u32 l = 0; l < W; l++) {
    u32 v = a[l];
    for (u32 k = 0; k < i.n; k++) {
      float r;
      switch (kind) {
        case GLSLstd450UnpackSnorm4x8: r = std::fmax(float(int8_t(v >> (8 * k))) / 127.0f, -1.0f); break;
        case GLSLstd450UnpackUnorm4x8: r = float((v >> (8 * k)) & 0xff) / 255.0f; break;
        case GLSLstd450UnpackSnorm2x16: r = std::fmax(float(int16_t(v >> (16 * k))) / 32767.0f, -1.0f); break;
        case GLSLstd450UnpackUnorm2x16: r = float((v >> (16 * k)) & 0xffff) / 65535.0f; break;
        default: r = halfToFloat((v >> (16 * k)) & 0xffff); break;
      }
      t[k * W + l] = r;
    }
  }
  copyMasked(s, R<u32>(s, i.d), s.tmp, i.n);
}

// InterpolateAtOffset: v + dFdx(v) * off.x + dFdy(v) * off.y (fine derivatives in the quad).
void hAtOffset(State& s, const Insn& i) {
  const float* v = R<float>(s, i.a);
  const float* off = R<float>(s, i.b);
  apply(s, R<float>(s, i.d), i.n, [&](u32 k, u32 l) {
    u32 q = k - (l & 3), x = l & 1, y = (l >> 1) & 1;
    float dx = v[q + (y << 1) + 1] - v[q + (y << 1)];
    float dy = v[q + 2 + x] - v[q + x];
    return v[k] + dx * off[l] + dy * off[W + l];
  });
}

}  // namespace

bool lowerGlsl(Lowerer& L, const SpvInst& in) {
  if (in.op != spv::OpExtInst || in.n < 5 || in.w[3] != L.glslSet) return false;
  const uint32_t* w = in.w;
  uint32_t inst = w[4], d = L.r(w[2]), n = L.typeOfId(w[2]).scalars;
  uint32_t nargs = in.n - 5;
  auto arg = [&](uint32_t k) { return k < nargs ? L.r(w[5 + k]) : (L.error("error: " + glslName(inst) + ": missing operand"), 0u); };
  auto argN = [&](uint32_t k) { return k < nargs ? L.typeOfId(w[5 + k]).scalars : 0u; };
  auto u = [&](Handler h) { L.emit(h, d, arg(0), 0, 0, n); };
  auto b = [&](Handler h) { L.emit(h, d, arg(0), arg(1), 0, n); };
  auto t = [&](Handler h) { L.emit(h, d, arg(0), arg(1), arg(2), n); };
  switch (inst) {
    case GLSLstd450Round: u(hUn<float, float, Round>); break;
    case GLSLstd450RoundEven: u(hUn<float, float, RoundEven>); break;
    case GLSLstd450Trunc: u(hUn<float, float, Trunc>); break;
    case GLSLstd450FAbs: u(hUn<float, float, FAbs>); break;
    case GLSLstd450SAbs: u(hUn<i32, i32, SAbs>); break;
    case GLSLstd450FSign: u(hUn<float, float, FSign>); break;
    case GLSLstd450SSign: u(hUn<i32, i32, SSign>); break;
    case GLSLstd450Floor: u(hUn<float, float, Floor>); break;
    case GLSLstd450Ceil: u(hUn<float, float, Ceil>); break;
    case GLSLstd450Fract: u(hUn<float, float, Fract>); break;
    case GLSLstd450Radians: u(hUn<float, float, Radians>); break;
    case GLSLstd450Degrees: u(hUn<float, float, Degrees>); break;
    case GLSLstd450Sin: u(hUn<float, float, Sin>); break;
    case GLSLstd450Cos: u(hUn<float, float, Cos>); break;
    case GLSLstd450Tan: u(hUn<float, float, Tan>); break;
    case GLSLstd450Asin: u(hUn<float, float, Asin>); break;
    case GLSLstd450Acos: u(hUn<float, float, Acos>); break;
    case GLSLstd450Atan: u(hUn<float, float, Atan>); break;
    case GLSLstd450Sinh: u(hUn<float, float, Sinh>); break;
    case GLSLstd450Cosh: u(hUn<float, float, Cosh>); break;
    case GLSLstd450Tanh: u(hUn<float, float, Tanh>); break;
    case GLSLstd450Asinh: u(hUn<float, float, Asinh>); break;
    case GLSLstd450Acosh: u(hUn<float, float, Acosh>); break;
    case GLSLstd450Atanh: u(hUn<float, float, Atanh>); break;
    case GLSLstd450Atan2: b(hBin<float, float, Atan2>); break;
    case GLSLstd450Pow: b(hBin<float, float, Pow>); break;
    case GLSLstd450Exp: u(hUn<float, float, Exp>); break;
    case GLSLstd450Log: u(hUn<float, float, Log>); break;
    case GLSLstd450Exp2: u(hUn<float, float, Exp2>); break;
    case GLSLstd450Log2: u(hUn<float, float, Log2>); break;
    case GLSLstd450Sqrt: u(hUn<float, float, Sqrt>); break;
    case GLSLstd450InverseSqrt: u(hUn<float, float, InvSqrt>); break;
    case GLSLstd450Determinant: L.emit(hDeterminant, d, arg(0), 0, 0, L.typeOfId(w[5]).count); break;
    case GLSLstd450MatrixInverse: L.emit(hInverse, d, arg(0), 0, 0, L.typeOfId(w[5]).count); break;
    case GLSLstd450Modf: case GLSLstd450Frexp: {
      uint32_t whole = L.newReg(n);
      L.emit(inst == GLSLstd450Modf ? hModf : hFrexp, d, arg(0), 0, whole, n);
      if (nargs < 2 || !emitStore(L, w[6], whole)) L.error("error: " + glslName(inst) + ": bad pointer operand");
      break;
    }
    case GLSLstd450ModfStruct: case GLSLstd450FrexpStruct: {
      uint32_t k = argN(0);  // struct {T fract; T whole / int exp}
      L.emit(inst == GLSLstd450ModfStruct ? hModf : hFrexp, d, arg(0), 0, d + k * W, k);
      break;
    }
    case GLSLstd450FMin: b(hBin<float, float, FMin>); break;
    case GLSLstd450FMax: b(hBin<float, float, FMax>); break;
    case GLSLstd450NMin: b(hBin<float, float, NMin>); break;
    case GLSLstd450NMax: b(hBin<float, float, NMax>); break;
    case GLSLstd450UMin: b(hBin<u32, u32, UMin>); break;
    case GLSLstd450UMax: b(hBin<u32, u32, UMax>); break;
    case GLSLstd450SMin: b(hBin<i32, i32, SMin>); break;
    case GLSLstd450SMax: b(hBin<i32, i32, SMax>); break;
    case GLSLstd450FClamp: t(hTern<float, FClamp>); break;
    case GLSLstd450NClamp: t(hTern<float, NClamp>); break;
    case GLSLstd450UClamp: t(hTern<u32, UClamp>); break;
    case GLSLstd450SClamp: t(hTern<i32, SClamp>); break;
    case GLSLstd450FMix: t(hTern<float, FMix>); break;
    case GLSLstd450Step: b(hBin<float, float, Step>); break;
    case GLSLstd450SmoothStep: t(hTern<float, SmoothStep>); break;
    case GLSLstd450Fma: t(hTern<float, Fma>); break;
    case GLSLstd450Ldexp: b(hLdexp); break;
    case GLSLstd450PackSnorm4x8: case GLSLstd450PackUnorm4x8: case GLSLstd450PackSnorm2x16:
    case GLSLstd450PackUnorm2x16: case GLSLstd450PackHalf2x16:
      L.emit(hPack, d, arg(0), 0, 0, 1, inst);
      break;
    case GLSLstd450UnpackSnorm4x8: case GLSLstd450UnpackUnorm4x8: case GLSLstd450UnpackSnorm2x16:
    case GLSLstd450UnpackUnorm2x16: case GLSLstd450UnpackHalf2x16:
      L.emit(hUnpack, d, arg(0), 0, 0, n, inst);
      break;
    case GLSLstd450Length: L.emit(hLength, d, arg(0), 0, 0, argN(0)); break;
    case GLSLstd450Distance: L.emit(hDistance, d, arg(0), arg(1), 0, argN(0)); break;
    case GLSLstd450Cross: b(hCross); break;
    case GLSLstd450Normalize: u(hNormalize); break;
    case GLSLstd450FaceForward: t(hFaceForward); break;
    case GLSLstd450Reflect: b(hReflect); break;
    case GLSLstd450Refract: t(hRefract); break;
    case GLSLstd450FindILsb: u(hUn<u32, u32, FindILsb>); break;
    case GLSLstd450FindUMsb: u(hUn<u32, u32, FindUMsb>); break;
    case GLSLstd450FindSMsb: u(hUn<u32, u32, FindSMsb>); break;
    case GLSLstd450InterpolateAtCentroid: case GLSLstd450InterpolateAtSample:
      // Single-sample rasterization: the centroid and every sample are the pixel centre.
      if (nargs < 1 || !emitLoad(L, w[5], d)) L.error("error: " + glslName(inst) + ": bad pointer operand");
      break;
    case GLSLstd450InterpolateAtOffset: {
      uint32_t v = L.newReg(n);
      if (nargs < 2 || !emitLoad(L, w[5], v)) L.error("error: " + glslName(inst) + ": bad pointer operand");
      else L.emit(hAtOffset, d, v, arg(1), 0, n);
      break;
    }
    default: L.unsupportedOp(glslName(inst)); break;
  }
  return true;
}

}  // namespace vgpu::vm
