// Line and polygon stipple (GL 2.1 sections 3.4.2, 3.5.2): pixels worked out by hand from the
// patterns, the state and its errors, and stippled scenes against Mesa's llvmpipe pixel for pixel.
#include "device_test_util.h"

namespace vgpu::testing {
namespace {

class MesaStippleGL : public MesaGL {
 public:
  explicit MesaStippleGL(const OSMesaReference& r) : MesaGL(r), r_(r) {}
  void LineStipple(GLint f, GLushort p) { r_.fn<void (*)(GLint, GLushort)>("glLineStipple")(f, p); }
  void PolygonStipple(const GLubyte* m) { r_.fn<void (*)(const GLubyte*)>("glPolygonStipple")(m); }

 private:
  const OSMesaReference& r_;
};

TEST(LineStipple, DrawsThePatternsPixelsAlongTheMajorAxis) {
  auto c = makeContext(32, 8);
  pixelSpace(*c, 32, 8);
  c->Enable(GL_LINE_STIPPLE);
  c->LineStipple(2, 0b0000000000110101);  // bits 0, 2, 4, 5 -> pixels 0-1, 4-5, 8-11
  c->Begin(GL_LINES);
  c->Vertex4f(0, 2.5f, 0, 1);
  c->Vertex4f(32, 2.5f, 0, 1);
  c->End();
  const auto p = pixels(*c, 32, 8);
  std::string row;
  for (int x = 0; x < 32; ++x) row += pixelAt(p, 32, x, 2)[0] ? '#' : '.';
  // The pattern repeats every 16 bits x 2 pixels.
  EXPECT_EQ(row, "##..##..####....................");
  // A strip carries the counter on; GL_LINES starts each segment again.
  c->Clear(GL_COLOR_BUFFER_BIT);
  c->LineStipple(1, 0x00ff);
  c->Begin(GL_LINE_STRIP);
  c->Vertex4f(0, 4.5f, 0, 1);
  c->Vertex4f(4, 4.5f, 0, 1);
  c->Vertex4f(32, 4.5f, 0, 1);
  c->End();
  c->Begin(GL_LINES);
  c->Vertex4f(0, 6.5f, 0, 1);
  c->Vertex4f(4, 6.5f, 0, 1);
  c->Vertex4f(4, 6.5f, 0, 1);
  c->Vertex4f(32, 6.5f, 0, 1);
  c->End();
  const auto q = pixels(*c, 32, 8);
  std::string strip, lines;
  for (int x = 0; x < 32; ++x) {
    strip += pixelAt(q, 32, x, 4)[0] ? '#' : '.';
    lines += pixelAt(q, 32, x, 6)[0] ? '#' : '.';
  }
  EXPECT_EQ(strip, "########........########........");
  EXPECT_EQ(lines, "############........########....");
  GLint v = 0;
  c->GetIntegerv(GL_LINE_STIPPLE_PATTERN, &v);
  EXPECT_EQ(v, 0x00ff);
  c->LineStipple(1000, 1);  // the repeat count is clamped to [1, 256]
  c->GetIntegerv(GL_LINE_STIPPLE_REPEAT, &v);
  EXPECT_EQ(v, 256);
  EXPECT_EQ(c->IsEnabled(GL_LINE_STIPPLE), GL_TRUE);
  c->PushAttrib(GL_LINE_BIT);
  c->LineStipple(3, 0x1234);
  c->Disable(GL_LINE_STIPPLE);
  c->PopAttrib();
  EXPECT_EQ(c->IsEnabled(GL_LINE_STIPPLE), GL_TRUE);
  c->GetIntegerv(GL_LINE_STIPPLE_PATTERN, &v);
  EXPECT_EQ(v, 1);
  c->Begin(GL_LINES);
  c->LineStipple(1, 1);
  c->End();
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
}

TEST(PolygonStipple, MasksFilledPolygonsByWindowPosition) {
  auto c = makeContext(64, 64);
  pixelSpace(*c, 64, 64);
  // Rows alternate all-on / checkerboard: byte 0 of a row is pixels 0-7, MSB first.
  GLubyte mask[128];
  for (int y = 0; y < 32; ++y)
    for (int b = 0; b < 4; ++b) mask[y * 4 + b] = y % 2 ? 0xaa : 0xff;
  c->PolygonStipple(mask);
  c->Enable(GL_POLYGON_STIPPLE);
  c->Rectf(0, 0, 64, 64);
  c->WindowPos3f(40, 40, 0);
  static const GLubyte bits[4] = {0xff, 0, 0, 0};
  c->Bitmap(8, 1, 0, 0, 0, 0, bits);  // pixel rectangles are not stippled
  const auto p = pixels(*c, 64, 64);
  EXPECT_NE(pixelAt(p, 64, 3, 0)[0], 0);   // row 0: all on
  EXPECT_NE(pixelAt(p, 64, 0, 1)[0], 0);   // row 1: 0xaa, pixel 0 = MSB = 1
  EXPECT_EQ(pixelAt(p, 64, 1, 1)[0], 0);
  EXPECT_EQ(pixelAt(p, 64, 33, 33)[0], 0);  // the pattern repeats every 32 pixels
  EXPECT_NE(pixelAt(p, 64, 41, 40)[0], 0);  // the bitmap's row is whole (window row 40 is even anyway)
  EXPECT_EQ(pixelAt(p, 64, 43, 41)[0], 0);  // odd row, pixel 3 of its byte, outside the bitmap: off
  EXPECT_EQ(c->GetError(), 0u);
  GLubyte back[128] = {};
  c->GetPolygonStipple(back);
  EXPECT_EQ(std::vector<GLubyte>(back, back + 128), std::vector<GLubyte>(mask, mask + 128));
  c->GetPolygonStipple(nullptr);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
}

template <class GL>
void stippledScene(GL& gl) {
  gl.Viewport(0, 0, 64, 64);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Ortho(-1, 1, -1, 1, -1, 1);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.ClearColor(0, 0, 0, 0);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  GLubyte mask[128];
  for (int i = 0; i < 128; ++i) mask[i] = GLubyte(0x5a ^ (i * 37));
  gl.PolygonStipple(mask);
  gl.Enable(GL_POLYGON_STIPPLE);
  gl.Begin(GL_TRIANGLES);
  gl.Color4f(1, 0, 0, 1);
  gl.Vertex4f(-0.9f, -0.9f, 0, 1);
  gl.Color4f(0, 1, 0, 1);
  gl.Vertex4f(0.1f, -0.8f, 0, 1);
  gl.Color4f(0, 0, 1, 1);
  gl.Vertex4f(-0.5f, 0.2f, 0, 1);
  gl.End();
  gl.Disable(GL_POLYGON_STIPPLE);
  gl.Enable(GL_LINE_STIPPLE);
  gl.LineStipple(3, 0x3c9f);
  gl.Color4f(1, 1, 0, 1);
  gl.Begin(GL_LINE_STRIP);
  gl.Vertex4f(0.05f, -0.95f, 0, 1);
  gl.Vertex4f(0.93f, -0.3f, 0, 1);
  gl.Vertex4f(0.2f, 0.1f, 0, 1);
  gl.Vertex4f(0.31f, 0.97f, 0, 1);
  gl.End();
  gl.LineStipple(1, 0xf0f3);
  gl.Begin(GL_LINE_LOOP);
  gl.Color4f(0, 1, 1, 1);
  gl.Vertex4f(-0.9f, 0.3f, 0, 1);
  gl.Vertex4f(-0.2f, 0.35f, 0, 1);
  gl.Color4f(1, 0, 1, 1);
  gl.Vertex4f(-0.4f, 0.9f, 0, 1);
  gl.End();
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  gl.LineStipple(2, 0x7777);
  gl.Color4f(1, 1, 1, 1);
  gl.Rectf(0.4f, 0.3f, 0.9f, 0.8f);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.Disable(GL_LINE_STIPPLE);
}

TEST(Stipple, LinesAndPolygonsAsMesaDrawsThem) {
  expectSameAsMesa<MesaStippleGL>([](auto& gl) { stippledScene(gl); }, 64, 64, {0, 0, 0, 0}, 150);
}

}  // namespace
}  // namespace vgpu::testing
