// Facing: culling, front face, two-sided colour, polygon mode, polygon offset.
#include <gtest/gtest.h>

#include <atomic>

#include "helpers.h"

using namespace rt;

namespace {

Mesh ccwTriangle() {
  Mesh m(8);
  m.add(-1, -1, 0, 1, {1, 0, 0, 1, 0, 0, 1, 1}).add(3, -1, 0, 1, {1, 0, 0, 1, 0, 0, 1, 1}).add(-1, 3, 0, 1, {1, 0, 0, 1, 0, 0, 1, 1});
  return m;
}

Mesh cwTriangle() {
  Mesh m(8);
  m.add(-1, -1, 0, 1, {1, 0, 0, 1, 0, 0, 1, 1}).add(-1, 3, 0, 1, {1, 0, 0, 1, 0, 0, 1, 1}).add(3, -1, 0, 1, {1, 0, 0, 1, 0, 0, 1, 1});
  return m;
}

int drawn(const DrawState& stIn, const Mesh& m, uint64_t* facing = nullptr) {
  Framebuffer fb(8, 8);
  Pipeline p(1);
  DrawState st = stIn;
  st.viewport = {0, 0, 8, 8};
  Vertices v = m.vertices();
  std::atomic<uint64_t> face{0};
  DrawStats s = p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, lambdaShader([&](const FragmentBatch& in, FragmentOutput&) {
                         face = in.frontFacing & in.coverage;
                       }));
  if (facing) *facing = face;
  return int(s.fragments);
}

}  // namespace

TEST(Faces, CullingAndFrontFace) {
  DrawState st;
  EXPECT_EQ(drawn(st, ccwTriangle()), 64);
  EXPECT_EQ(drawn(st, cwTriangle()), 64);
  st.cullEnable = true;  // back faces
  EXPECT_EQ(drawn(st, ccwTriangle()), 64);
  EXPECT_EQ(drawn(st, cwTriangle()), 0);
  st.frontFace = FrontFace::CW;
  EXPECT_EQ(drawn(st, ccwTriangle()), 0);
  EXPECT_EQ(drawn(st, cwTriangle()), 64);
  st.cullFace = Face::Front;
  EXPECT_EQ(drawn(st, cwTriangle()), 0);
  EXPECT_EQ(drawn(st, ccwTriangle()), 64);
  st.cullFace = Face::FrontAndBack;
  EXPECT_EQ(drawn(st, cwTriangle()), 0);
  EXPECT_EQ(drawn(st, ccwTriangle()), 0);
}

TEST(Faces, FrontFacingFlag) {
  DrawState st;
  uint64_t f = 0;
  drawn(st, ccwTriangle(), &f);
  EXPECT_NE(f, 0u);
  drawn(st, cwTriangle(), &f);
  EXPECT_EQ(f, 0u);
  st.frontFace = FrontFace::CW;
  drawn(st, cwTriangle(), &f);
  EXPECT_NE(f, 0u);
}

TEST(Faces, FacingOfTriangleWithVertexBehindTheEye) {
  // Clip-space winding decides even when clipping flips nothing visible on screen.
  Mesh m(8);
  m.add(-1, -1, 0, 1).add(1, -1, 0, 1).add(0, 2, -3, -1);  // third vertex behind the eye
  DrawState st;
  uint64_t f = 0;
  int n = drawn(st, m, &f);
  EXPECT_GT(n, 0);
  // The visible part is the strip near the bottom edge, wound as (v0, v1, towards v2): the
  // projection of v2 (w < 0) lands above, so the visible part is counter-clockwise.
  EXPECT_NE(f, 0u);
}

TEST(Faces, TwoSidedColourUsesBackSlotsOnBackFaces) {
  Framebuffer fb(8, 8);
  Pipeline p(1);
  DrawState st = stateFor(fb);
  Mesh front = ccwTriangle(), back = cwTriangle();
  Vertices vf = front.vertices(), vb = back.vertices();
  vf.twoSided = vb.twoSided = {{0, 4, 4}};
  p.draw(fb, st, PrimitiveMode::Triangles, vf, nullptr, 3, varyingColor());
  EXPECT_EQ(pixel8(fb, 3, 3), (std::array<uint8_t, 4>{255, 0, 0, 255}));
  p.draw(fb, st, PrimitiveMode::Triangles, vb, nullptr, 3, varyingColor());
  EXPECT_EQ(pixel8(fb, 3, 3), (std::array<uint8_t, 4>{0, 0, 255, 255}));
}

TEST(Faces, PolygonModeLineDrawsQuadOutlineWithoutDiagonal) {
  const int W = 16, H = 16;
  Framebuffer fb(W, H);
  Pipeline p(1);
  DrawState st = stateFor(fb);
  st.polygonModeFront = st.polygonModeBack = PolygonMode::Line;
  Mesh m;
  auto at = [&](float x, float y) { m.add(x / W * 2 - 1, y / H * 2 - 1); };
  at(2.5f, 2.5f), at(12.5f, 2.5f), at(12.5f, 12.5f), at(2.5f, 12.5f);
  Vertices v = m.vertices();
  DrawStats s = p.draw(fb, st, PrimitiveMode::Quads, v, nullptr, 4, solid(1, 1, 1));
  EXPECT_EQ(s.fragments, 39u);  // the outline's top-left corner is not drawn, as on Mesa (see Modes tests)
  EXPECT_EQ(pixel8(fb, 7, 7)[0], 0);  // no diagonal
  EXPECT_EQ(pixel8(fb, 2, 7)[0], 255);
  st.polygonModeFront = PolygonMode::Point;
  s = p.draw(fb, st, PrimitiveMode::Quads, v, nullptr, 4, solid(1, 1, 1));
  EXPECT_EQ(s.fragments, 4u);
  // Back faces keep their own mode.
  st.polygonModeFront = PolygonMode::Fill;
  st.polygonModeBack = PolygonMode::Point;
  s = p.draw(fb, st, PrimitiveMode::Quads, v, nullptr, 4, solid(1, 1, 1));
  EXPECT_EQ(s.fragments, 100u);
}

TEST(Faces, PolygonOffsetUnitsAndFactor) {
  Framebuffer fb(8, 8);
  Pipeline p(1);
  DrawState st = stateFor(fb);
  Mesh flat;
  flat.add(-1, -1, 0).add(3, -1, 0).add(-1, 3, 0);
  Vertices v = flat.vertices();
  st.depthTest = true;
  st.depthFunc = CompareFunc::Always;
  st.offsetFill = true;
  st.offsetUnits = 4;
  p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, solid(1, 1, 1));
  uint32_t z = fb.depthStencil()[3 * 8 + 3] & 0xffffff;
  EXPECT_EQ(z, 8388615u);  // 0.5 plus 4 units of 2^-23, the value llvmpipe stores
  // Factor: window z = x / 8, a slope of 1/8 per pixel.
  Mesh slope;
  slope.add(-1, -1, -1).add(3, -1, 3).add(-1, 3, -1);
  Vertices sv = slope.vertices();
  st.offsetUnits = 0;
  st.offsetFactor = 2;
  p.draw(fb, st, PrimitiveMode::Triangles, sv, nullptr, 3, solid(1, 1, 1));
  float d = 0;
  fb.readDepth(3, 3, 1, 1, &d);
  // Window z at x = 3.5: (ndc -1 + 3.5/4 + 1)/2 = 0.4375, plus 2 * 0.125.
  EXPECT_NEAR(d, 0.4375f + 0.25f, 1e-6);
}
