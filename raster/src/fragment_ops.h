// Per-fragment operations (scalar, one fragment at a time).
#pragma once

#include <cstdint>

#include "vgpu/raster.h"

namespace vgpu::raster::detail {

inline float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }  // NaN -> 0
// Float to unorm8 as llvmpipe converts colours: the float product v * 255 rounded
// to the nearest integer, ties to even (0.3 -> 76, 0.5 -> 128, 0.7 -> 178). Adding
// 1.5 * 2^23 leaves no fraction bits, so the addition itself does that rounding.
inline uint8_t toUnorm8(float v) {
  const float biased = clamp01(v) * 255.0f + 12582912.0f;
  return uint8_t(int32_t(biased) - 12582912);
}

// a FUNC b.
inline bool compare(CompareFunc f, uint32_t a, uint32_t b) {
  switch (f) {
    case CompareFunc::Never: return false;
    case CompareFunc::Less: return a < b;
    case CompareFunc::Equal: return a == b;
    case CompareFunc::LEqual: return a <= b;
    case CompareFunc::Greater: return a > b;
    case CompareFunc::NotEqual: return a != b;
    case CompareFunc::GEqual: return a >= b;
    case CompareFunc::Always: return true;
  }
  return true;
}

// Depth test alone (no stencil): the common case, kept inline.
inline bool depthOnlyTest(const DrawState& st, uint32_t& ds, uint32_t z) {
  if (!compare(st.depthFunc, z, ds & 0xffffffu)) return false;
  if (st.depthWrite) ds = (ds & 0xff000000u) | z;
  return true;
}
// GL alpha test of the fragment's (clamped) alpha against the clamped reference.
// With unorm8 the test compares in the colour buffer's precision, as llvmpipe does
// for 8-bit buffers: alpha and reference are both converted to 0..255 first.
bool alphaTest(const DrawState& st, float alpha, bool unorm8);
// Stencil then depth test of one fragment at depth-stencil word `ds` with quantised depth `z`;
// applies stencil ops and the depth write. True when the fragment survives.
bool depthStencilTest(const DrawState& st, uint32_t& ds, uint32_t z, bool front);
void blendColor(const DrawState& st, const float s[4], const float d[4], const float k[4], float out[4]);
// GL logic op on packed RGBA8 words.
uint32_t logicOp(LogicOp op, uint32_t s, uint32_t d);
// Blend/mask one fragment colour into an RGBA32F pixel.
void writeColor32f(const DrawState& st, int attachment, float* dst, const float src[4]);

}  // namespace vgpu::raster::detail
