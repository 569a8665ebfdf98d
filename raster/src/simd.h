// Four float or int32 lanes as GCC vector types: the raster's vector paths use them
// for the same per-lane operations, in the same order, as its scalar reference code
// (SSE2 on the x86-64 baseline, the same roundings as the scalar instructions).
#pragma once

#include <cstdint>
#include <cstring>

namespace vgpu::raster::detail::simd {

typedef float f4 __attribute__((vector_size(16)));
typedef int32_t i4 __attribute__((vector_size(16)));
typedef uint32_t u4 __attribute__((vector_size(16)));
typedef double d2 __attribute__((vector_size(16)));

inline f4 load(const float* p) {
  f4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(float* p, f4 v) { std::memcpy(p, &v, sizeof v); }
inline void store(uint32_t* p, u4 v) { std::memcpy(p, &v, sizeof v); }
inline d2 splat2(double x) { return d2{x, x}; }
inline f4 splat(float x) { return f4{x, x, x, x}; }
// std::min(a, b) and std::max(a, b) per lane, NaNs included.
// Bit l set where lane l of v is negative.
inline unsigned signMask(i4 v) {
#if defined(__SSE2__)
  return unsigned(__builtin_ia32_movmskps(f4(v)));
#else
  return unsigned(v[0] < 0) | unsigned(v[1] < 0) << 1 | unsigned(v[2] < 0) << 2 | unsigned(v[3] < 0) << 3;
#endif
}
// std::clamp(v, 0, 1) as toUnorm8's clamp01 has it (v > 0 ? min(v, 1) : 0, NaN -> 0): max then
// min, each returning its second operand where the first is NaN, as maxps and minps do.
inline f4 clamp01(f4 v) {
#if defined(__SSE2__)
  return __builtin_ia32_minps(__builtin_ia32_maxps(v, splat(0.0f)), splat(1.0f));
#else
  const f4 m = v > splat(0.0f) ? v : splat(0.0f);
  return m < splat(1.0f) ? m : splat(1.0f);
#endif
}
inline f4 minOf(f4 a, f4 b) { return b < a ? b : a; }
inline f4 maxOf(f4 a, f4 b) { return a < b ? b : a; }

}  // namespace vgpu::raster::detail::simd
