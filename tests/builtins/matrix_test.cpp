// Matrix stacks and set-time transformations of GLState against GLM.
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "test_util.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {
namespace {

using test::expectNear;

TEST(Matrix, DefaultsAreIdentity) {
  GLState s;
  expectNear(s.modelView(), glm::mat4(1));
  expectNear(s.projection(), glm::mat4(1));
  for (int u = 0; u < kMaxTextureUnits; ++u) expectNear(s.textureMatrix(u), glm::mat4(1));
  EXPECT_EQ(s.matrixMode(), GLenum(GL_MODELVIEW));
}

TEST(Matrix, OperationsMatchGlm) {
  GLState s;
  glm::mat4 expect(1);
  EXPECT_EQ(s.Translatef(1, 2, 3), GLenum(GL_NO_ERROR));
  expect = glm::translate(expect, glm::vec3(1, 2, 3));
  s.Rotatef(30, 0, 1, 1);
  expect = glm::rotate(expect, glm::radians(30.0f), glm::normalize(glm::vec3(0, 1, 1)));
  s.Scalef(2, -1, 0.5f);
  expect = glm::scale(expect, glm::vec3(2, -1, 0.5f));
  expectNear(s.modelView(), expect);

  s.MatrixMode(GL_PROJECTION);
  s.Frustum(-1, 1, -0.75, 0.75, 1, 100);
  expectNear(s.projection(), glm::frustum(-1.0f, 1.0f, -0.75f, 0.75f, 1.0f, 100.0f));
  s.LoadIdentity();
  s.Ortho(0, 640, 0, 480, -1, 1);
  expectNear(s.projection(), glm::ortho(0.0f, 640.0f, 0.0f, 480.0f, -1.0f, 1.0f));
  // The modelview was not touched by projection operations.
  expectNear(s.modelView(), expect);

  float m[16];
  for (int i = 0; i < 16; ++i) m[i] = float(i % 5) - 1.5f;
  s.MatrixMode(GL_MODELVIEW);
  s.MultMatrixf(m);
  expectNear(s.modelView(), expect * glm::make_mat4(m));
  s.LoadMatrixf(m);
  expectNear(s.modelView(), glm::make_mat4(m));
}

TEST(Matrix, TextureMatrixFollowsActiveUnit) {
  GLState s;
  s.MatrixMode(GL_TEXTURE);
  EXPECT_EQ(s.ActiveTexture(GL_TEXTURE3), GLenum(GL_NO_ERROR));
  s.Scalef(2, 2, 2);
  expectNear(s.textureMatrix(3), glm::scale(glm::mat4(1), glm::vec3(2)));
  expectNear(s.textureMatrix(0), glm::mat4(1));
  EXPECT_EQ(s.ActiveTexture(GL_TEXTURE0 + kMaxTextureUnits), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(s.activeTexture(), 3);
}

TEST(Matrix, StackDepthsAndErrors) {
  GLState s;
  EXPECT_EQ(s.PopMatrix(), GLenum(GL_STACK_UNDERFLOW));
  for (int i = 1; i < kModelViewStackDepth; ++i) ASSERT_EQ(s.PushMatrix(), GLenum(GL_NO_ERROR)) << i;
  EXPECT_EQ(s.PushMatrix(), GLenum(GL_STACK_OVERFLOW));
  EXPECT_EQ(s.stack(GL_MODELVIEW).depth(), kModelViewStackDepth);

  s.MatrixMode(GL_TEXTURE);
  for (int i = 1; i < kTextureStackDepth; ++i) ASSERT_EQ(s.PushMatrix(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(s.PushMatrix(), GLenum(GL_STACK_OVERFLOW));

  EXPECT_EQ(s.MatrixMode(GL_COLOR), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(s.matrixMode(), GLenum(GL_TEXTURE));
  EXPECT_EQ(s.Ortho(1, 1, 0, 1, 0, 1), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(s.Frustum(-1, 1, -1, 1, 0, 10), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(s.Frustum(-1, 1, -1, 1, 1, 1), GLenum(GL_INVALID_VALUE));
}

TEST(Matrix, PushPopRestores) {
  GLState s;
  s.Translatef(1, 0, 0);
  glm::mat4 before = s.modelView();
  s.PushMatrix();
  s.Rotatef(90, 0, 0, 1);
  EXPECT_NE(s.modelView(), before);
  s.PopMatrix();
  expectNear(s.modelView(), before);
}

TEST(Matrix, RotateAboutZeroAxisIsNoOp) {
  GLState s;
  s.Rotatef(45, 0, 0, 0);
  expectNear(s.modelView(), glm::mat4(1));
}

TEST(Matrix, GenerationBumpsOnChangeOnly) {
  GLState s;
  uint64_t g = s.generation();
  uint64_t mv = s.version(kGroupModelView);
  s.Translatef(0, 1, 0);
  EXPECT_GT(s.generation(), g);
  EXPECT_GT(s.version(kGroupModelView), mv);
  uint64_t p = s.version(kGroupProjection);
  g = s.generation();
  EXPECT_EQ(s.PopMatrix(), GLenum(GL_STACK_UNDERFLOW));
  EXPECT_EQ(s.generation(), g);
  EXPECT_EQ(s.version(kGroupProjection), p);
}

TEST(SetTime, LightPositionAndSpotDirectionUseCurrentModelView) {
  GLState s;
  s.Translatef(0, 0, -5);
  s.Rotatef(90, 0, 1, 0);
  const float pos[4] = {1, 2, 3, 1};
  const float dir[3] = {0, 0, -1};
  s.Lightfv(GL_LIGHT2, GL_POSITION, pos);
  s.Lightfv(GL_LIGHT2, GL_SPOT_DIRECTION, dir);
  glm::mat4 mv = s.modelView();
  expectNear(s.light(2).position, mv * glm::vec4(1, 2, 3, 1));
  expectNear(s.light(2).spotDirection, glm::mat3(mv) * glm::vec3(0, 0, -1));
  // Changing the modelview later does not move the light.
  glm::vec4 eye = s.light(2).position;
  s.LoadIdentity();
  expectNear(s.light(2).position, eye);
}

TEST(SetTime, EyePlanesAndClipPlanesUseInverseModelView) {
  GLState s;
  s.Translatef(0, 0, -2);
  s.Scalef(2, 2, 2);
  const float plane[4] = {0, 0, 1, 1};
  s.ActiveTexture(GL_TEXTURE1);
  s.TexGenfv(GL_T, GL_EYE_PLANE, plane);
  glm::mat4 inv = glm::inverse(s.modelView());
  glm::vec4 expect = glm::vec4(0, 0, 1, 1) * inv;  // row vector times inverse
  expectNear(s.unit(1).gen[1].eyePlane, expect);
  // The plane is the image of the object-space plane: points on it satisfy it in eye space.
  glm::vec4 objPoint(3, 4, -1, 1);
  EXPECT_NEAR(glm::dot(glm::vec4(0, 0, 1, 1), objPoint), 0, 1e-6);
  EXPECT_NEAR(glm::dot(s.unit(1).gen[1].eyePlane, s.modelView() * objPoint), 0, 1e-5);

  const double eq[4] = {1, 0, 0, -1};
  s.ClipPlane(GL_CLIP_PLANE5, eq);
  expectNear(s.clipPlane(5).eyePlane, glm::vec4(1, 0, 0, -1) * inv);
  EXPECT_EQ(s.ClipPlane(GL_CLIP_PLANE0 + kMaxClipPlanes, eq), GLenum(GL_INVALID_ENUM));
}

TEST(State, Defaults) {
  GLState s;
  EXPECT_EQ(s.light(0).diffuse, glm::vec4(1));
  EXPECT_EQ(s.light(1).diffuse, glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(s.light(0).position, glm::vec4(0, 0, 1, 0));
  EXPECT_EQ(s.light(3).spotCutoff, 180.0f);
  EXPECT_EQ(s.material(0).diffuse, glm::vec4(0.8f, 0.8f, 0.8f, 1));
  EXPECT_EQ(s.lightModel().ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1));
  EXPECT_EQ(s.fog().mode, GLenum(GL_EXP));
  EXPECT_EQ(s.unit(0).env.mode, GLenum(GL_MODULATE));
  EXPECT_EQ(s.unit(0).gen[0].objectPlane, glm::vec4(1, 0, 0, 0));
  EXPECT_EQ(s.unit(0).gen[1].eyePlane, glm::vec4(0, 1, 0, 0));
  EXPECT_EQ(s.unit(0).gen[2].eyePlane, glm::vec4(0));
  EXPECT_EQ(s.currentColor(), glm::vec4(1));
  EXPECT_FALSE(s.IsEnabled(GL_LIGHTING));
}

TEST(State, ParameterErrors) {
  GLState s;
  float v = 200;
  EXPECT_EQ(s.Lightfv(GL_LIGHT0, GL_SPOT_EXPONENT, &v), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(s.Lightfv(GL_LIGHT0, GL_SPOT_CUTOFF, &v), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(s.Lightfv(GL_LIGHT0 + 8, GL_AMBIENT, &v), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(s.Materialfv(GL_FRONT, GL_SHININESS, &v), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(s.Materialfv(GL_LEFT, GL_AMBIENT, &v), GLenum(GL_INVALID_ENUM));
  float mode = float(GL_LINEAR_MIPMAP_LINEAR);
  EXPECT_EQ(s.Fogfv(GL_FOG_MODE, &mode), GLenum(GL_INVALID_ENUM));
  float three = 3;
  EXPECT_EQ(s.TexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE, &three), GLenum(GL_INVALID_VALUE));
  float sphere = float(GL_SPHERE_MAP);
  EXPECT_EQ(s.TexGenfv(GL_R, GL_TEXTURE_GEN_MODE, &sphere), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(s.TexGenfv(GL_S, GL_TEXTURE_GEN_MODE, &sphere), GLenum(GL_NO_ERROR));
  float normalMap = float(GL_NORMAL_MAP);
  EXPECT_EQ(s.TexGenfv(GL_Q, GL_TEXTURE_GEN_MODE, &normalMap), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(s.Enable(GL_DEPTH_TEST), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(s.PointSize(0), GLenum(GL_INVALID_VALUE));
  float neg = -1;
  EXPECT_EQ(s.Lightfv(GL_LIGHT1, GL_LINEAR_ATTENUATION, &neg), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(s.light(1).linearAttenuation, 0.0f);
}

TEST(State, ColorMaterialTracksCurrentColor) {
  GLState s;
  s.Color4f(0.1f, 0.2f, 0.3f, 0.4f);
  EXPECT_EQ(s.material(0).diffuse, glm::vec4(0.8f, 0.8f, 0.8f, 1));
  s.Enable(GL_COLOR_MATERIAL);  // enabling copies the current colour at once
  EXPECT_EQ(s.material(0).diffuse, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
  EXPECT_EQ(s.material(1).ambient, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
  s.ColorMaterial(GL_BACK, GL_EMISSION);
  s.Color4f(1, 0, 0, 1);
  EXPECT_EQ(s.material(1).emission, glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(s.material(0).emission, glm::vec4(0, 0, 0, 1));
  // Explicit values for a tracked parameter are ignored while tracking, as Mesa does.
  const float green[4] = {0, 1, 0, 1};
  s.Materialfv(GL_FRONT_AND_BACK, GL_EMISSION, green);
  EXPECT_EQ(s.material(1).emission, glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(s.material(0).emission, glm::vec4(0, 1, 0, 1));
}

TEST(State, EnablesPerTextureUnit) {
  GLState s;
  s.ActiveTexture(GL_TEXTURE2);
  s.Enable(GL_TEXTURE_2D);
  s.Enable(GL_TEXTURE_GEN_S);
  EXPECT_TRUE(s.unit(2).enabled2D);
  EXPECT_TRUE(s.unit(2).gen[0].enabled);
  EXPECT_FALSE(s.unit(0).enabled2D);
  EXPECT_TRUE(s.IsEnabled(GL_TEXTURE_2D));
  s.ActiveTexture(GL_TEXTURE0);
  EXPECT_FALSE(s.IsEnabled(GL_TEXTURE_2D));
  s.Enable(GL_LIGHT7);
  EXPECT_TRUE(s.light(7).enabled);
  s.Enable(GL_CLIP_PLANE3);
  EXPECT_TRUE(s.IsEnabled(GL_CLIP_PLANE3));
}

}  // namespace
}  // namespace vgpu::builtins
