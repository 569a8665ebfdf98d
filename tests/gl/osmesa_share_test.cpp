// OSMesaCreateContext*'s sharelist through the C API of libOSMesa.so.8: textures, buffers, display
// lists, shaders and programs and renderbuffers are one set of objects for the contexts of a share
// group (framebuffer objects are not shared), in one thread or several, and deleting a program,
// texture, buffer or renderbuffer another context uses follows GL's rule (it goes when no
// context uses it).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

namespace {

struct Surface {
  OSMesaContext ctx;
  std::vector<uint8_t> pixels;
  explicit Surface(OSMesaContext share) : ctx(OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, share)), pixels(8 * 8 * 4) {
    EXPECT_NE(ctx, nullptr);
  }
  ~Surface() { OSMesaDestroyContext(ctx); }
  void makeCurrent() { ASSERT_TRUE(OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, 8, 8)); }
};

// A 1x1 texture of `rgba` bound to GL_TEXTURE_2D; its name.
GLuint solidTexture(const GLubyte rgba[4]) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  return tex;
}

// The centre pixel after a full-viewport quad with whatever texture GL_TEXTURE_2D binds now
// (GL_REPLACE).
std::array<int, 4> drawBound() {
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glRectf(-1, -1, 1, 1);
  glDisable(GL_TEXTURE_2D);
  GLubyte px[4] = {};
  glReadPixels(4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  return {px[0], px[1], px[2], px[3]};
}

// The same with `tex` bound.
std::array<int, 4> drawTextured(GLuint tex) {
  glBindTexture(GL_TEXTURE_2D, tex);
  return drawBound();
}

TEST(OSMesaShare, ObjectsOfOneContextAreTheOthers) {
  Surface a(nullptr);
  Surface b(a.ctx);
  Surface alone(nullptr);
  a.makeCurrent();
  const GLubyte red[4] = {255, 0, 0, 255};
  const GLuint tex = solidTexture(red);
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  const GLfloat data[4] = {1, 2, 3, 4};
  glBufferData(GL_ARRAY_BUFFER, sizeof data, data, GL_STATIC_DRAW);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glColor3f(0, 1, 0);
  glRectf(-1, -1, 1, 1);
  glEndList();
  GLuint rb = 0, fbo = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 4, 4);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  const GLuint program = glCreateProgram();
  const GLuint shader = glCreateShader(GL_FRAGMENT_SHADER);
  const char* source = "void main() { gl_FragColor = vec4(0.0, 0.0, 1.0, 1.0); }";
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  glAttachShader(program, shader);
  glLinkProgram(program);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  ASSERT_TRUE(linked);
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));

  b.makeCurrent();
  EXPECT_TRUE(glIsTexture(tex));
  EXPECT_TRUE(glIsBuffer(buffer));
  EXPECT_TRUE(glIsList(list));
  EXPECT_TRUE(glIsRenderbuffer(rb));
  EXPECT_TRUE(glIsProgram(program));
  EXPECT_TRUE(glIsShader(shader));
  EXPECT_FALSE(glIsFramebuffer(fbo));  // framebuffer objects are per context
  EXPECT_EQ(drawTextured(tex), (std::array<int, 4>{255, 0, 0, 255}));
  GLfloat read[4] = {};
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glGetBufferSubData(GL_ARRAY_BUFFER, 0, sizeof read, read);
  EXPECT_EQ(read[3], 4.0f);
  glCallList(list);
  GLubyte px[4] = {};
  glReadPixels(4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(px[1], 255);
  glUseProgram(program);
  glRectf(-1, -1, 1, 1);
  glUseProgram(0);
  glReadPixels(4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(px[2], 255);
  GLint width = 0;
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &width);
  EXPECT_EQ(width, 4);
  // One namespace: a name B makes is none A has.
  GLuint other = 0;
  glGenTextures(1, &other);
  EXPECT_NE(other, tex);
  EXPECT_NE(other, buffer);
  // Changes in B show in A.
  const GLubyte green[4] = {0, 255, 0, 255};
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, green);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));

  a.makeCurrent();
  EXPECT_EQ(drawTextured(tex), (std::array<int, 4>{0, 255, 0, 255}));
  EXPECT_TRUE(glIsFramebuffer(fbo));

  alone.makeCurrent();
  EXPECT_FALSE(glIsTexture(tex));
  EXPECT_FALSE(glIsList(list));
  EXPECT_FALSE(glIsProgram(program));
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
}

TEST(OSMesaShare, ObjectsOutliveTheContextThatMadeThem) {
  auto* a = new Surface(nullptr);
  Surface b(a->ctx);
  a->makeCurrent();
  const GLubyte blue[4] = {0, 0, 255, 255};
  const GLuint tex = solidTexture(blue);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  delete a;
  b.makeCurrent();
  EXPECT_TRUE(glIsTexture(tex));
  EXPECT_EQ(drawTextured(tex), (std::array<int, 4>{0, 0, 255, 255}));
  // A context shares with a context that shares: one group.
  Surface c(b.ctx);
  c.makeCurrent();
  EXPECT_TRUE(glIsTexture(tex));
  glDeleteTextures(1, &tex);
  b.makeCurrent();
  EXPECT_FALSE(glIsTexture(tex));
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
}

TEST(OSMesaShare, AProgramDeletedWhileAnotherContextUsesItStaysUntilUnused) {
  Surface a(nullptr);
  Surface b(a.ctx);
  a.makeCurrent();
  const GLuint program = glCreateProgram();
  const GLuint shader = glCreateShader(GL_FRAGMENT_SHADER);
  const char* source = "void main() { gl_FragColor = vec4(1.0, 0.0, 1.0, 1.0); }";
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  glAttachShader(program, shader);
  glLinkProgram(program);
  glUseProgram(program);
  b.makeCurrent();
  glDeleteShader(shader);
  glDeleteProgram(program);  // current in A: flagged, not gone
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_TRUE(glIsProgram(program));
  GLint status = 0;
  glGetProgramiv(program, GL_DELETE_STATUS, &status);
  EXPECT_TRUE(status);
  a.makeCurrent();
  glRectf(-1, -1, 1, 1);  // A still draws with it
  GLubyte px[4] = {};
  glReadPixels(4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(px[0], 255);
  EXPECT_EQ(px[2], 255);
  glUseProgram(0);  // no context uses it: deleted, and its flagged shader with it
  EXPECT_FALSE(glIsProgram(program));
  EXPECT_FALSE(glIsShader(shader));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
}

TEST(OSMesaShare, ATextureDeletedWhileAnotherContextBindsItStaysThere) {
  // GL 2.1 appendix D: the name is free at once; the context that binds the object keeps it
  // until it binds another.
  Surface a(nullptr);
  Surface b(a.ctx);
  a.makeCurrent();
  const GLubyte yellow[4] = {255, 255, 0, 255};
  const GLuint tex = solidTexture(yellow);  // bound in A
  glPushAttrib(GL_TEXTURE_BIT);
  b.makeCurrent();
  glBindTexture(GL_TEXTURE_2D, tex);
  glDeleteTextures(1, &tex);
  EXPECT_FALSE(glIsTexture(tex));
  GLint binding = -1;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &binding);
  EXPECT_EQ(binding, 0);  // B's binding reverted to 0
  a.makeCurrent();
  EXPECT_FALSE(glIsTexture(tex));
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &binding);
  EXPECT_EQ(GLuint(binding), tex);  // still the object A knew by that name
  EXPECT_EQ(drawBound(), (std::array<int, 4>{255, 255, 0, 255}));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);  // still A's to change
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glBindTexture(GL_TEXTURE_2D, 0);
  glPopAttrib();  // the pushed binding brings it back once more
  EXPECT_EQ(drawBound(), (std::array<int, 4>{255, 255, 0, 255}));
  glBindTexture(GL_TEXTURE_2D, 0);  // no context uses it now: it is gone
  glBindTexture(GL_TEXTURE_2D, tex);  // the free name makes a new, empty texture
  EXPECT_TRUE(glIsTexture(tex));
  GLint width = -1;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
  EXPECT_EQ(width, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
}

// GL 2.1 appendix D: a buffer or renderbuffer deleted in one context stays for another that
// binds it, names it in a vertex array (its own or a pushed one) or attaches it; its name is free
// at once, and the context that deleted it has its own bindings reset.
TEST(OSMesaShare, ABufferOrRenderbufferDeletedWhileAnotherContextUsesItStaysThere) {
  Surface a(nullptr);
  Surface b(a.ctx);
  a.makeCurrent();
  GLuint buffer = 0, rb = 0, fbo = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  const GLfloat quad[8] = {-1, -1, 1, -1, 1, 1, -1, 1};
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  glEnableClientState(GL_VERTEX_ARRAY);
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);  // the pushed array names the buffer too
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 8, 8);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
  EXPECT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  b.makeCurrent();
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glDeleteBuffers(1, &buffer);
  glDeleteRenderbuffers(1, &rb);
  EXPECT_FALSE(glIsBuffer(buffer));
  EXPECT_FALSE(glIsRenderbuffer(rb));
  GLint binding = -1;
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &binding);
  EXPECT_EQ(binding, 0);  // B's bindings were reset
  glGetIntegerv(GL_RENDERBUFFER_BINDING, &binding);
  EXPECT_EQ(binding, 0);
  a.makeCurrent();
  EXPECT_FALSE(glIsBuffer(buffer));
  EXPECT_FALSE(glIsRenderbuffer(rb));
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &binding);
  EXPECT_EQ(GLuint(binding), buffer);  // the name A knew it by
  glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &binding);
  EXPECT_EQ(GLuint(binding), buffer);
  GLfloat back[8] = {};
  glGetBufferSubData(GL_ARRAY_BUFFER, 0, sizeof back, back);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(back[i], quad[i]);
  // The array still draws the window-filling quad from the buffer.
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor4f(0, 1, 0, 1);
  glDrawArrays(GL_QUADS, 0, 4);
  GLubyte px[4] = {};
  glReadPixels(4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ((std::array<int, 4>{px[0], px[1], px[2], px[3]}), (std::array<int, 4>{0, 255, 0, 255}));
  // The framebuffer object keeps its renderbuffer: complete, drawn into, read back.
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  EXPECT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME,
                                        &binding);
  EXPECT_EQ(GLuint(binding), rb);
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ((std::array<int, 4>{px[0], px[1], px[2], px[3]}), (std::array<int, 4>{255, 0, 0, 255}));
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  // Let go of the buffer in the arrays and the binding: the pushed snapshot still holds it, and
  // popping brings the array back to it.
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  static const GLfloat clientQuad[8] = {-1, -1, 0, -1, 0, 1, -1, 1};  // the left half
  glVertexPointer(2, GL_FLOAT, 0, clientQuad);
  glPopClientAttrib();
  glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &binding);
  EXPECT_EQ(GLuint(binding), buffer);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor4f(0, 0, 1, 1);
  glDrawArrays(GL_QUADS, 0, 4);
  glReadPixels(6, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);  // right half: the buffer's quad drew it
  EXPECT_EQ((std::array<int, 4>{px[0], px[1], px[2], px[3]}), (std::array<int, 4>{0, 0, 255, 255}));
  // The last uses go: the objects with them; the free names make new, empty objects.
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glVertexPointer(2, GL_FLOAT, 0, clientQuad);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDeleteFramebuffers(1, &fbo);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  GLint size = -1;
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
  EXPECT_EQ(size, 0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
}

TEST(OSMesaShare, SharedContextsInSeveralThreads) {
  // Four contexts of one group, each in its own thread, make textures and buffers of the group
  // and draw with a texture another thread made: every frame shows its colour.
  Surface first(nullptr);
  OSMesaMakeCurrent(first.ctx, first.pixels.data(), GL_UNSIGNED_BYTE, 8, 8);
  const GLubyte colour[4] = {40, 80, 120, 255};
  const GLuint shared = solidTexture(colour);
  glFinish();
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  std::atomic<int> good{0}, bad{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      Surface s(first.ctx);
      s.makeCurrent();
      for (int i = 0; i < 20; ++i) {
        const GLubyte mine[4] = {1, 2, 3, 4};
        GLuint tex = solidTexture(mine);
        GLuint buffer = 0;
        glGenBuffers(1, &buffer);
        glBindBuffer(GL_ARRAY_BUFFER, buffer);
        glBufferData(GL_ARRAY_BUFFER, 1024, nullptr, GL_DYNAMIC_DRAW);
        (drawTextured(shared) == std::array<int, 4>{40, 80, 120, 255} ? good : bad)++;
        glDeleteBuffers(1, &buffer);
        glDeleteTextures(1, &tex);
      }
      if (glGetError() != GL_NO_ERROR) bad++;
      OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(good.load(), 80);
  EXPECT_EQ(bad.load(), 0);
  OSMesaMakeCurrent(first.ctx, first.pixels.data(), GL_UNSIGNED_BYTE, 8, 8);
  EXPECT_TRUE(glIsTexture(shared));
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
}

}  // namespace
