// Matrix stacks and set-time transformations of GLState: against the specification's formulas
// (OperationsFollowTheSpecsFormulas) and, for the stacks and units, GLM.
#include <array>
#include <cmath>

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

// The matrices of the GL 2.1 specification (section 2.11.2), in double and column-major, written
// out from its formulas so that the expectations do not come from GLM, which GLState uses.
using Spec = std::array<double, 16>;

Spec specMul(const Spec& a, const Spec& b) {
  Spec r{};
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row)
      for (int k = 0; k < 4; ++k) r[c * 4 + row] += a[k * 4 + row] * b[c * 4 + k];
  return r;
}
Spec specIdentity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }
Spec specTranslate(double x, double y, double z) { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1}; }
Spec specScale(double x, double y, double z) { return {x, 0, 0, 0, 0, y, 0, 0, 0, 0, z, 0, 0, 0, 0, 1}; }
// R = u u^T + cos(a) (I - u u^T) + sin(a) S, u the unit axis, S its cross-product matrix.
Spec specRotate(double degrees, double x, double y, double z) {
  const double len = std::sqrt(x * x + y * y + z * z), u[3] = {x / len, y / len, z / len};
  const double a = degrees * 3.14159265358979323846 / 180, c = std::cos(a), s = std::sin(a);
  const double S[3][3] = {{0, -u[2], u[1]}, {u[2], 0, -u[0]}, {-u[1], u[0], 0}};
  Spec r = specIdentity();
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) {
      double uu = u[row] * u[col];
      r[col * 4 + row] = uu + c * ((row == col ? 1 : 0) - uu) + s * S[row][col];
    }
  return r;
}
Spec specFrustum(double l, double r, double b, double t, double n, double f) {
  return {2 * n / (r - l), 0, 0, 0, 0, 2 * n / (t - b), 0, 0, (r + l) / (r - l), (t + b) / (t - b), -(f + n) / (f - n), -1,
          0, 0, -2 * f * n / (f - n), 0};
}
Spec specOrtho(double l, double r, double b, double t, double n, double f) {
  return {2 / (r - l), 0, 0, 0, 0, 2 / (t - b), 0, 0, 0, 0, -2 / (f - n), 0,
          -(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n), 1};
}
void expectSpec(const glm::mat4& got, const Spec& want, double eps = 1e-5) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(got[c][r], want[c * 4 + r], eps * std::max(1.0, std::fabs(want[c * 4 + r]))) << "column " << c << " row " << r;
}

TEST(Matrix, OperationsFollowTheSpecsFormulas) {
  GLState s;
  EXPECT_EQ(s.Translatef(1, 2, 3), GLenum(GL_NO_ERROR));
  s.Rotatef(30, 0, 1, 1);
  s.Scalef(2, -1, 0.5f);
  // Each operation multiplies the current matrix on the right.
  const Spec mv = specMul(specMul(specTranslate(1, 2, 3), specRotate(30, 0, 1, 1)), specScale(2, -1, 0.5));
  expectSpec(s.modelView(), mv);
  // One entry by hand: the rotation about (0, 1, 1)/sqrt 2 by 30 degrees maps x to
  // (cos 30, sin 30 / sqrt 2, -sin 30 / sqrt 2); scaled by 2, column 0 is (1.732051, 0.707107, -0.707107).
  EXPECT_NEAR(s.modelView()[0][0], 1.7320508f, 1e-6f);
  EXPECT_NEAR(s.modelView()[0][1], 0.7071068f, 1e-6f);
  EXPECT_NEAR(s.modelView()[0][2], -0.7071068f, 1e-6f);

  s.MatrixMode(GL_PROJECTION);
  s.Frustum(-1, 1, -0.75, 0.75, 1, 100);
  expectSpec(s.projection(), specFrustum(-1, 1, -0.75, 0.75, 1, 100));
  s.LoadIdentity();
  s.Ortho(0, 640, 0, 480, -1, 1);
  expectSpec(s.projection(), specOrtho(0, 640, 0, 480, -1, 1));
  // The modelview was not touched by projection operations.
  expectSpec(s.modelView(), mv);

  float m[16];
  Spec md;
  for (int i = 0; i < 16; ++i) md[i] = m[i] = float(i % 5) - 1.5f;
  s.MatrixMode(GL_MODELVIEW);
  s.MultMatrixf(m);
  expectSpec(s.modelView(), specMul(mv, md));
  s.LoadMatrixf(m);
  expectSpec(s.modelView(), md, 0);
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
