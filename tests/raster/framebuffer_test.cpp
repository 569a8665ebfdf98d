#include <gtest/gtest.h>

#include <stdexcept>

#include "helpers.h"

using namespace rt;

TEST(Framebuffer, RejectsBadSizes) {
  EXPECT_THROW(Framebuffer(0, 4), std::invalid_argument);
  EXPECT_THROW(Framebuffer(4, 20000), std::invalid_argument);
  EXPECT_THROW(Framebuffer(4, 4, ColorFormat::RGBA8, 9), std::invalid_argument);
}

TEST(Framebuffer, ClearColorRoundsToNearestUnorm) {
  Framebuffer fb(4, 4);
  float c[4] = {0.5f, 1.0f / 255.0f * 0.49f, 2.0f, -1.0f};
  fb.clearColor(0, c);
  auto p = pixel8(fb, 2, 3);
  EXPECT_EQ(p[0], 128);  // 127.5 rounds up
  EXPECT_EQ(p[1], 0);
  EXPECT_EQ(p[2], 255);
  EXPECT_EQ(p[3], 0);
}

TEST(Framebuffer, ClearWithMaskAndScissorRowsBottomUp) {
  Framebuffer fb(8, 8);
  float black[4] = {0, 0, 0, 0};
  fb.clearColor(0, black);
  float white[4] = {1, 1, 1, 1};
  bool mask[4] = {true, false, true, false};
  Rect r{1, 0, 2, 3};  // x 1..2, y 0..2 (bottom rows)
  fb.clearColor(0, white, mask, &r);
  std::vector<uint8_t> all(8 * 8 * 4);
  fb.readColor(0, 0, 0, 8, 8, all.data());
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      bool in = x >= 1 && x <= 2 && y <= 2;
      const uint8_t* p = &all[(y * 8 + x) * 4];
      EXPECT_EQ(p[0], in ? 255 : 0) << x << "," << y;
      EXPECT_EQ(p[1], 0);
      EXPECT_EQ(p[2], in ? 255 : 0);
      EXPECT_EQ(p[3], 0);
    }
}

TEST(Framebuffer, FloatFormatKeepsValues) {
  Framebuffer fb(2, 2, ColorFormat::RGBA32F, 2);
  float c[4] = {-0.25f, 3.5f, 0.1f, 1.0f};
  fb.clearColor(1, c);
  auto p = pixel(fb, 1, 1, 1);
  EXPECT_FLOAT_EQ(p[0], -0.25f);
  EXPECT_FLOAT_EQ(p[1], 3.5f);
  EXPECT_FLOAT_EQ(p[2], 0.1f);
  auto q = pixel(fb, 1, 1, 0);
  EXPECT_FLOAT_EQ(q[1], 0.0f);
}

TEST(Framebuffer, DepthIsQuantisedTo24Bits) {
  Framebuffer fb(2, 2);
  EXPECT_EQ(Framebuffer::quantizeDepth(0.0), 0u);
  EXPECT_EQ(Framebuffer::quantizeDepth(1.0), 0xffffffu);
  EXPECT_EQ(Framebuffer::quantizeDepth(0.5), 8388608u);
  EXPECT_EQ(Framebuffer::quantizeDepth(2.0), 0xffffffu);
  fb.clearDepth(0.25);
  float d = 0;
  fb.readDepth(1, 1, 1, 1, &d);
  EXPECT_NEAR(d, 0.25f, 1.0f / 16777215.0f);
  EXPECT_EQ(fb.depthStencil()[3] & 0xffffff, Framebuffer::quantizeDepth(0.25));
}

TEST(Framebuffer, StencilClearHonoursWriteMaskAndKeepsDepth) {
  Framebuffer fb(2, 2);
  fb.clearDepth(0.75);
  fb.clearStencil(0xff);
  fb.clearStencil(0x00, 0x0f);
  uint8_t s = 0;
  fb.readStencil(0, 0, 1, 1, &s);
  EXPECT_EQ(s, 0xf0);
  EXPECT_EQ(fb.depthStencil()[0] & 0xffffff, Framebuffer::quantizeDepth(0.75));
}

TEST(Framebuffer, ReadOutsideIsClipped) {
  Framebuffer fb(2, 2);
  float white[4] = {1, 1, 1, 1};
  fb.clearColor(0, white);
  std::vector<uint8_t> px(3 * 3 * 4, 7);
  fb.readColor(0, 1, 1, 3, 3, px.data());
  EXPECT_EQ(px[0], 255);       // (1,1) inside
  EXPECT_EQ(px[4], 7);         // (2,1) outside, untouched
}
