// Sampling: filters, wrap modes, border, mipmaps and LOD, shadow compare,
// cube faces, completeness, texelFetch and size queries.
#include <cmath>
#include <functional>
#include <tuple>
#include <utility>

#include "test_util.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {
namespace {

// A 2D RGBA32F texture whose texel (x, y) at level 0 is (x, y, level, 1).
void fill2D(Texture* t, int w, int h, int level = 0, GLint internal = GL_RGBA32F) {
  std::vector<float> px;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) px.insert(px.end(), {float(x), float(y), float(level), 1});
  ASSERT_EQ(t->image(t->target(), level, internal, w, h, 1, 0, GL_RGBA, GL_FLOAT, px.data()), GLenum(GL_NO_ERROR));
}

struct Lanes {
  std::vector<float> s, t, r, dref, lod, out[4];
  explicit Lanes(int n) : s(n), t(n), r(n), dref(n), lod(n) {
    for (auto& o : out) o.assign(n, -1);
  }
  SampleOutput output() { return SampleOutput{{out[0].data(), out[1].data(), out[2].data(), out[3].data()}}; }
};

glm::vec4 sampleAt(const Texture& tex, float s, float t, float lod = 0, bool withLod = true) {
  Lanes l(1);
  l.s[0] = s;
  l.t[0] = t;
  l.lod[0] = lod;
  SampleInput in;
  in.count = 1;
  in.coord[0] = l.s.data();
  in.coord[1] = l.t.data();
  if (withLod) in.lod = l.lod.data();
  tex.sample(in, l.output());
  return {l.out[0][0], l.out[1][0], l.out[2][0], l.out[3][0]};
}

void setFilters(Texture* t, GLenum min, GLenum mag) {
  t->parameteri(GL_TEXTURE_MIN_FILTER, GLint(min));
  t->parameteri(GL_TEXTURE_MAG_FILTER, GLint(mag));
}

TEST(Sample, Rgba8NearestAndLinear) {
  Texture t(GL_TEXTURE_2D);
  const uint8_t px[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  ASSERT_EQ(t.image(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px), GLenum(GL_NO_ERROR));
  setFilters(&t, GL_NEAREST, GL_NEAREST);
  test::expectNear(sampleAt(t, 0.25f, 0.25f), glm::vec4(1, 0, 0, 1));
  test::expectNear(sampleAt(t, 0.75f, 0.25f), glm::vec4(0, 1, 0, 1));
  test::expectNear(sampleAt(t, 0.25f, 0.75f), glm::vec4(0, 0, 1, 1));
  setFilters(&t, GL_LINEAR, GL_LINEAR);
  // RGBA8 filters in 8-bit fixed point as llvmpipe does: the centre weighs all four
  // texels equally: 255 * 1/2 -> 128 (rounded), 0 -> 0.
  test::expectNear(sampleAt(t, 0.5f, 0.5f), glm::vec4(128, 128, 128, 255) / 255.0f);
  // A texel centre returns that texel exactly.
  test::expectNear(sampleAt(t, 0.25f, 0.25f), glm::vec4(1, 0, 0, 1));
  // 3/8 across between texel 0 and 1 (weight 64/256): 255 - 64 = 191 and 64.
  test::expectNear(sampleAt(t, 0.375f, 0.25f), glm::vec4(191, 64, 0, 255) / 255.0f);
}

// Values measured on Mesa 22.3 llvmpipe with piglit's 2x2 white/black checkerboard
// (REPEAT, LINEAR): the 8-bit path differs from float filtering at these points.
TEST(Sample, Rgba8MatchesLlvmpipeFixedPoint) {
  Texture t(GL_TEXTURE_2D);
  const uint8_t px[16] = {255, 255, 255, 255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255, 255};
  t.image(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  setFilters(&t, GL_LINEAR, GL_LINEAR);
  const std::pair<float, int> measured[] = {{0.3f, 229}, {0.2999f, 229}, {0.33f, 214}, {0.27f, 245},
                                            {0.95f, 102}, {0.9f, 77}, {0.8f, 26}, {0.97f, 113}};
  for (auto [s, want] : measured) EXPECT_EQ(std::lround(sampleAt(t, s, 0.25f).x * 255), want) << "s = " << s;
  // CLAMP_TO_BORDER leaves the 8-bit path: float weights (border red, as piglit sets it).
  t.parameteri(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  const float red[4] = {1, 0, 0, 1};
  t.parameterfv(GL_TEXTURE_BORDER_COLOR, red);
  test::expectNear(sampleAt(t, 0.0f, 0.25f), glm::vec4(1, 0.5f, 0.5f, 1));  // measured: (255, 128, 128)
}

// Mesa 22.3 llvmpipe, piglit's miptree texture (8x8 RGBA8, level 1 green, level 2 blue),
// GL_LINEAR_MIPMAP_LINEAR: the level weight is truncated to 1/256.
TEST(Sample, Rgba8MipWeightMatchesLlvmpipe) {
  Texture t(GL_TEXTURE_2D);
  const uint8_t colors[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}};
  for (int l = 0; l < 4; ++l) {
    int n = 8 >> l;
    std::vector<uint8_t> px;
    for (int i = 0; i < n * n; ++i) px.insert(px.end(), colors[l], colors[l] + 4);
    t.image(GL_TEXTURE_2D, l, GL_RGBA, n, n, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  }
  setFilters(&t, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  const std::tuple<float, int, int> measured[] = {{3.2f, 93, 162}, {3.3f, 82, 173}, {2.9f, 122, 133}, {3.0f, 112, 143}};
  for (auto [rho, green, blue] : measured) {
    Lanes l(4);
    for (int i = 0; i < 4; ++i) {
      l.s[i] = 0.3f + float(i & 1) * rho / 8;
      l.t[i] = 0.6f + float(i >> 1) * rho / 8;
    }
    SampleInput in;
    in.count = 4;
    in.coord[0] = l.s.data();
    in.coord[1] = l.t.data();
    in.quads = true;
    t.sample(in, l.output());
    EXPECT_EQ(std::lround(l.out[1][0] * 255), green) << "rho = " << rho;
    EXPECT_EQ(std::lround(l.out[2][0] * 255), blue) << "rho = " << rho;
  }
}

TEST(Sample, IncompleteIsOpaqueBlack) {
  Texture t(GL_TEXTURE_2D);
  fill2D(&t, 4, 4);
  // Default min filter needs mipmaps: incomplete.
  EXPECT_FALSE(t.complete());
  test::expectNear(sampleAt(t, 0.5f, 0.5f), glm::vec4(0, 0, 0, 1));
  t.parameteri(GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  EXPECT_TRUE(t.complete());
  Texture empty(GL_TEXTURE_2D);
  EXPECT_FALSE(empty.complete());
}

TEST(Sample, WrapModesNearest) {
  Texture t(GL_TEXTURE_2D);
  fill2D(&t, 4, 1);
  setFilters(&t, GL_NEAREST, GL_NEAREST);
  auto x = [&](float s) { return sampleAt(t, s, 0.5f).x; };
  t.parameteri(GL_TEXTURE_WRAP_S, GL_REPEAT);
  EXPECT_EQ(x(1.1f), 0);
  EXPECT_EQ(x(-0.1f), 3);
  EXPECT_EQ(x(1.0f), 0);
  t.parameteri(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  EXPECT_EQ(x(1.5f), 3);
  EXPECT_EQ(x(-2), 0);
  t.parameteri(GL_TEXTURE_WRAP_S, GL_CLAMP);
  EXPECT_EQ(x(1.0f), 3);
  t.parameteri(GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
  EXPECT_EQ(x(1.1f), 3);  // mirrored: 1.1 -> 0.9
  EXPECT_EQ(x(1.9f), 0);
  EXPECT_EQ(x(-0.1f), 0);
  t.parameteri(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  const float border[4] = {0.25f, 0.5f, 0.75f, 1};
  t.parameterfv(GL_TEXTURE_BORDER_COLOR, border);
  test::expectNear(sampleAt(t, 1.2f, 0.5f), glm::vec4(0.25f, 0.5f, 0.75f, 1));
  EXPECT_EQ(x(0.9f), 3);
}

TEST(Sample, WrapModesLinearAtEdges) {
  Texture t(GL_TEXTURE_2D);
  fill2D(&t, 4, 1);
  setFilters(&t, GL_LINEAR, GL_LINEAR);
  t.parameteri(GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  auto x = [&](float s) { return sampleAt(t, s, 0.5f).x; };
  t.parameteri(GL_TEXTURE_WRAP_S, GL_REPEAT);
  EXPECT_NEAR(x(0.0f), 1.5f, 1e-6);  // halfway between texel 3 and texel 0
  t.parameteri(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  EXPECT_NEAR(x(0.0f), 0.0f, 1e-6);
  EXPECT_NEAR(x(1.0f), 3.0f, 1e-6);
  t.parameteri(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  const float border[4] = {10, 10, 10, 10};  // clamped to 1 by GL 2.1
  t.parameterfv(GL_TEXTURE_BORDER_COLOR, border);
  EXPECT_NEAR(x(0.0f), 0.5f, 1e-6);  // texel 0 (0) and the border (1), half each
  t.parameteri(GL_TEXTURE_WRAP_S, GL_CLAMP);
  EXPECT_NEAR(x(-3.0f), 0.5f, 1e-6);  // GL_CLAMP blends with the border at the edge
  t.parameteri(GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
  EXPECT_NEAR(x(0.0f), 0.0f, 1e-6);
}

TEST(Sample, MipmapSelection) {
  Texture t(GL_TEXTURE_2D);
  fill2D(&t, 8, 8, 0);
  fill2D(&t, 4, 4, 1);
  fill2D(&t, 2, 2, 2);
  EXPECT_FALSE(t.complete());  // the 1x1 level is missing
  fill2D(&t, 1, 1, 3);
  EXPECT_TRUE(t.complete());
  auto level = [&](float lod) { return sampleAt(t, 0.5f, 0.5f, lod).z; };
  setFilters(&t, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
  EXPECT_EQ(level(0.49f), 0);
  EXPECT_EQ(level(0.5f), 1);  // halves round up, as llvmpipe does
  EXPECT_EQ(level(1.49f), 1);
  EXPECT_EQ(level(1.4f), 1);
  EXPECT_EQ(level(2.6f), 3);
  EXPECT_EQ(level(10), 3);
  setFilters(&t, GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST);
  EXPECT_NEAR(level(1.25f), 1.25f, 1e-6);
  EXPECT_NEAR(level(2.75f), 2.75f, 1e-6);
  EXPECT_EQ(level(3.5f), 3);
  // Base/max level and LOD clamps.
  t.parameteri(GL_TEXTURE_MAX_LEVEL, 1);
  EXPECT_EQ(level(3), 1);
  t.parameteri(GL_TEXTURE_MAX_LEVEL, 1000);
  const float minLod = 2;
  t.parameterfv(GL_TEXTURE_MIN_LOD, &minLod);
  EXPECT_NEAR(level(0.5f), 2.0f, 1e-6);
  const float m = -1000;
  t.parameterfv(GL_TEXTURE_MIN_LOD, &m);
  const float bias = 1;
  t.parameterfv(GL_TEXTURE_LOD_BIAS, &bias);
  EXPECT_NEAR(level(0.5f), 1.5f, 1e-6);
}

TEST(Sample, LodFromDerivatives) {
  Texture t(GL_TEXTURE_2D);
  fill2D(&t, 16, 16, 0);
  fill2D(&t, 8, 8, 1);
  fill2D(&t, 4, 4, 2);
  fill2D(&t, 2, 2, 3);
  fill2D(&t, 1, 1, 4);
  setFilters(&t, GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST);
  // One quad whose s steps by 4 texels per pixel and t by 1: rho = 4, lambda = 2.
  Lanes l(4);
  for (int i = 0; i < 4; ++i) {
    l.s[i] = 0.5f + float(i & 1) * (4.0f / 16);
    l.t[i] = 0.5f + float(i >> 1) * (1.0f / 16);
  }
  SampleInput in;
  in.count = 4;
  in.coord[0] = l.s.data();
  in.coord[1] = l.t.data();
  in.quads = true;
  t.sample(in, l.output());
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(l.out[2][i], 2.0f, 1e-5) << "lane " << i;
  // Explicit derivatives: |(3, 4)| texels = 5 -> lambda = log2(5) = 2.32, which llvmpipe
  // approximates piecewise linearly: 0.5 * (4 + 25/16 - 1) = 2.28125.
  std::vector<float> dsdx(1, 3.0f / 16), dtdx(1, 4.0f / 16), zero(1, 0);
  Lanes one(1);
  one.s[0] = one.t[0] = 0.5f;
  SampleInput g;
  g.count = 1;
  g.coord[0] = one.s.data();
  g.coord[1] = one.t.data();
  g.dPdx[0] = dsdx.data();
  g.dPdx[1] = dtdx.data();
  g.dPdy[0] = zero.data();
  g.dPdy[1] = zero.data();
  t.sample(g, one.output());
  EXPECT_NEAR(one.out[2][0], 2.28125f, 1e-5);
  // The texture unit bias and the shader bias add.
  g.unitLodBias = 0.5f;
  std::vector<float> b(1, 0.25f);
  g.bias = b.data();
  t.sample(g, one.output());
  EXPECT_NEAR(one.out[2][0], 2.28125f + 0.75f, 1e-5);
  // Vertex-shader style: no derivatives and no lod is level 0.
  SampleInput v;
  v.count = 1;
  v.coord[0] = one.s.data();
  v.coord[1] = one.t.data();
  t.sample(v, one.output());
  EXPECT_EQ(one.out[2][0], 0.0f);
}

TEST(Sample, MagnificationUsesMagFilter) {
  Texture t(GL_TEXTURE_2D);
  fill2D(&t, 2, 1);
  fill2D(&t, 1, 1, 1);
  setFilters(&t, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR);
  EXPECT_NEAR(sampleAt(t, 0.5f, 0.5f, -1).x, 0.5f, 1e-6);  // linear between texels 0 and 1
  EXPECT_NEAR(sampleAt(t, 0.4f, 0.5f, 0.2f).x, 0.0f, 1e-6);  // minified: nearest in level 0
}

TEST(Sample, ShadowCompare) {
  Texture t(GL_TEXTURE_2D);
  const float d[4] = {0.2f, 0.4f, 0.6f, 0.8f};
  ASSERT_EQ(t.image(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, 2, 2, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d),
            GLenum(GL_NO_ERROR));
  setFilters(&t, GL_NEAREST, GL_NEAREST);
  // Without compare: the depth value per GL_DEPTH_TEXTURE_MODE (LUMINANCE).
  test::expectNear(sampleAt(t, 0.25f, 0.25f), glm::vec4(0.2f, 0.2f, 0.2f, 1));
  t.parameteri(GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
  test::expectNear(sampleAt(t, 0.25f, 0.25f), glm::vec4(0, 0, 0, 0.2f));
  t.parameteri(GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
  t.parameteri(GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  EXPECT_EQ(t.baseFormat(), GLenum(GL_INTENSITY));
  auto shadow = [&](float s, float tt, float ref) {
    Lanes l(1);
    l.s[0] = s;
    l.t[0] = tt;
    l.dref[0] = ref;
    SampleInput in;
    in.count = 1;
    in.coord[0] = l.s.data();
    in.coord[1] = l.t.data();
    in.dref = l.dref.data();
    t.sample(in, l.output());
    return l.out[3][0];
  };
  EXPECT_EQ(shadow(0.25f, 0.25f, 0.1f), 1.0f);  // LEQUAL: 0.1 <= 0.2
  EXPECT_EQ(shadow(0.25f, 0.25f, 0.3f), 0.0f);
  t.parameteri(GL_TEXTURE_COMPARE_FUNC, GL_GREATER);
  EXPECT_EQ(shadow(0.25f, 0.25f, 0.3f), 1.0f);
  t.parameteri(GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  // Linear: compare each texel, then filter: at the centre, refs 0.5 pass for 0.6 and 0.8.
  setFilters(&t, GL_LINEAR, GL_LINEAR);
  EXPECT_NEAR(shadow(0.5f, 0.5f, 0.5f), 0.5f, 1e-6);
  // Projective: coordinates and reference divided by q.
  Lanes l(1);
  l.s[0] = 0.5f;
  l.t[0] = 0.5f;
  l.dref[0] = 0.3f;  // 0.15 after the division passes against 0.2; 0.3 would not
  std::vector<float> q(1, 2.0f);
  SampleInput in;
  in.count = 1;
  in.coord[0] = l.s.data();
  in.coord[1] = l.t.data();
  in.dref = l.dref.data();
  in.proj = q.data();
  setFilters(&t, GL_NEAREST, GL_NEAREST);
  t.sample(in, l.output());
  EXPECT_EQ(l.out[0][0], 1.0f);  // texel (0, 0): depth 0.2
}

TEST(Sample, CubeFaceSelection) {
  Texture t(GL_TEXTURE_CUBE_MAP);
  for (int f = 0; f < 6; ++f) {
    // Face f, 2x2: texel (x, y) = (f, x, y, 1).
    std::vector<float> px;
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) px.insert(px.end(), {float(f), float(x), float(y), 1});
    ASSERT_EQ(t.image(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA32F, 2, 2, 1, 0, GL_RGBA, GL_FLOAT, px.data()),
              GLenum(GL_NO_ERROR));
  }
  setFilters(&t, GL_NEAREST, GL_NEAREST);
  EXPECT_TRUE(t.complete());
  auto at = [&](float x, float y, float z) {
    Lanes l(1);
    l.s[0] = x;
    l.t[0] = y;
    l.r[0] = z;
    SampleInput in;
    in.count = 1;
    in.coord[0] = l.s.data();
    in.coord[1] = l.t.data();
    in.coord[2] = l.r.data();
    t.sample(in, l.output());
    return glm::vec3(l.out[0][0], l.out[1][0], l.out[2][0]);
  };
  // +X: sc = -z, tc = -y. Direction (1, 0.5, 0.5): s = (1 - 0.5)/2 = 0.25, t = 0.25.
  test::expectNear(at(1, 0.5f, 0.5f), glm::vec3(0, 0, 0));
  test::expectNear(at(1, -0.5f, -0.5f), glm::vec3(0, 1, 1));
  // -X: sc = +z.
  test::expectNear(at(-1, -0.5f, 0.5f), glm::vec3(1, 1, 1));
  // +Y: sc = x, tc = z.
  test::expectNear(at(0.5f, 1, -0.5f), glm::vec3(2, 1, 0));
  // -Y: tc = -z.
  test::expectNear(at(0.5f, -1, -0.5f), glm::vec3(3, 1, 1));
  // +Z: sc = x, tc = -y.
  test::expectNear(at(-0.5f, 0.5f, 1), glm::vec3(4, 0, 0));
  // -Z: sc = -x.
  test::expectNear(at(-0.5f, 0.5f, -1), glm::vec3(5, 1, 0));
}

TEST(Sample, CubeIncompleteWhenFacesDiffer) {
  Texture t(GL_TEXTURE_CUBE_MAP);
  std::vector<float> px(16 * 4, 1.0f);
  for (int f = 0; f < 6; ++f)
    t.image(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA32F, f == 3 ? 4 : 2, f == 3 ? 4 : 2, 1, 0, GL_RGBA,
            GL_FLOAT, px.data());
  setFilters(&t, GL_NEAREST, GL_NEAREST);
  EXPECT_FALSE(t.complete());
}

TEST(Sample, FetchAndSize) {
  Texture t(GL_TEXTURE_2D);
  fill2D(&t, 4, 2, 0);
  fill2D(&t, 2, 1, 1);
  fill2D(&t, 1, 1, 2);
  int w, h, d;
  t.size(0, &w, &h, &d);
  EXPECT_EQ(w, 4);
  EXPECT_EQ(h, 2);
  EXPECT_EQ(d, 1);
  t.size(1, &w, &h, &d);
  EXPECT_EQ(w, 2);
  EXPECT_EQ(h, 1);
  t.size(5, &w, &h, &d);
  EXPECT_EQ(w, 0);
  std::vector<int32_t> x = {3, 1, 4}, y = {1, 0, 0}, lod = {0, 1, 0};
  std::vector<float> out[4];
  for (auto& o : out) o.assign(3, -1);
  FetchInput in;
  in.count = 3;
  in.coord[0] = x.data();
  in.coord[1] = y.data();
  in.lod = lod.data();
  t.fetch(in, SampleOutput{{out[0].data(), out[1].data(), out[2].data(), out[3].data()}});
  EXPECT_EQ(out[0][0], 3);
  EXPECT_EQ(out[1][0], 1);
  EXPECT_EQ(out[0][1], 1);
  EXPECT_EQ(out[2][1], 1);  // level 1
  EXPECT_EQ(out[3][2], 0);  // out of range: zero
}

TEST(Sample, GenerateMipmapAveragesTexels) {
  Texture t(GL_TEXTURE_2D);
  const uint8_t px[16] = {255, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 255, 255};
  t.image(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  ASSERT_EQ(t.generateMipmap(), GLenum(GL_NO_ERROR));
  EXPECT_TRUE(t.complete());
  const TextureLevel& l1 = t.level(0, 1);
  ASSERT_EQ(l1.width, 1);
  // (255 + 0 + 0 + 0) / 4 = 63.75 -> 64 at 8 bits.
  EXPECT_NEAR(l1.texel(0, 0, 0)[0], 64 / 255.0f, 1e-6);
  EXPECT_NEAR(l1.texel(0, 0, 0)[2], 64 / 255.0f, 1e-6);
  EXPECT_EQ(l1.texel(0, 0, 0)[3], 1.0f);
  Texture empty(GL_TEXTURE_2D);
  EXPECT_EQ(empty.generateMipmap(), GLenum(GL_INVALID_OPERATION));
}

// sRGB textures are converted to linear before filtering (GL 2.1 section 3.8.15): halfway between
// an encoding of 0 and one of 255 is the linear 0.5 (filtering the encodings and then converting
// would give 0.2140), by NEAREST the texels' linear values; and not in llvmpipe's 8-bit steps.
TEST(Sample, SrgbIsLinearBeforeFiltering) {
  Texture t(GL_TEXTURE_2D);
  const uint8_t px[8] = {0, 128, 255, 64, 255, 128, 0, 192};
  ASSERT_EQ(t.image(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, 2, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px), GLenum(GL_NO_ERROR));
  setFilters(&t, GL_NEAREST, GL_NEAREST);
  test::expectNear(sampleAt(t, 0.25f, 0.5f), glm::vec4(0, 0.2158605001f, 1, 64 / 255.0f));
  setFilters(&t, GL_LINEAR, GL_LINEAR);
  // 3/8 of the way from texel 0 to texel 1 (u = 0.4375 * 2 - 0.5 = 0.375): linear weights of the
  // linear values: red 0.375, green 0.2158605, blue 0.625, alpha (64 + 0.375 * 128) / 255.
  test::expectNear(sampleAt(t, 0.4375f, 0.5f), glm::vec4(0.375f, 0.2158605001f, 0.625f, 112 / 255.0f));
  test::expectNear(sampleAt(t, 0.5f, 0.5f), glm::vec4(0.5f, 0.2158605001f, 0.5f, 128 / 255.0f));
}

// glGenerateMipmap of an sRGB image averages linear values and stores the nearest encoding:
// (0 + 1) / 2 = 0.5 -> 188 (not the average 128 of the encodings), whose linear value is
// 0.5028864580.
TEST(Sample, SrgbMipmapsAverageLinearValues) {
  Texture t(GL_TEXTURE_2D);
  const uint8_t px[8] = {0, 0, 0, 255, 255, 255, 255, 255};
  ASSERT_EQ(t.image(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, 2, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px), GLenum(GL_NO_ERROR));
  ASSERT_EQ(t.generateMipmap(), GLenum(GL_NO_ERROR));
  const float* texel = t.level(0, 1).texel(0, 0, 0);
  EXPECT_NEAR(texel[0], 0.5028864580f, 1e-6f);
  EXPECT_NEAR(texel[2], 0.5028864580f, 1e-6f);
  EXPECT_EQ(texel[3], 1.0f);
  EXPECT_EQ(int(linearToSrgb(texel[1])), 188);
}

}  // namespace
}  // namespace vgpu::builtins
