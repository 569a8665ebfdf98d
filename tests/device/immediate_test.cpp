// Immediate mode, glRect, glArrayElement, glInterleavedArrays and the multi-draws on vgpu's
// device: pixels hand-derived from the primitives' coverage (GL pixel centres at half
// integers), errors as the GL 2.1 spec names them, and a lit scene against Mesa's llvmpipe.
#include "device_test_util.h"

namespace vgpu::testing {
namespace {

constexpr int W = 16, H = 16;

// Pixels (x, y) with x0 <= x < x1, y0 <= y < y1 have colour `in`, the others `out`.
void expectRect(const std::vector<uint8_t>& p, int x0, int y0, int x1, int y1, std::array<int, 4> in,
                std::array<int, 4> out = {0, 0, 0, 0}) {
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      bool inside = x >= x0 && x < x1 && y >= y0 && y < y1;
      ASSERT_EQ(pixelAt(p, W, x, y), inside ? in : out) << "pixel " << x << "," << y;
    }
}

TEST(Immediate, QuadCoversItsPixelCentres) {
  auto c = makeContext(W, H);
  pixelSpace(*c, W, H);
  c->Color4f(1, 0, 0, 1);
  c->Begin(GL_QUADS);
  c->Vertex4f(2, 3, 0, 1);
  c->Vertex4f(10, 3, 0, 1);
  c->Vertex4f(10, 7, 0, 1);
  c->Vertex4f(2, 7, 0, 1);
  c->End();
  EXPECT_EQ(c->GetError(), 0u);
  expectRect(pixels(*c, W, H), 2, 3, 10, 7, {255, 0, 0, 255});
}

TEST(Immediate, EachVertexKeepsTheColourCurrentWhenItWasGiven) {
  // Flat shading takes the provoking vertex: the last of each triangle.
  auto c = makeContext(W, H);
  pixelSpace(*c, W, H);
  c->ShadeModel(GL_FLAT);
  c->Begin(GL_TRIANGLES);
  c->Color4f(1, 0, 0, 1);
  c->Vertex4f(0, 0, 0, 1);
  c->Vertex4f(8, 0, 0, 1);
  c->Color4f(0, 0, 1, 1);
  c->Vertex4f(8, 16, 0, 1);  // blue provokes the first triangle
  c->Color4f(0, 1, 0, 1);
  c->Vertex4f(8, 0, 0, 1);
  c->Vertex4f(16, 0, 0, 1);
  c->Vertex4f(16, 16, 0, 1);  // green the second
  c->End();
  auto p = pixels(*c, W, H);
  EXPECT_EQ(pixelAt(p, W, 6, 2), (std::array<int, 4>{0, 0, 255, 255}));
  EXPECT_EQ(pixelAt(p, W, 14, 2), (std::array<int, 4>{0, 255, 0, 255}));
  EXPECT_EQ(pixelAt(p, W, 1, 14), (std::array<int, 4>{0, 0, 0, 0}));  // outside both
  // The current colour after glEnd is the last one given.
  GLfloat current[4];
  c->GetFloatv(GL_CURRENT_COLOR, current);
  EXPECT_EQ(current[1], 1.0f);
}

TEST(Immediate, QuadStripAndPolygon) {
  auto c = makeContext(W, H);
  pixelSpace(*c, W, H);
  c->ShadeModel(GL_FLAT);
  // Two quads of a strip: vertex 2i+3 provokes quad i (GL 2.1 table 2.2).
  c->Begin(GL_QUAD_STRIP);
  c->Color4f(0.2f, 0.2f, 0.2f, 1);
  c->Vertex4f(0, 0, 0, 1);
  c->Vertex4f(0, 4, 0, 1);
  c->Vertex4f(4, 0, 0, 1);
  c->Color4f(1, 0, 0, 1);
  c->Vertex4f(4, 4, 0, 1);
  c->Vertex4f(8, 0, 0, 1);
  c->Color4f(0, 1, 0, 1);
  c->Vertex4f(8, 4, 0, 1);
  c->End();
  // A polygon: the first vertex provokes.
  c->Begin(GL_POLYGON);
  c->Color4f(0, 0, 1, 1);
  c->Vertex4f(8, 8, 0, 1);
  c->Color4f(1, 1, 1, 1);
  c->Vertex4f(16, 8, 0, 1);
  c->Vertex4f(16, 16, 0, 1);
  c->Vertex4f(8, 16, 0, 1);
  c->End();
  auto p = pixels(*c, W, H);
  EXPECT_EQ(pixelAt(p, W, 2, 2), (std::array<int, 4>{255, 0, 0, 255}));
  EXPECT_EQ(pixelAt(p, W, 6, 2), (std::array<int, 4>{0, 255, 0, 255}));
  EXPECT_EQ(pixelAt(p, W, 12, 12), (std::array<int, 4>{0, 0, 255, 255}));
  EXPECT_EQ(pixelAt(p, W, 12, 2), (std::array<int, 4>{0, 0, 0, 0}));
}

TEST(Immediate, RectIsAPolygonOfItsCorners) {
  auto c = makeContext(W, H);
  pixelSpace(*c, W, H);
  c->Color4f(0, 1, 0, 1);
  c->Rectf(12, 10, 4, 2);  // corners in either order
  expectRect(pixels(*c, W, H), 4, 2, 12, 10, {0, 255, 0, 255});
}

TEST(Immediate, GenericAttributeZeroIsTheVertex) {
  auto c = makeContext(W, H);
  pixelSpace(*c, W, H);
  c->Color4f(1, 1, 0, 1);
  const GLfloat v[4][4] = {{0, 0, 0, 1}, {4, 0, 0, 1}, {4, 4, 0, 1}, {0, 4, 0, 1}};
  c->Begin(GL_QUADS);
  for (auto& q : v) c->VertexAttrib4fv(0, q);
  c->End();
  expectRect(pixels(*c, W, H), 0, 0, 4, 4, {255, 255, 0, 255});
}

TEST(Immediate, ErrorsOfBeginAndEnd) {
  auto c = makeContext(W, H);
  c->End();
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));  // End without Begin
  c->Begin(GL_POLYGON + 1);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_FALSE(c->insideBeginEnd());

  c->Begin(GL_TRIANGLES);
  c->Begin(GL_TRIANGLES);  // nested
  c->Translatef(1, 0, 0);  // not allowed between Begin and End
  GLfloat m[16];
  c->GetFloatv(GL_MODELVIEW_MATRIX, m);  // nor are queries
  c->Color4f(0, 1, 0, 1);                // attributes are
  c->Vertex4f(0, 0, 0, 1);
  EXPECT_EQ(c->GetError(), 0u);          // GetError itself is an error here and returns 0
  c->End();
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->GetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[12], 0.0f) << "Translatef between Begin and End changed the matrix";
  GLfloat color[4];
  c->GetFloatv(GL_CURRENT_COLOR, color);
  EXPECT_EQ(color[0], 0.0f);
  EXPECT_EQ(color[1], 1.0f);
  // Vertices outside Begin/End, incomplete primitives and empty batches draw nothing and are no error.
  c->Vertex4f(1, 1, 0, 1);
  c->Begin(GL_TRIANGLES);
  c->Vertex4f(0, 0, 0, 1);
  c->Vertex4f(1, 0, 0, 1);
  c->End();
  c->Begin(GL_QUADS);
  c->End();
  EXPECT_EQ(c->GetError(), 0u);
  auto p = pixels(*c, W, H);
  EXPECT_EQ(countDifferent(p, std::vector<uint8_t>(p.size(), 0), 0), 0);
}

TEST(Immediate, ArrayElementReadsTheEnabledArrays) {
  auto c = makeContext(W, H);
  pixelSpace(*c, W, H);
  const GLfloat pos[] = {0, 0, 8, 0, 8, 8, 0, 8, 8, 8, 16, 8, 16, 16, 8, 16};
  const GLubyte col[] = {255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255,
                         0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255};
  c->LegacyArrayPointer(GL_VERTEX_ARRAY, 2, GL_FLOAT, 0, pos);
  c->LegacyArrayPointer(GL_COLOR_ARRAY, 4, GL_UNSIGNED_BYTE, 0, col);
  c->EnableClientState(GL_VERTEX_ARRAY);
  c->EnableClientState(GL_COLOR_ARRAY);
  c->Begin(GL_QUADS);
  for (int i = 7; i >= 0; --i) c->ArrayElement(i);
  c->End();
  EXPECT_EQ(c->GetError(), 0u);
  auto p = pixels(*c, W, H);
  EXPECT_EQ(pixelAt(p, W, 3, 3), (std::array<int, 4>{255, 0, 0, 255}));
  EXPECT_EQ(pixelAt(p, W, 12, 12), (std::array<int, 4>{0, 0, 255, 255}));
  EXPECT_EQ(pixelAt(p, W, 12, 3), (std::array<int, 4>{0, 0, 0, 0}));
  // ArrayElement sets the current colour from the array, as glColor would.
  GLfloat color[4];
  c->GetFloatv(GL_CURRENT_COLOR, color);
  EXPECT_EQ(color[0], 1.0f);
  EXPECT_EQ(color[2], 0.0f);
  c->ArrayElement(-1);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
}

TEST(Immediate, InterleavedArraysFollowTable2_5) {
  auto c = makeContext(W, H);
  pixelSpace(*c, W, H);
  // GL_C4UB_V2F: 4 colour bytes then 2 floats, stride 12.
  struct V {
    GLubyte c[4];
    GLfloat x, y;
  };
  const V v[] = {{{0, 255, 255, 255}, 4, 4}, {{0, 255, 255, 255}, 12, 4}, {{0, 255, 255, 255}, 12, 12},
                 {{0, 255, 255, 255}, 4, 12}};
  c->InterleavedArrays(GL_C4UB_V2F, 0, v);
  EXPECT_EQ(c->GetError(), 0u);
  c->DrawArrays(GL_QUADS, 0, 4);
  expectRect(pixels(*c, W, H), 4, 4, 12, 12, {0, 255, 255, 255});
  c->InterleavedArrays(GL_RGBA, 0, v);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->InterleavedArrays(GL_V2F, -4, v);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
}

TEST(Immediate, MultiDrawAndRangeElements) {
  auto c = makeContext(W, H);
  pixelSpace(*c, W, H);
  const GLfloat pos[] = {0, 0, 4, 0, 4, 4, 0, 4, 8, 8, 12, 8, 12, 12, 8, 12};
  c->LegacyArrayPointer(GL_VERTEX_ARRAY, 2, GL_FLOAT, 0, pos);
  c->EnableClientState(GL_VERTEX_ARRAY);
  c->Color4f(1, 1, 1, 1);
  const GLint first[] = {0, 4};
  const GLsizei count[] = {4, 4};
  c->MultiDrawArrays(GL_QUADS, first, count, 2);
  EXPECT_EQ(c->GetError(), 0u);
  auto p = pixels(*c, W, H);
  EXPECT_EQ(pixelAt(p, W, 2, 2)[0], 255);
  EXPECT_EQ(pixelAt(p, W, 10, 10)[0], 255);
  EXPECT_EQ(pixelAt(p, W, 6, 6)[0], 0);

  c->Clear(GL_COLOR_BUFFER_BIT);
  const GLushort idx[] = {4, 5, 6, 7};
  c->DrawRangeElements(GL_QUADS, 4, 7, 4, GL_UNSIGNED_SHORT, idx);
  EXPECT_EQ(c->GetError(), 0u);
  p = pixels(*c, W, H);
  EXPECT_EQ(pixelAt(p, W, 2, 2)[0], 0);
  EXPECT_EQ(pixelAt(p, W, 10, 10)[0], 255);
  c->DrawRangeElements(GL_QUADS, 7, 4, 4, GL_UNSIGNED_SHORT, idx);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  const GLsizei bad[] = {4, -1};
  c->MultiDrawArrays(GL_QUADS, first, bad, 2);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->MultiDrawArrays(GL_QUADS, nullptr, nullptr, 1);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  const void* const indices[] = {idx};
  c->MultiDrawElements(GL_QUADS, count, GL_FLOAT, indices, 1);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
}

// A lit, flat- and smooth-shaded scene of quads, a quad strip, a polygon and triangles, drawn
// the same way on vgpu and on Mesa.
template <class G>
void litScene(G& g) {
  g.Viewport(0, 0, 64, 64);
  g.ClearColor(0.1f, 0.1f, 0.2f, 1);
  g.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  g.MatrixMode(GL_PROJECTION);
  g.LoadIdentity();
  g.Frustum(-1, 1, -1, 1, 2, 20);
  g.MatrixMode(GL_MODELVIEW);
  g.LoadIdentity();
  g.Translatef(0, 0, -6);
  g.Rotatef(30, 1, 0.5f, 0);
  g.Enable(GL_DEPTH_TEST);
  g.Enable(GL_LIGHTING);
  g.Enable(GL_LIGHT0);
  const GLfloat pos[4] = {2, 3, 4, 0};
  g.Lightfv(GL_LIGHT0, GL_POSITION, pos);
  const GLfloat red[4] = {0.8f, 0.1f, 0.1f, 1};
  g.Materialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
  g.ShadeModel(GL_FLAT);
  g.Begin(GL_QUADS);  // a cube's six faces
  const float f[6][3] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  for (auto& n : f) {
    g.Normal3f(n[0], n[1], n[2]);
    float u[3] = {n[1], n[2], n[0]}, v[3] = {n[2], n[0], n[1]};
    for (int k = 0; k < 4; ++k) {
      float a = (k == 0 || k == 3) ? -1 : 1, b = k < 2 ? -1 : 1;
      g.Vertex4f(n[0] + a * u[0] + b * v[0], n[1] + a * u[1] + b * v[1], n[2] + a * u[2] + b * v[2], 1);
    }
  }
  g.End();
  g.ShadeModel(GL_SMOOTH);
  g.Disable(GL_LIGHTING);
  g.Begin(GL_QUAD_STRIP);
  for (int i = 0; i <= 6; ++i) {
    g.Color4f(i / 6.0f, 1 - i / 6.0f, 0.5f, 1);
    g.Vertex4f(-2.5f + i * 0.8f, -2.5f, 1.5f, 1);
    g.Vertex4f(-2.5f + i * 0.8f, -1.8f, 1.8f, 1);
  }
  g.End();
  g.Begin(GL_POLYGON);
  for (int i = 0; i < 6; ++i) {
    float a = float(i) * 3.14159265f / 3;
    g.Color4f(0.5f + 0.5f * std::cos(a), 0.5f + 0.5f * std::sin(a), 1, 1);
    g.Vertex4f(1.8f + 0.6f * std::cos(a), 1.8f + 0.6f * std::sin(a), 1.2f, 1);
  }
  g.End();
  g.Rectf(-2.8f, 1.5f, -1.9f, 2.6f);
  g.Finish();
}

TEST(Immediate, LitSceneMatchesMesa) {
  expectSameAsMesa([](auto& g) { litScene(g); }, 64, 64, {26, 26, 51, 255}, 1000);
}

// A point light given with w != 1 is at xyz / w (superquadrics places it at (10, 1, 1, 10)),
// lit with specular highlights, smooth-shaded on a sphere-like fan of normals.
template <class G>
void homogeneousLightScene(G& g) {
  g.Viewport(0, 0, 64, 64);
  g.ClearColor(0, 0, 0, 1);
  g.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  g.MatrixMode(GL_PROJECTION);
  g.LoadIdentity();
  g.Frustum(-0.2, 0.2, -0.2, 0.2, 1, 20);
  g.MatrixMode(GL_MODELVIEW);
  g.LoadIdentity();
  g.Enable(GL_LIGHTING);
  g.Enable(GL_LIGHT0);
  g.Enable(GL_NORMALIZE);
  const GLfloat pos[4] = {10, 1, 1, 10};
  g.Lightfv(GL_LIGHT0, GL_POSITION, pos);
  const GLfloat spec[4] = {0.8f, 0.8f, 0.8f, 1}, shininess = 50;
  g.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  g.Materialfv(GL_FRONT_AND_BACK, GL_SHININESS, &shininess);
  g.Translatef(0, 0, -5);
  g.Scalef(0.7f, 0.7f, 0.7f);
  g.Begin(GL_QUADS);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      for (int k = 0; k < 4; ++k) {
        const float x = -1 + 0.25f * float(i + (k == 1 || k == 2)), y = -1 + 0.25f * float(j + (k >= 2));
        g.Normal3f(x, y, 1.2f);
        g.Vertex4f(x, y, 0, 1);
      }
    }
  g.End();
  g.Finish();
}

TEST(Immediate, HomogeneousPointLightMatchesMesa) {
  expectSameAsMesa([](auto& g) { homogeneousLightScene(g); }, 64, 64, {0, 0, 0, 255}, 1000);
}

}  // namespace
}  // namespace vgpu::testing
