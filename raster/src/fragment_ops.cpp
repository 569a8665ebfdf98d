// Per-fragment operations after shading: alpha test, stencil, depth, blending,
// logic op and colour masks, for one fragment at a time in primitive order.
#include "fragment_ops.h"

#include <algorithm>
#include <cmath>

namespace vgpu::raster::detail {

namespace {

uint8_t stencilOp(StencilOp op, uint8_t s, uint8_t ref) {
  switch (op) {
    case StencilOp::Keep: return s;
    case StencilOp::Zero: return 0;
    case StencilOp::Replace: return ref;
    case StencilOp::Incr: return s == 0xff ? s : uint8_t(s + 1);
    case StencilOp::Decr: return s == 0 ? s : uint8_t(s - 1);
    case StencilOp::Invert: return uint8_t(~s);
    case StencilOp::IncrWrap: return uint8_t(s + 1);
    case StencilOp::DecrWrap: return uint8_t(s - 1);
  }
  return s;
}

void applyStencil(uint32_t& ds, const StencilFace& f, StencilOp op) {
  uint8_t s = uint8_t(ds >> 24);
  uint8_t n = stencilOp(op, s, f.ref);
  uint8_t v = uint8_t((s & ~f.writeMask) | (n & f.writeMask));
  ds = (ds & 0x00ffffffu) | (uint32_t(v) << 24);
}

float factor(BlendFactor f, int c, const float s[4], const float d[4], const float k[4]) {
  switch (f) {
    case BlendFactor::Zero: return 0.0f;
    case BlendFactor::One: return 1.0f;
    case BlendFactor::SrcColor: return s[c];
    case BlendFactor::OneMinusSrcColor: return 1.0f - s[c];
    case BlendFactor::SrcAlpha: return s[3];
    case BlendFactor::OneMinusSrcAlpha: return 1.0f - s[3];
    case BlendFactor::DstAlpha: return d[3];
    case BlendFactor::OneMinusDstAlpha: return 1.0f - d[3];
    case BlendFactor::DstColor: return d[c];
    case BlendFactor::OneMinusDstColor: return 1.0f - d[c];
    case BlendFactor::SrcAlphaSaturate: return c < 3 ? std::min(s[3], 1.0f - d[3]) : 1.0f;
    case BlendFactor::ConstantColor: return k[c];
    case BlendFactor::OneMinusConstantColor: return 1.0f - k[c];
    case BlendFactor::ConstantAlpha: return k[3];
    case BlendFactor::OneMinusConstantAlpha: return 1.0f - k[3];
  }
  return 0.0f;
}

float equation(BlendEquation e, float s, float fs, float d, float fd) {
  switch (e) {
    case BlendEquation::Add: return s * fs + d * fd;
    case BlendEquation::Subtract: return s * fs - d * fd;
    case BlendEquation::ReverseSubtract: return d * fd - s * fs;
    case BlendEquation::Min: return std::min(s, d);
    case BlendEquation::Max: return std::max(s, d);
  }
  return s;
}

}  // namespace

uint32_t logicOp(LogicOp op, uint32_t s, uint32_t d) {
  switch (op) {
    case LogicOp::Clear: return 0;
    case LogicOp::And: return s & d;
    case LogicOp::AndReverse: return s & ~d;
    case LogicOp::Copy: return s;
    case LogicOp::AndInverted: return ~s & d;
    case LogicOp::Noop: return d;
    case LogicOp::Xor: return s ^ d;
    case LogicOp::Or: return s | d;
    case LogicOp::Nor: return ~(s | d);
    case LogicOp::Equiv: return ~(s ^ d);
    case LogicOp::Invert: return ~d;
    case LogicOp::OrReverse: return s | ~d;
    case LogicOp::CopyInverted: return ~s;
    case LogicOp::OrInverted: return ~s | d;
    case LogicOp::Nand: return ~(s & d);
    case LogicOp::Set: return ~0u;
  }
  return s;
}

bool alphaTest(const DrawState& st, float alpha, bool unorm8) {
  float ref = std::clamp(st.alphaRef, 0.0f, 1.0f);
  if (unorm8) {
    alpha = float(toUnorm8(alpha));
    ref = float(toUnorm8(ref));
  }
  switch (st.alphaFunc) {
    case CompareFunc::Never: return false;
    case CompareFunc::Less: return alpha < ref;
    case CompareFunc::Equal: return alpha == ref;
    case CompareFunc::LEqual: return alpha <= ref;
    case CompareFunc::Greater: return alpha > ref;
    case CompareFunc::NotEqual: return alpha != ref;
    case CompareFunc::GEqual: return alpha >= ref;
    case CompareFunc::Always: return true;
  }
  return true;
}

bool depthStencilTest(const DrawState& st, uint32_t& ds, uint32_t z, bool front) {
  const StencilFace& f = front ? st.stencilFront : st.stencilBack;
  if (st.stencilTest) {
    uint8_t s = uint8_t(ds >> 24);
    if (!compare(f.func, uint32_t(f.ref & f.valueMask), uint32_t(s & f.valueMask))) {
      applyStencil(ds, f, f.sfail);
      return false;
    }
  }
  if (st.depthTest) {
    if (!compare(st.depthFunc, z, ds & 0xffffffu)) {
      if (st.stencilTest) applyStencil(ds, f, f.dpfail);
      return false;
    }
    if (st.depthWrite) ds = (ds & 0xff000000u) | z;
  }
  if (st.stencilTest) applyStencil(ds, f, f.dppass);
  return true;
}

void blendColor(const DrawState& st, const float s[4], const float d[4], const float k[4], float out[4]) {
  const BlendState& b = st.blend;
  for (int c = 0; c < 4; ++c) {
    bool alpha = c == 3;
    BlendFactor fs = alpha ? b.srcAlpha : b.srcRGB, fd = alpha ? b.dstAlpha : b.dstRGB;
    out[c] = equation(alpha ? b.eqAlpha : b.eqRGB, s[c], factor(fs, c, s, d, k), d[c], factor(fd, c, s, d, k));
  }
}

void writeColor32f(const DrawState& st, int attachment, float* dst, const float src[4]) {
  if (!st.colorWrites) return;
  const auto& mask = st.colorMask[attachment];
  float s[4], o[4];
  for (int c = 0; c < 4; ++c) s[c] = st.clampFloatColor ? clamp01(src[c]) : src[c];
  if (st.blend.enable) {
    float k[4];
    for (int c = 0; c < 4; ++c) k[c] = st.clampFloatColor ? clamp01(st.blendColor[c]) : st.blendColor[c];
    blendColor(st, s, dst, k, o);
  } else {
    for (int c = 0; c < 4; ++c) o[c] = s[c];
  }
  for (int c = 0; c < 4; ++c)
    if (mask[c]) dst[c] = o[c];
}

}  // namespace vgpu::raster::detail
