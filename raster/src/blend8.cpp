// Blending into RGBA8 in 8-bit fixed point, the way llvmpipe blends unorm8 buffers:
// source, destination, constant and factors as bytes, products rounded exactly
// (a * b / 255), sums and differences saturated. This matches Mesa to the bit, where
// blending in float and rounding once differs from it by one or two steps.
#include <algorithm>
#include <cmath>

#include "blend8.h"
#include "fragment_ops.h"

namespace vgpu::raster::detail {

namespace {

inline int32_t unorm8(float v) { return toUnorm8(v); }

// a * b / 255, rounded to nearest, for a, b in [0, 255]. Every step fits 16 bits, so the
// lane loops use 16-bit vector multiplies.
inline uint16_t mul8(uint16_t a, uint16_t b) {
  uint16_t t = uint16_t(a * b + 128);
  return uint16_t((t + (t >> 8)) >> 8);
}

// Factor `f` for channel `c` of every lane; S, D are SoA bytes (rows of kMaxLanes), K bytes.
void factor8(BlendFactor f, int c, const uint16_t* S, const uint16_t* D, const uint16_t K[4], uint16_t* out, int n) {
  const uint16_t* sc = S + c * kMaxLanes;
  const uint16_t* sa = S + 3 * kMaxLanes;
  const uint16_t* dc = D + c * kMaxLanes;
  const uint16_t* da = D + 3 * kMaxLanes;
  switch (f) {
    case BlendFactor::Zero: std::fill(out, out + n, uint16_t(0)); return;
    case BlendFactor::One: std::fill(out, out + n, uint16_t(255)); return;
    case BlendFactor::SrcColor: std::copy(sc, sc + n, out); return;
    case BlendFactor::OneMinusSrcColor: for (int l = 0; l < n; ++l) out[l] = 255 - sc[l]; return;
    case BlendFactor::SrcAlpha: std::copy(sa, sa + n, out); return;
    case BlendFactor::OneMinusSrcAlpha: for (int l = 0; l < n; ++l) out[l] = uint16_t(255 - sa[l]); return;
    case BlendFactor::DstAlpha: std::copy(da, da + n, out); return;
    case BlendFactor::OneMinusDstAlpha: for (int l = 0; l < n; ++l) out[l] = uint16_t(255 - da[l]); return;
    case BlendFactor::DstColor: std::copy(dc, dc + n, out); return;
    case BlendFactor::OneMinusDstColor: for (int l = 0; l < n; ++l) out[l] = uint16_t(255 - dc[l]); return;
    case BlendFactor::SrcAlphaSaturate:
      if (c == 3) {
        std::fill(out, out + n, uint16_t(255));
      } else {
        for (int l = 0; l < n; ++l) out[l] = std::min(sa[l], uint16_t(255 - da[l]));
      }
      return;
    case BlendFactor::ConstantColor: std::fill(out, out + n, K[c]); return;
    case BlendFactor::OneMinusConstantColor: std::fill(out, out + n, uint16_t(255 - K[c])); return;
    case BlendFactor::ConstantAlpha: std::fill(out, out + n, K[3]); return;
    case BlendFactor::OneMinusConstantAlpha: std::fill(out, out + n, uint16_t(255 - K[3])); return;
  }
  std::fill(out, out + n, uint16_t(0));
}

}  // namespace

void blendUnorm8(const DrawState& st, const float* src, const uint32_t* dst, uint32_t* out, int n) {
  alignas(64) uint16_t S[4 * kMaxLanes], D[4 * kMaxLanes], R[4 * kMaxLanes], fs[kMaxLanes], fd[kMaxLanes];
  uint16_t K[4];
  for (int c = 0; c < 4; ++c) {
    K[c] = uint16_t(std::lrint(std::max(0.0f, std::min(st.blendColor[c], 1.0f)) * 255.0f));
    for (int l = 0; l < n; ++l) {
      S[c * kMaxLanes + l] = uint16_t(unorm8(src[c * kMaxLanes + l]));
      D[c * kMaxLanes + l] = uint16_t((dst[l] >> (8 * c)) & 0xffu);
    }
  }
  const BlendState& b = st.blend;
  for (int c = 0; c < 4; ++c) {
    const bool alpha = c == 3;
    const BlendEquation eq = alpha ? b.eqAlpha : b.eqRGB;
    const uint16_t* s = S + c * kMaxLanes;
    const uint16_t* d = D + c * kMaxLanes;
    uint16_t* r = R + c * kMaxLanes;
    if (eq == BlendEquation::Min) {
      for (int l = 0; l < n; ++l) r[l] = std::min(s[l], d[l]);
      continue;
    }
    if (eq == BlendEquation::Max) {
      for (int l = 0; l < n; ++l) r[l] = std::max(s[l], d[l]);
      continue;
    }
    factor8(alpha ? b.srcAlpha : b.srcRGB, c, S, D, K, fs, n);
    factor8(alpha ? b.dstAlpha : b.dstRGB, c, S, D, K, fd, n);
    if (eq == BlendEquation::Add) {
      for (int l = 0; l < n; ++l) r[l] = uint16_t(std::min(255, mul8(s[l], fs[l]) + mul8(d[l], fd[l])));
    } else if (eq == BlendEquation::Subtract) {
      for (int l = 0; l < n; ++l) r[l] = uint16_t(std::max(0, mul8(s[l], fs[l]) - mul8(d[l], fd[l])));
    } else {
      for (int l = 0; l < n; ++l) r[l] = uint16_t(std::max(0, mul8(d[l], fd[l]) - mul8(s[l], fs[l])));
    }
  }
  for (int l = 0; l < n; ++l)
    out[l] = uint32_t(R[l]) | (uint32_t(R[kMaxLanes + l]) << 8) | (uint32_t(R[2 * kMaxLanes + l]) << 16) |
             (uint32_t(R[3 * kMaxLanes + l]) << 24);
}

}  // namespace vgpu::raster::detail
