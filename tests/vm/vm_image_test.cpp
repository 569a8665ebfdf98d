// Derivatives from the quad and image instructions through a recording Environment.
#include <cmath>

#include "vm_test_util.h"

using namespace vmtest;
using vgpu::vm::TexOp;
using vgpu::vm::TextureRequest;

namespace {

// Returns (coord0, coord1, dPdx0 or lod, unit) per lane and remembers the last request.
struct FakeEnv : vgpu::vm::Environment {
  std::vector<TextureRequest> seen;
  void texture(const TextureRequest& q) override {
    seen.push_back(q);
    for (int l = 0; l < kLanes; l++) {
      if (!(q.mask >> l & 1)) continue;
      float c0 = q.coord ? q.coord[l] : 0, c1 = q.coord && q.coordComponents > 1 ? q.coord[kLanes + l] : 0;
      float z = q.dPdx ? q.dPdx[l] : (q.lod ? q.lod[l] : -1.0f);
      if (q.op == TexOp::SampleBias) z = q.lod[l];
      if (q.shadow && q.dref) z = q.dref[l];
      if (q.op == TexOp::Fetch) { c0 = float(q.icoord[l]); c1 = float(q.icoord[kLanes + l]); z = q.ilod ? float(q.ilod[l]) : -1; }
      if (q.op == TexOp::QuerySize) {
        q.result[l] = uint32_t(64 + q.unit[l]);
        q.result[kLanes + l] = uint32_t(32 + (q.ilod ? q.ilod[l] : 0));
        continue;
      }
      q.result[l] = bits(c0);
      q.result[kLanes + l] = bits(c1);
      q.result[2 * kLanes + l] = bits(z);
      q.result[3 * kLanes + l] = bits(float(q.unit[l]));
    }
  }
};

}  // namespace

TEST(VmImage, DerivativesInsideQuads) {
  std::string err;
  auto p = loadFS(R"(#version 400
#extension GL_ARB_derivative_control : enable
in vec2 pos;
out vec4 color;
void main() {
  float f = pos.x * pos.x + 3.0 * pos.y;
  color = vec4(dFdx(f), dFdy(f), fwidth(f), dFdxFine(f) + dFdyCoarse(f));
})", &err, 400);
  ASSERT_TRUE(p) << err;
  Runner r(p);
  // 16 quads in a row; quad q covers pixels (2q, 0)..(2q+1, 1).
  auto px = [](int l) { return float((l / 4) * 2 + (l & 1)); };
  auto py = [](int l) { return float((l >> 1) & 1); };
  for (int l = 0; l < kLanes; l++) {
    r.input("pos", 0, l, px(l));
    r.input("pos", 1, l, py(l));
  }
  auto res = r.run();
  ASSERT_TRUE(res.ok) << res.error;
  auto f = [&](int l) { return px(l) * px(l) + 3.0f * py(l); };
  for (int l = 0; l < kLanes; l++) {
    int q = l & ~3, row = l & 2, col = l & 1;
    float dxC = f(q + 1) - f(q), dyC = f(q + 2) - f(q);
    float dxF = f(q + row + 1) - f(q + row);
    EXPECT_FLOAT_EQ(r.out("color", 0, l), dxC) << l;
    EXPECT_FLOAT_EQ(r.out("color", 1, l), dyC) << l;
    EXPECT_FLOAT_EQ(r.out("color", 2, l), std::fabs(dxC) + std::fabs(dyC)) << l;
    EXPECT_FLOAT_EQ(r.out("color", 3, l), dxF + dyC) << l;
    (void)col;
  }
}

TEST(VmImage, SampleProjShadowAndDynamicSamplerIndex) {
  std::string err;
  auto p = loadFS(R"(
uniform sampler2D tex[3];
uniform sampler2DShadow sh;
varying vec4 tc;
varying float which;
void main() {
  vec4 a = texture2D(tex[int(which)], tc.xy);
  vec4 b = texture2DProj(tex[1], tc);
  vec4 c = shadow2D(sh, tc.xyz);
  vec4 d = texture2D(tex[0], tc.xy, 2.0);
  gl_FragData[0] = a; gl_FragData[1] = b; gl_FragData[2] = c; gl_FragData[3] = d;
})", &err);
  ASSERT_TRUE(p) << err;
  Runner r(p);
  FakeEnv env;
  r.exec().setEnvironment(&env);
  r.uniformI("tex", {5, 6, 7});
  r.uniformI("sh", {9});
  for (int l = 0; l < kLanes; l++) {
    float x = float(l % 2 + (l / 4) * 2), y = float((l >> 1) & 1);
    r.input("tc", 0, l, x * 0.5f);
    r.input("tc", 1, l, y * 0.25f);
    r.input("tc", 2, l, 0.75f);
    r.input("tc", 3, l, 2.0f);
    r.input("which", 0, l, float(l % 3));
  }
  auto res = r.run();
  ASSERT_TRUE(res.ok) << res.error;
  ASSERT_EQ(env.seen.size(), 4u);
  EXPECT_EQ(env.seen[0].op, TexOp::Sample);
  EXPECT_EQ(env.seen[1].op, TexOp::Sample);
  EXPECT_TRUE(env.seen[2].shadow);
  EXPECT_EQ(env.seen[3].op, TexOp::SampleBias);
  for (int l = 0; l < kLanes; l++) {
    float x = float(l % 2 + (l / 4) * 2) * 0.5f, y = float((l >> 1) & 1) * 0.25f;
    EXPECT_FLOAT_EQ(r.out("gl_FragData", 0, l), x);
    EXPECT_FLOAT_EQ(r.out("gl_FragData", 1, l), y);
    EXPECT_FLOAT_EQ(r.out("gl_FragData", 2, l), 0.5f);  // d(tc.x)/dx within the quad
    EXPECT_FLOAT_EQ(r.out("gl_FragData", 3, l), float(5 + l % 3));
    // Proj: coordinates divided by q = 2, derivatives of the projected ones.
    EXPECT_FLOAT_EQ(r.out("gl_FragData", 4, l), x / 2);
    EXPECT_FLOAT_EQ(r.out("gl_FragData", 5, l), y / 2);
    EXPECT_FLOAT_EQ(r.out("gl_FragData", 6, l), 0.25f);
    EXPECT_FLOAT_EQ(r.out("gl_FragData", 7, l), 6.0f);
    // Shadow: dref is tc.z, result is the scalar compare (component 0 broadcast by glslang).
    EXPECT_FLOAT_EQ(r.out("gl_FragData", 8, l), x);
    EXPECT_FLOAT_EQ(r.out("gl_FragData", 14, l), 2.0f);  // d.z = bias
  }
}

TEST(VmImage, VertexLodFetchAndSize) {
  std::string err;
  auto p = loadVS(R"(#version 130
uniform sampler2D t;
in vec2 uv;
out vec4 a; out vec4 b; out vec4 c; out vec4 d;
void main() {
  a = textureLod(t, uv, 3.0);
  b = texture(t, uv);                        // vertex stage: base level
  c = texelFetch(t, ivec2(uv), int(uv.x));
  ivec2 sz = textureSize(t, 1);
  d = vec4(sz, 0.0, 0.0);
  gl_Position = vec4(0.0);
})", &err, 130);
  ASSERT_TRUE(p) << err;
  Runner r(p);
  FakeEnv env;
  r.exec().setEnvironment(&env);
  r.uniformI("t", {4});
  for (int l = 0; l < kLanes; l++) {
    r.input("uv", 0, l, float(l % 5));
    r.input("uv", 1, l, float(l % 7));
  }
  auto res = r.run();
  ASSERT_TRUE(res.ok) << res.error;
  ASSERT_EQ(env.seen.size(), 4u);
  EXPECT_EQ(env.seen[0].op, TexOp::SampleLod);
  EXPECT_EQ(env.seen[1].op, TexOp::SampleLod);
  EXPECT_EQ(env.seen[2].op, TexOp::Fetch);
  EXPECT_EQ(env.seen[3].op, TexOp::QuerySize);
  for (int l = 0; l < kLanes; l++) {
    EXPECT_FLOAT_EQ(r.out("a", 2, l), 3.0f);
    EXPECT_FLOAT_EQ(r.out("b", 2, l), 0.0f);
    EXPECT_FLOAT_EQ(r.out("c", 0, l), float(l % 5));
    EXPECT_FLOAT_EQ(r.out("c", 1, l), float(l % 7));
    EXPECT_FLOAT_EQ(r.out("c", 2, l), float(l % 5));
    EXPECT_FLOAT_EQ(r.out("d", 0, l), 68.0f);
    EXPECT_FLOAT_EQ(r.out("d", 1, l), 33.0f);
  }
}
