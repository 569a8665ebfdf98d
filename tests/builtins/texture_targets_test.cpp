// 1D and 3D textures, trilinear mipmapping, mipmap generation rules, cube
// LOD, completeness corner cases and parameter validation.
#include <cmath>

#include "test_util.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {
namespace {

struct Out {
  std::vector<float> c[4];
  explicit Out(int n) {
    for (auto& v : c) v.assign(size_t(n), -1);
  }
  SampleOutput get() { return SampleOutput{{c[0].data(), c[1].data(), c[2].data(), c[3].data()}}; }
  glm::vec4 at(int i) const { return {c[0][i], c[1][i], c[2][i], c[3][i]}; }
};

glm::vec4 sample1(const Texture& t, glm::vec3 coord, const float* lod = nullptr, const float* proj = nullptr) {
  float s = coord.x, tt = coord.y, r = coord.z;
  SampleInput in;
  in.count = 1;
  in.coord[0] = &s;
  in.coord[1] = &tt;
  in.coord[2] = &r;
  in.lod = lod;
  in.proj = proj;
  Out o(1);
  t.sample(in, o.get());
  return o.at(0);
}

void nearest(Texture* t) {
  t->parameteri(GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  t->parameteri(GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

TEST(Texture1D, IgnoresTAndProjectsByQ) {
  Texture t(GL_TEXTURE_1D);
  const float px[4 * 4] = {0, 0, 0, 1, 1, 0, 0, 1, 2, 0, 0, 1, 3, 0, 0, 1};
  ASSERT_EQ(t.image(GL_TEXTURE_1D, 0, GL_RGBA32F, 4, 7, 9, 0, GL_RGBA, GL_FLOAT, px), GLenum(GL_NO_ERROR));
  EXPECT_EQ(t.level(0, 0).height, 1);  // height and depth are 1 for a 1D image
  nearest(&t);
  EXPECT_EQ(sample1(t, {0.6f, 123, 0}).x, 2);
  const float q = 2;
  EXPECT_EQ(sample1(t, {1.2f, 0, 0}, nullptr, &q).x, 2);  // 1.2 / 2 = 0.6
  t.parameteri(GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  t.parameteri(GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  t.parameteri(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  EXPECT_NEAR(sample1(t, {0.5f, 0, 0}).x, 1.5f, 1e-6);
}

TEST(Texture3D, TrilinearAndWrapR) {
  Texture t(GL_TEXTURE_3D);
  std::vector<float> px;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) px.insert(px.end(), {float(x), float(y), float(z), 1});
  ASSERT_EQ(t.image(GL_TEXTURE_3D, 0, GL_RGBA32F, 2, 2, 2, 0, GL_RGBA, GL_FLOAT, px.data()), GLenum(GL_NO_ERROR));
  nearest(&t);
  test::expectNear(sample1(t, {0.75f, 0.25f, 0.75f}), glm::vec4(1, 0, 1, 1));
  t.parameteri(GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  t.parameteri(GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  t.parameteri(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  t.parameteri(GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  t.parameteri(GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  test::expectNear(sample1(t, {0.5f, 0.5f, 0.5f}), glm::vec4(0.5f, 0.5f, 0.5f, 1));
  test::expectNear(sample1(t, {0.5f, 0.5f, 0.625f}), glm::vec4(0.5f, 0.5f, 0.75f, 1));
  t.parameteri(GL_TEXTURE_WRAP_R, GL_REPEAT);
  // r = 0: halfway between slice 1 (wrapped from -1) and slice 0.
  EXPECT_NEAR(sample1(t, {0.5f, 0.5f, 0.0f}).z, 0.5f, 1e-6);
}

TEST(Texture3D, GeneratedMipmapsHalveEveryAxis) {
  Texture t(GL_TEXTURE_3D);
  std::vector<float> px(4 * 4 * 2 * 4, 0.5f);
  ASSERT_EQ(t.image(GL_TEXTURE_3D, 0, GL_RGBA32F, 4, 4, 2, 0, GL_RGBA, GL_FLOAT, px.data()), GLenum(GL_NO_ERROR));
  ASSERT_EQ(t.generateMipmap(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(t.level(0, 1).depth, 1);
  EXPECT_EQ(t.level(0, 2).width, 1);
  EXPECT_TRUE(t.complete());
}

TEST(Mipmaps, LinearMipmapLinearBlendsLevels) {
  Texture t(GL_TEXTURE_2D);
  // Level 0 all 0, level 1 all 1, level 2 all 2 (in red).
  for (int l = 0; l < 3; ++l) {
    int n = 4 >> l;
    std::vector<float> px(size_t(n * n * 4), float(l));
    ASSERT_EQ(t.image(GL_TEXTURE_2D, l, GL_RGBA32F, n, n, 1, 0, GL_RGBA, GL_FLOAT, px.data()), GLenum(GL_NO_ERROR));
  }
  t.parameteri(GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  float lod = 1.25f;
  EXPECT_NEAR(sample1(t, {0.3f, 0.7f, 0}, &lod).x, 1.25f, 1e-6);
  lod = 0.45f;
  t.parameteri(GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  EXPECT_EQ(sample1(t, {0.3f, 0.7f, 0}, &lod).x, 0);
  lod = 0.6f;
  EXPECT_EQ(sample1(t, {0.3f, 0.7f, 0}, &lod).x, 1);
  // Base level 1: level 1 is sampled for magnification and the chain is 1..2.
  t.parameteri(GL_TEXTURE_BASE_LEVEL, 1);
  lod = -1;
  EXPECT_EQ(sample1(t, {0.3f, 0.7f, 0}, &lod).x, 1);
  lod = 5;
  EXPECT_EQ(sample1(t, {0.3f, 0.7f, 0}, &lod).x, 2);
  // Base level above max level: incomplete.
  t.parameteri(GL_TEXTURE_MAX_LEVEL, 0);
  EXPECT_FALSE(t.complete());
}

TEST(Mipmaps, MismatchedLevelMakesIncomplete) {
  Texture t(GL_TEXTURE_2D);
  std::vector<float> px(64, 0);
  t.image(GL_TEXTURE_2D, 0, GL_RGBA32F, 2, 2, 1, 0, GL_RGBA, GL_FLOAT, px.data());
  t.image(GL_TEXTURE_2D, 1, GL_RGBA8, 1, 1, 1, 0, GL_RGBA, GL_FLOAT, px.data());
  EXPECT_FALSE(t.complete());  // internal formats differ
  t.image(GL_TEXTURE_2D, 1, GL_RGBA32F, 2, 2, 1, 0, GL_RGBA, GL_FLOAT, px.data());
  EXPECT_FALSE(t.complete());  // wrong size
  t.image(GL_TEXTURE_2D, 1, GL_RGBA32F, 1, 1, 1, 0, GL_RGBA, GL_FLOAT, px.data());
  EXPECT_TRUE(t.complete());
  // Redefining level 0 larger makes the chain incomplete again.
  t.image(GL_TEXTURE_2D, 0, GL_RGBA32F, 4, 4, 1, 0, GL_RGBA, GL_FLOAT, px.data());
  EXPECT_FALSE(t.complete());
}

TEST(Mipmaps, NonPowerOfTwoGeneration) {
  Texture t(GL_TEXTURE_2D);
  // 3x1 ramp: generated level 1 is 1x1, sampled at the centre of the 3 texels.
  const float px[12] = {0, 0, 0, 1, 0.5f, 0, 0, 1, 1, 0, 0, 1};
  t.image(GL_TEXTURE_2D, 0, GL_RGBA32F, 3, 1, 1, 0, GL_RGBA, GL_FLOAT, px);
  ASSERT_EQ(t.generateMipmap(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(t.level(0, 1).width, 1);
  EXPECT_NEAR(t.level(0, 1).texel(0, 0, 0)[0], 0.5f, 1e-6);
  EXPECT_TRUE(t.complete());
}

TEST(Mipmaps, AutoGenerateOnBaseLevelUpload) {
  Texture t(GL_TEXTURE_2D);
  t.parameteri(GL_GENERATE_MIPMAP, GL_TRUE);
  const uint8_t px[16] = {255, 255, 255, 255, 0, 0, 0, 0, 0, 0, 0, 0, 255, 255, 255, 255};
  t.image(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_TRUE(t.complete());
  EXPECT_NEAR(t.level(0, 1).texel(0, 0, 0)[0], 128 / 255.0f, 1e-6);  // 127.5 rounds to 128
}

TEST(CubeMap, QuadLodUsesOneFace) {
  Texture t(GL_TEXTURE_CUBE_MAP);
  for (int l = 0; l < 4; ++l) {
    int n = 8 >> l;
    std::vector<float> px(size_t(n * n * 4), float(l));
    for (int f = 0; f < 6; ++f)
      ASSERT_EQ(t.image(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, l, GL_RGBA32F, n, n, 1, 0, GL_RGBA, GL_FLOAT, px.data()),
                GLenum(GL_NO_ERROR));
  }
  t.parameteri(GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_LINEAR);
  EXPECT_TRUE(t.complete());
  // Directions around +Z; x steps 0.5 per pixel -> s steps 0.25 -> 2 texels at 8: lambda = 1.
  float x[4], y[4], z[4];
  for (int i = 0; i < 4; ++i) {
    x[i] = float(i & 1) * 0.5f;
    y[i] = float(i >> 1) * 0.125f;
    z[i] = 1;
  }
  SampleInput in;
  in.count = 4;
  in.coord[0] = x;
  in.coord[1] = y;
  in.coord[2] = z;
  in.quads = true;
  Out o(4);
  t.sample(in, o.get());
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(o.c[0][i], 1.0f, 1e-5) << i;
}

TEST(TextureParams, Validation) {
  Texture t(GL_TEXTURE_2D);
  EXPECT_EQ(t.parameteri(GL_TEXTURE_MIN_FILTER, GL_REPEAT), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(t.parameteri(GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(t.parameteri(GL_TEXTURE_WRAP_S, GL_NEAREST), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(t.parameteri(GL_TEXTURE_BASE_LEVEL, -1), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(t.parameteri(GL_TEXTURE_COMPARE_FUNC, GL_ONE), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(t.parameteri(GL_DEPTH_TEXTURE_MODE, GL_RGBA), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(t.parameteri(0x1234, 0), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(t.parameteri(GL_TEXTURE_WRAP_R, GL_MIRRORED_REPEAT), GLenum(GL_NO_ERROR));
  EXPECT_EQ(t.sampler().wrapR, GLenum(GL_MIRRORED_REPEAT));
  const float f[4] = {float(GL_CLAMP_TO_BORDER), 0, 0, 0};
  EXPECT_EQ(t.parameterfv(GL_TEXTURE_WRAP_T, f), GLenum(GL_NO_ERROR));
  EXPECT_EQ(t.sampler().wrapT, GLenum(GL_CLAMP_TO_BORDER));
  const float lods[1] = {2.5f};
  t.parameterfv(GL_TEXTURE_MAX_LOD, lods);
  EXPECT_EQ(t.sampler().maxLod, 2.5f);
}

TEST(DepthTexture, BorderTakesPartInCompare) {
  Texture t(GL_TEXTURE_2D);
  const float d[1] = {0.5f};
  t.image(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 1, 1, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d);
  nearest(&t);
  t.parameteri(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  t.parameteri(GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  const float border[4] = {1, 0, 0, 0};
  t.parameterfv(GL_TEXTURE_BORDER_COLOR, border);
  float s = 2, tt = 0.5f, ref = 0.75f;
  SampleInput in;
  in.count = 1;
  in.coord[0] = &s;
  in.coord[1] = &tt;
  in.dref = &ref;
  Out o(1);
  t.sample(in, o.get());
  EXPECT_EQ(o.c[0][0], 1.0f);  // 0.75 <= border depth 1
  s = 0.5f;
  t.sample(in, o.get());
  EXPECT_EQ(o.c[0][0], 0.0f);  // 0.75 > 0.5
  // References outside [0, 1] are clamped for fixed-point depth: 1.5 -> 1 <= 1 passes at the border.
  s = 2;
  ref = 1.5f;
  t.sample(in, o.get());
  EXPECT_EQ(o.c[0][0], 1.0f);
}

}  // namespace
}  // namespace vgpu::builtins
