// Clipping: near/far, w < 0, user clip distances, depth clamp, guard band. The reference
// solves, per pixel centre, for the clip-space barycentrics of the point that projects there.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.h"

using namespace rt;

namespace {

struct ClipVertex {
  double c[4];
  double value;
  double dist = 1.0;
};

// For pixel centre (nx, ny) in NDC, finds b with sum b_i = 1 and (sum b_i c_i).xy / w = (nx, ny).
// Returns false when the point is not on the visible part of the triangle (with `margin` slack).
bool reference(const ClipVertex v[3], double nx, double ny, bool useDist, double margin, double* value, bool* sure) {
  double m[3][3], r[3] = {0, 0, 1};
  for (int i = 0; i < 3; ++i) {
    m[0][i] = v[i].c[0] - nx * v[i].c[3];
    m[1][i] = v[i].c[1] - ny * v[i].c[3];
    m[2][i] = 1.0;
  }
  auto det3 = [](double a[3][3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  double d = det3(m);
  if (std::fabs(d) < 1e-12) {
    *sure = false;
    return false;
  }
  double b[3];
  for (int k = 0; k < 3; ++k) {
    double t[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) t[i][j] = j == k ? r[i] : m[i][j];
    b[k] = det3(t) / d;
  }
  double w = 0, z = 0, val = 0, dist = 0;
  for (int i = 0; i < 3; ++i) {
    w += b[i] * v[i].c[3];
    z += b[i] * v[i].c[2];
    val += b[i] * v[i].value;
    dist += b[i] * v[i].dist;
  }
  double tests[6] = {b[0], b[1], b[2], w > 0 ? z / w + 1 : -1, w > 0 ? 1 - z / w : -1, useDist ? dist / std::fabs(w) : 1};
  bool inside = true, near = false;
  for (double t : tests) {
    if (t < 0) inside = false;
    if (std::fabs(t) < margin) near = true;
  }
  if (!(w > 0)) inside = false;
  *sure = !near;
  *value = val;
  return inside;
}

struct Result {
  int checked = 0, mismatched = 0, drawn = 0;
};

Result compare(const ClipVertex v[3], DrawState* stOverride = nullptr, bool useDist = false) {
  const int W = 64, H = 64;
  Framebuffer fb(W, H, ColorFormat::RGBA32F);
  float clear[4] = {-1, -1, -1, -1};
  fb.clearColor(0, clear);
  Pipeline p(1);
  Mesh m(1);
  std::vector<float> dist;
  for (int i = 0; i < 3; ++i) {
    m.add(float(v[i].c[0]), float(v[i].c[1]), float(v[i].c[2]), float(v[i].c[3]), {float(v[i].value)});
    dist.push_back(float(v[i].dist));
  }
  DrawState st = stOverride ? *stOverride : stateFor(fb);
  Vertices vx = m.vertices();
  if (useDist) {
    vx.clipDistances = {dist.data(), 1, 1, 1};
    st.clipDistanceMask = 1;
  }
  p.draw(fb, st, PrimitiveMode::Triangles, vx, nullptr, 3, varyingColor());
  Result res;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      double nx = (x + 0.5) / W * 2 - 1, ny = (y + 0.5) / H * 2 - 1;
      double value = 0;
      bool sure = false;
      bool inside = reference(v, nx, ny, useDist, 0.02, &value, &sure);
      auto c = pixel(fb, x, y);
      bool drawn = c[3] > 0;
      res.drawn += drawn;
      if (!sure) continue;
      ++res.checked;
      if (drawn != inside || (inside && std::fabs(c[0] - value) > 1e-3)) {
        ++res.mismatched;
        ADD_FAILURE() << "pixel " << x << "," << y << " drawn " << drawn << " expected " << inside << " value "
                      << c[0] << " expected " << value;
        if (res.mismatched > 5) return res;
      }
    }
  return res;
}

// A perspective projection (frustum n = 1, f = 10, 90 degrees) of an eye-space point.
ClipVertex project(double x, double y, double z, double value) {
  const double n = 1, f = 10;
  ClipVertex v;
  v.c[0] = x;
  v.c[1] = y;
  v.c[2] = -(f + n) / (f - n) * z - 2 * f * n / (f - n);
  v.c[3] = -z;
  v.value = value;
  return v;
}

}  // namespace

TEST(Clip, TriangleInsideMatchesReference) {
  ClipVertex v[3] = {project(-2, -1.5, -3, 0), project(2.5, -1, -4, 1), project(0, 2, -2, 0.5)};
  Result r = compare(v);
  EXPECT_GT(r.checked, 1000);
  EXPECT_EQ(r.mismatched, 0);
}

TEST(Clip, TriangleCrossingNearPlaneWithVertexBehindTheEye) {
  ClipVertex v[3] = {project(-2, -1, -3, 0), project(2, -1, -3, 1), project(0, 1, 1, 0.25)};
  ASSERT_LT(v[2].c[3], 0);
  Result r = compare(v);
  EXPECT_GT(r.drawn, 300);
  EXPECT_GT(r.checked, 1000);
  EXPECT_EQ(r.mismatched, 0);
}

TEST(Clip, TriangleCrossingFarPlane) {
  ClipVertex v[3] = {project(-2, -2, -2, 0), project(2, -2, -2, 1), project(0, 30, -30, 0.5)};
  Result r = compare(v);
  EXPECT_GT(r.checked, 1000);
  EXPECT_EQ(r.mismatched, 0);
}

TEST(Clip, UserClipDistance) {
  ClipVertex v[3] = {project(-3, -3, -2, 0), project(3, -3, -2, 1), project(0, 3, -2, 0.5)};
  // distance = x_clip - 0.3 w + 0.2 y_clip: a slanted plane through the triangle.
  for (ClipVertex& c : v) c.dist = c.c[0] - 0.3 * c.c[3] + 0.2 * c.c[1];
  Result r = compare(v, nullptr, true);
  EXPECT_GT(r.drawn, 200);
  EXPECT_GT(r.checked, 1000);
  EXPECT_EQ(r.mismatched, 0);
}

TEST(Clip, DisabledClipDistanceIsIgnored) {
  Framebuffer fb(8, 8);
  Pipeline p(1);
  Mesh m;
  m.add(-1, -1).add(3, -1).add(-1, 3);
  std::vector<float> dist = {-1, -1, -1};
  Vertices v = m.vertices();
  v.clipDistances = {dist.data(), 1, 1, 1};
  DrawState st = stateFor(fb);
  p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, solid(1, 1, 1));
  EXPECT_EQ(pixel8(fb, 4, 4)[0], 255);
  float black[4] = {0, 0, 0, 0};
  fb.clearColor(0, black);
  st.clipDistanceMask = 1;
  p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, solid(1, 1, 1));
  EXPECT_EQ(pixel8(fb, 4, 4)[0], 0);
}

TEST(Clip, HugeTriangleUsesGuardBand) {
  ClipVertex v[3] = {{{-1e5, -1e5, 0, 1}, 0}, {{1e5, -1e5, 0, 1}, 1}, {{0, 1e5, 0, 1}, 0.5}};
  Result r = compare(v);
  EXPECT_EQ(r.drawn, 64 * 64);
  EXPECT_EQ(r.mismatched, 0);
}

TEST(Clip, DepthClampKeepsGeometryBeyondFar) {
  Framebuffer fb(8, 8);
  Pipeline p(1);
  Mesh m;
  m.add(-1, -1, 1.5f).add(3, -1, 1.5f).add(-1, 3, 1.5f);
  Vertices v = m.vertices();
  DrawState st = stateFor(fb);
  st.depthTest = true;
  st.depthFunc = CompareFunc::Always;
  fb.clearDepth(0.0);
  p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, solid(1, 1, 1));
  EXPECT_EQ(pixel8(fb, 4, 4)[0], 0);
  st.depthClamp = true;
  st.depthNear = 0.2;
  st.depthFar = 0.6;
  p.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3, solid(1, 1, 1));
  EXPECT_EQ(pixel8(fb, 4, 4)[0], 255);
  float d = 0;
  fb.readDepth(4, 4, 1, 1, &d);
  EXPECT_NEAR(d, 0.6f, 1e-6);
}

TEST(Clip, DegenerateAndOutsideTrianglesDrawNothing) {
  Framebuffer fb(8, 8);
  Pipeline p(1);
  Mesh m;
  m.add(0, 0, 0, 0).add(1, 0, 0, 0).add(0, 1, 0, 0);    // w = 0 everywhere
  m.add(2, 2, 0, 1).add(3, 2, 0, 1).add(2, 3, 0, 1);    // outside x and y
  m.add(-1, -1).add(1, 1).add(0, 0);                    // zero area
  m.add(NAN, 0, 0, 1).add(1, 0, 0, 1).add(0, 1, 0, 1);  // NaN position
  Vertices v = m.vertices();
  DrawStats s = p.draw(fb, stateFor(fb), PrimitiveMode::Triangles, v, nullptr, m.count(), solid(1, 1, 1));
  EXPECT_EQ(s.fragments, 0u);
}

TEST(Clip, LineAndPointClipping) {
  Framebuffer fb(16, 16);
  Pipeline p(1);
  Mesh m;
  // A horizontal line at window y = 8.5 from behind the eye to inside.
  m.add(-0.5f, 1.0f / 16, 0.0f, 1.0f).add(1.5f, -1.0f / 16, 2.0f, -1.0f);
  Vertices v = m.vertices();
  DrawStats s = p.draw(fb, stateFor(fb), PrimitiveMode::Lines, v, nullptr, 2, solid(1, 1, 1));
  EXPECT_GT(s.fragments, 0u);
  EXPECT_EQ(pixel8(fb, 4, 8)[0], 255);
  // A point beyond the far plane vanishes; with a clip distance < 0 too.
  Mesh pts;
  pts.add(0, 0, 2.0f, 1.0f).add(0.5f, 0.5f, 0.0f, 1.0f);
  std::vector<float> dist = {1, -1};
  Vertices pv = pts.vertices();
  pv.clipDistances = {dist.data(), 1, 1, 1};
  DrawState st = stateFor(fb);
  st.clipDistanceMask = 1;
  s = p.draw(fb, st, PrimitiveMode::Points, pv, nullptr, 2, solid(1, 1, 1));
  EXPECT_EQ(s.fragments, 0u);
}

TEST(Clip, DepthClampedTriangleThroughTheEyePlane) {
  // One vertex behind the eye: with depth clamp only w > 0 clips, and the visible part keeps
  // everything near clipping would have cut off.
  ClipVertex v[3] = {project(-0.2, -0.2, -0.5, 0), project(0.3, -0.2, -0.5, 1), project(0, 1, 2, 0.25)};
  auto count = [&](bool clamp) {
    Framebuffer fb(64, 64);
    Pipeline p(1);
    Mesh m(1);
    for (auto& c : v) m.add(float(c.c[0]), float(c.c[1]), float(c.c[2]), float(c.c[3]), {float(c.value)});
    DrawState st = stateFor(fb);
    st.depthClamp = clamp;
    st.depthTest = true;
    st.depthFunc = CompareFunc::Always;
    Vertices vx = m.vertices();
    DrawStats s = p.draw(fb, st, PrimitiveMode::Triangles, vx, nullptr, 3, varyingColor());
    std::vector<float> d(64 * 64);
    fb.readDepth(0, 0, 64, 64, d.data());
    for (float z : d) EXPECT_TRUE(z >= 0.0f && z <= 1.0f);
    return s.fragments;
  };
  uint64_t clipped = count(false), clamped = count(true);
  EXPECT_EQ(clipped, 0u);  // the whole triangle is nearer than the near plane
  EXPECT_GT(clamped, 500u);
}
