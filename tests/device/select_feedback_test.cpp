// Selection and feedback (GL 2.1 sections 5.2-5.3): hit records and feedback tokens worked out by
// hand from the primitives drawn (window z of glOrtho(0, w, 0, h, -1, 1) is (1 - z) / 2, scaled to
// 2^32 - 1 in hit records), the errors of both modes, and picking and feedback scenes read back
// from Mesa's libOSMesa.
#include <cmath>

#include "device_test_util.h"

namespace vgpu::testing {
namespace {

// The same calls on Mesa, under ctx::Context's names.
class MesaSelectGL : public MesaGL {
 public:
  explicit MesaSelectGL(const OSMesaReference& r) : MesaGL(r), r_(r) {}
  GLint RenderMode(GLenum m) { return r_.fn<GLint (*)(GLenum)>("glRenderMode")(m); }
  void SelectBuffer(GLsizei n, GLuint* b) { r_.fn<void (*)(GLsizei, GLuint*)>("glSelectBuffer")(n, b); }
  void FeedbackBuffer(GLsizei n, GLenum t, GLfloat* b) {
    r_.fn<void (*)(GLsizei, GLenum, GLfloat*)>("glFeedbackBuffer")(n, t, b);
  }
  void InitNames() { r_.fn<void (*)()>("glInitNames")(); }
  void PushName(GLuint n) { r_.fn<void (*)(GLuint)>("glPushName")(n); }
  void PopName() { r_.fn<void (*)()>("glPopName")(); }
  void LoadName(GLuint n) { r_.fn<void (*)(GLuint)>("glLoadName")(n); }
  void PassThrough(GLfloat t) { r_.fn<void (*)(GLfloat)>("glPassThrough")(t); }
  void LineStipple(GLint f, GLushort p) { r_.fn<void (*)(GLint, GLushort)>("glLineStipple")(f, p); }
  void LoadMatrixf(const GLfloat* m) { r_.fn<void (*)(const GLfloat*)>("glLoadMatrixf")(m); }
  void MultMatrixf(const GLfloat* m) { r_.fn<void (*)(const GLfloat*)>("glMultMatrixf")(m); }

 private:
  const OSMesaReference& r_;
};

GLuint scaledZ(double z) { return GLuint(std::lround(z * 4294967295.0)); }

template <class GL>
void triangle(GL& gl, float x, float y, float size, float z) {
  gl.Begin(GL_TRIANGLES);
  gl.Vertex4f(x, y, z, 1);
  gl.Vertex4f(x + size, y, z, 1);
  gl.Vertex4f(x, y + size, z, 1);
  gl.End();
}

TEST(Selection, HitRecordsHoldTheNamesAndTheZRangeAfterClipping) {
  auto c = makeContext(32, 32);
  pixelSpace(*c, 32, 32);
  c->ClearColor(0.25f, 0.5f, 0.75f, 1);
  c->Clear(GL_COLOR_BUFFER_BIT);
  std::vector<GLuint> buf(64, 0xdeadbeef);
  c->SelectBuffer(GLsizei(buf.size()), buf.data());
  EXPECT_EQ(c->RenderMode(GL_SELECT), 0);  // leaving GL_RENDER
  c->InitNames();
  c->PushName(1);
  triangle(*c, 2, 2, 10, 0);  // z 0.5
  c->LoadName(2);
  triangle(*c, 100, 2, 10, 0);  // outside the view volume: no hit
  c->LoadName(3);
  c->Begin(GL_LINES);  // window z 0.25 to 0.75
  c->Vertex4f(1, 20, 0.5f, 1);
  c->Vertex4f(30, 20, -0.5f, 1);
  c->End();
  c->PushName(4);
  c->Begin(GL_TRIANGLES);  // through the near plane (window z 0 there): clipped to z 0 .. 0.5
  c->Vertex4f(5, 5, 0, 1);
  c->Vertex4f(25, 5, 3, 1);
  c->Vertex4f(5, 25, 3, 1);
  c->End();
  c->PopName();
  c->LoadName(5);
  c->Clear(GL_COLOR_BUFFER_BIT);  // no hit, and nothing is cleared
  c->RasterPos4f(4, 4, 0.5f, 1);  // a valid raster position is a hit at its z (0.25)
  GLint depth = -1;
  c->GetIntegerv(GL_NAME_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 1);
  GLint mode = 0;
  c->GetIntegerv(GL_RENDER_MODE, &mode);
  EXPECT_EQ(mode, GL_SELECT);
  EXPECT_EQ(c->RenderMode(GL_RENDER), 4);
  EXPECT_EQ(c->GetError(), 0u);
  const std::vector<GLuint> expected = {
      1, scaledZ(0.5), scaledZ(0.5), 1,           //
      1, scaledZ(0.25), scaledZ(0.75), 3,         //
      2, 0, scaledZ(0.5), 3, 4,                   //
      1, scaledZ(0.25), scaledZ(0.25), 5,         //
      0xdeadbeef};
  EXPECT_EQ(std::vector<GLuint>(buf.begin(), buf.begin() + GLsizei(expected.size())), expected);
  EXPECT_EQ(scaledZ(0.5), 2147483648u);
  // Selection drew and cleared nothing.
  EXPECT_EQ(countNot(pixels(*c, 32, 32), {64, 128, 191, 255}), 0);
}

TEST(Selection, OverflowGivesANegativeHitCount) {
  auto c = makeContext(16, 16);
  pixelSpace(*c, 16, 16);
  std::vector<GLuint> buf(6, 7);
  c->SelectBuffer(5, buf.data());
  c->RenderMode(GL_SELECT);
  c->InitNames();
  c->PushName(9);
  triangle(*c, 1, 1, 5, 0);
  c->LoadName(10);
  triangle(*c, 1, 1, 5, 0);
  EXPECT_EQ(c->RenderMode(GL_RENDER), -1);
  // The words that fit are written, the sixth is not.
  EXPECT_EQ(buf, (std::vector<GLuint>{1, scaledZ(0.5), scaledZ(0.5), 9, 1, 7}));
  // Selection again from the start of the buffer.
  c->RenderMode(GL_SELECT);
  c->PushName(11);
  triangle(*c, 1, 1, 5, 0);
  EXPECT_EQ(c->RenderMode(GL_RENDER), 1);
  EXPECT_EQ(buf[3], 11u);
  EXPECT_EQ(c->GetError(), 0u);
}

TEST(Selection, Errors) {
  auto c = makeContext(16, 16);
  EXPECT_EQ(c->RenderMode(GL_SELECT), 0);  // no select buffer yet
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  GLint mode = 0;
  c->GetIntegerv(GL_RENDER_MODE, &mode);
  EXPECT_EQ(mode, GL_RENDER);
  c->PushName(1);  // outside selection: ignored
  c->PopName();
  c->LoadName(1);
  EXPECT_EQ(c->GetError(), 0u);
  c->SelectBuffer(-1, nullptr);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->SelectBuffer(4, nullptr);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(c->RenderMode(GL_TEXTURE_2D), 0);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  GLuint buf[8];
  c->SelectBuffer(8, buf);
  c->RenderMode(GL_SELECT);
  c->SelectBuffer(8, buf);  // in selection mode
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->LoadName(3);  // empty stack
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->PopName();
  EXPECT_EQ(c->GetError(), GLenum(GL_STACK_UNDERFLOW));
  GLint max = 0;
  c->GetIntegerv(GL_MAX_NAME_STACK_DEPTH, &max);
  EXPECT_EQ(max, 64);
  for (GLint i = 0; i < max; ++i) c->PushName(GLuint(i));
  EXPECT_EQ(c->GetError(), 0u);
  c->PushName(99);
  EXPECT_EQ(c->GetError(), GLenum(GL_STACK_OVERFLOW));
  c->Begin(GL_TRIANGLES);
  EXPECT_EQ(c->RenderMode(GL_RENDER), 0);
  c->End();
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  void* p = nullptr;
  c->GetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
  EXPECT_EQ(p, static_cast<void*>(buf));
  GLint size = 0;
  c->GetIntegerv(GL_SELECTION_BUFFER_SIZE, &size);
  EXPECT_EQ(size, 8);
  EXPECT_EQ(c->RenderMode(GL_RENDER), 0);
  c->GetIntegerv(GL_NAME_STACK_DEPTH, &size);
  EXPECT_EQ(size, 0);
}

TEST(Feedback, TokensOfEachPrimitiveAfterClipping) {
  auto c = makeContext(32, 32);
  pixelSpace(*c, 32, 32);
  std::vector<GLfloat> buf(256, -99);
  c->FeedbackBuffer(GLsizei(buf.size()), GL_3D_COLOR, buf.data());
  c->RenderMode(GL_FEEDBACK);
  c->Color4f(1, 0, 0, 1);
  c->Begin(GL_POINTS);
  c->Vertex4f(5.5f, 6.5f, 0, 1);
  c->Vertex4f(50, 6.5f, 0, 1);  // outside: nothing
  c->End();
  c->PassThrough(7);
  c->Begin(GL_LINE_STRIP);
  c->Color4f(0, 1, 0, 1);
  c->Vertex4f(1, 1, 0.5f, 1);
  c->Vertex4f(9, 1, 0.5f, 1);
  c->Color4f(0, 0, 1, 0.5f);
  c->Vertex4f(9, 9, -0.5f, 1);
  c->End();
  c->Begin(GL_TRIANGLES);  // the left half is outside: clipped at x = 0 into four vertices
  c->Color4f(1, 1, 1, 1);
  c->Vertex4f(-8, 0, 0, 1);
  c->Vertex4f(8, 0, 0, 1);
  c->Vertex4f(8, 16, 0, 1);
  c->End();
  const GLint n = c->RenderMode(GL_RENDER);
  EXPECT_EQ(c->GetError(), 0u);
  const std::vector<GLfloat> head = {
      GL_POINT_TOKEN, 5.5f, 6.5f, 0.5f, 1, 0, 0, 1,                     //
      GL_PASS_THROUGH_TOKEN, 7,                                          //
      GL_LINE_RESET_TOKEN, 1, 1, 0.25f, 0, 1, 0, 1, 9, 1, 0.25f, 0, 1, 0, 1,  //
      GL_LINE_TOKEN, 9, 1, 0.25f, 0, 1, 0, 1, 9, 9, 0.75f, 0, 0, 1, 0.5f,      //
      GL_POLYGON_TOKEN, 4};
  ASSERT_EQ(n, GLint(head.size() + 4 * 7));
  for (size_t i = 0; i < head.size(); ++i) EXPECT_FLOAT_EQ(buf[i], head[i]) << "value " << i;
  // The clipped polygon: (0,0), (8,0), (8,16), (0,8), in its winding from some start.
  std::vector<std::pair<float, float>> poly;
  for (int v = 0; v < 4; ++v) {
    const float* p = &buf[head.size() + size_t(v) * 7];
    poly.push_back({p[0], p[1]});
    EXPECT_FLOAT_EQ(p[2], 0.5f);
    EXPECT_FLOAT_EQ(p[3], 1.0f);
  }
  const std::vector<std::pair<float, float>> ccw = {{0, 0}, {8, 0}, {8, 16}, {0, 8}};
  bool found = false;
  for (int start = 0; start < 4; ++start) {
    bool same = true;
    for (int v = 0; v < 4; ++v)
      same = same && std::fabs(poly[size_t(v)].first - ccw[size_t((start + v) % 4)].first) < 1e-4f &&
             std::fabs(poly[size_t(v)].second - ccw[size_t((start + v) % 4)].second) < 1e-4f;
    found = found || same;
  }
  EXPECT_TRUE(found) << poly[0].first << "," << poly[0].second << " " << poly[1].first << "," << poly[1].second << " "
                     << poly[2].first << "," << poly[2].second << " " << poly[3].first << "," << poly[3].second;
  EXPECT_EQ(buf[size_t(n)], -99.0f);
}

TEST(Feedback, VertexTypesPixelRectanglesAndOverflow) {
  auto c = makeContext(16, 16);
  pixelSpace(*c, 16, 16);
  std::vector<GLfloat> buf(64, -99);
  c->FeedbackBuffer(GLsizei(buf.size()), GL_4D_COLOR_TEXTURE, buf.data());
  c->RenderMode(GL_FEEDBACK);
  c->Color4f(0.5f, 0.25f, 1, 1);
  c->MultiTexCoord4f(GL_TEXTURE0, 0.5f, 2, 3, 4);
  c->Begin(GL_POINTS);
  c->Vertex4f(6, 8, 0, 2);  // window (3, 4), clip w 2
  c->End();
  c->WindowPos3f(2, 3, 0.5f);
  static const GLubyte bits[4] = {0xff, 0, 0, 0};
  c->Bitmap(8, 1, 0, 0, 1, 0, bits);  // moves the raster position by 1
  c->DrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bits);
  c->CopyPixels(0, 0, 1, 1, GL_COLOR);
  EXPECT_EQ(c->RenderMode(GL_RENDER), 4 * 13);
  const std::vector<GLfloat> expected = {
      GL_POINT_TOKEN, 3, 4, 0.5f, 2, 0.5f, 0.25f, 1, 1, 0.5f, 2, 3, 4,       //
      GL_BITMAP_TOKEN, 2, 3, 0.5f, 1, 0.5f, 0.25f, 1, 1, 0.5f, 2, 3, 4,      //
      GL_DRAW_PIXEL_TOKEN, 3, 3, 0.5f, 1, 0.5f, 0.25f, 1, 1, 0.5f, 2, 3, 4,  //
      GL_COPY_PIXEL_TOKEN, 3, 3, 0.5f, 1, 0.5f, 0.25f, 1, 1, 0.5f, 2, 3, 4};
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_FLOAT_EQ(buf[i], expected[i]) << "value " << i;
  // GL_2D in a buffer of 4: a point (3 values) fits, a second does not.
  c->FeedbackBuffer(4, GL_2D, buf.data());
  c->RenderMode(GL_FEEDBACK);
  c->Begin(GL_POINTS);
  c->Vertex4f(1, 2, 0, 1);
  c->Vertex4f(3, 4, 0, 1);
  c->End();
  EXPECT_EQ(c->RenderMode(GL_RENDER), -1);
  EXPECT_EQ(std::vector<GLfloat>(buf.begin(), buf.begin() + 5), (std::vector<GLfloat>{GL_POINT_TOKEN, 1, 2, GL_POINT_TOKEN, 2}));
  EXPECT_EQ(c->GetError(), 0u);
}

TEST(Feedback, Errors) {
  auto c = makeContext(16, 16);
  GLfloat buf[8];
  EXPECT_EQ(c->RenderMode(GL_FEEDBACK), 0);  // no feedback buffer yet
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->FeedbackBuffer(8, GL_RGBA, buf);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->FeedbackBuffer(-1, GL_2D, buf);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->FeedbackBuffer(8, GL_2D, nullptr);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->PassThrough(1);  // outside feedback: ignored
  EXPECT_EQ(c->GetError(), 0u);
  c->FeedbackBuffer(8, GL_3D, buf);
  c->RenderMode(GL_FEEDBACK);
  c->FeedbackBuffer(8, GL_3D, buf);  // in feedback mode
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  GLint v = 0;
  c->GetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &v);
  EXPECT_EQ(v, GL_3D);
  c->GetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &v);
  EXPECT_EQ(v, 8);
  EXPECT_EQ(c->RenderMode(GL_RENDER), 0);
}

// Picking as old programs do it: a pick matrix (gluPickMatrix's) in front of a perspective
// projection, named objects, the hit records read back; then the same scene in feedback.
template <class GL>
std::pair<std::vector<GLuint>, GLint> pickScene(GL& gl, float pickX, float pickY) {
  gl.Viewport(0, 0, 64, 64);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  const float sx = 64 / 6.0f, sy = 64 / 6.0f;  // gluPickMatrix(x, y, 6, 6, {0, 0, 64, 64})
  const float pick[16] = {sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, 1, 0, (64 - 2 * pickX) / 6, (64 - 2 * pickY) / 6, 0, 1};
  gl.MultMatrixf(pick);
  gl.Frustum(-1, 1, -1, 1, 1, 10);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.Translatef(0, 0, -4);
  std::vector<GLuint> buf(128, 0);
  gl.SelectBuffer(GLsizei(buf.size()), buf.data());
  gl.RenderMode(GL_SELECT);
  gl.InitNames();
  gl.PushName(0);
  for (int i = 0; i < 3; ++i) {
    gl.LoadName(GLuint(10 + i));
    gl.PushMatrix();
    gl.Translatef(-2.0f + 2.0f * float(i), 0.5f * float(i), -0.7f * float(i));
    gl.Rotatef(30.0f * float(i), 1, 0.5f, 0);
    gl.Begin(GL_QUADS);
    gl.Vertex4f(-0.8f, -0.8f, 0, 1);
    gl.Vertex4f(0.8f, -0.8f, 0.3f, 1);
    gl.Vertex4f(0.8f, 0.8f, 0, 1);
    gl.Vertex4f(-0.8f, 0.8f, -0.3f, 1);
    gl.End();
    gl.PushName(GLuint(100 + i));
    gl.Begin(GL_LINES);
    gl.Vertex4f(-1.2f, 0, 0.2f, 1);
    gl.Vertex4f(1.2f, 0, -0.2f, 1);
    gl.End();
    gl.PopName();
    gl.PopMatrix();
  }
  const GLint hits = gl.RenderMode(GL_RENDER);
  return {buf, hits};
}

// Reads the hit records: names exactly, z within float rounding (Mesa scales in single precision).
void expectSameHits(const std::pair<std::vector<GLuint>, GLint>& ours, const std::pair<std::vector<GLuint>, GLint>& mesa) {
  ASSERT_EQ(ours.second, mesa.second);
  size_t i = 0;
  for (GLint h = 0; h < ours.second; ++h) {
    ASSERT_EQ(ours.first[i], mesa.first[i]) << "names in hit " << h;
    for (size_t k = 1; k <= 2; ++k)
      EXPECT_NEAR(double(ours.first[i + k]), double(mesa.first[i + k]), 4096.0) << "z of hit " << h;
    for (size_t k = 3; k < 3 + ours.first[i]; ++k) EXPECT_EQ(ours.first[i + k], mesa.first[i + k]);
    i += 3 + ours.first[i];
  }
}

TEST(Selection, PickingMatchesMesa) {
  OSMesaReference mesa(64, 64);
  if (!mesa.available()) VGPU_MISSING_DEPENDENCY("Mesa's libOSMesa (Debian libosmesa6)");
  MesaSelectGL m(mesa);
  auto c = makeContext(64, 64);
  int total = 0;
  for (auto [x, y] : {std::pair<float, float>{32, 32}, {12, 30}, {50, 40}, {32, 20}, {2, 2}}) {
    const auto expected = pickScene(m, x, y);
    ASSERT_EQ(m.GetError(), 0u);
    const auto ours = pickScene(*c, x, y);
    EXPECT_EQ(c->GetError(), 0u);
    expectSameHits(ours, expected);
    total += expected.second;
  }
  EXPECT_GT(total, 3);
}

template <class GL>
std::vector<GLfloat> feedbackScene(GL& gl, GLenum type, bool stipple) {
  gl.Viewport(0, 0, 64, 64);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Frustum(-1, 1, -1, 1, 1, 10);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.Translatef(0, 0, -3);
  std::vector<GLfloat> buf(512, 0);
  gl.FeedbackBuffer(GLsizei(buf.size()), type, buf.data());
  gl.RenderMode(GL_FEEDBACK);
  if (stipple) gl.Enable(GL_LINE_STIPPLE);  // lines then say where their stipple restarts
  gl.LineStipple(2, 0x0f0f);
  gl.Begin(GL_TRIANGLES);
  gl.Color4f(1, 0, 0, 1);
  gl.MultiTexCoord4f(GL_TEXTURE0, 0, 0, 0, 1);
  gl.Vertex4f(-0.5f, -0.5f, 0, 1);
  gl.Color4f(0, 1, 0, 1);
  gl.MultiTexCoord4f(GL_TEXTURE0, 1, 0, 0, 1);
  gl.Vertex4f(0.5f, -0.5f, -0.5f, 1);
  gl.Color4f(0, 0, 1, 0.5f);
  gl.MultiTexCoord4f(GL_TEXTURE0, 0, 1, 0.5f, 2);
  gl.Vertex4f(0, 0.6f, 0.3f, 1);
  gl.End();
  gl.PassThrough(42);
  gl.Begin(GL_LINE_STRIP);  // its last segment leaves the view volume: clipped
  gl.Vertex4f(-0.8f, 0.2f, 0, 1);
  gl.Vertex4f(0.1f, 0.3f, 0.2f, 1);
  gl.Vertex4f(3, 0.9f, 0, 1);
  gl.End();
  gl.Begin(GL_LINES);
  gl.Vertex4f(-0.3f, -0.7f, 0, 1);
  gl.Vertex4f(0.2f, -0.6f, 0, 1);
  gl.Vertex4f(0.3f, -0.7f, 0, 1);
  gl.Vertex4f(0.6f, -0.3f, 0.4f, 1);
  gl.End();
  gl.Begin(GL_POINTS);
  gl.Vertex4f(0.25f, 0.25f, -1, 1);
  gl.End();
  gl.Enable(GL_CULL_FACE);  // a back-facing triangle gives nothing
  gl.Begin(GL_TRIANGLES);
  gl.Vertex4f(-0.5f, -0.5f, 0, 1);
  gl.Vertex4f(0, 0.6f, 0, 1);
  gl.Vertex4f(0.5f, -0.5f, 0, 1);
  gl.End();
  gl.Disable(GL_CULL_FACE);
  gl.Disable(GL_LINE_STIPPLE);
  const GLint n = gl.RenderMode(GL_RENDER);
  buf.resize(size_t(std::max(n, 0)));
  return buf;
}

TEST(Feedback, MatchesMesa) {
  OSMesaReference mesa(64, 64);
  if (!mesa.available()) VGPU_MISSING_DEPENDENCY("Mesa's libOSMesa (Debian libosmesa6)");
  MesaSelectGL m(mesa);
  auto c = makeContext(64, 64);
  for (GLenum type : {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE}) for (bool stipple : {false, true}) {
    const std::vector<GLfloat> expected = feedbackScene(m, type, stipple);
    ASSERT_EQ(m.GetError(), 0u);
    const std::vector<GLfloat> ours = feedbackScene(*c, type, stipple);
    EXPECT_EQ(c->GetError(), 0u);
    ASSERT_EQ(ours.size(), expected.size()) << "type " << type;
    ASSERT_GT(expected.size(), 20u);
    // Mesa 22 writes GL_LINE_TOKEN for every segment; GL 2.1 section 5.3 has GL_LINE_RESET_TOKEN
    // where the stipple counter restarts (vgpu): the two are one token here.
    auto sameToken = [](GLfloat v) { return v == GLfloat(GL_LINE_RESET_TOKEN) ? GLfloat(GL_LINE_TOKEN) : v; };
    for (size_t i = 0; i < ours.size(); ++i)
      EXPECT_NEAR(sameToken(ours[i]), expected[i], 1e-3f * std::max(1.0f, std::fabs(expected[i]))) << "type " << type << " value " << i;
  }
}

}  // namespace
}  // namespace vgpu::testing
