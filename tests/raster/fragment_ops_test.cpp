// Per-fragment operations: blending, alpha test, stencil, logic op, outputs, discard, depth writes.
#include <gtest/gtest.h>

#include <atomic>

#include "helpers.h"

using namespace rt;

namespace {

Mesh fullWindow() {
  Mesh m;
  m.add(-1, -1).add(3, -1).add(-1, 3);
  return m;
}

// Clears to `dst`, draws `src` with `st`, returns the pixel (float framebuffer unless rgba8).
std::array<float, 4> blendOnce(DrawState st, std::array<float, 4> dst, std::array<float, 4> src, bool rgba8 = false) {
  Framebuffer fb(4, 4, rgba8 ? ColorFormat::RGBA8 : ColorFormat::RGBA32F);
  fb.clearColor(0, dst.data());
  Pipeline p(1);
  st.viewport = {0, 0, 4, 4};
  Mesh m = fullWindow();
  Vertices v = m.vertices();
  p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, solid(src[0], src[1], src[2], src[3]));
  return pixel(fb, 1, 1);
}

void expectColor(std::array<float, 4> got, std::array<float, 4> want, float tol = 1e-6f) {
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], want[c], tol) << "channel " << c;
}

DrawState blending(BlendFactor s, BlendFactor d, BlendEquation e = BlendEquation::Add) {
  DrawState st;
  st.blend.enable = true;
  st.blend.srcRGB = st.blend.srcAlpha = s;
  st.blend.dstRGB = st.blend.dstAlpha = d;
  st.blend.eqRGB = st.blend.eqAlpha = e;
  st.blendColor = {0.1f, 0.2f, 0.3f, 0.4f};
  return st;
}

const std::array<float, 4> kDst = {0.2f, 0.4f, 0.6f, 0.8f};
const std::array<float, 4> kSrc = {0.5f, 0.25f, 1.0f, 0.5f};

}  // namespace

TEST(Blend, FactorsAgainstHandComputedValues) {
  using F = BlendFactor;
  // src * fs + dst * fd with src (0.5, 0.25, 1, 0.5), dst (0.2, 0.4, 0.6, 0.8), constant (0.1, 0.2, 0.3, 0.4).
  expectColor(blendOnce(blending(F::One, F::One), kDst, kSrc), {0.7f, 0.65f, 1.6f, 1.3f});
  expectColor(blendOnce(blending(F::SrcAlpha, F::OneMinusSrcAlpha), kDst, kSrc), {0.35f, 0.325f, 0.8f, 0.65f});
  expectColor(blendOnce(blending(F::DstColor, F::Zero), kDst, kSrc), {0.1f, 0.1f, 0.6f, 0.4f});
  expectColor(blendOnce(blending(F::Zero, F::SrcColor), kDst, kSrc), {0.1f, 0.1f, 0.6f, 0.4f});
  expectColor(blendOnce(blending(F::OneMinusDstColor, F::OneMinusSrcColor), kDst, kSrc),
              {0.5f * 0.8f + 0.2f * 0.5f, 0.25f * 0.6f + 0.4f * 0.75f, 1.0f * 0.4f + 0.0f, 0.5f * 0.2f + 0.8f * 0.5f});
  expectColor(blendOnce(blending(F::DstAlpha, F::OneMinusDstAlpha), kDst, kSrc),
              {0.5f * 0.8f + 0.2f * 0.2f, 0.25f * 0.8f + 0.4f * 0.2f, 0.8f + 0.6f * 0.2f, 0.5f * 0.8f + 0.8f * 0.2f});
  expectColor(blendOnce(blending(F::ConstantColor, F::OneMinusConstantColor), kDst, kSrc),
              {0.05f + 0.18f, 0.05f + 0.32f, 0.3f + 0.42f, 0.2f + 0.48f});
  expectColor(blendOnce(blending(F::ConstantAlpha, F::OneMinusConstantAlpha), kDst, kSrc),
              {0.2f + 0.12f, 0.1f + 0.24f, 0.4f + 0.36f, 0.2f + 0.48f});
  // Saturate: min(As, 1 - Ad) = min(0.5, 0.2) = 0.2 for RGB, 1 for alpha.
  expectColor(blendOnce(blending(F::SrcAlphaSaturate, F::Zero), kDst, kSrc), {0.1f, 0.05f, 0.2f, 0.5f});
}

TEST(Blend, Equations) {
  using F = BlendFactor;
  using E = BlendEquation;
  expectColor(blendOnce(blending(F::One, F::One, E::Subtract), kDst, kSrc), {0.3f, -0.15f, 0.4f, -0.3f});
  expectColor(blendOnce(blending(F::One, F::One, E::ReverseSubtract), kDst, kSrc), {-0.3f, 0.15f, -0.4f, 0.3f});
  // Min and max ignore the factors.
  expectColor(blendOnce(blending(F::Zero, F::Zero, E::Min), kDst, kSrc), {0.2f, 0.25f, 0.6f, 0.5f});
  expectColor(blendOnce(blending(F::Zero, F::Zero, E::Max), kDst, kSrc), {0.5f, 0.4f, 1.0f, 0.8f});
}

TEST(Blend, SeparateRgbAndAlpha) {
  DrawState st = blending(BlendFactor::One, BlendFactor::One);
  st.blend.srcAlpha = BlendFactor::Zero;
  st.blend.dstAlpha = BlendFactor::One;
  st.blend.eqAlpha = BlendEquation::Max;
  expectColor(blendOnce(st, kDst, kSrc), {0.7f, 0.65f, 1.6f, 0.8f});
}

TEST(Blend, Rgba8ClampsAndRounds) {
  DrawState st = blending(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
  // 0.5 * 0.5 + 1.0 * 0.5 = 0.75 -> 191.25 -> 191; source 2.0 clamps to 1 first: 0.5 + 0.5 * 0 -> 128.
  auto c = blendOnce(st, {1.0f, 0.0f, 0.0f, 1.0f}, {0.5f, 2.0f, -1.0f, 0.5f}, true);
  EXPECT_EQ(int(c[0] * 255 + 0.5f), 191);
  EXPECT_EQ(int(c[1] * 255 + 0.5f), 128);
  EXPECT_EQ(int(c[2] * 255 + 0.5f), 0);
  EXPECT_EQ(int(c[3] * 255 + 0.5f), 191);  // 0.25 + 0.5
  // Without blending: unorm rounding of k/255 +- a little stays k.
  DrawState plain;
  for (int k : {0, 1, 127, 128, 254, 255}) {
    auto d = blendOnce(plain, {0, 0, 0, 0}, {k / 255.0f + 0.0019f, k / 255.0f - 0.0019f, 0.5f, 1.0f}, true);
    EXPECT_EQ(int(d[0] * 255 + 0.5f), k);
    EXPECT_EQ(int(d[1] * 255 + 0.5f), k);
    EXPECT_EQ(int(d[2] * 255 + 0.5f), 128);
  }
}

TEST(Blend, FloatColourClampOnlyWhenAsked) {
  DrawState st;
  expectColor(blendOnce(st, kDst, {2.0f, -1.0f, 0.5f, 1.0f}), {2.0f, -1.0f, 0.5f, 1.0f});
  st.clampFloatColor = true;
  expectColor(blendOnce(st, kDst, {2.0f, -1.0f, 0.5f, 1.0f}), {1.0f, 0.0f, 0.5f, 1.0f});
}

TEST(Blend, LogicOpOnRgba8) {
  DrawState st;
  st.logicOpEnable = true;
  st.logicOp = LogicOp::Xor;
  auto c = blendOnce(st, {1.0f, 0.0f, 1.0f, 0.0f}, {1.0f, 1.0f, 0.0f, 0.0f}, true);
  expectColor(c, {0.0f, 1.0f, 1.0f, 0.0f});
  st.logicOp = LogicOp::CopyInverted;
  c = blendOnce(st, {0, 0, 0, 0}, {1.0f, 0.0f, 1.0f, 0.0f}, true);
  expectColor(c, {0.0f, 1.0f, 0.0f, 1.0f});
}

TEST(AlphaTest, FunctionsAndReference) {
  struct Case {
    CompareFunc f;
    float alpha;
    bool pass;
  } cases[] = {
      {CompareFunc::Less, 0.25f, true},    {CompareFunc::Less, 0.5f, false},  {CompareFunc::Greater, 0.75f, true},
      {CompareFunc::GEqual, 0.5f, true},   {CompareFunc::Equal, 0.5f, true},  {CompareFunc::NotEqual, 0.5f, false},
      {CompareFunc::Never, 0.5f, false},   {CompareFunc::LEqual, 0.51f, false},
  };
  for (const Case& c : cases) {
    DrawState st;
    st.alphaTest = true;
    st.alphaFunc = c.f;
    st.alphaRef = 0.5f;
    auto px = blendOnce(st, {0, 0, 0, 0}, {1, 1, 1, c.alpha});
    EXPECT_EQ(px[0], c.pass ? 1.0f : 0.0f) << int(c.f) << " " << c.alpha;
  }
}

TEST(Stencil, OpsFuncsAndMasks) {
  Framebuffer fb(4, 4);
  Pipeline p(1);
  DrawState st = stateFor(fb);
  Mesh m = fullWindow();
  Vertices v = m.vertices();
  auto stencil = [&] {
    uint8_t s = 0;
    fb.readStencil(1, 1, 1, 1, &s);
    return int(s);
  };
  fb.clearStencil(5);
  st.stencilTest = true;
  st.stencilFront.func = CompareFunc::Always;
  st.stencilFront.dppass = StencilOp::Incr;
  p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, solid(1, 1, 1));
  EXPECT_EQ(stencil(), 6);
  st.stencilFront.dppass = StencilOp::Invert;
  st.stencilFront.writeMask = 0x0f;
  p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, solid(1, 1, 1));
  EXPECT_EQ(stencil(), 0x09);  // 0x06 with the low nibble inverted
  st.stencilFront.writeMask = 0xff;
  fb.clearStencil(0);
  st.stencilFront.dppass = StencilOp::DecrWrap;
  p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, solid(1, 1, 1));
  EXPECT_EQ(stencil(), 255);
  st.stencilFront.dppass = StencilOp::Incr;
  p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, solid(1, 1, 1));
  EXPECT_EQ(stencil(), 255);  // saturates
  st.stencilFront.dppass = StencilOp::IncrWrap;
  p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, solid(1, 1, 1));
  EXPECT_EQ(stencil(), 0);
  // Test with masks: ref 0x13 & 0x0f == 3 == stored 0x23 & 0x0f passes EQUAL; a failing test runs sfail.
  fb.clearStencil(0x23);
  float black[4] = {0, 0, 0, 0};
  fb.clearColor(0, black);
  st.stencilFront = {CompareFunc::Equal, 0x13, 0x0f, 0xff, StencilOp::Zero, StencilOp::Keep, StencilOp::Replace};
  p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, solid(1, 1, 1));
  EXPECT_EQ(stencil(), 0x13);
  EXPECT_EQ(pixel8(fb, 1, 1)[0], 255);
  fb.clearColor(0, black);
  st.stencilFront.ref = 0x14;
  p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, solid(1, 1, 1));
  EXPECT_EQ(stencil(), 0);  // sfail = zero
  EXPECT_EQ(pixel8(fb, 1, 1)[0], 0);
}

TEST(Stencil, DepthFailAndBackFace) {
  Framebuffer fb(4, 4);
  Pipeline p(1);
  DrawState st = stateFor(fb);
  fb.clearDepth(0.0);
  fb.clearStencil(1);
  st.stencilTest = true;
  st.depthTest = true;
  st.stencilFront.dpfail = StencilOp::Replace;
  st.stencilFront.ref = 7;
  st.stencilBack.dpfail = StencilOp::Replace;
  st.stencilBack.ref = 9;
  Mesh front = fullWindow(), back;
  back.add(-1, -1).add(-1, 3).add(3, -1);
  Vertices vf = front.vertices(), vb = back.vertices();
  p.draw(fb, st, PrimitiveMode::Triangles, vf, nullptr, 3, solid(1, 1, 1));
  uint8_t s = 0;
  fb.readStencil(2, 2, 1, 1, &s);
  EXPECT_EQ(s, 7);
  p.draw(fb, st, PrimitiveMode::Triangles, vb, nullptr, 3, solid(1, 1, 1));
  fb.readStencil(2, 2, 1, 1, &s);
  EXPECT_EQ(s, 9);
}

TEST(Outputs, MultipleRenderTargetsAndBroadcast) {
  Framebuffer fb(4, 4, ColorFormat::RGBA8, 3);
  Pipeline p(1);
  DrawState st = stateFor(fb);
  st.colorMask[1] = {false, true, true, true};
  Mesh m = fullWindow();
  Vertices v = m.vertices();
  DrawShader sh = lambdaShader(
      [](const FragmentBatch& in, FragmentOutput& out) {
        for (int o = 0; o < 3; ++o)
          for (int c = 0; c < 4; ++c)
            for (int l = 0; l < in.lanes; ++l) out.color[(o * 4 + c) * kMaxLanes + l] = c == o ? 1.0f : 0.0f;
      },
      3);
  p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, sh);
  EXPECT_EQ(pixel(fb, 1, 1, 0), (std::array<float, 4>{1, 0, 0, 0}));
  EXPECT_EQ(pixel(fb, 1, 1, 1), (std::array<float, 4>{0, 1, 0, 0}));
  EXPECT_EQ(pixel(fb, 1, 1, 2), (std::array<float, 4>{0, 0, 1, 0}));
  sh.outputs = 1;
  sh.broadcastOutput0 = true;
  p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, sh);
  EXPECT_EQ(pixel(fb, 1, 1, 0), (std::array<float, 4>{1, 0, 0, 0}));
  EXPECT_EQ(pixel(fb, 1, 1, 1), (std::array<float, 4>{0, 0, 0, 0}));  // red masked off
  EXPECT_EQ(pixel(fb, 1, 1, 2), (std::array<float, 4>{1, 0, 0, 0}));
}

TEST(Outputs, DiscardAndFragDepth) {
  Framebuffer fb(8, 8);
  Pipeline p(1);
  DrawState st = stateFor(fb);
  st.depthTest = true;
  st.depthFunc = CompareFunc::Always;
  Mesh m = fullWindow();
  Vertices v = m.vertices();
  DrawShader sh = lambdaShader([](const FragmentBatch& in, FragmentOutput& out) {
    for (int l = 0; l < in.lanes; ++l) {
      for (int c = 0; c < 4; ++c) out.color[c * kMaxLanes + l] = 1.0f;
      out.depth[l] = in.x[l] / 8.0f;
      if (in.x[l] < 4.0f) out.discarded |= uint64_t(1) << l;
    }
  });
  sh.writesDepth = true;
  sh.mayDiscard = true;
  p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, sh);
  EXPECT_EQ(pixel8(fb, 2, 2)[0], 0);
  EXPECT_EQ(pixel8(fb, 6, 2)[0], 255);
  float d[2];
  fb.readDepth(2, 2, 1, 1, &d[0]);
  fb.readDepth(6, 2, 1, 1, &d[1]);
  EXPECT_NEAR(d[0], 1.0f, 1e-6);  // untouched
  EXPECT_NEAR(d[1], 6.5f / 8.0f, 1e-6);
}

TEST(Outputs, EarlyDepthSkipsShadingOfHiddenQuads) {
  Framebuffer fb(64, 64);
  Pipeline p(1);
  DrawState st = stateFor(fb);
  st.depthTest = true;
  Mesh nearM;
  nearM.add(-1, -1, -0.5f).add(3, -1, -0.5f).add(-1, 3, -0.5f);
  Vertices nv = nearM.vertices();
  p.draw(fb, st, PrimitiveMode::Triangles, nv, nullptr, 3, solid(1, 0, 0));
  Mesh farM;
  farM.add(-1, -1, 0.5f).add(3, -1, 0.5f).add(-1, 3, 0.5f);
  Vertices fv = farM.vertices();
  DrawShader sh = solid(0, 1, 0);
  DrawStats s = p.draw(fb, st, PrimitiveMode::Triangles, fv, nullptr, 3, sh);
  EXPECT_EQ(s.fragments, 0u);
  sh.mayDiscard = true;  // late tests: everything is shaded, nothing written
  s = p.draw(fb, st, PrimitiveMode::Triangles, fv, nullptr, 3, sh);
  EXPECT_EQ(s.fragments, 64u * 64u);
  EXPECT_EQ(pixel8(fb, 10, 10), (std::array<uint8_t, 4>{255, 0, 0, 255}));
}
