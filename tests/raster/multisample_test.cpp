// Multisampled framebuffers: coverage, depth and stencil per sample at the standard 4x positions
// (0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875) of a pixel, the shader once per
// pixel, alpha-to-coverage, glSampleCoverage, GL_MULTISAMPLE off, and the resolve of read-backs.
// Every expectation is worked out by hand from those positions: an edge at x = 1.5 crosses pixel 1
// between the samples at x 1.375 (sample 0) and 1.625 (sample 3).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "helpers.h"

namespace {

using namespace rt;

// The rectangle [x0, x1] x [y0, y1] (window pixels) as two triangles, at depth z (NDC) or with
// depth z0 at x0 and z1 at x1.
Mesh rect(const Framebuffer& fb, float x0, float y0, float x1, float y1, float z0 = 0.0f, float z1 = 0.0f) {
  Mesh m;
  m.add(ndcX(fb, x0), ndcY(fb, y0), z0).add(ndcX(fb, x1), ndcY(fb, y0), z1).add(ndcX(fb, x1), ndcY(fb, y1), z1);
  m.add(ndcX(fb, x0), ndcY(fb, y0), z0).add(ndcX(fb, x1), ndcY(fb, y1), z1).add(ndcX(fb, x0), ndcY(fb, y1), z0);
  return m;
}

void draw(Pipeline& p, Framebuffer& fb, const DrawState& st, const Mesh& m, const DrawShader& s) {
  Vertices v = m.vertices();
  p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, m.count(), s);
}

// Sample k of pixel (x, y), red channel in 0..255.
int sampleRed(const Framebuffer& fb, int x, int y, int k) {
  uint8_t c[4];
  fb.readColor(0, x, y, 1, 1, c, k);
  return c[0];
}

// Bit k set: sample k of pixel (x, y) has red 204 (0.8).
unsigned redSamples(const Framebuffer& fb, int x, int y) {
  unsigned bits = 0;
  for (int k = 0; k < kMaxSamples; ++k)
    if (sampleRed(fb, x, y, k) == 204) bits |= 1u << k;
  return bits;
}

TEST(Multisample, FramebufferTakesOneOrFourSamples) {
  EXPECT_THROW(Framebuffer(4, 4, ColorFormat::RGBA8, 1, 2), std::invalid_argument);
  EXPECT_THROW(Framebuffer(4, 4, ColorFormat::RGBA8, 1, 8), std::invalid_argument);
  Framebuffer fb(4, 4, ColorFormat::RGBA8, 1, 4);
  EXPECT_EQ(fb.samples(), 4);
  const float c[4] = {0.2f, 0.4f, 0.6f, 1.0f};
  fb.clearColor(0, c);
  fb.clearDepth(0.25);
  fb.clearStencil(9);
  for (int k = 0; k < 4; ++k) {
    uint8_t p[4];
    fb.readColor(0, 3, 3, 1, 1, p, k);
    EXPECT_EQ(p[0], 51) << "sample " << k;  // 0.2 * 255
    float d = 0;
    fb.readDepth(3, 3, 1, 1, &d, k);
    EXPECT_NEAR(d, 0.25, 1e-7);
    uint8_t s = 0;
    fb.readStencil(3, 3, 1, 1, &s, k);
    EXPECT_EQ(s, 9);
  }
}

TEST(Multisample, VerticalEdgeCoversTheSamplesLeftOfIt) {
  Pipeline p(1);
  Framebuffer fb(4, 4, ColorFormat::RGBA8, 1, 4);
  // Left of x = 1.5: in pixel 1 the samples at x 1.375 (0) and 1.125 (2).
  draw(p, fb, stateFor(fb), rect(fb, 0, 0, 1.5f, 4), solid(0.8f, 0, 0));
  EXPECT_EQ(redSamples(fb, 0, 2), 0xfu);
  EXPECT_EQ(redSamples(fb, 1, 2), 0x5u);
  EXPECT_EQ(redSamples(fb, 2, 2), 0x0u);
  // The resolve: the mean of 204, 0, 204, 0 is 102.
  EXPECT_EQ(pixel8(fb, 1, 2)[0], 102);
  EXPECT_EQ(pixel8(fb, 0, 2)[0], 204);
  EXPECT_NEAR(pixel(fb, 1, 2)[0], 0.4f, 1e-6);
}

TEST(Multisample, HorizontalEdgeCoversTheSamplesBelowIt) {
  Pipeline p(1);
  Framebuffer fb(4, 4, ColorFormat::RGBA8, 1, 4);
  // Below y = 2.5: in row 2 the samples at y 2.125 (0) and 2.375 (1).
  draw(p, fb, stateFor(fb), rect(fb, 0, 0, 4, 2.5f), solid(0.8f, 0, 0));
  EXPECT_EQ(redSamples(fb, 3, 2), 0x3u);
  EXPECT_EQ(redSamples(fb, 3, 1), 0xfu);
  EXPECT_EQ(redSamples(fb, 3, 3), 0x0u);
}

TEST(Multisample, CoverageReachesPixelsWhoseCentreIsOutside) {
  Pipeline p(1);
  Framebuffer fb(4, 4, ColorFormat::RGBA8, 1, 4);
  // [0, 1.3]: pixel 1's centre (1.5) is outside, its samples at 1.125 (2) are inside.
  draw(p, fb, stateFor(fb), rect(fb, 0, 0, 1.3f, 4), solid(0.8f, 0, 0));
  EXPECT_EQ(redSamples(fb, 1, 0), 0x4u);
  // With GL_MULTISAMPLE off the centre decides: nothing in pixel 1.
  Framebuffer off(4, 4, ColorFormat::RGBA8, 1, 4);
  DrawState st = stateFor(off);
  st.multisample = false;
  draw(p, off, st, rect(off, 0, 0, 1.3f, 4), solid(0.8f, 0, 0));
  EXPECT_EQ(redSamples(off, 1, 0), 0x0u);
  EXPECT_EQ(redSamples(off, 0, 0), 0xfu);
  // And a centre inside covers all four samples, even those outside the rectangle.
  draw(p, off, st, rect(off, 0, 0, 2.6f, 4), solid(0.8f, 0, 0));
  EXPECT_EQ(redSamples(off, 2, 0), 0xfu);
}

TEST(Multisample, TheShaderRunsOncePerPixel) {
  Pipeline p(1);
  Framebuffer fb(4, 4, ColorFormat::RGBA8, 1, 4);
  // One triangle whose right edge is x = 1.5 over the whole framebuffer.
  Mesh m;
  m.add(ndcX(fb, 1.5f), ndcY(fb, -10)).add(ndcX(fb, 1.5f), ndcY(fb, 20)).add(ndcX(fb, -20), ndcY(fb, 5));
  Vertices v = m.vertices();
  const DrawStats stats = p.draw(fb, stateFor(fb), PrimitiveMode::Triangles, v, nullptr, m.count(), solid(0.8f, 0, 0));
  EXPECT_EQ(stats.fragments, 8u) << "columns 0 and 1, four rows: one invocation per covered pixel";
  EXPECT_EQ(redSamples(fb, 1, 3), 0x5u);
}

TEST(Multisample, DepthIsTestedPerSample) {
  Pipeline p(1);
  Framebuffer fb(4, 4, ColorFormat::RGBA8, 1, 4);
  fb.clearDepth(1.0);
  DrawState st = stateFor(fb);
  st.depthTest = true;
  // A red square at window depth 0.5, then a green one whose depth rises from 0 at x = 0 to 1 at
  // x = 3 (NDC -1 to 1): it is in front where x < 1.5, so in pixel 1 at samples 0 and 2 only.
  draw(p, fb, st, rect(fb, 0, 0, 4, 4), solid(0.8f, 0, 0));
  draw(p, fb, st, rect(fb, 0, 0, 3, 4, -1.0f, 1.0f), solid(0, 0.8f, 0));
  EXPECT_EQ(redSamples(fb, 1, 1), 0xau) << "samples 1 and 3 stay red";
  EXPECT_EQ(redSamples(fb, 0, 1), 0x0u);
  EXPECT_EQ(redSamples(fb, 2, 1), 0xfu);
  float d[4];
  for (int k = 0; k < 4; ++k) fb.readDepth(1, 1, 1, 1, &d[k], k);
  // Sample 0 at x = 1.375: depth 1.375 / 3; sample 1 kept 0.5.
  EXPECT_NEAR(d[0], 1.375 / 3.0, 1e-6);
  EXPECT_NEAR(d[2], 1.125 / 3.0, 1e-6);
  EXPECT_NEAR(d[1], 0.5, 1e-6);
}

TEST(Multisample, StencilIsKeptPerSample) {
  Pipeline p(1);
  Framebuffer fb(4, 4, ColorFormat::RGBA8, 1, 4);
  DrawState st = stateFor(fb);
  st.stencilTest = true;
  st.stencilFront.ref = st.stencilBack.ref = 1;
  st.stencilFront.dppass = st.stencilBack.dppass = StencilOp::Replace;
  draw(p, fb, st, rect(fb, 0, 0, 1.5f, 4), solid(0, 0, 0));
  uint8_t s[4];
  for (int k = 0; k < 4; ++k) fb.readStencil(1, 0, 1, 1, &s[k], k);
  EXPECT_EQ(s[0], 1);
  EXPECT_EQ(s[1], 0);
  EXPECT_EQ(s[2], 1);
  EXPECT_EQ(s[3], 0);
  // Where the stencil is 1: a full square writes samples 0 and 2 of pixel 1.
  st.stencilFront.func = st.stencilBack.func = CompareFunc::Equal;
  st.stencilFront.dppass = st.stencilBack.dppass = StencilOp::Keep;
  draw(p, fb, st, rect(fb, 0, 0, 4, 4), solid(0.8f, 0, 0));
  EXPECT_EQ(redSamples(fb, 1, 0), 0x5u);
  EXPECT_EQ(redSamples(fb, 3, 0), 0x0u);
}

TEST(Multisample, AlphaToCoverageKeepsCeilAlphaTimesFourSamples) {
  Pipeline p(1);
  const float alphas[] = {0.1f, 0.3f, 0.6f, 0.9f, 0.0f};
  const unsigned expected[] = {0x1u, 0x3u, 0x7u, 0xfu, 0x0u};
  for (int i = 0; i < 5; ++i) {
    Framebuffer fb(4, 4, ColorFormat::RGBA8, 1, 4);
    DrawState st = stateFor(fb);
    st.alphaToCoverage = true;
    draw(p, fb, st, rect(fb, 0, 0, 4, 4), solid(0.8f, 0, 0, alphas[i]));
    EXPECT_EQ(redSamples(fb, 2, 2), expected[i]) << "alpha " << alphas[i];
  }
  // Alpha-to-one: the written alpha is 1.
  Framebuffer fb(4, 4, ColorFormat::RGBA8, 1, 4);
  DrawState st = stateFor(fb);
  st.alphaToCoverage = st.alphaToOne = true;
  draw(p, fb, st, rect(fb, 0, 0, 4, 4), solid(0.8f, 0, 0, 0.3f));
  uint8_t c[4];
  fb.readColor(0, 2, 2, 1, 1, c, 0);
  EXPECT_EQ(c[3], 255);
}

TEST(Multisample, SampleCoverageKeepsTheFirstSamples) {
  Pipeline p(1);
  struct Case {
    float value;
    bool invert;
    unsigned bits;
  } cases[] = {{0.5f, false, 0x3u}, {0.5f, true, 0xcu}, {0.25f, false, 0x1u}, {1.0f, false, 0xfu}, {0.0f, false, 0x0u},
               {0.7f, false, 0x3u}};
  for (const Case& k : cases) {
    Framebuffer fb(4, 4, ColorFormat::RGBA8, 1, 4);
    DrawState st = stateFor(fb);
    st.sampleCoverage = true;
    st.sampleCoverageValue = k.value;
    st.sampleCoverageInvert = k.invert;
    draw(p, fb, st, rect(fb, 0, 0, 4, 4), solid(0.8f, 0, 0));
    EXPECT_EQ(redSamples(fb, 1, 1), k.bits) << k.value << (k.invert ? " inverted" : "");
  }
}

TEST(Multisample, BlendingReadsEachSample) {
  Pipeline p(1);
  Framebuffer fb(4, 4, ColorFormat::RGBA8, 1, 4);
  draw(p, fb, stateFor(fb), rect(fb, 0, 0, 1.5f, 4), solid(0.8f, 0, 0));  // samples 0, 2 of pixel 1: 204
  DrawState st = stateFor(fb);
  st.blend.enable = true;
  st.blend.srcRGB = st.blend.dstRGB = BlendFactor::One;
  draw(p, fb, st, rect(fb, 0, 0, 4, 4), solid(0.2f, 0, 0));  // + 51
  EXPECT_EQ(sampleRed(fb, 1, 0, 0), 255);
  EXPECT_EQ(sampleRed(fb, 1, 0, 1), 51);
  EXPECT_EQ(sampleRed(fb, 1, 0, 2), 255);
  EXPECT_EQ(sampleRed(fb, 1, 0, 3), 51);
  EXPECT_EQ(pixel8(fb, 1, 0)[0], 153);  // (255 + 51 + 255 + 51) / 4
}

TEST(Multisample, VectorAndReferencePathsWriteTheSameSamples) {
  // A fan of thin triangles with blending: every sample of both framebuffers word for word.
  Framebuffer fb[2] = {Framebuffer(40, 40, ColorFormat::RGBA8, 1, 4), Framebuffer(40, 40, ColorFormat::RGBA8, 1, 4)};
  Mesh m(4);
  for (int i = 0; i < 24; ++i) {
    const float a0 = 0.2618f * float(i), a1 = a0 + 0.13f;
    m.add(0.02f, 0.01f, 0, 1, {1, 0, 0, 0.6f});
    m.add(0.95f * std::cos(a0), 0.95f * std::sin(a0), 0, 1, {0, 1, 0, 0.6f});
    m.add(0.95f * std::cos(a1), 0.95f * std::sin(a1), 0, 1, {0, 0, 1, 0.6f});
  }
  for (int k = 0; k < 2; ++k) {
    Pipeline p(1);
    p.setReference(k == 1);
    DrawState st = stateFor(fb[k]);
    st.blend.enable = true;
    st.blend.srcRGB = st.blend.srcAlpha = BlendFactor::SrcAlpha;
    st.blend.dstRGB = st.blend.dstAlpha = BlendFactor::OneMinusSrcAlpha;
    draw(p, fb[k], stateFor(fb[k]), rect(fb[k], 0, 0, 40, 40), solid(0.2f, 0.3f, 0.4f));
    draw(p, fb[k], st, m, varyingColor());
  }
  const size_t words = fb[0].planeSize() * 4;
  int differing = 0, partial = 0;
  for (size_t i = 0; i < words; ++i) differing += fb[0].color8(0)[i] != fb[1].color8(0)[i];
  for (size_t i = 0; i < fb[0].planeSize(); ++i)
    partial += fb[0].color8(0)[i] != fb[0].color8(0)[i + fb[0].planeSize()];
  EXPECT_EQ(differing, 0);
  EXPECT_GT(partial, 20) << "samples 0 and 1 differ along the edges";
}

TEST(Multisample, ALineIsARectangleOfItsWidth) {
  // From (0.5, 2) to (3.5, 2), width 1: the samples with 0.5 <= x <= 3.5 and 1.5 <= y <= 2.5.
  Pipeline p(1);
  Framebuffer fb(4, 4, ColorFormat::RGBA8, 1, 4);
  Mesh m;
  m.add(ndcX(fb, 0.5f), ndcY(fb, 2.0f)).add(ndcX(fb, 3.5f), ndcY(fb, 2.0f));
  Vertices v = m.vertices();
  p.draw(fb, stateFor(fb), PrimitiveMode::Lines, v, nullptr, m.count(), solid(0.8f, 0, 0));
  EXPECT_EQ(redSamples(fb, 1, 2), 0x3u) << "y 2.125 and 2.375";
  EXPECT_EQ(redSamples(fb, 1, 1), 0xcu) << "y 1.625 and 1.875";
  EXPECT_EQ(redSamples(fb, 0, 2), 0x2u) << "x 0.875 of those two";
  EXPECT_EQ(redSamples(fb, 3, 1), 0x4u) << "x 3.125 of those two";
  EXPECT_EQ(redSamples(fb, 1, 3), 0x0u);
  // A point of size 2 at (2, 2): the square [1, 3] x [1, 3], not whole pixels.
  Framebuffer pf(4, 4, ColorFormat::RGBA8, 1, 4);
  Mesh pt;
  pt.add(ndcX(pf, 2.0f), ndcY(pf, 2.0f));
  DrawState st = stateFor(pf);
  st.pointSize = 2.0f;
  Vertices pv = pt.vertices();
  p.draw(pf, st, PrimitiveMode::Points, pv, nullptr, 1, solid(0.8f, 0, 0));
  EXPECT_EQ(redSamples(pf, 1, 1), 0xfu);
  EXPECT_EQ(redSamples(pf, 2, 2), 0xfu);
  EXPECT_EQ(redSamples(pf, 0, 1), 0x0u);
  EXPECT_EQ(redSamples(pf, 3, 3), 0x0u);
}

TEST(Multisample, SingleSampledDrawsAreUnchanged) {
  // The same rectangle on one sample covers whole pixels by their centres.
  Pipeline p(1);
  Framebuffer fb(4, 4);
  draw(p, fb, stateFor(fb), rect(fb, 0, 0, 1.5f, 4), solid(0.8f, 0, 0));
  EXPECT_EQ(pixel8(fb, 0, 0)[0], 204);
  EXPECT_EQ(pixel8(fb, 1, 0)[0], 0) << "a centre on a right edge is outside";
}

}  // namespace
