// Every GL 2.1 primitive mode: coverage, decomposition and the provoking vertex.
#include <cmath>
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <vector>

#include "helpers.h"

using namespace rt;

namespace {

struct Hits {
  int width, height;
  std::vector<int> n;
  Hits(int w, int h) : width(w), height(h), n(size_t(w) * h) {}
  int at(int x, int y) const { return n[size_t(y) * width + x]; }
  int total() const {
    int t = 0;
    for (int v : n) t += v;
    return t;
  }
};

// Draws on one thread and counts covered lanes per pixel.
Hits drawCount(int W, int H, PrimitiveMode mode, const Mesh& m, DrawState* override = nullptr,
               const std::vector<uint32_t>* indices = nullptr) {
  Framebuffer fb(W, H);
  Pipeline p(1);
  Hits hits(W, H);
  DrawState st = override ? *override : stateFor(fb);
  Vertices v = m.vertices();
  DrawShader sh = lambdaShader([&](const FragmentBatch& in, FragmentOutput& out) {
    for (int l = 0; l < in.lanes; ++l) {
      for (int c = 0; c < 4; ++c) out.color[c * kMaxLanes + l] = 1;
      if ((in.coverage >> l) & 1) hits.n[size_t(in.y[l]) * W + size_t(in.x[l])]++;
    }
  });
  if (indices)
    p.draw(fb, st, mode, v, indices->data(), int(indices->size()), sh);
  else
    p.draw(fb, st, mode, v, nullptr, m.count(), sh);
  return hits;
}

// Window position (pixels) of a vertex, w = 1.
struct Px {
  float x, y;
};
Mesh windowMesh(int W, int H, std::initializer_list<Px> pts, int varyings = 0,
                std::initializer_list<std::vector<float>> vals = {}) {
  Mesh m(varyings);
  auto it = vals.begin();
  for (Px p : pts) {
    std::vector<float> v;
    if (it != vals.end()) v = *it++;
    m.add(p.x / W * 2 - 1, p.y / H * 2 - 1, 0, 1, v);
  }
  return m;
}

void expectRectOnce(const Hits& h, int x0, int y0, int x1, int y1) {
  for (int y = 0; y < h.height; ++y)
    for (int x = 0; x < h.width; ++x) {
      bool in = x >= x0 && x < x1 && y >= y0 && y < y1;
      ASSERT_EQ(h.at(x, y), in ? 1 : 0) << x << "," << y;
    }
}

// Renders flat-shaded with varyings 0..2 as colour, returns the red channel at (x, y).
std::array<uint8_t, 4> flatColorAt(PrimitiveMode mode, const Mesh& m, ProvokingVertex pv, int x, int y) {
  Framebuffer fb(16, 16);
  Pipeline p(1);
  DrawState st = stateFor(fb);
  st.provoking = pv;
  Mesh flat = m;
  flat.interp.assign(size_t(flat.varyings), Interpolation::Flat);
  Vertices v = flat.vertices();
  p.draw(fb, st, mode, v, nullptr, flat.count(), varyingColor());
  return pixel8(fb, x, y);
}

}  // namespace

TEST(Modes, PointsSizeOneAndThree) {
  Mesh m = windowMesh(16, 16, {{2.5f, 2.5f}, {10.5f, 7.5f}});
  Hits h = drawCount(16, 16, PrimitiveMode::Points, m);
  EXPECT_EQ(h.total(), 2);
  EXPECT_EQ(h.at(2, 2), 1);
  EXPECT_EQ(h.at(10, 7), 1);
  DrawState st;
  st.viewport = {0, 0, 16, 16};
  st.pointSize = 3;
  h = drawCount(16, 16, PrimitiveMode::Points, m, &st);
  EXPECT_EQ(h.total(), 18);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) EXPECT_EQ(h.at(10 + dx, 7 + dy), 1);
}

TEST(Modes, PointSizeFromVertexAndClipping) {
  Mesh m = windowMesh(16, 16, {{4.0f, 4.0f}, {12.5f, 12.5f}, {30.0f, 30.0f}});
  m.psize = {2.0f, 5.0f, 4.0f};
  Hits h = drawCount(16, 16, PrimitiveMode::Points, m);
  EXPECT_EQ(h.total(), 4 + 25);  // the third lies outside the window
  EXPECT_EQ(h.at(3, 3), 1);
  EXPECT_EQ(h.at(4, 4), 1);
  EXPECT_EQ(h.at(5, 5), 0);
}

TEST(Modes, WidePointAtWindowEdgeKeepsVisiblePart) {
  Mesh m = windowMesh(16, 16, {{15.5f, 8.5f}});
  DrawState st;
  st.viewport = {0, 0, 16, 16};
  st.pointSize = 5;
  Hits h = drawCount(16, 16, PrimitiveMode::Points, m, &st);
  EXPECT_EQ(h.total(), 3 * 5);
}

TEST(Modes, HorizontalLineIsHalfOpen) {
  Mesh m = windowMesh(16, 16, {{1.5f, 2.5f}, {6.5f, 2.5f}});
  Hits h = drawCount(16, 16, PrimitiveMode::Lines, m);
  EXPECT_EQ(h.total(), 5);
  for (int x = 1; x <= 5; ++x) EXPECT_EQ(h.at(x, 2), 1) << x;
  // Reversed: from 6.5 to 1.5 the first pixel is 6 and the last (1) is not drawn.
  Mesh r = windowMesh(16, 16, {{6.5f, 2.5f}, {1.5f, 2.5f}});
  h = drawCount(16, 16, PrimitiveMode::Lines, r);
  EXPECT_EQ(h.total(), 5);
  for (int x = 2; x <= 6; ++x) EXPECT_EQ(h.at(x, 2), 1) << x;
}

TEST(Modes, DiagonalLineOnePixelPerColumn) {
  Mesh m = windowMesh(32, 32, {{0.5f, 1.0f}, {30.5f, 12.0f}});
  Hits h = drawCount(32, 32, PrimitiveMode::Lines, m);
  EXPECT_EQ(h.total(), 30);
  for (int x = 0; x < 30; ++x) {
    int col = 0;
    for (int y = 0; y < 32; ++y) col += h.at(x, y);
    EXPECT_EQ(col, 1) << x;
  }
}

TEST(Modes, WideLine) {
  Mesh m = windowMesh(16, 16, {{2.0f, 8.0f}, {12.0f, 8.0f}});
  DrawState st;
  st.viewport = {0, 0, 16, 16};
  st.lineWidth = 3;
  Hits h = drawCount(16, 16, PrimitiveMode::Lines, m, &st);
  // Centres 2.5..11.5 (10 columns) x rows whose centre is within 1.5 of y = 8: 6.5, 7.5, 8.5.
  expectRectOnce(h, 2, 6, 12, 9);
}

TEST(Modes, LineStripAndLoopDrawEachPixelOnce) {
  // A square outline: the strip leaves the closing edge open, the loop closes it.
  Mesh m = windowMesh(16, 16, {{2.5f, 2.5f}, {10.5f, 2.5f}, {10.5f, 10.5f}, {2.5f, 10.5f}});
  Hits strip = drawCount(16, 16, PrimitiveMode::LineStrip, m);
  EXPECT_EQ(strip.total(), 24);
  // Mesa's llvmpipe leaves out the corner (2, 10): the closing edge ends there and the left edge,
  // a y-major line starting downwards exactly on that pixel centre, does not draw its first pixel.
  Hits loop = drawCount(16, 16, PrimitiveMode::LineLoop, m);
  EXPECT_EQ(loop.total(), 31);
  for (int v : loop.n) EXPECT_LE(v, 1);
  EXPECT_EQ(loop.at(2, 6), 1);
  EXPECT_EQ(loop.at(2, 10), 0);
  EXPECT_EQ(loop.at(2, 2), 1);
  EXPECT_EQ(loop.at(10, 10), 1);
  EXPECT_EQ(strip.at(2, 6), 0);
  Hits lines = drawCount(16, 16, PrimitiveMode::Lines, m);
  EXPECT_EQ(lines.total(), 16);
}

TEST(Modes, AllPolygonModesCoverRectangleOnce) {
  const int W = 20, H = 12;
  // Rectangle x 3..17, y 2..10 in several decompositions.
  Px a{3, 2}, b{17, 2}, c{17, 10}, d{3, 10}, e{10, 2}, f{10, 10};
  expectRectOnce(drawCount(W, H, PrimitiveMode::Triangles, windowMesh(W, H, {a, b, c, a, c, d})), 3, 2, 17, 10);
  expectRectOnce(drawCount(W, H, PrimitiveMode::TriangleStrip, windowMesh(W, H, {a, b, d, c})), 3, 2, 17, 10);
  expectRectOnce(drawCount(W, H, PrimitiveMode::TriangleFan, windowMesh(W, H, {a, b, c, d})), 3, 2, 17, 10);
  expectRectOnce(drawCount(W, H, PrimitiveMode::Quads, windowMesh(W, H, {a, b, c, d})), 3, 2, 17, 10);
  expectRectOnce(drawCount(W, H, PrimitiveMode::QuadStrip, windowMesh(W, H, {a, d, e, f, b, c})), 3, 2, 17, 10);
  expectRectOnce(drawCount(W, H, PrimitiveMode::Polygon, windowMesh(W, H, {a, e, b, c, f, d})), 3, 2, 17, 10);
}

TEST(Modes, IndexedDrawAndIncompletePrimitives) {
  const int W = 20, H = 12;
  Mesh m = windowMesh(W, H, {{3, 2}, {17, 2}, {17, 10}, {3, 10}});
  std::vector<uint32_t> idx = {0, 1, 2, 0, 2, 3, 1};  // last index alone: ignored
  expectRectOnce(drawCount(W, H, PrimitiveMode::Triangles, m, nullptr, &idx), 3, 2, 17, 10);
  std::vector<uint32_t> two = {0, 1};
  EXPECT_EQ(drawCount(W, H, PrimitiveMode::TriangleStrip, m, nullptr, &two).total(), 0);
  std::vector<uint32_t> three = {0, 1, 2};
  EXPECT_EQ(drawCount(W, H, PrimitiveMode::Quads, m, nullptr, &three).total(), 0);
}

TEST(Modes, ProvokingVertexPerMode) {
  // Colours: vertex i has red = i * 0.1. Probes at a pixel inside the first primitive.
  auto mesh = [](std::initializer_list<Px> pts) {
    Mesh m(3);
    int i = 0;
    for (Px p : pts) {
      m.add(p.x / 16 * 2 - 1, p.y / 16 * 2 - 1, 0, 1, {float(i) * 0.1f, 0, 0});
      ++i;
    }
    return m;
  };
  auto red = [](std::array<uint8_t, 4> c) { return int(c[0]); };
  auto r = [](int i) { return int(std::lrint(float(i) * 0.1f * 255.0f)); };  // unorm8: ties to even, as llvmpipe
  using PV = ProvokingVertex;
  Mesh tris = mesh({{1, 1}, {15, 1}, {1, 15}});
  EXPECT_EQ(red(flatColorAt(PrimitiveMode::Triangles, tris, PV::Last, 3, 3)), r(2));
  EXPECT_EQ(red(flatColorAt(PrimitiveMode::Triangles, tris, PV::First, 3, 3)), r(0));
  // Strip: second triangle (1, 2, 3) covers the upper right.
  Mesh strip = mesh({{1, 1}, {15, 1}, {1, 15}, {15, 15}});
  EXPECT_EQ(red(flatColorAt(PrimitiveMode::TriangleStrip, strip, PV::Last, 12, 12)), r(3));
  EXPECT_EQ(red(flatColorAt(PrimitiveMode::TriangleStrip, strip, PV::First, 12, 12)), r(1));
  // Fan (0, 1, 2), (0, 2, 3): the second triangle's provoking vertex is 3 (last) or 2 (first).
  Mesh fan = mesh({{1, 1}, {15, 1}, {15, 15}, {1, 15}});
  EXPECT_EQ(red(flatColorAt(PrimitiveMode::TriangleFan, fan, PV::Last, 3, 10)), r(3));
  EXPECT_EQ(red(flatColorAt(PrimitiveMode::TriangleFan, fan, PV::First, 3, 10)), r(2));
  // Quads and quad strips always use the quad's last vertex; polygons the first.
  EXPECT_EQ(red(flatColorAt(PrimitiveMode::Quads, fan, PV::Last, 3, 3)), r(3));
  EXPECT_EQ(red(flatColorAt(PrimitiveMode::Quads, fan, PV::First, 3, 3)), r(3));
  Mesh qs = mesh({{1, 1}, {1, 15}, {15, 1}, {15, 15}});
  EXPECT_EQ(red(flatColorAt(PrimitiveMode::QuadStrip, qs, PV::Last, 8, 8)), r(3));
  EXPECT_EQ(red(flatColorAt(PrimitiveMode::Polygon, fan, PV::Last, 12, 12)), r(0));
  EXPECT_EQ(red(flatColorAt(PrimitiveMode::Polygon, fan, PV::First, 12, 12)), r(0));
  // Lines: last or first vertex of the segment.
  Mesh line = mesh({{1.5f, 4.5f}, {14.5f, 4.5f}});
  EXPECT_EQ(red(flatColorAt(PrimitiveMode::Lines, line, PV::Last, 5, 4)), r(1));
  EXPECT_EQ(red(flatColorAt(PrimitiveMode::Lines, line, PV::First, 5, 4)), r(0));
}

TEST(Modes, SmoothLineInterpolatesAlongTheLine) {
  Framebuffer fb(16, 4, ColorFormat::RGBA32F);
  Pipeline p(1);
  Mesh m(1);
  m.add(0.5f / 16 * 2 - 1, 0.25f, 0, 1, {0.0f}).add(8.5f / 16 * 2 - 1, 0.25f, 0, 1, {1.0f});
  Vertices v = m.vertices();
  p.draw(fb, stateFor(fb), PrimitiveMode::Lines, v, nullptr, 2, varyingColor());
  for (int x = 0; x < 8; ++x) EXPECT_NEAR(pixel(fb, x, 2)[0], x / 8.0f, 1e-5) << x;
}

TEST(Modes, PointSpriteCoordinates) {
  Framebuffer fb(16, 16, ColorFormat::RGBA32F);
  Pipeline p(1);
  Mesh m;
  m.add(0, 0);  // window (8, 8)
  DrawState st = stateFor(fb);
  st.pointSize = 4;
  st.pointSprite = true;
  DrawShader sh = lambdaShader([](const FragmentBatch& in, FragmentOutput& out) {
    for (int l = 0; l < in.lanes; ++l) {
      out.color[l] = in.pointCoord[l];
      out.color[kMaxLanes + l] = in.pointCoord[kMaxLanes + l];
      out.color[2 * kMaxLanes + l] = 0;
      out.color[3 * kMaxLanes + l] = 1;
    }
  });
  Vertices v = m.vertices();
  p.draw(fb, st, PrimitiveMode::Points, v, nullptr, 1, sh);
  // Pixel (6, 9): centre (6.5, 9.5): s = 0.5 + (6.5 - 8) / 4, upper-left origin t = 0.5 - (9.5 - 8) / 4.
  EXPECT_FLOAT_EQ(pixel(fb, 6, 9)[0], 0.125f);
  EXPECT_FLOAT_EQ(pixel(fb, 6, 9)[1], 0.125f);
  st.pointSpriteOrigin = PointSpriteOrigin::LowerLeft;
  p.draw(fb, st, PrimitiveMode::Points, v, nullptr, 1, sh);
  EXPECT_FLOAT_EQ(pixel(fb, 6, 9)[1], 0.875f);
}

// --- which primitive a fragment comes from (FragmentBatch::primitive) ---

namespace {

// The primitive's vertices (sequence positions) of the fragment at pixel (x, y), as a list.
std::vector<int> primitiveAt(PrimitiveMode mode, const Mesh& m, const std::vector<uint32_t>& indices, int x, int y) {
  Framebuffer fb(8, 8);
  Pipeline p(1);
  DrawState st = stateFor(fb);
  Vertices v = m.vertices();
  std::vector<int> got;
  std::mutex mu;
  int n = indices.empty() ? m.count() : int(indices.size());
  p.draw(fb, st, mode, v, indices.empty() ? nullptr : indices.data(), n,
         lambdaShader([&](const FragmentBatch& b, FragmentOutput&) {
           for (int l = 0; l < b.lanes; ++l)
             if ((b.coverage >> l & 1) && b.x[l] == float(x) + 0.5f && b.y[l] == float(y) + 0.5f) {
               std::lock_guard<std::mutex> lock(mu);
               const PrimitiveSource& s = *b.primitive[l / 4];
               got.assign(s.vertices, s.vertices + s.count);
             }
         }));
  return got;
}

// The 8x8 window's corners in NDC: v0 bottom left, v1 bottom right, v2 top left, v3 top right.
Mesh corners() {
  Mesh m;
  m.add(-1, -1).add(1, -1).add(-1, 1).add(1, 1);
  return m;
}

}  // namespace

TEST(PrimitiveSource, StripsFansAndListsNameTheirVerticesInTheSequence) {
  // A strip's second triangle is (v2, v1, v3) in GL's order for odd triangles (v1, v2 swapped
  // from v1, v2, v3 to keep the winding): pixel (6, 6) is in it, (1, 1) in the first.
  EXPECT_EQ(primitiveAt(PrimitiveMode::TriangleStrip, corners(), {}, 1, 1), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(primitiveAt(PrimitiveMode::TriangleStrip, corners(), {}, 6, 6), (std::vector<int>{2, 1, 3}));
  // Indexed: positions in the index list, not the vertices they name.
  EXPECT_EQ(primitiveAt(PrimitiveMode::Triangles, corners(), {3, 2, 1, 0, 1, 2}, 6, 6), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(primitiveAt(PrimitiveMode::Triangles, corners(), {3, 2, 1, 0, 1, 2}, 1, 1), (std::vector<int>{3, 4, 5}));
  // A fan around v0 over v1, v3, v2: its second triangle (v0, v3, v2) holds the top left.
  EXPECT_EQ(primitiveAt(PrimitiveMode::TriangleFan, corners(), {0, 1, 3, 2}, 1, 6), (std::vector<int>{0, 2, 3}));
  // A quad (v0, v1, v3, v2 around): split along v0-v2's diagonal into (0, 1, 2) and (0, 2, 3),
  // the provoking vertex 3 added to the first.
  EXPECT_EQ(primitiveAt(PrimitiveMode::Quads, corners(), {0, 1, 3, 2}, 6, 1), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(primitiveAt(PrimitiveMode::Quads, corners(), {0, 1, 3, 2}, 1, 6), (std::vector<int>{0, 2, 3}));
}

TEST(PrimitiveSource, LinesAndPoints) {
  // A line strip along the bottom row then up the right column (pixel centres).
  Mesh m;
  m.add(-1, -0.625f).add(1, -0.625f).add(0.75f, 1);
  EXPECT_EQ(primitiveAt(PrimitiveMode::LineStrip, m, {}, 3, 1), (std::vector<int>{0, 1}));
  EXPECT_EQ(primitiveAt(PrimitiveMode::LineStrip, m, {}, 7, 5), (std::vector<int>{1, 2}));
  Mesh pts;
  pts.add(-0.875f, -0.875f).add(0.875f, 0.875f);
  EXPECT_EQ(primitiveAt(PrimitiveMode::Points, pts, {}, 7, 7), (std::vector<int>{1}));
}
