// Occlusion queries (GL 2.1 section 4.1.7): the samples-passed counts of draws worked out by hand
// from the rectangles drawn, the errors of section 4.1.7 and 6.1.12, and a scene counted by Mesa.
#include "device_test_util.h"

namespace vgpu::testing {
namespace {

// The same query calls on Mesa, under ctx::Context's names.
class MesaQueryGL : public MesaGL {
 public:
  explicit MesaQueryGL(const OSMesaReference& r) : MesaGL(r), r_(r) {}
  void GenQueries(GLsizei n, GLuint* ids) { r_.fn<void (*)(GLsizei, GLuint*)>("glGenQueries")(n, ids); }
  void BeginQuery(GLenum t, GLuint id) { r_.fn<void (*)(GLenum, GLuint)>("glBeginQuery")(t, id); }
  void EndQuery(GLenum t) { r_.fn<void (*)(GLenum)>("glEndQuery")(t); }
  void GetQueryObjectuiv(GLuint id, GLenum p, GLuint* v) {
    r_.fn<void (*)(GLuint, GLenum, GLuint*)>("glGetQueryObjectuiv")(id, p, v);
  }

 private:
  const OSMesaReference& r_;
};

template <class GL>
GLuint count(GL& gl, GLuint query, void (*draw)(GL&)) {
  gl.BeginQuery(GL_SAMPLES_PASSED, query);
  draw(gl);
  gl.EndQuery(GL_SAMPLES_PASSED);
  GLuint n = 12345;
  gl.GetQueryObjectuiv(query, GL_QUERY_RESULT, &n);
  return n;
}

TEST(OcclusionQuery, CountsTheFragmentsThatPassTheDepthTest) {
  auto c = makeContext(32, 32);
  pixelSpace(*c, 32, 32);
  GLuint q[2];
  c->GenQueries(2, q);
  EXPECT_NE(q[0], q[1]);
  EXPECT_EQ(c->IsQuery(q[0]), GL_FALSE);  // a generated name is no query object before glBeginQuery
  // 10 x 10 pixels: centres (0.5 .. 9.5) inside [0, 10).
  EXPECT_EQ(count<ctx::Context>(*c, q[0], [](ctx::Context& g) { g.Rectf(0, 0, 10, 10); }), 100u);
  EXPECT_EQ(c->IsQuery(q[0]), GL_TRUE);
  // With the depth test, the half of a second rectangle at the same depth over the first fails GL_LESS.
  c->Clear(GL_DEPTH_BUFFER_BIT);
  c->Enable(GL_DEPTH_TEST);
  c->Rectf(0, 0, 10, 10);
  EXPECT_EQ(count<ctx::Context>(*c, q[1], [](ctx::Context& g) { g.Rectf(5, 0, 15, 10); }), 50u);
  // Colour writes off change nothing; the scissor box and a failing stencil test do.
  c->ColorMask(0, 0, 0, 0);
  c->Disable(GL_DEPTH_TEST);
  EXPECT_EQ(count<ctx::Context>(*c, q[0], [](ctx::Context& g) { g.Rectf(0, 0, 4, 4); }), 16u);
  c->Enable(GL_SCISSOR_TEST);
  c->Scissor(0, 0, 2, 32);
  EXPECT_EQ(count<ctx::Context>(*c, q[0], [](ctx::Context& g) { g.Rectf(0, 0, 4, 4); }), 8u);
  c->Disable(GL_SCISSOR_TEST);
  c->Enable(GL_STENCIL_TEST);
  c->StencilFunc(GL_NEVER, 0, 0xff);
  EXPECT_EQ(count<ctx::Context>(*c, q[0], [](ctx::Context& g) { g.Rectf(0, 0, 4, 4); }), 0u);
  c->Disable(GL_STENCIL_TEST);
  // Points, lines and a bitmap count too: a 1-pixel point, a 6-pixel horizontal line, 8 x 2 set bits.
  EXPECT_EQ(count<ctx::Context>(*c, q[0], [](ctx::Context& g) {
              g.Begin(GL_POINTS);
              g.Vertex4f(3.5f, 3.5f, 0, 1);
              g.End();
              g.Begin(GL_LINES);
              g.Vertex4f(10.5f, 20.5f, 0, 1);
              g.Vertex4f(16.5f, 20.5f, 0, 1);
              g.End();
              static const GLubyte bits[8] = {0xff, 0, 0, 0, 0xff, 0, 0, 0};  // rows 4-byte aligned
              g.WindowPos3f(20, 20, 0);
              g.Bitmap(8, 2, 0, 0, 0, 0, bits);
            }),
            1u + 6u + 16u);
  EXPECT_EQ(c->GetError(), 0u);
  // The result is always available (vgpu draws synchronously).
  GLuint available = 0;
  c->GetQueryObjectuiv(q[0], GL_QUERY_RESULT_AVAILABLE, &available);
  EXPECT_EQ(available, GLuint(GL_TRUE));
}

TEST(OcclusionQuery, CountsSamplesInAMultisampledFramebuffer) {
  auto c = makeContext(16, 16);
  GLuint rb = 0, fbo = 0;
  c->GenRenderbuffers(1, &rb);
  c->BindRenderbuffer(GL_RENDERBUFFER, rb);
  c->RenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 16, 16);
  c->GenFramebuffers(1, &fbo);
  c->BindFramebuffer(GL_FRAMEBUFFER, fbo);
  c->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
  ASSERT_EQ(c->CheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  pixelSpace(*c, 16, 16);
  GLuint q = 0;
  c->GenQueries(1, &q);
  // 4 x 4 pixels on pixel edges: every sample of each is inside.
  EXPECT_EQ(count<ctx::Context>(*c, q, [](ctx::Context& g) { g.Rectf(2, 2, 6, 6); }), 16u * 4u);
  EXPECT_EQ(c->GetError(), 0u);
}

TEST(OcclusionQuery, StateAndErrors) {
  auto c = makeContext(16, 16);
  GLint v = -1;
  c->GetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &v);
  EXPECT_GE(v, 32);  // GL 2.1 table 6.35's minimum for a 16384 x 16384 viewport
  c->GetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
  EXPECT_EQ(v, 0);
  c->GenQueries(-1, nullptr);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->DeleteQueries(-1, nullptr);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->BeginQuery(GL_TEXTURE_2D, 1);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->BeginQuery(GL_SAMPLES_PASSED, 0);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->EndQuery(GL_SAMPLES_PASSED);  // none active
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  // A name never generated becomes a query object at glBeginQuery (GL 2.1, compatibility).
  c->BeginQuery(GL_SAMPLES_PASSED, 7);
  EXPECT_EQ(c->GetError(), 0u);
  c->GetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
  EXPECT_EQ(v, 7);
  c->BeginQuery(GL_SAMPLES_PASSED, 8);  // one active already
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  GLuint r = 99;
  c->GetQueryObjectuiv(7, GL_QUERY_RESULT, &r);  // active
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(r, 99u);
  c->EndQuery(GL_TEXTURE_2D);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->EndQuery(GL_SAMPLES_PASSED);
  EXPECT_EQ(c->GetError(), 0u);
  c->GetQueryObjectuiv(7, GL_QUERY_RESULT, &r);
  EXPECT_EQ(r, 0u);
  c->GetQueryObjectuiv(7, GL_TEXTURE_2D, &r);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->GetQueryObjectuiv(8, GL_QUERY_RESULT, &r);  // no query object
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->GetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &v);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->GetQueryiv(GL_TEXTURE_2D, GL_CURRENT_QUERY, &v);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  // Between glBegin and glEnd every query command is an error.
  c->Begin(GL_POINTS);
  c->BeginQuery(GL_SAMPLES_PASSED, 7);
  c->End();
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->GetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
  EXPECT_EQ(v, 0);
  // Deleting the active query ends it; its name is no query object any more.
  c->BeginQuery(GL_SAMPLES_PASSED, 7);
  const GLuint seven = 7;
  c->DeleteQueries(1, &seven);
  c->GetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
  EXPECT_EQ(v, 0);
  EXPECT_EQ(c->IsQuery(7), GL_FALSE);
  EXPECT_EQ(c->IsQuery(0), GL_FALSE);
  EXPECT_EQ(c->GetError(), 0u);
}

TEST(OcclusionQuery, BeginAndEndAreCompiledIntoDisplayLists) {
  auto c = makeContext(16, 16);
  pixelSpace(*c, 16, 16);
  c->NewList(1, GL_COMPILE);
  c->BeginQuery(GL_SAMPLES_PASSED, 3);
  c->Rectf(0, 0, 3, 3);
  c->EndQuery(GL_SAMPLES_PASSED);
  c->EndList();
  EXPECT_EQ(c->IsQuery(3), GL_FALSE);
  c->CallList(1);
  GLuint r = 0;
  c->GetQueryObjectuiv(3, GL_QUERY_RESULT, &r);
  EXPECT_EQ(r, 9u);
  EXPECT_EQ(c->GetError(), 0u);
}

// A depth-tested scene of overlapping triangles: Mesa's count and vgpu's agree.
template <class GL>
std::vector<GLuint> overlapScene(GL& gl) {
  gl.Viewport(0, 0, 40, 40);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Ortho(-1, 1, -1, 1, -1, 1);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.ClearDepth(1);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  GLuint q[3];
  gl.GenQueries(3, q);
  std::vector<GLuint> out;
  out.push_back(count<GL>(gl, q[0], [](GL& g) {
    g.Begin(GL_TRIANGLES);
    g.Vertex4f(-0.9f, -0.8f, 0.2f, 1);
    g.Vertex4f(0.7f, -0.6f, 0.2f, 1);
    g.Vertex4f(0.1f, 0.9f, 0.2f, 1);
    g.End();
  }));
  out.push_back(count<GL>(gl, q[1], [](GL& g) {
    g.Begin(GL_QUADS);  // tilted through the first: partly in front
    g.Vertex4f(-0.5f, -0.5f, -0.6f, 1);
    g.Vertex4f(0.8f, -0.5f, 0.8f, 1);
    g.Vertex4f(0.8f, 0.4f, 0.8f, 1);
    g.Vertex4f(-0.5f, 0.4f, -0.6f, 1);
    g.End();
  }));
  out.push_back(count<GL>(gl, q[2], [](GL& g) { g.Rectf(-0.3f, -0.3f, 0.3f, 0.3f); }));
  return out;
}

TEST(OcclusionQuery, CountsAsMesaDoes) {
  OSMesaReference mesa(40, 40);
  if (!mesa.available()) VGPU_MISSING_DEPENDENCY("Mesa's libOSMesa (Debian libosmesa6)");
  MesaQueryGL m(mesa);
  const std::vector<GLuint> expected = overlapScene(m);
  ASSERT_EQ(m.GetError(), 0u);
  auto c = makeContext(40, 40);
  const std::vector<GLuint> ours = overlapScene(*c);
  EXPECT_EQ(c->GetError(), 0u);
  EXPECT_EQ(ours, expected);
  EXPECT_GT(expected[0], 100u);
  EXPECT_GT(expected[1], 0u);
}

}  // namespace
}  // namespace vgpu::testing
