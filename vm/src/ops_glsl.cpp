// The Glsl family (handlers.def): every GLSL.std.450 instruction GLSL can reach, in float32 with at least the
// precision GLSL 4.x specifies (the C++ library's float functions; pow/exp/log are
// correctly rounded or within 1-2 ulp there, well inside GLSL's bounds; pow with an
// integer exponent is the VM's own, correctly rounded but for results within 2^-44 of a
// halfway point: powLanes).
#include <spirv/unified1/GLSL.std.450.h>

#include <cmath>
#include <limits>

#include "internal.h"

namespace vgpu::vm {

namespace {

using u32 = uint32_t;
using i32 = int32_t;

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
  for (size_t l = 0; l < W; l++) acc[l] = a[l] * a[l];
  for (size_t c = 1; c < i.n; c++)
    for (size_t l = 0; l < W; l++) acc[l] += a[c * W + l] * a[c * W + l];
  apply(s, R<float>(s, i.d), 1, [&](size_t l) { return std::sqrt(acc[l]); });
}

void hDistance(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  const float* b = R<float>(s, i.b);
  float acc[W];
  for (size_t l = 0; l < W; l++) acc[l] = (a[l] - b[l]) * (a[l] - b[l]);
  for (size_t c = 1; c < i.n; c++)
    for (size_t l = 0; l < W; l++) {
      float t = a[c * W + l] - b[c * W + l];
      acc[l] += t * t;
    }
  apply(s, R<float>(s, i.d), 1, [&](size_t l) { return std::sqrt(acc[l]); });
}

void hNormalize(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  float inv[W];
  for (size_t l = 0; l < W; l++) inv[l] = a[l] * a[l];
  for (size_t c = 1; c < i.n; c++)
    for (size_t l = 0; l < W; l++) inv[l] += a[c * W + l] * a[c * W + l];
  for (size_t l = 0; l < W; l++) inv[l] = 1.0f / std::sqrt(inv[l]);
  apply(s, R<float>(s, i.d), i.n, [&](size_t k, size_t l) { return a[k] * inv[l]; });
}

void hCross(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  const float* b = R<float>(s, i.b);
  float* t = reinterpret_cast<float*>(s.tmp);
  for (size_t l = 0; l < W; l++) {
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
  for (size_t l = 0; l < W; l++) d[l] = N[l] * I[l];
  for (size_t c = 1; c < i.n; c++)
    for (size_t l = 0; l < W; l++) d[l] += N[c * W + l] * I[c * W + l];
  apply(s, R<float>(s, i.d), i.n, [&](size_t k, size_t l) { return I[k] - 2.0f * d[l] * N[k]; });
}

void hRefract(State& s, const Insn& i) {
  const float* I = R<float>(s, i.a);
  const float* N = R<float>(s, i.b);
  const float* eta = R<float>(s, i.c);
  float d[W], kk[W], f[W];
  for (size_t l = 0; l < W; l++) d[l] = N[l] * I[l];
  for (size_t c = 1; c < i.n; c++)
    for (size_t l = 0; l < W; l++) d[l] += N[c * W + l] * I[c * W + l];
  for (size_t l = 0; l < W; l++) {
    kk[l] = 1.0f - eta[l] * eta[l] * (1.0f - d[l] * d[l]);
    f[l] = kk[l] < 0.0f ? 0.0f : eta[l] * d[l] + std::sqrt(kk[l]);
  }
  apply(s, R<float>(s, i.d), i.n, [&](size_t k, size_t l) {
    return kk[l] < 0.0f ? 0.0f : eta[l] * I[k] - f[l] * N[k];
  });
}

void hFaceForward(State& s, const Insn& i) {
  const float* N = R<float>(s, i.a);
  const float* I = R<float>(s, i.b);
  const float* Nr = R<float>(s, i.c);
  float d[W];
  for (size_t l = 0; l < W; l++) d[l] = Nr[l] * I[l];
  for (size_t c = 1; c < i.n; c++)
    for (size_t l = 0; l < W; l++) d[l] += Nr[c * W + l] * I[c * W + l];
  apply(s, R<float>(s, i.d), i.n, [&](size_t k, size_t l) { return d[l] < 0.0f ? N[k] : -N[k]; });
}

// pow(x, y) of one component's lanes into out. An exponent that is an integer below 256 in
// magnitude (a shininess, a square) is x^|y| by squaring in double, inverted when y < 0: the
// double result is within 2^-44 of x^y, so its rounding to float is x^y correctly rounded
// but for a result that close to a halfway point (a result below float's normal range is 0,
// as the flushed std::pow gives it, one past its range infinity). Other exponents, and x NaN
// or infinite, take std::pow. The lane loops are branch-free (integer compares,
// unconditional divisions) so that every build vectorizes them, with the same bits: each step
// is one IEEE operation, no contraction, and a lane's result depends on its x and y alone.
typedef double Double4 __attribute__((vector_size(32)));

// The end of pow for one component's lanes: 1/x^|y| where y < 0 (when `negative`), the rounding
// to float, and std::pow for the lanes whose exponent is not such an integer (integral[l] 0; all
// are when integral is null) or whose x is NaN or infinite.
void powFinish(const State& s, const float* __restrict x, const float* __restrict y, const int32_t* __restrict integral,
               bool negative, double* __restrict acc, float* __restrict out) {
  if (negative)
    for (size_t l = 0; l < W; l++) {
      const double inv = 1.0 / acc[l];
      acc[l] = std::bit_cast<i32>(y[l]) < 0 ? inv : acc[l];
    }
  i32 other[W];
  for (size_t l = 0; l < W; l++) {
    out[l] = float(acc[l]);
    const i32 ax = std::bit_cast<i32>(x[l]) & 0x7fffffff;
    other[l] = ~((integral ? integral[l] : -1) & -i32(ax < 0x7f800000)) & (s.full ? -1 : s.lm[l]);
  }
  i32 anyOther = 0;
  for (size_t l = 0; l < W; l++) anyOther |= other[l];
  if (anyOther)
    for (size_t l = 0; l < W; l++)
      if (other[l]) out[l] = std::pow(x[l], y[l]);
}

// x^e by squaring in double, e the same in every lane: e's set bits in ascending order, 16 lanes
// a step. The first is x^(2^b) itself (1.0 times it), and the squarings past the last bit are
// left out.
void powSquare(const float* __restrict x, u32 e, double* __restrict acc) {
  for (size_t l = 0; l < W; l += 16) {
    Double4 b[4], r[4];
    for (int k = 0; k < 4; k++)
      for (int j = 0; j < 4; j++) b[k][j] = double(x[l + 4 * size_t(k) + size_t(j)]);
    for (int k = 0; k < 4; k++) r[k] = Double4{1.0, 1.0, 1.0, 1.0};
    for (u32 u = e; u; u >>= 1) {
      if (u & 1)
        for (int k = 0; k < 4; k++) r[k] *= b[k];
      if (u > 1)
        for (int k = 0; k < 4; k++) b[k] *= b[k];
    }
    std::memcpy(acc + l, r, sizeof r);
  }
}

void powLanes(const State& s, const float* __restrict x, const float* __restrict y, float* __restrict out) {
  alignas(64) uint64_t n[W];  // |y| where it is such an integer
  int32_t integral[W];        // -1 where it is, 0 elsewhere
  u32 any = 0, all = ~0u, negative = 0;
  for (size_t l = 0; l < W; l++) {
    const u32 iy = std::bit_cast<u32>(y[l]), ay = iy & 0x7fffffffu;
    const i32 small = -i32(ay < 0x43800000u);  // |y| < 256, not NaN
    const float c = std::bit_cast<float>((ay & u32(small)) | (0x43800000u & ~u32(small)));
    const i32 k = i32(c);
    const i32 is = -i32(float(k) == c) & small;
    integral[l] = is;
    n[l] = u32(k & is);
    any |= u32(k & is) | ~u32(is) << 8;  // a lane of another exponent sets bits past 255
    all &= u32(k & is) | ~u32(is) << 8;
    negative |= iy & u32(is);
  }
  alignas(64) double acc[W];
  if (any == all && any <= 0xffu) {
    // One exponent in every lane.
    powSquare(x, any, acc);
  } else {
    // Every lane takes the steps of the largest exponent: a step past a lane's bits multiplies
    // by 1.0, which changes nothing, so the lanes get what the uniform steps give them.
    alignas(64) double base[W];
    for (size_t l = 0; l < W; l++) base[l] = double(x[l]);
    for (size_t l = 0; l < W; l++) acc[l] = 1.0;
    const int bits = 32 - std::countl_zero(any & 0xffu);
    for (int b = 0; b < bits; b++)
      for (size_t l = 0; l < W; l++) {
        const uint64_t m = uint64_t(0) - ((n[l] >> b) & 1);
        acc[l] *= std::bit_cast<double>((std::bit_cast<uint64_t>(base[l]) & m) | (std::bit_cast<uint64_t>(1.0) & ~m));
        base[l] *= base[l];
      }
  }
  powFinish(s, x, y, integral, negative >> 31, acc, out);
}

void hPow(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  const float* b = R<float>(s, i.b);
  float* d = R<float>(s, i.d);
  for (size_t c = 0; c < i.n; c++) {
    alignas(64) float t[W];
    powLanes(s, a + c * W, b + c * W, t);
    copyMasked(s, reinterpret_cast<u32*>(d + c * W), reinterpret_cast<const u32*>(t), 1);
  }
}

// pow(a, b) with b a constant of one value in every component and lane, an integer below 256 in
// magnitude: c = |b|, and b's sign is the register's. What hPow computes for it without looking
// at the exponents (powLanes' path for one exponent).
void hPowInt(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  const float* b = R<float>(s, i.b);
  float* d = R<float>(s, i.d);
  const bool negative = std::bit_cast<i32>(b[0]) < 0;
  for (size_t c = 0; c < i.n; c++) {
    alignas(64) double acc[W];
    alignas(64) float t[W];
    powSquare(a + c * W, i.c, acc);
    powFinish(s, a + c * W, b + c * W, nullptr, negative, acc, t);
    copyMasked(s, reinterpret_cast<u32*>(d + c * W), reinterpret_cast<const u32*>(t), 1);
  }
}

// Fract part into d, whole part into register c (then stored or placed in the struct).
void hModf(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  float* whole = R<float>(s, i.c);
  apply(s, whole, i.n, [&](size_t k) { return std::trunc(a[k]); });
  apply(s, R<float>(s, i.d), i.n, [&](size_t k) { return std::isinf(a[k]) ? std::copysign(0.0f, a[k]) : a[k] - std::trunc(a[k]); });
}

void hFrexp(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  i32* e = R<i32>(s, i.c);
  apply(s, e, i.n, [&](size_t k) {
    int x = 0;
    if (std::isfinite(a[k])) std::frexp(a[k], &x);
    return i32(x);
  });
  apply(s, R<float>(s, i.d), i.n, [&](size_t k) {
    int x;
    return std::isfinite(a[k]) ? std::frexp(a[k], &x) : a[k];
  });
}

void hLdexp(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  const i32* e = R<i32>(s, i.b);
  apply(s, R<float>(s, i.d), i.n, [&](size_t k) { return std::ldexp(a[k], e[k] < -300 ? -300 : (e[k] > 300 ? 300 : e[k])); });
}

// Cofactor-based determinant of an n x n column-major matrix for one lane.
float detN(const float* m, u32 l, u32 n, const u32* cols, const u32* rows) {
  auto at = [&](u32 c, u32 r) { return m[(cols[c] * 4 + rows[r]) * W + l]; };
  if (n == 1) return at(0, 0);
  if (n == 2) return at(0, 0) * at(1, 1) - at(1, 0) * at(0, 1);
  float sum = 0.0f;
  for (size_t c = 0; c < n; c++) {
    u32 sub[4], k = 0;
    for (size_t j = 0; j < n; j++)
      if (j != c) sub[k++] = cols[j];
    float minor = detN(m, l, n - 1, sub, rows + 1);
    sum += (c % 2 ? -1.0f : 1.0f) * at(c, 0) * minor;
  }
  return sum;
}

// Expands an n x n matrix into a 4-row scratch layout so detN can index it uniformly.
void toScratch(const float* a, u32 n, float* t) {
  for (size_t c = 0; c < n; c++)
    for (size_t r = 0; r < n; r++)
      for (size_t l = 0; l < W; l++) t[(c * 4 + r) * W + l] = a[(c * n + r) * W + l];
}

void hDeterminant(State& s, const Insn& i) {
  float* t = reinterpret_cast<float*>(s.tmp);
  toScratch(R<float>(s, i.a), i.n, t);
  const u32 idx[4] = {0, 1, 2, 3};
  float out[W];
  for (size_t l = 0; l < W; l++) out[l] = detN(t, l, i.n, idx, idx);
  apply(s, R<float>(s, i.d), 1, [&](size_t l) { return out[l]; });
}

void hInverse(State& s, const Insn& i) {
  float* t = reinterpret_cast<float*>(s.tmp);
  u32 n = i.n;
  toScratch(R<float>(s, i.a), n, t);
  float* res = t + 16 * W;
  const u32 idx[4] = {0, 1, 2, 3};
  for (size_t l = 0; l < W; l++) {
    float det = detN(t, l, n, idx, idx);
    for (size_t c = 0; c < n; c++)
      for (size_t r = 0; r < n; r++) {
        // inverse[c][r] = cofactor(r, c) / det: remove column r and row c.
        u32 cols[4], rows[4], kc = 0, kr = 0;
        for (size_t j = 0; j < n; j++) {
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
  apply(s, R<u32>(s, i.d), 1, [&](size_t l) {
    auto c = [&](size_t k) { return a[k * W + l]; };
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
  for (size_t l = 0; l < W; l++) {
    u32 v = a[l];
    for (size_t k = 0; k < i.n; k++) {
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
  apply(s, R<float>(s, i.d), i.n, [&](size_t k, size_t l) {
    u32 q = k - (l & 3), x = l & 1, y = (l >> 1) & 1;
    float dx = v[q + (y << 1) + 1] - v[q + (y << 1)];
    float dy = v[q + 2 + x] - v[q + x];
    return v[k] + dx * off[l] + dy * off[W + l];
  });
}

}  // namespace

VGPU_RUN(Round, unary<float, float, Round>)
VGPU_RUN(RoundEven, unary<float, float, RoundEven>)
VGPU_RUN(Trunc, unary<float, float, Trunc>)
VGPU_RUN(FAbs, unary<float, float, FAbs>)
VGPU_RUN(SAbs, unary<i32, i32, SAbs>)
VGPU_RUN(FSign, unary<float, float, FSign>)
VGPU_RUN(SSign, unary<i32, i32, SSign>)
VGPU_RUN(Floor, unary<float, float, Floor>)
VGPU_RUN(Ceil, unary<float, float, Ceil>)
VGPU_RUN(Fract, unary<float, float, Fract>)
VGPU_RUN(Radians, unary<float, float, Radians>)
VGPU_RUN(Degrees, unary<float, float, Degrees>)
VGPU_RUN(Sin, unary<float, float, Sin>)
VGPU_RUN(Cos, unary<float, float, Cos>)
VGPU_RUN(Tan, unary<float, float, Tan>)
VGPU_RUN(Asin, unary<float, float, Asin>)
VGPU_RUN(Acos, unary<float, float, Acos>)
VGPU_RUN(Atan, unary<float, float, Atan>)
VGPU_RUN(Sinh, unary<float, float, Sinh>)
VGPU_RUN(Cosh, unary<float, float, Cosh>)
VGPU_RUN(Tanh, unary<float, float, Tanh>)
VGPU_RUN(Asinh, unary<float, float, Asinh>)
VGPU_RUN(Acosh, unary<float, float, Acosh>)
VGPU_RUN(Atanh, unary<float, float, Atanh>)
VGPU_RUN(Atan2, binary<float, float, float, Atan2>)
VGPU_RUN(Pow, hPow)
VGPU_RUN(PowInt, hPowInt)
VGPU_RUN(Exp, unary<float, float, Exp>)
VGPU_RUN(Log, unary<float, float, Log>)
VGPU_RUN(Exp2, unary<float, float, Exp2>)
VGPU_RUN(Log2, unary<float, float, Log2>)
VGPU_RUN(Sqrt, unary<float, float, Sqrt>)
VGPU_RUN(InverseSqrt, unary<float, float, InvSqrt>)
VGPU_RUN(Determinant, hDeterminant)
VGPU_RUN(MatrixInverse, hInverse)
VGPU_RUN(Modf, hModf)
VGPU_RUN(Frexp, hFrexp)
VGPU_RUN(FMin, binary<float, float, float, FMin>)
VGPU_RUN(FMax, binary<float, float, float, FMax>)
VGPU_RUN(NMin, binary<float, float, float, NMin>)
VGPU_RUN(NMax, binary<float, float, float, NMax>)
VGPU_RUN(UMin, binary<u32, u32, u32, UMin>)
VGPU_RUN(UMax, binary<u32, u32, u32, UMax>)
VGPU_RUN(SMin, binary<i32, i32, i32, SMin>)
VGPU_RUN(SMax, binary<i32, i32, i32, SMax>)
VGPU_RUN(FClamp, ternary<float, FClamp>)
VGPU_RUN(NClamp, ternary<float, NClamp>)
VGPU_RUN(UClamp, ternary<u32, UClamp>)
VGPU_RUN(SClamp, ternary<i32, SClamp>)
VGPU_RUN(FMix, ternary<float, FMix>)
VGPU_RUN(Step, binary<float, float, float, Step>)
VGPU_RUN(SmoothStep, ternary<float, SmoothStep>)
VGPU_RUN(Fma, ternary<float, Fma>)
VGPU_RUN(Ldexp, hLdexp)
VGPU_RUN(Pack, hPack)
VGPU_RUN(Unpack, hUnpack)
VGPU_RUN(Length, hLength)
VGPU_RUN(Distance, hDistance)
VGPU_RUN(Cross, hCross)
VGPU_RUN(Normalize, hNormalize)
VGPU_RUN(FaceForward, hFaceForward)
VGPU_RUN(Reflect, hReflect)
VGPU_RUN(Refract, hRefract)
VGPU_RUN(FindILsb, unary<u32, u32, FindILsb>)
VGPU_RUN(FindUMsb, unary<u32, u32, FindUMsb>)
VGPU_RUN(FindSMsb, unary<u32, u32, FindSMsb>)
VGPU_RUN(InterpolateAtOffset, hAtOffset)

#ifndef VGPU_HANDLERS_ONLY  // the lowering is compiled once (handlers.h)

// Whether pow's exponent (operand 2) is a constant whose components are one float, an integer
// below 256 in magnitude; e = its magnitude.
static bool powConstExponent(const Lowerer& L, const SpvInst& in, uint32_t& e) {
  if (in.n < 7) return false;
  const auto it = L.constWords.find(in.w[6]);
  if (it == L.constWords.end() || it->second.empty()) return false;
  const std::vector<uint32_t>& w = it->second;
  for (uint32_t x : w)
    if (x != w[0]) return false;
  const float y = std::fabs(std::bit_cast<float>(w[0]));
  if (!(y < 256.0f) || y != float(uint32_t(y))) return false;
  e = uint32_t(y);
  return true;
}

bool lowerExtInst(Lowerer& L, const SpvInst& in, HandlerId) {
  if (in.n < 5 || in.w[3] != L.glslSet) return false;
  Route r = glslRoute(in.w[4]);
  if (r.family == Family::None) {
    L.unsupportedOp(glslName(in.w[4]));
    return true;
  }
  if (!lowerRouted(L, in, r)) return false;
  // pow with an exponent of one constant small integer: PowInt, which skips the look at the
  // exponents' lanes.
  uint32_t e = 0;
  if (r.handler == HandlerId::Pow && L.errors.empty() && !L.out->empty() && L.out->back().op == HandlerId::Pow &&
      powConstExponent(L, in, e)) {
    Insn& i = L.out->back();
    i.op = HandlerId::PowInt;
    i.fn = L.dispatch[uint32_t(HandlerId::PowInt)];
    i.c = e;
  }
  return true;
}

namespace {

// The value operand k of an extended instruction (an error when it is missing).
uint32_t arg(Lowerer& L, const SpvInst& in, uint32_t k) {
  if (5 + k < in.n) return L.r(in.w[5 + k]);
  L.error(glslName(in.w[4]) + ": missing operand");
  return 0;
}

// The value operand k's id (0 when it is missing: arg's error then).
uint32_t argId(const SpvInst& in, uint32_t k) { return 5 + k < in.n ? in.w[5 + k] : 0; }

// The components a Pack instruction reads and an Unpack one writes.
uint32_t packedComponents(uint32_t inst) {
  return inst == GLSLstd450PackSnorm4x8 || inst == GLSLstd450PackUnorm4x8 || inst == GLSLstd450UnpackSnorm4x8 ||
                 inst == GLSLstd450UnpackUnorm4x8
             ? 4
             : 2;
}

// Whether a value of n components fits the pointee of pointer `ptr` (one that is no pointer is
// the caller's "bad pointer operand").
bool pointeeHas(Lowerer& L, uint32_t ptr, uint32_t n, const std::string& what) {
  return ptr >= L.m.ptrs.size() || L.m.ptrs[ptr].var < 0 || L.fitsPointee(L.m.ptrs[ptr], n, what);
}

}  // namespace

bool lowerMatrixUn(Lowerer& L, const SpvInst& in, HandlerId h) {
  const uint32_t m = argId(in, 0);
  if (!L.isMatrix(m, "the operand")) return true;
  const TypeInfo& t = L.typeOfId(m);
  if (t.scalars != t.count * t.count) {
    L.error("the operand is not a square matrix");
    return true;
  }
  if (!L.hasComponents(in.w[2], h == HandlerId::Determinant ? 1 : t.scalars, "the result")) return true;
  L.emit(h, L.r(in.w[2]), arg(L, in, 0), 0, 0, in.n > 5 ? L.typeOfId(in.w[5]).count : 0);
  return true;
}

bool lowerModfFrexp(Lowerer& L, const SpvInst& in, HandlerId h) {
  uint32_t n = L.typeOfId(in.w[2]).scalars;
  if (!L.hasComponents(argId(in, 0), n, "the operand") || (in.n >= 7 && !pointeeHas(L, in.w[6], n, "the result")))
    return true;
  uint32_t whole = L.newReg(n);
  L.emit(h, L.r(in.w[2]), arg(L, in, 0), 0, whole, n);
  if (in.n < 7 || !emitStore(L, in.w[6], whole)) L.error(glslName(in.w[4]) + ": bad pointer operand");
  return true;
}

bool lowerModfFrexpStruct(Lowerer& L, const SpvInst& in, HandlerId h) {
  uint32_t k = in.n > 5 ? L.typeOfId(in.w[5]).scalars : 0;  // struct {T fract; T whole / int exp}
  if (!L.hasComponents(in.w[2], 2 * k, "the result")) return true;
  uint32_t d = L.r(in.w[2]);
  L.emit(h, d, arg(L, in, 0), 0, d + k * W, k);
  return true;
}

bool lowerPack(Lowerer& L, const SpvInst& in, HandlerId h) {
  if (!L.hasComponents(argId(in, 0), packedComponents(in.w[4]), "the operand") || !L.hasComponents(in.w[2], 1, "the result"))
    return true;
  L.emit(h, L.r(in.w[2]), arg(L, in, 0), 0, 0, 1, in.w[4]);
  return true;
}

bool lowerUnpack(Lowerer& L, const SpvInst& in, HandlerId h) {
  if (!L.hasComponents(argId(in, 0), 1, "the operand") || !L.hasComponents(in.w[2], packedComponents(in.w[4]), "the result"))
    return true;
  L.emit(h, L.r(in.w[2]), arg(L, in, 0), 0, 0, L.typeOfId(in.w[2]).scalars, in.w[4]);
  return true;
}

bool lowerInterpolateAt(Lowerer& L, const SpvInst& in, HandlerId) {
  if (in.n >= 6 && !pointeeHas(L, in.w[5], L.typeOfId(in.w[2]).scalars, "the result")) return true;
  if (in.n < 6 || !emitLoad(L, in.w[5], L.r(in.w[2]))) L.error(glslName(in.w[4]) + ": bad pointer operand");
  return true;
}

bool lowerInterpolateAtOffset(Lowerer& L, const SpvInst& in, HandlerId h) {
  uint32_t n = L.typeOfId(in.w[2]).scalars;
  if ((in.n >= 6 && !pointeeHas(L, in.w[5], n, "the result")) || !L.hasComponents(argId(in, 1), 2, "the offset"))
    return true;
  uint32_t v = L.newReg(n);
  if (in.n < 7 || !emitLoad(L, in.w[5], v)) L.error(glslName(in.w[4]) + ": bad pointer operand");
  else L.emit(h, L.r(in.w[2]), v, arg(L, in, 1), 0, n);
  return true;
}

#endif  // VGPU_HANDLERS_ONLY

}  // namespace vgpu::vm
