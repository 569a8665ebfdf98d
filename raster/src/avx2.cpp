// The eight-lane paths of avx2.h. Each loop runs eight lanes a step and its last four lanes
// (runs come in quads) as the four-lane path does.
#include "avx2.h"

#include <algorithm>
#include <cstring>

#include "simd.h"
#include "worker.h"

// (Not "fma": products and sums stay separate roundings. Clang ignores GCC's target pragma:
// it takes the attribute on every function of the file instead.)
#if defined(__x86_64__) || defined(__i386__)
#if defined(__clang__)
#pragma clang attribute push (__attribute__((target("avx2"))), apply_to = function)
#define VGPU_RASTER_CLANG_TARGET 1
#else
#pragma GCC target("avx2")
#endif
#define VGPU_RASTER_AVX2 1
#endif
// Eight-lane values pass between this file's functions only, all compiled for AVX2.
#pragma GCC diagnostic ignored "-Wpsabi"


namespace vgpu::raster::detail::avx2 {

namespace {

typedef float f8 __attribute__((vector_size(32)));
typedef int32_t i8 __attribute__((vector_size(32)));
typedef uint32_t u8 __attribute__((vector_size(32)));

inline f8 load8(const float* p) {
  f8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store8(float* p, f8 v) { std::memcpy(p, &v, sizeof v); }
inline void store8(uint32_t* p, u8 v) { std::memcpy(p, &v, sizeof v); }
inline f8 splat8(float x) { return f8{x, x, x, x, x, x, x, x}; }
// simd::clamp01: max then min, each returning its second operand where the first is NaN.
inline f8 clamp01x8(f8 v) {
#if defined(VGPU_RASTER_AVX2)
  return __builtin_ia32_minps256(__builtin_ia32_maxps256(v, splat8(0.0f)), splat8(1.0f));
#else
  const f8 m = v > splat8(0.0f) ? v : splat8(0.0f);
  return m < splat8(1.0f) ? m : splat8(1.0f);
#endif
}

// One plane a + b dx + c dy, in four or eight lanes.
template <class V>
struct Plane {
  V a, b, c;
  V at(V dx, V dy) const { return a + b * dx + c * dy; }
};
template <class V>
Plane<V> plane(const float p[3]) {
  Plane<V> r;
  for (int i = 0; i < int(sizeof(V) / sizeof(float)); ++i) r.a[i] = p[0], r.b[i] = p[1], r.c[i] = p[2];
  return r;
}

// interpolateRun's lane loop for vectors of V (f8 or simd::f4), lanes [a, b) in steps of V.
template <class V>
void planes(const DrawContext& ctx, WorkerState& w, const Prim& p, int a, int b, bool persp, bool screen) {
  constexpr int n = int(sizeof(V) / sizeof(float));
  auto load = [](const float* q) {
    V v;
    std::memcpy(&v, q, sizeof v);
    return v;
  };
  auto store = [](float* q, V v) { std::memcpy(q, &v, sizeof v); };
  auto all = [](float x) {
    V v;
    for (int i = 0; i < n; ++i) v[i] = x;
    return v;
  };
  const V x0 = all(p.x0), y0 = all(p.y0), zMin = all(float(ctx.zMin)), zMax = all(float(ctx.zMax));
  const Plane<V> z = plane<V>(p.zf), iw = plane<V>(p.iw), p1 = plane<V>(p.p1), p2 = plane<V>(p.p2);
  const Plane<V> s1 = plane<V>(p.s1), s2 = plane<V>(p.s2);
  for (int l = a; l < b; l += n) {
    const V dx = load(w.x + l) - x0, dy = load(w.y + l) - y0;
    const V zv = z.at(dx, dy);
    // simd::maxOf(zMin, simd::minOf(zv, zMax)).
    const V lo = zMax < zv ? zMax : zv;
    store(w.z + l, zMin < lo ? lo : zMin);
    const V wv = iw.at(dx, dy);
    store(w.w + l, wv);
    if (persp) {
      const V r = all(1.0f) / wv;
      store(w.pb1 + l, p1.at(dx, dy) * r);
      store(w.pb2 + l, p2.at(dx, dy) * r);
    }
    if (screen) {
      store(w.sb1 + l, s1.at(dx, dy));
      store(w.sb2 + l, s2.at(dx, dy));
    }
  }
}

// out[l] = e0 + u[l] * e1 + v[l] * e2 for lanes [a, b).
void combine(float* out, const float* u, const float* v, const float e[3], int a, int b) {
  const f8 e0 = splat8(e[0]), e1 = splat8(e[1]), e2 = splat8(e[2]);
  int l = a;
  for (; l + 8 <= b; l += 8) store8(out + l, e0 + load8(u + l) * e1 + load8(v + l) * e2);
  if (l < b) {
    using namespace simd;
    const f4 f0 = splat(e[0]), f1 = splat(e[1]), f2 = splat(e[2]);
    store(out + l, f0 + load(u + l) * f1 + load(v + l) * f2);
  }
}

}  // namespace

void interpolateRun(const DrawContext& ctx, WorkerState& w, const Prim& p, int a, int b) {
  const bool persp = !ctx.smoothVaryings.empty(), screen = !ctx.noPerspVaryings.empty();
  const int mid = a + (b - a) / 8 * 8;
  planes<f8>(ctx, w, p, a, mid, persp, screen);
  planes<simd::f4>(ctx, w, p, mid, b, persp, screen);
  const float* attrs = p.attrs;
  for (uint16_t v : ctx.smoothVaryings) combine(w.varyings + v * kMaxLanes, w.pb1, w.pb2, attrs + 3 * v, a, b);
  for (uint16_t v : ctx.noPerspVaryings) combine(w.varyings + v * kMaxLanes, w.sb1, w.sb2, attrs + 3 * v, a, b);
  for (uint16_t v : ctx.flatVaryings) {
    float* out = w.varyings + v * kMaxLanes;
    std::fill(out + a, out + b, attrs[3 * v]);
  }
}

void packVector(const float* c, uint32_t* out, int n) {
  auto unorm8 = [](f8 v) {
    const f8 biased = clamp01x8(v) * splat8(255.0f) + splat8(12582912.0f);
    return u8(__builtin_convertvector(biased, i8) - 12582912);
  };
  int l = 0;
  for (; l + 8 <= n; l += 8) {
    const u8 r = unorm8(load8(c + l)), g = unorm8(load8(c + kMaxLanes + l));
    const u8 b = unorm8(load8(c + 2 * kMaxLanes + l)), a = unorm8(load8(c + 3 * kMaxLanes + l));
    store8(out + l, r | (g << 8) | (b << 16) | (a << 24));
  }
  if (l < n) {
    using namespace simd;
    auto unorm4 = [](f4 v) {
      const f4 biased = simd::clamp01(v) * splat(255.0f) + splat(12582912.0f);
      return u4(__builtin_convertvector(biased, i4) - 12582912);
    };
    const u4 r = unorm4(load(c + l)), g = unorm4(load(c + kMaxLanes + l));
    const u4 b = unorm4(load(c + 2 * kMaxLanes + l)), a = unorm4(load(c + 3 * kMaxLanes + l));
    store(out + l, r | (g << 8) | (b << 16) | (a << 24));
  }
}

}  // namespace vgpu::raster::detail::avx2

#if defined(VGPU_RASTER_CLANG_TARGET)
#pragma clang attribute pop
#endif
