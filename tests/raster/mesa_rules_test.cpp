// Pixel rules as Mesa's llvmpipe (22.3, compatibility context, FBO) produces them: the
// expected pixels below were read back from llvmpipe for the same vertices.
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "helpers.h"

using namespace rt;

namespace {

using PixelSet = std::set<std::pair<int, int>>;

PixelSet drawn(PrimitiveMode mode, std::initializer_list<std::array<float, 2>> pts, float size, bool sprite = false) {
  const int W = 64, H = 64;
  Framebuffer fb(W, H);
  Pipeline p(1);
  DrawState st = stateFor(fb);
  st.lineWidth = size;
  st.pointSize = size;
  st.pointSprite = sprite;
  Mesh m;
  for (auto& q : pts) m.add(q[0] / 32 - 1, q[1] / 32 - 1);
  Vertices v = m.vertices();
  p.draw(fb, st, mode, v, nullptr, m.count(), solid(1, 1, 1));
  PixelSet s;
  std::vector<int> mask = redMask(fb);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if (mask[y * W + x]) s.insert({x, y});
  return s;
}

}  // namespace

TEST(MesaRules, SteepLineFromPixelCentreDownwards) {
  PixelSet expect = {{12, 2}, {12, 3}, {12, 4}, {11, 5}, {11, 6}, {11, 7}, {11, 8}, {11, 9}, {11, 10}, {10, 11}, {10, 12}};
  EXPECT_EQ(drawn(PrimitiveMode::Lines, {{10.5f, 13.5f}, {12.5f, 1.5f}}, 1), expect);
}

TEST(MesaRules, ShallowLineWithFractionalEnds) {
  PixelSet expect = {{3, 5}, {4, 6}, {5, 6}, {6, 6}, {7, 6}, {8, 6}, {9, 7},
                     {10, 7}, {11, 7}, {12, 7}, {13, 8}, {14, 8}, {15, 8}, {16, 8}};
  EXPECT_EQ(drawn(PrimitiveMode::Lines, {{3.25f, 5.75f}, {17.5f, 9.0f}}, 1), expect);
}

TEST(MesaRules, WideSteepLine) {
  PixelSet got = drawn(PrimitiveMode::Lines, {{20.0f, 30.5f}, {31.5f, 8.5f}}, 3);
  EXPECT_EQ(got.size(), 66u);
  for (auto px : {std::pair{29, 9}, {30, 9}, {31, 9}, {18, 30}, {19, 30}, {20, 30}, {26, 17}}) EXPECT_TRUE(got.count(px));
  EXPECT_FALSE(got.count({30, 8}));
  EXPECT_FALSE(got.count({20, 31}));
}

TEST(MesaRules, NonSpritePointsUseGL21Squares) {
  EXPECT_EQ(drawn(PrimitiveMode::Points, {{44.0f, 30.5f}}, 1), (PixelSet{{44, 30}}));
  EXPECT_EQ(drawn(PrimitiveMode::Points, {{52.5f, 60.5f}}, 2), (PixelSet{{52, 60}, {53, 60}, {52, 61}, {53, 61}}));
  EXPECT_EQ(drawn(PrimitiveMode::Points, {{49.5f, 47.0f}}, 2), (PixelSet{{49, 46}, {50, 46}, {49, 47}, {50, 47}}));
  PixelSet five = drawn(PrimitiveMode::Points, {{15.0f, 29.0f}}, 5);
  EXPECT_EQ(five.size(), 25u);
  EXPECT_TRUE(five.count({13, 27}) && five.count({17, 31}));
  // 1.5 rounds down to one pixel.
  EXPECT_EQ(drawn(PrimitiveMode::Points, {{10.2f, 10.7f}}, 1.5f), (PixelSet{{10, 10}}));
}

TEST(MesaRules, PointSpritesUseTheFillRule) {
  EXPECT_EQ(drawn(PrimitiveMode::Points, {{44.0f, 30.5f}}, 1, true), (PixelSet{{43, 30}}));
  EXPECT_EQ(drawn(PrimitiveMode::Points, {{10.0f, 10.0f}}, 1.5f, true), (PixelSet{{9, 9}, {10, 9}, {9, 10}, {10, 10}}));
  EXPECT_EQ(drawn(PrimitiveMode::Points, {{20.3f, 20.6f}}, 3.3f, true).size(), 9u);
}

TEST(MesaRules, QuadDiagonalDependsOnConventionAndFlatInputs) {
  // Red only at v1 of the square v0 (0,0), v1 (W,0), v2 (W,H), v3 (0,H). At pixel (20, 12),
  // (0.5125, 0.3125) of the square, the split along v0-v2 gives x - y = 0.2, along v1-v3 x.
  const int W = 40, H = 40;
  auto redAt = [&](ProvokingVertex pv, bool flatOther) {
    Framebuffer fb(W, H, ColorFormat::RGBA32F);
    Pipeline p(1);
    DrawState st = stateFor(fb);
    st.provoking = pv;
    Mesh m(2);
    m.add(-1, -1, 0, 1, {0, 0}).add(1, -1, 0, 1, {1, 0}).add(1, 1, 0, 1, {0, 0}).add(-1, 1, 0, 1, {0, 0});
    m.interp = {Interpolation::Smooth, flatOther ? Interpolation::Flat : Interpolation::Smooth};
    Vertices v = m.vertices();
    p.draw(fb, st, PrimitiveMode::Quads, v, nullptr, 4, varyingColor());
    return pixel(fb, 20, 12)[0];
  };
  EXPECT_NEAR(redAt(ProvokingVertex::Last, false), 0.2f, 1e-4);
  EXPECT_NEAR(redAt(ProvokingVertex::First, false), 0.5125f, 1e-4);
  EXPECT_NEAR(redAt(ProvokingVertex::Last, true), 0.5125f, 1e-4);
}
