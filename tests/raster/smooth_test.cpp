// GL_LINE_SMOOTH / GL_POINT_SMOOTH coverage against values worked out by hand from
// the quads Mesa's draw module draws (see raster/src/smooth.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.h"

using namespace rt;

namespace {

// Alpha written into an RGBA32F buffer by a white shader of alpha 1.
float alphaAt(const Framebuffer& fb, int x, int y) { return pixel(fb, x, y)[3]; }

}  // namespace

TEST(Smooth, HorizontalLineCoverageIsDistanceFromTheCentreLine) {
  Framebuffer fb(32, 16, ColorFormat::RGBA32F);
  Pipeline p(1);
  Mesh m;
  // From (4, 8.25) to (20, 8.25): pixel centres of row 8 (y = 8.5) lie 0.25 from the line,
  // row 7's 0.75 and row 9's 1.25; half width 1, so coverage 0.75, 0.25 and 0.
  m.add(ndcX(fb, 4.0f), ndcY(fb, 8.25f)).add(ndcX(fb, 20.0f), ndcY(fb, 8.25f));
  DrawState st = stateFor(fb);
  st.lineSmooth = true;
  p.draw(fb, st, PrimitiveMode::Lines, m.vertices(), nullptr, 2, solid(1, 1, 1));
  EXPECT_NEAR(alphaAt(fb, 12, 8), 0.75f, 1e-5f);
  EXPECT_NEAR(alphaAt(fb, 12, 7), 0.25f, 1e-5f);
  EXPECT_NEAR(alphaAt(fb, 12, 9), 0.0f, 1e-5f);
  // Along the line: half length 8.5 from the middle (12); pixel 3's centre is 8.5 away
  // (coverage 0 along), pixel 4's 7.5 (1); pixel 20's 8.5.
  EXPECT_NEAR(alphaAt(fb, 4, 8), 0.75f, 1e-5f);
  EXPECT_NEAR(alphaAt(fb, 3, 8), 0.0f, 1e-5f);
  EXPECT_NEAR(alphaAt(fb, 20, 8), 0.0f, 1e-5f);
  EXPECT_NEAR(alphaAt(fb, 19, 8), 0.75f, 1e-5f);
}

TEST(Smooth, WideLineHasAHalfWidthOfHalfTheWidthPlusAHalf) {
  Framebuffer fb(32, 16, ColorFormat::RGBA32F);
  Pipeline p(1);
  Mesh m;
  m.add(ndcX(fb, 4.0f), ndcY(fb, 8.0f)).add(ndcX(fb, 20.0f), ndcY(fb, 8.0f));
  DrawState st = stateFor(fb);
  st.lineSmooth = true;
  st.lineWidth = 3.0f;  // half width 2: centres 0.5, 1.5 and 2.5 away get 1, 0.5 and 0
  p.draw(fb, st, PrimitiveMode::Lines, m.vertices(), nullptr, 2, solid(1, 1, 1));
  EXPECT_NEAR(alphaAt(fb, 12, 8), 1.0f, 1e-5f);
  EXPECT_NEAR(alphaAt(fb, 12, 7), 1.0f, 1e-5f);
  EXPECT_NEAR(alphaAt(fb, 12, 9), 0.5f, 1e-5f);
  EXPECT_NEAR(alphaAt(fb, 12, 6), 0.5f, 1e-5f);
  EXPECT_NEAR(alphaAt(fb, 12, 10), 0.0f, 1e-5f);
}

TEST(Smooth, PointDropsTheCornersAndScalesAlphaInside) {
  Framebuffer fb(16, 16, ColorFormat::RGBA32F);
  Pipeline p(1);
  Mesh m;
  m.add(ndcX(fb, 8.0f), ndcY(fb, 8.0f));
  DrawState st = stateFor(fb);
  st.pointSmooth = true;
  st.pointSize = 8.0f;  // radius 4, k = (1 - 1/4)^2 = 0.5625
  float clear[4] = {0, 0, 0, -1};
  fb.clearColor(0, clear);
  p.draw(fb, st, PrimitiveMode::Points, m.vertices(), nullptr, 1, solid(1, 1, 1, 0.5f));
  // Centre pixel (7, 7): (s, t) = (-0.125, -0.125), d = 0.03125 <= k:
  // alpha 0.5 * (1 - d) / (1 - k).
  EXPECT_NEAR(alphaAt(fb, 7, 7), 0.5f * (1.0f - 0.03125f) / (1.0f - 0.5625f), 1e-5f);
  // (4, 7): s = -0.875, d = 0.78125 > k: alpha unchanged.
  EXPECT_NEAR(alphaAt(fb, 4, 7), 0.5f, 1e-5f);
  // (4, 4): d = 1.53 > 1: not drawn.
  EXPECT_EQ(alphaAt(fb, 4, 4), -1.0f);
}
