// Evaluators (glMap*, glEvalCoord*, glMapGrid*, glEvalMesh*, glEvalPoint*, glGetMap*) and pixel
// maps (glPixelMap*, glGetPixelMap*, GL_MAP_COLOR / GL_MAP_STENCIL in the pixel paths) through
// the C API of libOSMesa.so.8, bad input included. The expected values are derived by hand from
// GL 2.1 sections 5.1 and 3.6 (Bezier curves evaluated on paper, map lookups by their index).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

struct Current {
  OSMesaContext ctx;
  std::vector<uint8_t> buffer;
  Current(int w, int h) : ctx(OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr)), buffer(size_t(w) * h * 4, 0) {
    EXPECT_NE(ctx, nullptr);
    EXPECT_TRUE(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, w, h));
    // Object coordinates are window coordinates: glOrtho over the viewport.
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
  }
  ~Current() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
};

GLenum error() { return glGetError(); }

// The feedback values (GL_3D_COLOR: token, x y z r g b a per vertex) of what `draw` draws.
template <class F>
std::vector<GLfloat> feedback(F draw) {
  std::vector<GLfloat> buffer(4096);
  glFeedbackBuffer(GLsizei(buffer.size()), GL_3D_COLOR, buffer.data());
  glRenderMode(GL_FEEDBACK);
  draw();
  const GLint n = glRenderMode(GL_RENDER);
  buffer.resize(size_t(std::max(n, 0)));
  return buffer;
}

// The vertices (x y r g b a) of the point tokens of a feedback buffer.
std::vector<std::array<float, 6>> points(const std::vector<GLfloat>& fb) {
  std::vector<std::array<float, 6>> out;
  for (size_t i = 0; i < fb.size();) {
    const GLenum token = GLenum(fb[i]);
    if (token == GL_POINT_TOKEN) {
      out.push_back({fb[i + 1], fb[i + 2], fb[i + 4], fb[i + 5], fb[i + 6], fb[i + 7]});
      i += 8;
    } else if (token == GL_LINE_TOKEN || token == GL_LINE_RESET_TOKEN) {
      i += 15;
    } else if (token == GL_POLYGON_TOKEN) {
      i += 2 + size_t(fb[i + 1]) * 7;
    } else {
      ADD_FAILURE() << "token " << fb[i];
      break;
    }
  }
  return out;
}

// The points `emit` makes between glBegin(GL_POINTS) and glEnd, by feedback.
template <class F>
std::vector<std::array<float, 6>> pointsOf(F emit) {
  return points(feedback([&] {
    glBegin(GL_POINTS);
    emit();
    glEnd();
  }));
}

// The count of each token of a feedback buffer: points, lines (with resets), polygons.
std::array<int, 3> tokens(const std::vector<GLfloat>& fb) {
  std::array<int, 3> n{};
  for (size_t i = 0; i < fb.size();) {
    const GLenum token = GLenum(fb[i]);
    if (token == GL_POINT_TOKEN) ++n[0], i += 8;
    else if (token == GL_LINE_TOKEN || token == GL_LINE_RESET_TOKEN) ++n[1], i += 15;
    else if (token == GL_POLYGON_TOKEN) ++n[2], i += 2 + size_t(fb[i + 1]) * 7;
    else return {-1, -1, -1};
  }
  return n;
}

// A quadratic curve (0,0) (4,8) (8,0) on [2, 4]: at u = 3 (t = 1/2) it is (4, 4); at u = 2.5
// (t = 1/4) it is (0.75*0.75*0 + 2*0.75*0.25*4 + 0.25*0.25*8, 2*0.75*0.25*8) = (2, 3).
const GLfloat kCurve[3][3] = {{0, 0, 0}, {4, 8, 0}, {8, 0, 0}};

TEST(OSMesaEvaluators, EvalCoordEvaluatesTheEnabledMapsAndKeepsTheCurrentValues) {
  Current cur(16, 16);
  glMap1f(GL_MAP1_VERTEX_3, 2, 4, 3, 3, &kCurve[0][0]);
  const GLfloat colors[2][4] = {{1, 0, 0, 1}, {0, 0, 1, 1}};  // linear: t = 1/4 gives (0.75, 0, 0.25, 1)
  glMap1f(GL_MAP1_COLOR_4, 2, 4, 4, 2, &colors[0][0]);
  ASSERT_EQ(error(), GLenum(GL_NO_ERROR));
  glColor4f(0.5f, 0.5f, 0.5f, 0.5f);
  // No vertex map enabled: no vertex.
  std::vector<GLfloat> fb = feedback([] {
    glBegin(GL_POINTS);
    glEvalCoord1f(3);
    glEnd();
  });
  EXPECT_TRUE(points(fb).empty());
  glEnable(GL_MAP1_VERTEX_3);
  fb = feedback([] {
    glBegin(GL_POINTS);
    glEvalCoord1f(3);    // the current colour (map disabled)
    glEnable(GL_MAP1_COLOR_4);
    glEvalCoord1d(2.5);  // the evaluated colour
    glVertex2f(1, 1);    // the current colour again
    glEnd();
  });
  // glEnable between glBegin and glEnd is an error; the map stays disabled for the second point.
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glEnable(GL_MAP1_COLOR_4);
  fb = feedback([] {
    glBegin(GL_POINTS);
    glEvalCoord1f(3);
    const GLfloat u = 2.5f;
    glEvalCoord1fv(&u);
    glVertex2f(1, 1);
    glEnd();
  });
  auto p = points(fb);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[0][0], 4, 1e-4);
  EXPECT_NEAR(p[0][1], 4, 1e-4);
  EXPECT_NEAR(p[0][2], 0.5, 1e-4);   // colour at t = 1/2: (0.5, 0, 0.5, 1)
  EXPECT_NEAR(p[0][4], 0.5, 1e-4);
  EXPECT_NEAR(p[1][0], 2, 1e-4);
  EXPECT_NEAR(p[1][1], 3, 1e-4);
  EXPECT_NEAR(p[1][2], 0.75, 1e-4);
  EXPECT_NEAR(p[1][4], 0.25, 1e-4);
  EXPECT_NEAR(p[2][2], 0.5, 1e-4);   // glVertex: the current colour, unchanged by the evaluations
  EXPECT_NEAR(p[2][5], 0.5, 1e-4);
  GLfloat current[4];
  glGetFloatv(GL_CURRENT_COLOR, current);
  EXPECT_FLOAT_EQ(current[0], 0.5f);
  EXPECT_FLOAT_EQ(current[3], 0.5f);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(OSMesaEvaluators, RationalMapsAndVertex4OverridesVertex3) {
  Current cur(16, 16);
  // A rational quadratic with weights 1, 2, 1 and homogeneous points (0,0,0,1) (8,8,0,2) (8,0,0,1)
  // at t = 1/2: (0.5*8 + 0.25*8, 0.5*8, 0, 0.25 + 1 + 0.25) = (6, 4, 0, 1.5) -> window (4, 8/3).
  const GLdouble rational[3][4] = {{0, 0, 0, 1}, {8, 8, 0, 2}, {8, 0, 0, 1}};
  glMap1d(GL_MAP1_VERTEX_4, 0, 1, 4, 3, &rational[0][0]);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 3, &kCurve[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP1_VERTEX_4);
  auto p = pointsOf([] { glEvalCoord1f(0.5f); });
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p[0][0], 4, 1e-4);
  EXPECT_NEAR(p[0][1], 8.0 / 3.0, 1e-4);
}

TEST(OSMesaEvaluators, AutoNormalIsTheNormalizedCrossProductOfTheDerivatives) {
  Current cur(16, 16);
  // The plane z = x over [0,8]^2 (u along x, v along y): dp/du x dp/dv = (1,0,1) x (0,1,0) =
  // (-1, 0, 1), normalized (-0.7071, 0, 0.7071). A white directional light along +z with a
  // diffuse material of 1 and no ambient lights it by N.L = 0.7071.
  const GLfloat plane[2][2][3] = {{{0, 0, 0}, {0, 8, 0}}, {{8, 0, 8}, {8, 8, 8}}};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &plane[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 16, 0, 16, -10, 10);  // the plane's z in the view volume
  glMatrixMode(GL_MODELVIEW);
  const GLfloat light[] = {0, 0, 1, 0}, white[] = {1, 1, 1, 1}, black[] = {0, 0, 0, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glNormal3f(0, 0, -1);  // without GL_AUTO_NORMAL: this normal, facing away (0)
  auto draw = [] { glEvalCoord2f(0.5f, 0.5f); };
  auto p = pointsOf(draw);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p[0][2], 0, 1e-3);
  glEnable(GL_AUTO_NORMAL);
  EXPECT_TRUE(glIsEnabled(GL_AUTO_NORMAL));
  p = pointsOf(draw);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p[0][0], 4, 1e-4);
  EXPECT_NEAR(p[0][1], 4, 1e-4);
  EXPECT_NEAR(p[0][2], std::sqrt(0.5), 2e-3);
  GLfloat normal[4];
  glGetFloatv(GL_CURRENT_NORMAL, normal);  // unchanged
  EXPECT_FLOAT_EQ(normal[2], -1.0f);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(OSMesaEvaluators, GridsMeshesAndPoints) {
  Current cur(16, 16);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 3, &kCurve[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glMapGrid1f(4, 0, 1);
  GLfloat domain[4];
  GLint segments[2];
  glGetFloatv(GL_MAP1_GRID_DOMAIN, domain);
  glGetIntegerv(GL_MAP1_GRID_SEGMENTS, segments);
  EXPECT_EQ(domain[0], 0.0f);
  EXPECT_EQ(domain[1], 1.0f);
  EXPECT_EQ(segments[0], 4);
  // 5 points; a strip of 4 lines; glEvalPoint1(2) is the curve at 1/2.
  EXPECT_EQ(tokens(feedback([] { glEvalMesh1(GL_POINT, 0, 4); })), (std::array<int, 3>{5, 0, 0}));
  EXPECT_EQ(tokens(feedback([] { glEvalMesh1(GL_LINE, 0, 4); })), (std::array<int, 3>{0, 4, 0}));
  auto p = pointsOf([] { glEvalPoint1(2); });
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p[0][0], 4, 1e-4);
  EXPECT_NEAR(p[0][1], 4, 1e-4);

  const GLfloat plane[2][2][3] = {{{0, 0, 0}, {0, 8, 0}}, {{8, 0, 0}, {8, 8, 0}}};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &plane[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glMapGrid2d(2, 0, 1, 3, 0, 1);
  GLint segments2[2];
  GLfloat domain2[4];
  glGetIntegerv(GL_MAP2_GRID_SEGMENTS, segments2);
  glGetFloatv(GL_MAP2_GRID_DOMAIN, domain2);
  EXPECT_EQ(segments2[0], 2);
  EXPECT_EQ(segments2[1], 3);
  EXPECT_EQ(domain2[3], 1.0f);
  // A 2 x 3 grid: 12 points; 4 lines of 2 segments and 3 of 3 (17 segments); 6 quads (12 triangles).
  EXPECT_EQ(tokens(feedback([] { glEvalMesh2(GL_POINT, 0, 2, 0, 3); })), (std::array<int, 3>{12, 0, 0}));
  EXPECT_EQ(tokens(feedback([] { glEvalMesh2(GL_LINE, 0, 2, 0, 3); })), (std::array<int, 3>{0, 17, 0}));
  EXPECT_EQ(tokens(feedback([] { glEvalMesh2(GL_FILL, 0, 2, 0, 3); })), (std::array<int, 3>{0, 0, 12}));
  glShadeModel(GL_FLAT);  // the quad strip itself: still two triangles a quad
  EXPECT_EQ(tokens(feedback([] { glEvalMesh2(GL_FILL, 0, 2, 0, 3); })), (std::array<int, 3>{0, 0, 12}));
  p = points(feedback([] {
    glBegin(GL_POINTS);
    glEvalPoint2(1, 3);  // (u, v) = (1/2, 1): (4, 8)
    glEnd();
  }));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p[0][0], 4, 1e-4);
  EXPECT_NEAR(p[0][1], 8, 1e-4);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  glMapGrid1f(0, 0, 1);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glMapGrid2f(1, 0, 1, -1, 0, 1);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glEvalMesh1(GL_FILL, 0, 1);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glEvalMesh2(GL_TRIANGLES, 0, 1, 0, 1);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glBegin(GL_POINTS);
  glEvalMesh2(GL_FILL, 0, 1, 0, 1);
  glEnd();
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glBegin(GL_POINTS);
  glMapGrid1f(2, 0, 1);
  glEnd();
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
}

TEST(OSMesaEvaluators, GetMapReturnsWhatMapDefined) {
  Current cur(4, 4);
  GLfloat f[64];
  GLdouble d[64];
  GLint i[64];
  // Initial maps: order 1 over [0, 1] holding the initial current value.
  glGetMapfv(GL_MAP1_COLOR_4, GL_COEFF, f);
  EXPECT_EQ(f[0], 1.0f);
  EXPECT_EQ(f[3], 1.0f);
  glGetMapfv(GL_MAP2_NORMAL, GL_COEFF, f);
  EXPECT_EQ(f[2], 1.0f);
  glGetMapiv(GL_MAP2_VERTEX_4, GL_ORDER, i);
  EXPECT_EQ(i[0], 1);
  EXPECT_EQ(i[1], 1);
  glGetMapdv(GL_MAP2_TEXTURE_COORD_1, GL_DOMAIN, d);
  EXPECT_EQ(d[1], 1.0);
  EXPECT_EQ(d[3], 1.0);
  // A 2 x 3 map of texture coordinates 2 with strides 7 and 2 (padding between): the
  // coefficients come back compact, u-major.
  GLfloat points[2 * 7];
  for (int k = 0; k < 14; ++k) points[k] = float(k);
  glMap2f(GL_MAP2_TEXTURE_COORD_2, -1, 3, 7, 2, 0.5f, 2, 2, 3, points);
  ASSERT_EQ(error(), GLenum(GL_NO_ERROR));
  glGetMapfv(GL_MAP2_TEXTURE_COORD_2, GL_COEFF, f);
  const float expected[12] = {0, 1, 2, 3, 4, 5, 7, 8, 9, 10, 11, 12};
  for (int k = 0; k < 12; ++k) EXPECT_EQ(f[k], expected[k]) << k;
  glGetMapiv(GL_MAP2_TEXTURE_COORD_2, GL_ORDER, i);
  EXPECT_EQ(i[0], 2);
  EXPECT_EQ(i[1], 3);
  glGetMapdv(GL_MAP2_TEXTURE_COORD_2, GL_DOMAIN, d);
  EXPECT_EQ(d[0], -1.0);
  EXPECT_EQ(d[1], 3.0);
  EXPECT_EQ(d[2], 0.5);
  EXPECT_EQ(d[3], 2.0);
  glGetMapiv(GL_MAP2_TEXTURE_COORD_2, GL_DOMAIN, i);  // rounded
  EXPECT_EQ(i[2], 1);
  GLint maxOrder = 0;
  glGetIntegerv(GL_MAX_EVAL_ORDER, &maxOrder);
  EXPECT_EQ(maxOrder, 30);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  glGetMapfv(GL_TEXTURE_2D, GL_COEFF, f);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glGetMapfv(GL_MAP1_VERTEX_3, GL_TEXTURE_2D, f);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
}

TEST(OSMesaEvaluators, MapErrors) {
  Current cur(4, 4);
  GLfloat p[31 * 4] = {};
  glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 2, p);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, p);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 31, p);  // past GL_MAX_EVAL_ORDER
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 30, p);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  glMap1f(GL_MAP1_VERTEX_4, 0, 1, 3, 2, p);  // stride below k = 4
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, p);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glMap1d(GL_MAP1_INDEX, 0, 1, 1, 2, nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 1, 1, 8, 2, p);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 3, 2, p);  // vstride below 4
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 31, p);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glMap2d(GL_MAP1_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glMap2f(GL_MAP1_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, p);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glBegin(GL_POINTS);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, p);
  glEnd();
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  // Maps are defined with texture unit 0 active.
  glActiveTexture(GL_TEXTURE1);
  glMap1f(GL_MAP1_TEXTURE_COORD_1, 0, 1, 1, 2, p);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glActiveTexture(GL_TEXTURE0);
  glEvalCoord2dv(nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  // Outside glBegin/glEnd an evaluation draws nothing and is no error.
  glEnable(GL_MAP1_VERTEX_3);
  glEvalCoord1f(0.5f);
  glEvalPoint1(0);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(OSMesaEvaluators, DisplayListsRecordEvaluationsAndMaps) {
  Current cur(16, 16);
  glMap1f(GL_MAP1_VERTEX_3, 2, 4, 3, 3, &kCurve[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  GLuint list = glGenLists(2);
  glNewList(list, GL_COMPILE);
  glBegin(GL_POINTS);
  glEvalCoord1f(3);
  glEnd();
  glEndList();
  // glMap1 is compiled too: the map changes when the list runs, not before.
  const GLfloat line[2][3] = {{0, 0, 0}, {8, 2, 0}};
  glNewList(list + 1, GL_COMPILE);
  glMap1f(GL_MAP1_VERTEX_3, 2, 4, 3, 2, &line[0][0]);
  glMapGrid1f(7, 0, 1);
  glEndList();
  GLint order = 0, segments = 0;
  glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
  glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &segments);
  EXPECT_EQ(order, 3);
  EXPECT_EQ(segments, 1);
  auto p = points(feedback([&] { glCallList(list); }));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p[0][1], 4, 1e-4);  // the quadratic at 1/2
  glCallList(list + 1);
  glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
  glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &segments);
  EXPECT_EQ(order, 2);
  EXPECT_EQ(segments, 7);
  p = points(feedback([&] { glCallList(list); }));  // the same list, now on the line
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p[0][0], 4, 1e-4);
  EXPECT_NEAR(p[0][1], 1, 1e-4);
  // A compiled erroneous glMap1 gives its error when the list runs.
  const GLuint bad = glGenLists(1);
  glNewList(bad, GL_COMPILE);
  glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 2, &line[0][0]);
  glEndList();
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  glCallList(bad);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glDeleteLists(list, 2);
  glDeleteLists(bad, 1);
}

TEST(OSMesaEvaluators, EvalBitPushesTheEnablesAndGrids) {
  Current cur(4, 4);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glMapGrid2f(5, 0, 2, 6, 1, 3);
  const GLfloat line[2][3] = {{0, 0, 0}, {8, 2, 0}};
  glPushAttrib(GL_EVAL_BIT);
  glDisable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP2_COLOR_4);
  glDisable(GL_AUTO_NORMAL);
  glMapGrid2f(1, 0, 1, 1, 0, 1);
  glMap1f(GL_MAP1_VERTEX_3, 2, 4, 3, 2, &line[0][0]);  // maps are not part of the group
  glPopAttrib();
  EXPECT_TRUE(glIsEnabled(GL_MAP1_VERTEX_3));
  EXPECT_FALSE(glIsEnabled(GL_MAP2_COLOR_4));
  EXPECT_TRUE(glIsEnabled(GL_AUTO_NORMAL));
  GLint segments[2];
  GLfloat domain[4];
  glGetIntegerv(GL_MAP2_GRID_SEGMENTS, segments);
  glGetFloatv(GL_MAP2_GRID_DOMAIN, domain);
  EXPECT_EQ(segments[0], 5);
  EXPECT_EQ(segments[1], 6);
  EXPECT_EQ(domain[1], 2.0f);
  EXPECT_EQ(domain[2], 1.0f);
  GLint order = 0;
  glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
  EXPECT_EQ(order, 2);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

// --- pixel maps ---------------------------------------------------------------------------

TEST(OSMesaPixelMaps, DefineAndQuery) {
  Current cur(4, 4);
  GLint size = 0;
  glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &size);
  EXPECT_EQ(size, 1);
  glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &size);
  EXPECT_EQ(size, 256);
  GLfloat f[256];
  glGetPixelMapfv(GL_PIXEL_MAP_I_TO_A, f);
  EXPECT_EQ(f[0], 0.0f);
  // Colour maps clamp to [0, 1]; index maps keep their values.
  const GLfloat values[3] = {-1, 0.25f, 2};
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 3, values);
  glGetIntegerv(GL_PIXEL_MAP_G_TO_G_SIZE, &size);
  EXPECT_EQ(size, 3);
  glGetPixelMapfv(GL_PIXEL_MAP_G_TO_G, f);
  EXPECT_EQ(f[0], 0.0f);
  EXPECT_EQ(f[1], 0.25f);
  EXPECT_EQ(f[2], 1.0f);
  const GLfloat indices[4] = {1.5f, 3, 300, 7};
  glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 4, indices);
  glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I, f);
  EXPECT_EQ(f[2], 300.0f);
  GLuint ui[4];
  glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_I, ui);  // index values come back as integers
  EXPECT_EQ(ui[1], 3u);
  EXPECT_EQ(ui[2], 300u);
  // Unsigned values of colour maps are normalized: 65535 is 1, 32768 is 32768/65535.
  const GLushort us[2] = {65535, 32768};
  glPixelMapusv(GL_PIXEL_MAP_I_TO_R, 2, us);
  glGetPixelMapfv(GL_PIXEL_MAP_I_TO_R, f);
  EXPECT_EQ(f[0], 1.0f);
  EXPECT_NEAR(f[1], 32768.0 / 65535.0, 1e-7);
  GLushort back[2];
  glGetPixelMapusv(GL_PIXEL_MAP_I_TO_R, back);
  EXPECT_EQ(back[0], 65535);
  EXPECT_EQ(back[1], 32768);
  const GLuint ui2[2] = {0, 0xffffffffu};
  glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 2, ui2);  // an index map: stored as given
  glGetPixelMapuiv(GL_PIXEL_MAP_S_TO_S, ui);
  EXPECT_EQ(ui[1], 0xffffffffu);
  glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_R, ui);
  EXPECT_EQ(ui[0], 0xffffffffu);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  // Bad input.
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, values);  // indexed maps are a power of two long
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 3, values);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 6, f);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, values);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 257, f);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glPixelMapfv(GL_TEXTURE_2D, 2, values);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glPixelMapuiv(GL_PIXEL_MAP_R_TO_R, 2, nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I_SIZE, f);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glGetPixelMapusv(GL_PIXEL_MAP_R_TO_R, nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glBegin(GL_POINTS);
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, values);
  glEnd();
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  // The maps belong to no attribute group (GL 2.1 state tables): GL_PIXEL_MODE_BIT puts back
  // GL_MAP_COLOR, not the maps.
  glPushAttrib(GL_PIXEL_MODE_BIT);
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 1, values);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glPopAttrib();
  glGetIntegerv(GL_PIXEL_MAP_G_TO_G_SIZE, &size);
  EXPECT_EQ(size, 1);
  GLboolean mapColor = GL_TRUE;
  glGetBooleanv(GL_MAP_COLOR, &mapColor);
  EXPECT_FALSE(mapColor);
}

// Unsigned bytes of a [0,1] value as the colour buffer stores it.
int byteOf(float v) { return int(std::lround(v * 255.0f)); }

TEST(OSMesaPixelMaps, ColorMapsInDrawReadAndTexImage) {
  Current cur(8, 8);
  // R_TO_R inverts (256 entries), G_TO_G has 4 steps, B_TO_B two, A_TO_A one.
  GLfloat invert[256];
  for (int i = 0; i < 256; ++i) invert[i] = 1.0f - float(i) / 255.0f;
  const GLfloat steps[4] = {0, 0.25f, 0.5f, 1}, blue[2] = {0.2f, 0.8f}, alpha[1] = {0.6f};
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, invert);
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 4, steps);
  glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, blue);
  glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 1, alpha);
  // (200, 100, 60, 255): r -> 1 - 200/255; g: round(100/255 * 3) = 1 -> 0.25; b: round(60/255) = 0
  // -> 0.2; a -> 0.6. With GL_RED_SCALE 0.5 first: r = 100/255 -> 1 - 100/255.
  const GLubyte pixel[4] = {200, 100, 60, 255};
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  GLboolean on = GL_FALSE;
  glGetBooleanv(GL_MAP_COLOR, &on);
  EXPECT_TRUE(on);
  glWindowPos2i(0, 0);
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glWindowPos2i(1, 0);
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  glPixelTransferf(GL_RED_SCALE, 1);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  GLubyte out[2][4], texel[4];
  glReadPixels(0, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  const int expected[4] = {255 - 200, byteOf(0.25f), byteOf(0.2f), byteOf(0.6f)};
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(out[0][c], expected[c]) << c;
    EXPECT_EQ(texel[c], expected[c]) << c;
  }
  EXPECT_EQ(out[1][0], 255 - 100);
  // glReadPixels maps too: pixel 0 read with the maps again (r: 55 -> 200).
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  EXPECT_EQ(out[0][0], 200);
  EXPECT_EQ(out[0][1], byteOf(0.25f));  // 64/255 * 3 = 0.75 -> entry 1
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  glDeleteTextures(1, &tex);
}

TEST(OSMesaPixelMaps, IndicesThroughTheMaps) {
  Current cur(8, 8);
  // Colour indices become RGBA through I_TO_R/G/B/A after GL_INDEX_SHIFT and GL_INDEX_OFFSET,
  // looked up by their low bits (the map is 4 long: index & 3).
  const GLfloat red[4] = {0, 0.2f, 0.6f, 1}, one[1] = {1};
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, red);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, one);
  const GLubyte indices[4] = {0, 1, 6, 9};
  glWindowPos2i(0, 0);
  glDrawPixels(4, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, indices);  // entries 0, 1, 2, 1
  glPixelTransferi(GL_INDEX_SHIFT, -1);
  glPixelTransferi(GL_INDEX_OFFSET, 1);
  glWindowPos2i(0, 1);
  glDrawPixels(4, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, indices);  // (i >> 1) + 1: 1, 1, 4 -> 0, 5 -> 1
  glPixelTransferi(GL_INDEX_SHIFT, 0);
  glPixelTransferi(GL_INDEX_OFFSET, 0);
  GLubyte out[2][4][4];
  glReadPixels(0, 0, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, out);
  const float row0[4] = {0, 0.2f, 0.6f, 0.2f}, row1[4] = {0.2f, 0.2f, 0, 0.2f};
  for (int x = 0; x < 4; ++x) {
    EXPECT_EQ(out[0][x][0], byteOf(row0[x])) << x;
    EXPECT_EQ(out[1][x][0], byteOf(row1[x])) << x;
    EXPECT_EQ(out[0][x][1], 0);    // I_TO_G: one entry of 0
    EXPECT_EQ(out[0][x][3], 255);  // I_TO_A: one entry of 1
  }
  // Stencil indices through S_TO_S after the offset: drawn, read back and copied.
  const GLuint sToS[4] = {7, 5, 3, 1};
  glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 4, sToS);
  const GLubyte stencil[4] = {0, 1, 2, 3};
  glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
  glPixelTransferi(GL_INDEX_OFFSET, 1);
  glWindowPos2i(0, 2);
  glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);  // s2s[(s + 1) & 3]: 5 3 1 7
  glPixelTransferi(GL_INDEX_OFFSET, 0);
  GLubyte s[4];
  glReadPixels(0, 2, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);  // mapped again: s2s[v & 3]: 5 1 5 1
  EXPECT_EQ(s[0], 5);
  EXPECT_EQ(s[1], 1);
  EXPECT_EQ(s[2], 5);
  EXPECT_EQ(s[3], 1);
  glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
  glReadPixels(0, 2, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
  EXPECT_EQ(s[0], 5);
  EXPECT_EQ(s[1], 3);
  EXPECT_EQ(s[2], 1);
  EXPECT_EQ(s[3], 7);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(OSMesaBadInput, PixelIndicesOutOfRange) {
  // Float indices past any integer, NaN and shifts past 64 bits address the maps by their low
  // bits (or 0): no overflow, no crash.
  Current cur(4, 4);
  const GLfloat indices[4] = {1e30f, -1e30f, std::nanf(""), 3};
  glPixelTransferi(GL_INDEX_SHIFT, 70);
  glPixelTransferi(GL_INDEX_OFFSET, -2147483647);
  glWindowPos2i(0, 0);
  glDrawPixels(4, 1, GL_COLOR_INDEX, GL_FLOAT, indices);
  glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
  glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_FLOAT, indices);
  GLubyte s[4];
  glReadPixels(0, 0, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
  glPixelTransferi(GL_INDEX_SHIFT, -70);
  glDrawPixels(4, 1, GL_COLOR_INDEX, GL_FLOAT, indices);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(OSMesaPixelMaps, CopyPixelsDepthStencil) {
  Current cur(8, 8);
  // Depth 0.25 and stencil 3 drawn at (0,0); copied to (4,4) as GL_DEPTH_STENCIL.
  const GLuint packed = (GLuint(0.25 * 0xffffff) << 8) | 3u;
  glEnable(GL_DEPTH_TEST);  // depth is written by fragments that pass it
  glDepthFunc(GL_ALWAYS);
  glWindowPos2i(0, 0);
  glDrawPixels(1, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, &packed);
  ASSERT_EQ(error(), GLenum(GL_NO_ERROR));
  glWindowPos2i(4, 4);
  glCopyPixels(0, 0, 1, 1, GL_DEPTH_STENCIL);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  GLfloat depth = 0;
  GLubyte s = 0;
  glReadPixels(4, 4, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  glReadPixels(4, 4, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
  EXPECT_NEAR(depth, 0.25, 1e-6);
  EXPECT_EQ(s, 3);
  glCopyPixels(0, 0, 1, 1, GL_RGBA);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
}

}  // namespace
