// The OSMesa API and GL entry points of build/lib/libOSMesa.so.8, called as a program calls
// them: contexts on the caller's buffer, its formats and layout, lookups, and bad input (wrong
// enums, sizes, null pointers, no current context), which must give GL errors or NULL/false.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace {

struct Current {
  OSMesaContext ctx;
  std::vector<uint8_t> buffer;
  Current(GLenum format, int w, int h, int bpp = 4, GLenum type = GL_UNSIGNED_BYTE)
      : ctx(OSMesaCreateContextExt(format, 24, 8, 0, nullptr)), buffer(size_t(w) * h * bpp, 0xAB) {
    EXPECT_NE(ctx, nullptr);
    EXPECT_TRUE(OSMesaMakeCurrent(ctx, buffer.data(), type, w, h));
  }
  ~Current() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
};

TEST(OSMesaApi, ClearLandsInTheCallersBufferInEachFormat) {
  struct Case {
    GLenum format;
    int bpp;
    std::vector<uint8_t> pixel;  // clear colour (0.2, 0.4, 0.6, 0.8) in the format's order
  };
  // 0.2*255 = 51, 0.4*255 = 102, 0.6*255 = 153, 0.8*255 = 204.
  const Case cases[] = {
      {OSMESA_RGBA, 4, {51, 102, 153, 204}}, {OSMESA_BGRA, 4, {153, 102, 51, 204}},
      {OSMESA_ARGB, 4, {204, 51, 102, 153}}, {OSMESA_RGB, 3, {51, 102, 153}},
      {OSMESA_BGR, 3, {153, 102, 51}},
  };
  for (const Case& c : cases) {
    Current cur(c.format, 5, 3, c.bpp);
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    for (int i = 0; i < 15; ++i)
      for (int k = 0; k < c.bpp; ++k) ASSERT_EQ(cur.buffer[size_t(i * c.bpp + k)], c.pixel[size_t(k)]) << c.format;
  }
}

TEST(OSMesaApi, Rgb565AndFloat) {
  {
    Current cur(OSMESA_RGB_565, 4, 4, 2, GL_UNSIGNED_SHORT_5_6_5);
    glClearColor(1.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    uint16_t v;
    std::memcpy(&v, cur.buffer.data(), 2);
    EXPECT_EQ(v, 0xF81F);  // red 31 << 11 | blue 31
  }
  {
    Current cur(OSMESA_RGBA, 2, 2, 16, GL_FLOAT);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    float px[4];
    std::memcpy(px, cur.buffer.data() + 16 * 3, 16);
    EXPECT_FLOAT_EQ(px[0], 0.25f);
    EXPECT_FLOAT_EQ(px[2], 0.75f);
  }
}

TEST(OSMesaApi, YUpAndRowLength) {
  // Scissored clear of the bottom row only: with Y_UP (default) it is the buffer's first row,
  // without, its last. ROW_LENGTH 6 on a 4-wide image leaves 2 pixels a row untouched.
  OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  std::vector<uint8_t> buf(6 * 3 * 4, 7);
  OSMesaPixelStore(OSMESA_ROW_LENGTH, 6);  // no context yet: ignored
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 4, 3));
  OSMesaPixelStore(OSMESA_ROW_LENGTH, 6);
  GLint v = 0;
  OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
  EXPECT_EQ(v, 6);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 4, 1);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(buf[0], 255);                 // row 0 = bottom
  EXPECT_EQ(buf[4 * 4], 7);               // padding pixel 4 of row 0 untouched
  EXPECT_EQ(buf[6 * 4], 0);               // row 1
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  glFinish();
  EXPECT_EQ(buf[0], 0);                   // row 0 = top now
  EXPECT_EQ(buf[2 * 6 * 4], 255);         // last row = bottom
  OSMesaGetIntegerv(OSMESA_Y_UP, &v);
  EXPECT_EQ(v, 0);
  OSMesaGetIntegerv(OSMESA_WIDTH, &v);
  EXPECT_EQ(v, 4);
  OSMesaGetIntegerv(OSMESA_HEIGHT, &v);
  EXPECT_EQ(v, 3);
  OSMesaGetIntegerv(OSMESA_FORMAT, &v);
  EXPECT_EQ(v, OSMESA_RGBA);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
}

TEST(OSMesaApi, StringsNameVgpu) {
  Current cur(OSMESA_RGBA, 4, 4);
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  ASSERT_NE(renderer, nullptr);
  EXPECT_NE(std::string(renderer).find("vgpu"), std::string::npos);
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  EXPECT_EQ(std::string(version).substr(0, 4), "2.1 ");
  EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_SHADING_LANGUAGE_VERSION)), "1.20");
  EXPECT_EQ(glGetString(0x1234), nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(OSMesaApi, ProcAddressFindsGlAndOSMesaFunctions) {
  EXPECT_NE(OSMesaGetProcAddress("glDrawArrays"), nullptr);
  EXPECT_NE(OSMesaGetProcAddress("glCreateShaderObjectARB"), nullptr);
  EXPECT_NE(OSMesaGetProcAddress("glBlitFramebuffer"), nullptr);
  EXPECT_EQ(OSMesaGetProcAddress("OSMesaMakeCurrent"), reinterpret_cast<OSMESAproc>(&OSMesaMakeCurrent));
  EXPECT_EQ(OSMesaGetProcAddress("glNoSuchFunction"), nullptr);
  EXPECT_EQ(OSMesaGetProcAddress(nullptr), nullptr);
  EXPECT_EQ(OSMesaGetProcAddress("eglGetProcAddress"), nullptr);
}

TEST(OSMesaApi, ViewportIsSetByTheFirstMakeCurrentOnly) {
  OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  std::vector<uint8_t> a(8 * 8 * 4), b(16 * 4 * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, a.data(), GL_UNSIGNED_BYTE, 8, 8));
  GLint vp[4];
  glGetIntegerv(GL_VIEWPORT, vp);
  EXPECT_EQ(vp[2], 8);
  EXPECT_EQ(vp[3], 8);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, b.data(), GL_UNSIGNED_BYTE, 16, 4));
  glGetIntegerv(GL_VIEWPORT, vp);
  EXPECT_EQ(vp[2], 8);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
}

TEST(OSMesaBadInput, ContextCreation) {
  EXPECT_EQ(OSMesaCreateContext(OSMESA_COLOR_INDEX, nullptr), nullptr);
  EXPECT_EQ(OSMesaCreateContext(0x9999, nullptr), nullptr);
  EXPECT_EQ(OSMesaCreateContextExt(OSMESA_RGBA, -1, 8, 0, nullptr), nullptr);
  const int core[] = {OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(core, nullptr), nullptr);
  const int gl33[] = {OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(gl33, nullptr), nullptr);
  const int unknown[] = {0x7777, 1, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(unknown, nullptr), nullptr);
  const int gl21[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_CONTEXT_MAJOR_VERSION, 2,
                      OSMESA_CONTEXT_MINOR_VERSION, 1, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(gl21, nullptr);
  EXPECT_NE(ctx, nullptr);
  OSMesaDestroyContext(ctx);
  OSMesaDestroyContext(nullptr);
}

TEST(OSMesaBadInput, MakeCurrent) {
  OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  std::vector<uint8_t> buf(16 * 16 * 4);
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, nullptr, GL_UNSIGNED_BYTE, 16, 16));
  EXPECT_FALSE(OSMesaMakeCurrent(nullptr, buf.data(), GL_UNSIGNED_BYTE, 16, 16));
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 0, 16));
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 16, -3));
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 100000, 16));
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, buf.data(), GL_INT, 16, 16));
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_SHORT_5_6_5, 16, 16));  // not RGB_565
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);

  // A buffer smaller than the size claimed, followed by unmapped memory: refused.
  const long page = sysconf(_SC_PAGESIZE);
  auto* mem = static_cast<uint8_t*>(mmap(nullptr, size_t(page) * 2, PROT_READ | PROT_WRITE,
                                         MAP_PRIVATE | MAP_ANONYMOUS, -1, 0));
  ASSERT_NE(mem, MAP_FAILED);
  munmap(mem + page, size_t(page));
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, mem, GL_UNSIGNED_BYTE, 64, 64));  // needs 16 KiB
  EXPECT_TRUE(OSMesaMakeCurrent(ctx, mem, GL_UNSIGNED_BYTE, 16, 16));   // 1 KiB fits
  EXPECT_EQ(OSMesaGetCurrentContext(), ctx);
  EXPECT_TRUE(OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0));
  munmap(mem, size_t(page));
  OSMesaDestroyContext(ctx);
}

TEST(OSMesaBadInput, GlCallsWithNoCurrentContext) {
  ASSERT_EQ(OSMesaGetCurrentContext(), nullptr);
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEnable(GL_DEPTH_TEST);
  GLint v = 42;
  glGetIntegerv(GL_VIEWPORT, &v);
  EXPECT_EQ(v, 42);
  EXPECT_EQ(glGetString(GL_RENDERER), nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(glCreateShader(GL_VERTEX_SHADER), 0u);
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  OSMesaColorClamp(GL_TRUE);
  GLint w = 5;
  OSMesaGetIntegerv(OSMESA_WIDTH, &w);
  EXPECT_EQ(w, 0);
  void* p = &w;
  GLint a, b, c;
  EXPECT_FALSE(OSMesaGetColorBuffer(nullptr, &a, &b, &c, &p));
  EXPECT_EQ(p, nullptr);
  EXPECT_FALSE(OSMesaGetDepthBuffer(nullptr, &a, &b, &c, &p));
}

TEST(OSMesaBadInput, GlErrorsNotCrashes) {
  Current cur(OSMESA_RGBA, 8, 8);
  glEnable(0x1234);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glViewport(0, 0, -1, 4);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glGetIntegerv(GL_VIEWPORT, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glShaderSource(12345, 1, nullptr, nullptr);
  EXPECT_NE(glGetError(), GLenum(GL_NO_ERROR));
  glGenBuffers(-1, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glGenTextures(2, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glLightfv(GL_LIGHT0, GL_DIFFUSE, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glReadPixels(0, 0, 4, 4, 0x1234, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glDrawArrays(GL_TRIANGLES, 0, 3);       // no arrays enabled, no program: draws nothing
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, nullptr);
  glGetError();
  glUniform4fv(99, 1, nullptr);
  EXPECT_NE(glGetError(), GLenum(GL_NO_ERROR));
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, 64, nullptr, 0x1234);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glBufferData(GL_ARRAY_BUFFER, 12 * 4, nullptr, GL_STATIC_DRAW);
  glVertexPointer(3, GL_FLOAT, 0, nullptr);
  glEnableClientState(GL_VERTEX_ARRAY);
  glDeleteBuffers(1, &buffer);            // deleted while the vertex array uses it
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glGetError();
  char log[4];
  GLsizei length = -1;
  glGetShaderInfoLog(777, 4, &length, log);
  glGetProgramInfoLog(777, -1, &length, log);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glFinish();
}

TEST(OSMesaBadInput, MultisampleErrorsNotCrashes) {
  Current cur(OSMESA_RGBA, 8, 8);
  GLuint rb[2] = {0, 0}, fbo = 0;
  glGenRenderbuffers(2, rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 5, GL_RGBA8, 8, 8);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE)) << "more than GL_MAX_SAMPLES";
  glRenderbufferStorageMultisampleEXT(GL_RENDERBUFFER, -4, GL_RGBA8, 8, 8);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  // 16384 x 16384 pixels of 4 samples (16 GiB as vgpu holds them): past the memory limit.
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 16384, 16384);
  EXPECT_EQ(glGetError(), GLenum(GL_OUT_OF_MEMORY));
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 8, 8);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH24_STENCIL8, 4, 4);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE)) << "sizes may differ";
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glSampleCoverage(-3.0f, GL_TRUE);
  glEnable(GL_SAMPLE_COVERAGE);
  glRectf(-1, -1, 1, 1);
  std::vector<uint8_t> pixels(8 * 8 * 4, 0);
  glReadPixels(0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION)) << "a multisampled read framebuffer";
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, 4, 4, 0, 0, 8, 8, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION)) << "a scaled resolve";
  glBlitFramebuffer(-100, -100, 100000, 100000, -100, -100, 100000, 100000, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << "rectangles past both framebuffers are clipped";
  glBlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  glGetError();
  glDeleteRenderbuffers(2, rb);  // deleted while attached: detached
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glRectf(-1, -1, 1, 1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_FRAMEBUFFER_OPERATION));
  glDeleteFramebuffers(1, &fbo);
  glFinish();
}

TEST(OSMesaApi, ContextsInSeveralThreadsAtOnce) {
  auto work = [](float shade, uint8_t* out) {
    OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, nullptr);
    std::vector<uint8_t> buf(32 * 32 * 4);
    if (!OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 32, 32)) return;
    for (int i = 0; i < 20; ++i) {
      glClearColor(shade, shade, shade, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      glFinish();
    }
    *out = buf[32 * 16 * 4 + 16 * 4];
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  };
  uint8_t a = 0, b = 0;
  std::thread ta(work, 0.2f, &a), tb(work, 0.8f, &b);
  ta.join();
  tb.join();
  EXPECT_EQ(a, 51);
  EXPECT_EQ(b, 204);
}

}  // namespace

namespace {

// Polygon-mode lines of a quad with one edge flag false: that edge is hidden, the others drawn.
// Pixels by hand: the quad spans pixel centres 1.5 .. 6.5 on an 8 x 8 window in window units.
TEST(OSMesaApi, EdgeFlagsHidePolygonEdgesInLineMode) {
  Current cur(OSMESA_RGBA, 8, 8);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 8, 0, 8, -1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  const GLfloat quad[8] = {1.5f, 1.5f, 6.5f, 1.5f, 6.5f, 6.5f, 1.5f, 6.5f};
  const GLboolean flags[4] = {GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE};  // hides 6.5,1.5 -> 6.5,6.5
  glVertexPointer(2, GL_FLOAT, 0, quad);
  glEdgeFlagPointer(0, flags);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_EDGE_FLAG_ARRAY);
  glDrawArrays(GL_QUADS, 0, 4);
  glFinish();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  auto at = [&](int x, int y) { return cur.buffer[(size_t(y) * 8 + size_t(x)) * 4]; };
  EXPECT_EQ(at(3, 1), 255);  // bottom edge
  EXPECT_EQ(at(1, 4), 255);  // left edge
  EXPECT_EQ(at(3, 6), 255);  // top edge
  EXPECT_EQ(at(6, 3), 0);  // the hidden right edge: cleared black
  EXPECT_EQ(at(6, 4), 0);
  GLvoid* p = nullptr;
  glGetPointerv(GL_EDGE_FLAG_ARRAY_POINTER, &p);
  EXPECT_EQ(p, static_cast<const void*>(flags));
}

TEST(OSMesaApi, ColourIndexStateIsKeptInAnRgbaContext) {
  Current cur(OSMESA_RGBA, 4, 4);
  GLfloat f = 0;
  GLint i = 0;
  glGetFloatv(GL_CURRENT_INDEX, &f);
  EXPECT_EQ(f, 1.0f);  // GL 2.1 table 6.5's initial values
  glGetIntegerv(GL_INDEX_WRITEMASK, &i);
  EXPECT_EQ(i, -1);
  glIndexi(7);
  glClearIndex(3);
  glIndexMask(0x0f);
  glGetFloatv(GL_CURRENT_INDEX, &f);
  EXPECT_EQ(f, 7.0f);
  glGetFloatv(GL_INDEX_CLEAR_VALUE, &f);
  EXPECT_EQ(f, 3.0f);
  glGetIntegerv(GL_INDEX_WRITEMASK, &i);
  EXPECT_EQ(i, 0x0f);
  glPushAttrib(GL_CURRENT_BIT | GL_COLOR_BUFFER_BIT);
  glIndexf(9);
  glIndexMask(1);
  glPopAttrib();
  glGetFloatv(GL_CURRENT_INDEX, &f);
  EXPECT_EQ(f, 7.0f);
  glGetIntegerv(GL_INDEX_WRITEMASK, &i);
  EXPECT_EQ(i, 0x0f);
  const GLubyte ub = 5;
  glIndexubv(&ub);
  glGetFloatv(GL_CURRENT_INDEX, &f);
  EXPECT_EQ(f, 5.0f);
  glIndexPointer(GL_UNSIGNED_SHORT, 0, nullptr);  // not an index array type
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glIndexfv(nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
}

TEST(OSMesaApi, ExtensionNamesOfTexturesPolygonOffsetAndShaderObjects) {
  Current cur(OSMESA_RGBA, 4, 4);
  GLuint t[2] = {0, 0};
  glGenTexturesEXT(2, t);
  EXPECT_NE(t[0], t[1]);
  glBindTexture(GL_TEXTURE_2D, t[0]);
  EXPECT_EQ(glIsTextureEXT(t[0]), GL_TRUE);
  GLboolean resident[2];
  EXPECT_EQ(glAreTexturesResidentEXT(1, t, resident), GL_TRUE);
  glDeleteTexturesEXT(1, t);
  EXPECT_EQ(glIsTextureEXT(t[0]), GL_FALSE);
  // GL_EXT_polygon_offset's bias is a window depth: 2^-23 is one unit of GL 1.1's.
  glPolygonOffsetEXT(2, 1.0f / 8388608.0f);
  GLfloat v[2];
  glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &v[0]);
  glGetFloatv(GL_POLYGON_OFFSET_UNITS, &v[1]);
  EXPECT_EQ(v[0], 2.0f);
  EXPECT_FLOAT_EQ(v[1], 1.0f);
  const GLhandleARB program = glCreateProgramObjectARB();
  const GLhandleARB shader = glCreateShaderObjectARB(GL_VERTEX_SHADER_ARB);
  glAttachObjectARB(program, shader);
  GLhandleARB attached[2] = {0, 0};
  GLsizei count = 0;
  glGetAttachedObjectsARB(program, 2, &count, attached);
  EXPECT_EQ(count, 1);
  EXPECT_EQ(attached[0], shader);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// The new families with null pointers and wrong enums through the C API: errors, not crashes.
TEST(OSMesaBadInput, QueriesSelectionFeedbackAndStippleErrors) {
  Current cur(OSMESA_RGBA, 8, 8);
  glGenQueries(2, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glGetQueryObjectuivARB(1, GL_QUERY_RESULT, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glBeginQueryARB(GL_TEXTURE_2D, 1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glSelectBuffer(4, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glFeedbackBuffer(4, GL_3D, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(glRenderMode(GL_FEEDBACK), 0);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glPolygonStipple(nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glGetPolygonStipple(nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  const char* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  ASSERT_NE(extensions, nullptr);
  EXPECT_NE(std::string(extensions).find("GL_ARB_occlusion_query"), std::string::npos);
}

}  // namespace
