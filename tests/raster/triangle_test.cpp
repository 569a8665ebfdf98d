// Triangles: coverage and the fill rule, interpolation, depth, threads.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>

#include "helpers.h"

using namespace rt;

namespace {

// Counts how often each pixel is shaded as a covered lane.
struct Counter {
  int width, height;
  std::vector<std::atomic<int>> hits;
  Counter(int w, int h) : width(w), height(h), hits(size_t(w) * h) {}
  DrawShader shader() {
    return lambdaShader([this](const FragmentBatch& in, FragmentOutput& out) {
      for (int l = 0; l < in.lanes; ++l) {
        for (int c = 0; c < 4; ++c) out.color[c * kMaxLanes + l] = 1.0f;
        if (!((in.coverage >> l) & 1)) continue;
        int x = int(in.x[l]), y = int(in.y[l]);
        EXPECT_EQ(in.x[l], float(x) + 0.5f);
        EXPECT_EQ(in.y[l], float(y) + 0.5f);
        hits[size_t(y) * width + x]++;
      }
    });
  }
};

Mesh windowTriangle(const Framebuffer& fb, float x0, float y0, float x1, float y1, float x2, float y2) {
  Mesh m;
  m.add(ndcX(fb, x0), ndcY(fb, y0)).add(ndcX(fb, x1), ndcY(fb, y1)).add(ndcX(fb, x2), ndcY(fb, y2));
  return m;
}

DrawStats draw(Pipeline& p, Framebuffer& fb, const DrawState& st, PrimitiveMode mode, const Mesh& m,
               const DrawShader& sh) {
  Vertices v = m.vertices();
  return p.draw(fb, st, mode, v, nullptr, m.count(), sh);
}

}  // namespace

TEST(Triangle, TopLeftRuleOnPixelCentres) {
  // Every edge passes through pixel centres: the left edge (x = 0.5) and the bottom edge (y = 0.5,
  // the top edge in memory order) keep their centres, the hypotenuse loses them.
  Framebuffer fb(8, 8);
  Pipeline p(1);
  Counter count(8, 8);
  draw(p, fb, stateFor(fb), PrimitiveMode::Triangles, windowTriangle(fb, 0.5f, 0.5f, 4.5f, 0.5f, 0.5f, 4.5f),
       count.shader());
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      int expect = (x + y <= 3) ? 1 : 0;
      EXPECT_EQ(count.hits[y * 8 + x].load(), expect) << x << "," << y;
    }
}

TEST(Triangle, WindingDoesNotChangeCoverage) {
  Framebuffer fb(16, 16);
  Pipeline p(1);
  Counter a(16, 16), b(16, 16);
  draw(p, fb, stateFor(fb), PrimitiveMode::Triangles, windowTriangle(fb, 1.5f, 2.5f, 13.0f, 4.5f, 6.5f, 14.5f),
       a.shader());
  draw(p, fb, stateFor(fb), PrimitiveMode::Triangles, windowTriangle(fb, 1.5f, 2.5f, 6.5f, 14.5f, 13.0f, 4.5f),
       b.shader());
  int total = 0;
  for (size_t i = 0; i < a.hits.size(); ++i) {
    EXPECT_EQ(a.hits[i].load(), b.hits[i].load());
    total += a.hits[i];
  }
  EXPECT_GT(total, 40);
}

TEST(Triangle, FullWindowQuadCoversEveryPixelOnce) {
  Framebuffer fb(67, 45);  // odd sizes: partial quads and tiles
  Pipeline p(1);
  Counter count(67, 45);
  Mesh m;
  m.add(-1, -1).add(1, -1).add(1, 1).add(-1, -1).add(1, 1).add(-1, 1);
  DrawStats s = draw(p, fb, stateFor(fb), PrimitiveMode::Triangles, m, count.shader());
  for (size_t i = 0; i < count.hits.size(); ++i) ASSERT_EQ(count.hits[i].load(), 1) << i;
  EXPECT_EQ(s.fragments, 67u * 45u);
  EXPECT_EQ(s.primitives, 2u);
}

TEST(Triangle, JitteredMeshHasNoGapsOrOverlaps) {
  // A grid of jittered vertices, sub-pixel positions everywhere, covering the window: every
  // pixel must be shaded exactly once.
  const int W = 96, H = 80, N = 9;
  Framebuffer fb(W, H);
  Pipeline p(2);
  Counter count(W, H);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> jitter(-0.3f, 0.3f);
  std::vector<std::array<float, 2>> grid((N + 1) * (N + 1));
  for (int j = 0; j <= N; ++j)
    for (int i = 0; i <= N; ++i) {
      float x = float(i) / N * 2 - 1, y = float(j) / N * 2 - 1;
      if (i > 0 && i < N) x += jitter(rng) / N;
      if (j > 0 && j < N) y += jitter(rng) / N;
      grid[j * (N + 1) + i] = {x, y};
    }
  Mesh m;
  auto put = [&](int i, int j) { m.add(grid[j * (N + 1) + i][0], grid[j * (N + 1) + i][1]); };
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) {
      put(i, j), put(i + 1, j), put(i + 1, j + 1);
      put(i, j), put(i + 1, j + 1), put(i, j + 1);
    }
  draw(p, fb, stateFor(fb), PrimitiveMode::Triangles, m, count.shader());
  for (size_t i = 0; i < count.hits.size(); ++i) ASSERT_EQ(count.hits[i].load(), 1) << "pixel " << i % W << "," << i / W;
}

TEST(Triangle, FanAroundCentreVertexHasNoGaps) {
  // Many thin triangles sharing a vertex inside a pixel: shared edges at all angles.
  const int W = 40, H = 40, K = 37;
  Framebuffer fb(W, H);
  Pipeline p(1);
  Counter count(W, H);
  Mesh m;
  m.add(0.013f, -0.021f);
  for (int k = 0; k <= K; ++k) {
    double a = 2 * M_PI * k / K;
    m.add(float(1.9 * std::cos(a)), float(1.9 * std::sin(a)));  // clipped by the viewport
  }
  draw(p, fb, stateFor(fb), PrimitiveMode::TriangleFan, m, count.shader());
  for (size_t i = 0; i < count.hits.size(); ++i) ASSERT_EQ(count.hits[i].load(), 1) << "pixel " << i % W << "," << i / W;
}

// Two triangles sharing the edge PQ, drawn from clip-space vertices with w != 1: every pixel
// along the edge belongs to exactly one of them. The far vertices lie 20 pixels either side of
// the edge's midpoint, so every centre within 1.5 pixels of the edge, away from its ends, is
// inside one triangle or on the edge. Edges with `exact` set have dyadic window coordinates
// and power-of-two w (projection is exact in float), and pass through pixel centres: there the
// fill rule alone decides. GL's window origin is the lower left, and Mesa applies the top-left
// rule to memory rows, which run upwards in GL: a centre on a shared edge belongs to the
// triangle to its right (larger x), or above it (larger y) where the edge is horizontal.
TEST(Triangle, SharedEdgeCoveredOncePerspective) {
  const int W = 64, H = 64;
  struct Edge {
    double px, py, qx, qy;  // window coordinates of P and Q
    float wp, wq, wr, ws;   // clip w of P, Q and of the far vertices R, S
    bool exact;
  };
  const Edge edges[] = {
      {0.5, 0.5, 60.5, 20.5, 2, 4, 0.5, 8, true},    // slope 1/3 through every third centre
      {0.5, 20.5, 63.5, 20.5, 2, 8, 4, 0.25, true},  // horizontal on a row of centres
      {31.5, 0.5, 31.5, 63.5, 0.5, 4, 2, 1, true},   // vertical on a column of centres
      {2.5, 2.5, 60.5, 60.5, 4, 0.5, 8, 2, true},    // 45 degrees through the diagonal centres
      {10.5, 1.5, 15.5, 61.5, 2, 0.25, 1, 4, true},  // steep: dx/dy = 1/12
      {60.5, 3.5, 3.5, 22.5, 8, 2, 0.5, 4, true},    // slope -1/3, right to left
      {3.25, 60.75, 61.125, 2.375, 3, 0.7f, 1.9f, 5.3f, false},
      {1.3, 30.5, 62.7, 30.515625, 1.5f, 2.5f, 0.35f, 6, false},  // nearly horizontal
      {10.1, 1.0, 10.6, 62.9, 5, 1.25f, 3.7f, 0.9f, false},       // nearly vertical
      {5.0 / 3, 1.1, 47.0 / 3, 58.9, 0.3f, 7, 2.2f, 1.1f, false},  // thirds, no centre on it
  };
  Framebuffer fb(W, H);
  Pipeline p(1);
  for (const Edge& e : edges) {
    SCOPED_TRACE(::testing::Message() << "edge (" << e.px << "," << e.py << ")-(" << e.qx << "," << e.qy << ")");
    const double dx = e.qx - e.px, dy = e.qy - e.py, len = std::hypot(dx, dy);
    const double mx = (e.px + e.qx) / 2, my = (e.py + e.qy) / 2, nx = -dy / len * 20, ny = dx / len * 20;
    auto vertex = [&](Mesh& m, double x, double y, float w) {
      m.add(float(x / W * 2 - 1) * w, float(y / H * 2 - 1) * w, 0.0f, w);
    };
    Mesh a, b;  // A = P Q R, B = Q P S: the same orientation, R and S on opposite sides
    vertex(a, e.px, e.py, e.wp), vertex(a, e.qx, e.qy, e.wq), vertex(a, mx + nx, my + ny, e.wr);
    vertex(b, e.qx, e.qy, e.wq), vertex(b, e.px, e.py, e.wp), vertex(b, mx - nx, my - ny, e.ws);
    Counter ca(W, H), cb(W, H);
    draw(p, fb, stateFor(fb), PrimitiveMode::Triangles, a, ca.shader());
    draw(p, fb, stateFor(fb), PrimitiveMode::Triangles, b, cb.shader());
    // The triangle that owns centres on the edge: A's far vertex R is at +n.
    const bool ownerA = dy == 0 ? ny > 0 : nx > 0;
    int band = 0, onEdge = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const int ha = ca.hits[size_t(y) * W + x].load(), hb = cb.hits[size_t(y) * W + x].load();
        EXPECT_LE(ha + hb, 1) << "pixel " << x << "," << y << " covered twice";
        const double cx = x + 0.5 - e.px, cy = y + 0.5 - e.py;
        const double t = (cx * dx + cy * dy) / (len * len), dist = (cx * dy - cy * dx) / len;
        if (t < 0.2 || t > 0.8 || std::fabs(dist) > 1.5) continue;
        ++band;
        EXPECT_EQ(ha + hb, 1) << "pixel " << x << "," << y << " at " << dist << " from the edge";
        if (e.exact && cx * dy - cy * dx == 0.0) {
          ++onEdge;
          EXPECT_EQ(ha, ownerA ? 1 : 0) << "centre " << x << "," << y << " on the edge";
        }
      }
    EXPECT_GT(band, 40);
    if (e.exact) {
      EXPECT_GE(onEdge, 3);
    }
  }
}

// Clipping keeps w > 0, however small: a vertex at w = 1e-39 (1/w beyond single precision's
// range) still lands on its window position, here the viewport's centre, so the triangle
// covers what the same triangle with that vertex at w = 1 covers.
TEST(Triangle, VertexWithTinyWStillProjects) {
  const int W = 32, H = 32;
  Framebuffer fb(W, H);
  Pipeline p(1);
  Counter tiny(W, H), unit(W, H);
  Mesh a, b;
  a.add(-0.6f, -0.7f).add(0.55f, -0.45f).add(0.0f, 0.0f, 0.0f, 1e-39f);
  b.add(-0.6f, -0.7f).add(0.55f, -0.45f).add(0.0f, 0.0f, 0.0f, 1.0f);
  draw(p, fb, stateFor(fb), PrimitiveMode::Triangles, a, tiny.shader());
  draw(p, fb, stateFor(fb), PrimitiveMode::Triangles, b, unit.shader());
  int covered = 0;
  for (size_t i = 0; i < tiny.hits.size(); ++i) {
    EXPECT_EQ(tiny.hits[i].load(), unit.hits[i].load()) << "pixel " << i % W << "," << i / W;
    covered += unit.hits[i].load();
  }
  EXPECT_GT(covered, 30);
  EXPECT_EQ(tiny.hits[15 * W + 16].load(), 1);  // just below the apex at (16, 16)
}

TEST(Triangle, PerspectiveCorrectInterpolation) {
  Framebuffer fb(32, 32, ColorFormat::RGBA32F);
  Pipeline p(1);
  const float w[3] = {1.0f, 3.0f, 0.5f};
  const float ndc[3][2] = {{-0.9f, -0.8f}, {0.95f, -0.3f}, {-0.2f, 0.9f}};
  const float val[3] = {0.0f, 1.0f, 0.25f};
  Mesh m(2);
  m.interp = {Interpolation::Smooth, Interpolation::NoPerspective};
  for (int i = 0; i < 3; ++i) m.add(ndc[i][0] * w[i], ndc[i][1] * w[i], 0.0f, w[i], {val[i], val[i]});
  draw(p, fb, stateFor(fb), PrimitiveMode::Triangles, m, varyingColor());
  int checked = 0;
  double wx[3], wy[3];
  for (int i = 0; i < 3; ++i) {
    wx[i] = (ndc[i][0] + 1) * 16;
    wy[i] = (ndc[i][1] + 1) * 16;
  }
  double area = (wx[1] - wx[0]) * (wy[2] - wy[0]) - (wx[2] - wx[0]) * (wy[1] - wy[0]);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      double px = x + 0.5, py = y + 0.5;
      double l[3];
      for (int i = 0; i < 3; ++i) {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        l[i] = ((wx[j] - px) * (wy[k] - py) - (wx[k] - px) * (wy[j] - py)) / area;
      }
      if (l[0] < 1e-3 || l[1] < 1e-3 || l[2] < 1e-3) continue;  // away from edges
      double num = 0, den = 0, lin = 0;
      for (int i = 0; i < 3; ++i) {
        num += l[i] * val[i] / w[i];
        den += l[i] / w[i];
        lin += l[i] * val[i];
      }
      auto c = pixel(fb, x, y);
      EXPECT_NEAR(c[0], num / den, 2e-5) << x << "," << y;
      EXPECT_NEAR(c[1], lin, 2e-5) << x << "," << y;
      EXPECT_EQ(c[3], 1.0f);
      ++checked;
    }
  EXPECT_GT(checked, 150);
}

TEST(Triangle, FragCoordZAndW) {
  Framebuffer fb(8, 8);
  Pipeline p(1);
  Mesh m;
  for (int i = 0; i < 3; ++i) {
    float v[3][2] = {{-1, -1}, {3, -1}, {-1, 3}};
    m.add(v[i][0] * 2.0f, v[i][1] * 2.0f, 0.5f * 2.0f, 2.0f);  // ndc z 0.5, w 2
  }
  std::atomic<int> bad{0}, seen{0};
  DrawState st = stateFor(fb);
  st.depthNear = 0.25;
  st.depthFar = 0.75;
  draw(p, fb, st, PrimitiveMode::Triangles, m, lambdaShader([&](const FragmentBatch& in, FragmentOutput&) {
         for (int l = 0; l < in.lanes; ++l) {
           if (!((in.coverage >> l) & 1)) continue;
           ++seen;
           if (std::fabs(in.z[l] - 0.625f) > 1e-6f || std::fabs(in.w[l] - 0.5f) > 1e-6f) ++bad;
           for (int c = 0; c < 4; ++c)
             if (in.fragCoord[c * kMaxLanes + l] != (c == 0 ? in.x : c == 1 ? in.y : c == 2 ? in.z : in.w)[l]) ++bad;
           if (!((in.frontFacing >> l) & 1)) ++bad;
         }
       }));
  EXPECT_EQ(seen.load(), 64);
  EXPECT_EQ(bad.load(), 0);
}

TEST(Triangle, FlatShadingUsesProvokingVertex) {
  Framebuffer fb(8, 8);
  Pipeline p(1);
  Mesh m(3);
  m.interp = {Interpolation::Flat, Interpolation::Flat, Interpolation::Flat};
  m.add(-1, -1, 0, 1, {1, 0, 0}).add(3, -1, 0, 1, {0, 1, 0}).add(-1, 3, 0, 1, {0, 0, 1});
  DrawState st = stateFor(fb);
  draw(p, fb, st, PrimitiveMode::Triangles, m, varyingColor());
  EXPECT_EQ(pixel8(fb, 3, 3), (std::array<uint8_t, 4>{0, 0, 255, 255}));
  st.provoking = ProvokingVertex::First;
  draw(p, fb, st, PrimitiveMode::Triangles, m, varyingColor());
  EXPECT_EQ(pixel8(fb, 3, 3), (std::array<uint8_t, 4>{255, 0, 0, 255}));
}

TEST(Triangle, DepthFunctionsAgainstClearedValue) {
  struct Case {
    CompareFunc f;
    bool less, equal, greater;  // passes for a fragment nearer / equal / farther than the buffer
  } cases[] = {
      {CompareFunc::Never, false, false, false}, {CompareFunc::Less, true, false, false},
      {CompareFunc::Equal, false, true, false},  {CompareFunc::LEqual, true, true, false},
      {CompareFunc::Greater, false, false, true}, {CompareFunc::NotEqual, true, false, true},
      {CompareFunc::GEqual, false, true, true},  {CompareFunc::Always, true, true, true},
  };
  Pipeline p(1);
  for (const Case& c : cases) {
    for (int which = 0; which < 3; ++which) {
      Framebuffer fb(4, 4);
      float black[4] = {0, 0, 0, 0};
      fb.clearColor(0, black);
      fb.clearDepth(0.5);
      float z = which == 0 ? -0.5f : which == 1 ? 0.0f : 0.5f;  // window 0.25, 0.5, 0.75
      Mesh m;
      m.add(-1, -1, z).add(3, -1, z).add(-1, 3, z);
      DrawState st = stateFor(fb);
      st.depthTest = true;
      st.depthFunc = c.f;
      draw(p, fb, st, PrimitiveMode::Triangles, m, solid(1, 1, 1));
      bool expect = which == 0 ? c.less : which == 1 ? c.equal : c.greater;
      EXPECT_EQ(pixel8(fb, 1, 2)[0], expect ? 255 : 0) << "func " << int(c.f) << " case " << which;
      float d = 0;
      fb.readDepth(1, 2, 1, 1, &d);
      float expectDepth = expect ? (z + 1) / 2 : 0.5f;
      EXPECT_NEAR(d, expectDepth, 1e-6) << "func " << int(c.f) << " case " << which;
    }
  }
}

TEST(Triangle, DepthMaskAndOrder) {
  Framebuffer fb(4, 4);
  Pipeline p(1);
  fb.clearDepth(1.0);
  DrawState st = stateFor(fb);
  st.depthTest = true;
  Mesh near, far;
  near.add(-1, -1, -0.5f).add(3, -1, -0.5f).add(-1, 3, -0.5f);
  far.add(-1, -1, 0.5f).add(3, -1, 0.5f).add(-1, 3, 0.5f);
  draw(p, fb, st, PrimitiveMode::Triangles, near, solid(1, 0, 0));
  draw(p, fb, st, PrimitiveMode::Triangles, far, solid(0, 1, 0));
  EXPECT_EQ(pixel8(fb, 2, 2), (std::array<uint8_t, 4>{255, 0, 0, 255}));
  st.depthWrite = false;
  st.depthFunc = CompareFunc::Always;
  draw(p, fb, st, PrimitiveMode::Triangles, far, solid(0, 0, 1));
  EXPECT_EQ(pixel8(fb, 2, 2), (std::array<uint8_t, 4>{0, 0, 255, 255}));
  float d = 0;
  fb.readDepth(2, 2, 1, 1, &d);
  EXPECT_NEAR(d, 0.25f, 1e-6);
}

TEST(Triangle, ScissorColorMaskAndViewport) {
  Framebuffer fb(16, 16);
  Pipeline p(1);
  float black[4] = {0, 0, 0, 0};
  fb.clearColor(0, black);
  DrawState st = stateFor(fb);
  st.viewport = {4, 4, 8, 8};
  st.scissorEnable = true;
  st.scissor = {0, 0, 10, 16};
  st.colorMask[0] = {true, false, true, true};
  Mesh m;
  m.add(-1, -1).add(1, -1).add(1, 1).add(-1, -1).add(1, 1).add(-1, 1);
  draw(p, fb, st, PrimitiveMode::Triangles, m, solid(1, 1, 1, 1));
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      bool in = x >= 4 && x < 10 && y >= 4 && y < 12;
      auto c = pixel8(fb, x, y);
      ASSERT_EQ(c[0], in ? 255 : 0) << x << "," << y;
      ASSERT_EQ(c[1], 0);
      ASSERT_EQ(c[2], in ? 255 : 0);
    }
}

TEST(Triangle, HelperLanesAreNotWritten) {
  Framebuffer fb(8, 8);
  Pipeline p(1);
  float black[4] = {0, 0, 0, 0};
  fb.clearColor(0, black);
  std::atomic<int> helpers{0};
  // One pixel-sized triangle around (2.5, 2.5): its quad has three helper lanes.
  Mesh m = windowTriangle(fb, 2.2f, 2.2f, 2.9f, 2.2f, 2.2f, 2.9f);
  draw(p, fb, stateFor(fb), PrimitiveMode::Triangles, m, lambdaShader([&](const FragmentBatch& in, FragmentOutput& out) {
         EXPECT_EQ(in.lanes, 4);
         for (int l = 0; l < in.lanes; ++l) {
           if (!((in.coverage >> l) & 1)) ++helpers;
           for (int c = 0; c < 4; ++c) out.color[c * kMaxLanes + l] = 1.0f;
         }
       }));
  EXPECT_EQ(helpers.load(), 3);
  int lit = 0;
  for (int v : redMask(fb)) lit += v;
  EXPECT_EQ(lit, 1);
  EXPECT_EQ(pixel8(fb, 2, 2)[0], 255);
}

TEST(Triangle, ImageIndependentOfThreadCount) {
  const int W = 200, H = 150;
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> pos(-1.3f, 1.3f), zr(-1.0f, 1.0f), col(0.0f, 1.0f), wr(0.5f, 2.0f);
  Mesh m(4);
  for (int t = 0; t < 300; ++t)
    for (int k = 0; k < 3; ++k) {
      float w = wr(rng);
      m.add(pos(rng) * w, pos(rng) * w, zr(rng) * w, w, {col(rng), col(rng), col(rng), col(rng)});
    }
  std::vector<std::vector<uint8_t>> images;
  std::vector<std::vector<float>> depths;
  for (int threads : {1, 2, 3, 8}) {
    Framebuffer fb(W, H);
    Pipeline p(threads);
    EXPECT_EQ(p.threads(), threads);
    DrawState st = stateFor(fb);
    st.depthTest = true;
    st.depthFunc = CompareFunc::LEqual;
    draw(p, fb, st, PrimitiveMode::Triangles, m, varyingColor());
    // Order-dependent blending on top, without depth writes.
    st.depthWrite = false;
    st.depthFunc = CompareFunc::Always;
    st.blend.enable = true;
    st.blend.srcRGB = BlendFactor::SrcAlpha;
    st.blend.dstRGB = BlendFactor::OneMinusSrcAlpha;
    draw(p, fb, st, PrimitiveMode::Triangles, m, varyingColor());
    std::vector<uint8_t> img(W * H * 4);
    std::vector<float> dep(W * H);
    fb.readColor(0, 0, 0, W, H, img.data());
    fb.readDepth(0, 0, W, H, dep.data());
    images.push_back(img);
    depths.push_back(dep);
  }
  for (size_t i = 1; i < images.size(); ++i) {
    EXPECT_TRUE(images[i] == images[0]) << "thread variant " << i;
    EXPECT_TRUE(depths[i] == depths[0]) << "thread variant " << i;
  }
}

TEST(Triangle, ShaderExceptionPropagates) {
  Framebuffer fb(128, 128);
  Pipeline p(2);
  Mesh m;
  m.add(-1, -1).add(3, -1).add(-1, 3);
  DrawShader bad = lambdaShader([](const FragmentBatch&, FragmentOutput&) { throw std::runtime_error("boom"); });
  EXPECT_THROW(draw(p, fb, stateFor(fb), PrimitiveMode::Triangles, m, bad), std::runtime_error);
  // The pipeline stays usable.
  draw(p, fb, stateFor(fb), PrimitiveMode::Triangles, m, solid(1, 0, 0));
  EXPECT_EQ(pixel8(fb, 100, 100)[0], 255);
}

TEST(Triangle, BadInputIsRejected) {
  Framebuffer fb(4, 4);
  Pipeline p(1);
  Mesh m;
  m.add(-1, -1).add(3, -1).add(-1, 3);
  Vertices v = m.vertices();
  uint32_t idx[3] = {0, 1, 5};
  EXPECT_THROW(p.draw(fb, stateFor(fb), PrimitiveMode::Triangles, v, idx, 3, solid(1, 1, 1)), std::invalid_argument);
  EXPECT_THROW(p.draw(fb, stateFor(fb), PrimitiveMode::Triangles, v, nullptr, 6, solid(1, 1, 1)),
               std::invalid_argument);
  DrawState st = stateFor(fb);
  st.viewport.width = 0;
  EXPECT_THROW(p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, solid(1, 1, 1)), std::invalid_argument);
}
