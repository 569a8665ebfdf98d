// Derived gl_* uniforms against hand-computed values, and the uniform table's
// change tracking.
#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "test_util.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {
namespace {

std::vector<float> eval(const GLState& s, const std::string& name, int arraySize = 1) {
  BuiltinUniform u;
  std::string error;
  EXPECT_TRUE(BuiltinUniform::resolve(name, arraySize, &u, &error)) << error;
  std::vector<float> out(size_t(u.scalars()), -999.0f);
  u.evaluate(s, out.data());
  return out;
}

void expectValues(const std::vector<float>& got, const std::vector<float>& want, float eps = 1e-5f) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], eps) << "scalar " << i;
}

TEST(Uniforms, NormalMatrixAndScale) {
  GLState s;
  s.Scalef(2, 4, 0.5f);
  // transpose(inverse(diag(2,4,0.5))) = diag(0.5, 0.25, 2)
  expectValues(eval(s, "gl_NormalMatrix"), {0.5f, 0, 0, 0, 0.25f, 0, 0, 0, 2});
  // Third row of the inverse is (0, 0, 2): f = 1/2.
  expectValues(eval(s, "gl_NormalScale"), {0.5f});
  s.LoadIdentity();
  s.Rotatef(90, 0, 0, 1);
  s.Scalef(3, 3, 3);
  // Rotation R times uniform 3: normal matrix = R / 3; rescale factor 3.
  expectValues(eval(s, "gl_NormalMatrix"), {0, 1.0f / 3, 0, -1.0f / 3, 0, 0, 0, 0, 1.0f / 3});
  expectValues(eval(s, "gl_NormalScale"), {3});
}

// The expected matrices are worked out by hand (column-major, as GL stores them):
// MV = T(1, 2, 3) S(2), P = glFrustum(-1, 1, -1, 1, 1, 10) = rows (1 0 0 0) (0 1 0 0)
// (0 0 -11/9 -20/9) (0 0 -1 0). A transpose's column-major list is the matrix's rows.
TEST(Uniforms, MatrixFamily) {
  GLState s;
  s.Translatef(1, 2, 3);
  s.Scalef(2, 2, 2);
  s.MatrixMode(GL_PROJECTION);
  s.Frustum(-1, 1, -1, 1, 1, 10);
  expectValues(eval(s, "gl_ModelViewMatrix"), {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1});
  // MV^-1 = S(1/2) T(-1, -2, -3).
  expectValues(eval(s, "gl_ModelViewMatrixInverse"), {0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 0.5f, 0, -0.5f, -1, -1.5f, 1});
  expectValues(eval(s, "gl_ModelViewMatrixTranspose"), {2, 0, 0, 1, 0, 2, 0, 2, 0, 0, 2, 3, 0, 0, 0, 1});
  expectValues(eval(s, "gl_ModelViewMatrixInverseTranspose"),
               {0.5f, 0, 0, -0.5f, 0, 0.5f, 0, -1, 0, 0, 0.5f, -1.5f, 0, 0, 0, 1});
  // P^-1 rows: (1 0 0 0) (0 1 0 0) (0 0 0 -1) (0 0 -9/20 11/20).
  expectValues(eval(s, "gl_ProjectionMatrixInverse"), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, -0.45f, 0, 0, -1, 0.55f}, 1e-5f);
  // P MV: columns P (2,0,0,0), P (0,2,0,0), P (0,0,2,0), P (1,2,3,1).
  expectValues(eval(s, "gl_ModelViewProjectionMatrix"),
               {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, -22.0f / 9, -2, 1, 2, -53.0f / 9, -3}, 1e-5f);
  // (P MV)^-1 = MV^-1 P^-1, rows (1/2 0 9/40 -11/40) (0 1/2 9/20 -11/20) (0 0 27/40 -53/40)
  // (0 0 -9/20 11/20); its transpose lists them.
  expectValues(eval(s, "gl_ModelViewProjectionMatrixInverseTranspose"),
               {0.5f, 0, 0.225f, -0.275f, 0, 0.5f, 0.45f, -0.55f, 0, 0, 0.675f, -1.325f, 0, 0, -0.45f, 0.55f}, 1e-5f);
}

TEST(Uniforms, SingularInverseIsIdentity) {
  GLState s;
  s.Scalef(1, 0, 1);
  std::vector<float> inv = eval(s, "gl_ModelViewMatrixInverse");
  const glm::mat4 id(1);
  expectValues(inv, std::vector<float>(glm::value_ptr(id), glm::value_ptr(id) + 16));
}

TEST(Uniforms, TextureMatrixArray) {
  GLState s;
  s.MatrixMode(GL_TEXTURE);
  s.ActiveTexture(GL_TEXTURE1);
  s.Translatef(0.5f, 0, 0);
  std::vector<float> all = eval(s, "gl_TextureMatrix[0]", 3);
  ASSERT_EQ(all.size(), 48u);
  EXPECT_EQ(all[12], 0.0f);       // unit 0 translation x
  EXPECT_EQ(all[16 + 12], 0.5f);  // unit 1 translation x
  EXPECT_EQ(all[32 + 12], 0.0f);
  std::vector<float> one = eval(s, "gl_TextureMatrixInverse[1]");
  EXPECT_EQ(one[12], -0.5f);
}

TEST(Uniforms, LightSourceDerived) {
  GLState s;
  const float pos[4] = {1, 0, 0, 0};
  s.Lightfv(GL_LIGHT1, GL_POSITION, pos);
  const float cutoff = 60, exponent = 8;
  s.Lightfv(GL_LIGHT1, GL_SPOT_CUTOFF, &cutoff);
  s.Lightfv(GL_LIGHT1, GL_SPOT_EXPONENT, &exponent);
  const float k[3] = {0.5f, 0.25f, 0.125f};
  s.Lightfv(GL_LIGHT1, GL_CONSTANT_ATTENUATION, &k[0]);
  s.Lightfv(GL_LIGHT1, GL_LINEAR_ATTENUATION, &k[1]);
  s.Lightfv(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, &k[2]);
  // halfVector = normalize(normalize(P) + (0,0,1)) = (1,0,1)/sqrt(2), w = 1.
  float h = 1.0f / std::sqrt(2.0f);
  expectValues(eval(s, "gl_LightSource[1].halfVector"), {h, 0, h, 1});
  expectValues(eval(s, "gl_LightSource[1].spotCosCutoff"), {0.5f});
  expectValues(eval(s, "gl_LightSource[1].spotCutoff"), {60});
  expectValues(eval(s, "gl_LightSource[1].spotExponent"), {8});
  expectValues(eval(s, "gl_LightSource[1].linearAttenuation"), {0.25f});
  expectValues(eval(s, "gl_LightSource[1].quadraticAttenuation"), {0.125f});
  expectValues(eval(s, "gl_LightSource[1].constantAttenuation"), {0.5f});
  expectValues(eval(s, "gl_LightSource[1].spotDirection"), {0, 0, -1});
  expectValues(eval(s, "gl_LightSource[0].position"), {0, 0, 1, 0});
  expectValues(eval(s, "gl_LightSource[0].halfVector"), {0, 0, 1, 1});
  expectValues(eval(s, "gl_LightSource[0].diffuse"), {1, 1, 1, 1});
  // A 180-degree cutoff: GLSL's -1 is clamped to 0, as Mesa reports it.
  expectValues(eval(s, "gl_LightSource[0].spotCosCutoff"), {0});
}

TEST(Uniforms, ProductsAndMaterials) {
  GLState s;
  const float la[4] = {0.5f, 0.25f, 1, 1}, ld[4] = {1, 0.5f, 0.5f, 1}, ls[4] = {0.2f, 0.4f, 0.6f, 0.8f};
  s.Lightfv(GL_LIGHT3, GL_AMBIENT, la);
  s.Lightfv(GL_LIGHT3, GL_DIFFUSE, ld);
  s.Lightfv(GL_LIGHT3, GL_SPECULAR, ls);
  const float ma[4] = {0.4f, 0.4f, 0.2f, 1}, md[4] = {0.5f, 1, 0.25f, 0.5f}, ms[4] = {1, 1, 0.5f, 1};
  const float me[4] = {0.1f, 0.2f, 0.3f, 1}, shin = 32;
  s.Materialfv(GL_FRONT, GL_AMBIENT, ma);
  s.Materialfv(GL_FRONT, GL_DIFFUSE, md);
  s.Materialfv(GL_FRONT, GL_SPECULAR, ms);
  s.Materialfv(GL_FRONT, GL_EMISSION, me);
  s.Materialfv(GL_BACK, GL_SHININESS, &shin);
  expectValues(eval(s, "gl_FrontLightProduct[3].ambient"), {0.2f, 0.1f, 0.2f, 1});
  expectValues(eval(s, "gl_FrontLightProduct[3].diffuse"), {0.5f, 0.5f, 0.125f, 0.5f});
  expectValues(eval(s, "gl_FrontLightProduct[3].specular"), {0.2f, 0.4f, 0.3f, 0.8f});
  // Back material keeps its defaults: diffuse 0.8 * light diffuse.
  expectValues(eval(s, "gl_BackLightProduct[3].diffuse"), {0.8f, 0.4f, 0.4f, 1});
  const float lma[4] = {0.5f, 0.5f, 1, 1};
  s.LightModelfv(GL_LIGHT_MODEL_AMBIENT, lma);
  // sceneColor = emission + ambient * light-model ambient, alpha from the diffuse material.
  expectValues(eval(s, "gl_FrontLightModelProduct.sceneColor"), {0.3f, 0.4f, 0.5f, 0.5f});
  expectValues(eval(s, "gl_BackLightModelProduct.sceneColor"), {0.1f, 0.1f, 0.2f, 1});
  expectValues(eval(s, "gl_LightModel.ambient"), {0.5f, 0.5f, 1, 1});
  expectValues(eval(s, "gl_FrontMaterial.emission"), {0.1f, 0.2f, 0.3f, 1});
  expectValues(eval(s, "gl_BackMaterial.shininess"), {32});
  expectValues(eval(s, "gl_FrontMaterial.shininess"), {0});
}

TEST(Uniforms, FogPointDepthRangeClipPlanesTexGen) {
  GLState s;
  const float start = 2, end = 10, density = 0.5f, color[4] = {0.25f, 0.5f, 2, 1};
  s.Fogfv(GL_FOG_START, &start);
  s.Fogfv(GL_FOG_END, &end);
  s.Fogfv(GL_FOG_DENSITY, &density);
  s.Fogfv(GL_FOG_COLOR, color);
  expectValues(eval(s, "gl_Fog.scale"), {0.125f});
  expectValues(eval(s, "gl_Fog.color"), {0.25f, 0.5f, 1, 1});  // clamped
  expectValues(eval(s, "gl_Fog.density"), {0.5f});
  s.Fogfv(GL_FOG_START, &end);
  expectValues(eval(s, "gl_Fog.scale"), {1});  // start == end

  s.DepthRange(0.25, 0.75);
  expectValues(eval(s, "gl_DepthRange.near"), {0.25f});
  expectValues(eval(s, "gl_DepthRange.far"), {0.75f});
  expectValues(eval(s, "gl_DepthRange.diff"), {0.5f});

  s.PointSize(4);
  const float att[3] = {1, 0.5f, 0.25f}, mn = 2;
  s.PointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
  s.PointParameterfv(GL_POINT_SIZE_MIN, &mn);
  expectValues(eval(s, "gl_Point.size"), {4});
  expectValues(eval(s, "gl_Point.sizeMin"), {2});
  expectValues(eval(s, "gl_Point.sizeMax"), {kMaxPointSize});
  expectValues(eval(s, "gl_Point.distanceLinearAttenuation"), {0.5f});
  expectValues(eval(s, "gl_Point.distanceQuadraticAttenuation"), {0.25f});
  expectValues(eval(s, "gl_Point.fadeThresholdSize"), {1});

  s.Translatef(0, 0, 1);
  const double eq[4] = {0, 0, 1, 0};
  s.ClipPlane(GL_CLIP_PLANE1, eq);
  // (0,0,1,0) * inverse(translate z+1) = (0, 0, 1, -1)
  std::vector<float> planes = eval(s, "gl_ClipPlane[0]", 2);
  expectValues(planes, {0, 0, 0, 0, 0, 0, 1, -1});

  const float objT[4] = {1, 2, 3, 4};
  s.ActiveTexture(GL_TEXTURE2);
  s.TexGenfv(GL_T, GL_OBJECT_PLANE, objT);
  expectValues(eval(s, "gl_ObjectPlaneT[2]"), {1, 2, 3, 4});
  expectValues(eval(s, "gl_ObjectPlaneS[2]"), {1, 0, 0, 0});
  expectValues(eval(s, "gl_EyePlaneR[0]"), {0, 0, 0, 0});
  const float envColor[4] = {0.5f, 0.25f, 0.125f, 1};
  s.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColor);
  expectValues(eval(s, "gl_TextureEnvColor[2]"), {0.5f, 0.25f, 0.125f, 1});
}

TEST(Uniforms, UnknownNamesAreErrors) {
  BuiltinUniform u;
  std::string error;
  EXPECT_FALSE(BuiltinUniform::resolve("gl_FrobMatrix", 1, &u, &error));
  EXPECT_NE(error.find("unknown built-in uniform 'gl_FrobMatrix'"), std::string::npos) << error;
  EXPECT_FALSE(BuiltinUniform::resolve("gl_LightSource[0].bogus", 1, &u, &error));
  EXPECT_NE(error.find("no member 'bogus'"), std::string::npos) << error;
  EXPECT_FALSE(BuiltinUniform::resolve("gl_LightSource[8].position", 1, &u, &error));
  EXPECT_FALSE(BuiltinUniform::resolve("gl_TextureMatrix[8]", 1, &u, &error));
  // glslang declares gl_TextureEnvColor[gl_MaxTextureImageUnits]: extra elements are zero.
  ASSERT_TRUE(BuiltinUniform::resolve("gl_TextureEnvColor[0]", 16, &u, &error)) << error;
  GLState s;
  const float white[4] = {1, 1, 1, 1};
  s.ActiveTexture(GL_TEXTURE7);
  s.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, white);
  std::vector<float> env(64, -1);
  u.evaluate(s, env.data());
  EXPECT_EQ(env[7 * 4], 1.0f);
  EXPECT_EQ(env[8 * 4], 0.0f);
  EXPECT_EQ(env[63], 0.0f);
  EXPECT_FALSE(BuiltinUniform::resolve("gl_NormalMatrix[0]", 1, &u, &error));
  EXPECT_FALSE(BuiltinUniform::resolve("gl_Fog.color]", 1, &u, &error));

  frontend::Uniform leaf;
  leaf.name = "gl_ModelViewMatrix";
  leaf.type = frontend::Type{frontend::BaseType::Float, 3, 3};
  leaf.builtin = true;
  EXPECT_FALSE(BuiltinUniform::resolve(leaf, &u, &error));
  EXPECT_NE(error.find("unexpected type"), std::string::npos);
}

TEST(UniformTable, WritesOnlyChangedLeaves) {
  std::vector<frontend::Uniform> leaves(3);
  leaves[0].name = "gl_ModelViewMatrix";
  leaves[0].type = {frontend::BaseType::Float, 4, 4};
  leaves[0].variableId = 10;
  leaves[0].builtin = true;
  leaves[1].name = "gl_LightSource[1].diffuse";
  leaves[1].type = {frontend::BaseType::Float, 1, 4};
  leaves[1].variableId = 20;
  leaves[1].scalarOffset = 4;  // after member ambient
  leaves[1].builtin = true;
  leaves[2].name = "userThing";
  leaves[2].type = {frontend::BaseType::Float, 1, 4};
  leaves[2].variableId = 30;

  BuiltinUniformTable table;
  std::string error;
  ASSERT_TRUE(table.build(leaves, &error)) << error;
  EXPECT_EQ(table.size(), 2u);

  std::vector<uint32_t> mv(16, 0xdeadbeef), lights(64, 0xdeadbeef);
  auto storage = [&](uint32_t id) -> uint32_t* {
    if (id == 10) return mv.data();
    if (id == 20) return lights.data();
    return nullptr;
  };
  GLState s;
  EXPECT_EQ(table.update(s, storage), 2);
  float f;
  std::memcpy(&f, &mv[0], 4);
  EXPECT_EQ(f, 1.0f);
  std::memcpy(&f, &lights[4], 4);
  EXPECT_EQ(f, 0.0f);  // light 1 diffuse defaults to black
  EXPECT_EQ(lights[0], 0xdeadbeefu);  // untouched outside the leaf
  EXPECT_EQ(table.update(s, storage), 0);  // nothing changed

  const float red[4] = {1, 0, 0, 1};
  s.Lightfv(GL_LIGHT1, GL_DIFFUSE, red);
  EXPECT_EQ(table.update(s, storage), 1);  // only the light leaf
  std::memcpy(&f, &lights[4], 4);
  EXPECT_EQ(f, 1.0f);
  s.Translatef(5, 0, 0);
  EXPECT_EQ(table.update(s, storage), 1);
  std::memcpy(&f, &mv[12], 4);
  EXPECT_EQ(f, 5.0f);

  leaves[2].name = "gl_Bogus";
  leaves[2].builtin = true;
  EXPECT_FALSE(table.build(leaves, &error));
  EXPECT_NE(error.find("gl_Bogus"), std::string::npos);
}

}  // namespace
}  // namespace vgpu::builtins
