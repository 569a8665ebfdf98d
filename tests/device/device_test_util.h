// Helpers of the device tests: vgpu's Context on a small window, and Mesa's libOSMesa
// (llvmpipe) loaded at run time as the reference for the same GL calls.
#pragma once

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "context/context.h"
#include "dependencies.h"

namespace vgpu::testing {

// vgpu's own device as the GL library makes it (GL's pixel-store defaults), one thread (the
// image does not depend on it), a w x h window.
inline std::unique_ptr<ctx::Context> makeContext(int w = 32, int h = 32) {
  ContextOptions o;
  o.threads = 1;
  o.glPixelStoreDefaults = true;
  auto c = std::make_unique<ctx::Context>(o);
  c->createFramebuffer(w, h, false);
  return c;
}

// Object coordinates == window coordinates on a w x h window.
inline void pixelSpace(ctx::Context& c, int w, int h) {
  c.MatrixMode(GL_PROJECTION);
  c.LoadIdentity();
  c.Ortho(0, w, 0, h, -1, 1);
  c.MatrixMode(GL_MODELVIEW);
  c.LoadIdentity();
}

// The RGBA8 pixels of the window, bottom row first (GL order).
inline std::vector<uint8_t> pixels(ctx::Context& c, int w, int h) {
  std::vector<uint8_t> out(size_t(w) * size_t(h) * 4);
  c.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  return out;
}

inline std::array<int, 4> pixelAt(const std::vector<uint8_t>& p, int w, int x, int y) {
  const uint8_t* q = &p[(size_t(y) * size_t(w) + size_t(x)) * 4];
  return {q[0], q[1], q[2], q[3]};
}

// Mesa's libOSMesa (Debian's libosmesa6), opened with dlopen so the tests build without it.
// available() is false (and the comparisons skip) where it is not installed.
class OSMesaReference {
 public:
  OSMesaReference(int w, int h) : w_(w), h_(h), buffer_(size_t(w) * size_t(h) * 4, 0) {
    lib_ = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!lib_) return;
    using CreateExt = void* (*)(GLenum, GLint, GLint, GLint, void*);
    using MakeCurrent = GLboolean (*)(void*, void*, GLenum, GLsizei, GLsizei);
    auto create = reinterpret_cast<CreateExt>(dlsym(lib_, "OSMesaCreateContextExt"));
    auto make = reinterpret_cast<MakeCurrent>(dlsym(lib_, "OSMesaMakeCurrent"));
    getProc_ = reinterpret_cast<void* (*)(const char*)>(dlsym(lib_, "OSMesaGetProcAddress"));
    destroy_ = reinterpret_cast<void (*)(void*)>(dlsym(lib_, "OSMesaDestroyContext"));
    if (!create || !make || !getProc_ || !destroy_) return;
    ctx_ = create(GL_RGBA, 24, 8, 16, nullptr);
    if (!ctx_ || !make(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, w, h)) return;
    auto getString = reinterpret_cast<const GLubyte* (*)(GLenum)>(proc("glGetString"));
    const char* r = getString ? reinterpret_cast<const char*>(getString(GL_RENDERER)) : nullptr;
    renderer_ = r ? r : "";
    ok_ = renderer_.find("vgpu") == std::string::npos;  // Mesa's, not vgpu's library
  }
  ~OSMesaReference() {
    if (ctx_) destroy_(ctx_);
    // The library stays loaded: Mesa's atexit handlers live in it.
  }
  bool available() const { return ok_; }
  const std::string& renderer() const { return renderer_; }
  void* proc(const char* name) const { return getProc_ ? getProc_(name) : nullptr; }
  template <class F>
  F fn(const char* name) const {
    return reinterpret_cast<F>(proc(name));
  }
  // The colour buffer, bottom row first (OSMesa's default Y_UP).
  const std::vector<uint8_t>& pixels() const { return buffer_; }

 private:
  int w_, h_;
  std::vector<uint8_t> buffer_;
  void* lib_ = nullptr;
  void* ctx_ = nullptr;
  void* (*getProc_)(const char*) = nullptr;
  void (*destroy_)(void*) = nullptr;
  std::string renderer_;
  bool ok_ = false;
};

// Pixels that differ by more than `tolerance` in some channel.
inline int countDifferent(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, int tolerance) {
  int n = 0;
  for (size_t i = 0; i + 3 < a.size() && i + 3 < b.size(); i += 4) {
    bool diff = false;
    for (size_t c = 0; c < 4; ++c) diff |= std::abs(int(a[i + c]) - int(b[i + c])) > tolerance;
    n += diff;
  }
  return n;
}

// Pixels that differ from `color` by more than 1 in some channel (what a draw changed on a
// cleared window).
inline int countNot(const std::vector<uint8_t>& p, std::array<int, 4> color) {
  std::vector<uint8_t> filled(p.size());
  for (size_t i = 0; i < filled.size(); ++i) filled[i] = uint8_t(color[i % 4]);
  return countDifferent(p, filled, 1);
}

}  // namespace vgpu::testing

namespace vgpu::testing {

// The GL calls of the comparison scenes on Mesa, under the names ctx::Context gives them,
// so one scene template runs on both.
class MesaGL {
 public:
  explicit MesaGL(const OSMesaReference& r) : r_(r) {}
#define VGPU_MESA_FN(ret, name, gl, params, args)                          \
  ret name params {                                                        \
    using F = ret(*) params;                                               \
    static F fn_ = nullptr;                                                \
    if (!fn_) fn_ = r_.fn<F>(gl);                                          \
    return fn_ args;                                                       \
  }
  VGPU_MESA_FN(void, Begin, "glBegin", (GLenum m), (m))
  VGPU_MESA_FN(void, End, "glEnd", (), ())
  VGPU_MESA_FN(void, Vertex4f, "glVertex4f", (GLfloat x, GLfloat y, GLfloat z, GLfloat w), (x, y, z, w))
  VGPU_MESA_FN(void, Color4f, "glColor4f", (GLfloat r, GLfloat g, GLfloat b, GLfloat a), (r, g, b, a))
  VGPU_MESA_FN(void, Normal3f, "glNormal3f", (GLfloat x, GLfloat y, GLfloat z), (x, y, z))
  VGPU_MESA_FN(void, MultiTexCoord4f, "glMultiTexCoord4f", (GLenum u, GLfloat s, GLfloat t, GLfloat r, GLfloat q),
               (u, s, t, r, q))
  VGPU_MESA_FN(void, EdgeFlag, "glEdgeFlag", (GLboolean f), (f))
  VGPU_MESA_FN(void, Rectf, "glRectf", (GLfloat a, GLfloat b, GLfloat c, GLfloat d), (a, b, c, d))
  VGPU_MESA_FN(void, NewList, "glNewList", (GLuint l, GLenum m), (l, m))
  VGPU_MESA_FN(void, EndList, "glEndList", (), ())
  VGPU_MESA_FN(void, CallList, "glCallList", (GLuint l), (l))
  VGPU_MESA_FN(void, CallLists, "glCallLists", (GLsizei n, GLenum t, const void* p), (n, t, p))
  VGPU_MESA_FN(void, ListBase, "glListBase", (GLuint b), (b))
  VGPU_MESA_FN(GLuint, GenLists, "glGenLists", (GLsizei n), (n))
  VGPU_MESA_FN(void, MatrixMode, "glMatrixMode", (GLenum m), (m))
  VGPU_MESA_FN(void, LoadIdentity, "glLoadIdentity", (), ())
  VGPU_MESA_FN(void, PushMatrix, "glPushMatrix", (), ())
  VGPU_MESA_FN(void, PopMatrix, "glPopMatrix", (), ())
  VGPU_MESA_FN(void, Translatef, "glTranslatef", (GLfloat x, GLfloat y, GLfloat z), (x, y, z))
  VGPU_MESA_FN(void, Rotatef, "glRotatef", (GLfloat a, GLfloat x, GLfloat y, GLfloat z), (a, x, y, z))
  VGPU_MESA_FN(void, Scalef, "glScalef", (GLfloat x, GLfloat y, GLfloat z), (x, y, z))
  VGPU_MESA_FN(void, Ortho, "glOrtho", (GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f),
               (l, r, b, t, n, f))
  VGPU_MESA_FN(void, Frustum, "glFrustum", (GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f),
               (l, r, b, t, n, f))
  VGPU_MESA_FN(void, Enable, "glEnable", (GLenum c), (c))
  VGPU_MESA_FN(void, Disable, "glDisable", (GLenum c), (c))
  VGPU_MESA_FN(void, Lightfv, "glLightfv", (GLenum l, GLenum p, const GLfloat* v), (l, p, v))
  VGPU_MESA_FN(void, Materialfv, "glMaterialfv", (GLenum f, GLenum p, const GLfloat* v), (f, p, v))
  VGPU_MESA_FN(void, ShadeModel, "glShadeModel", (GLenum m), (m))
  VGPU_MESA_FN(void, ClearColor, "glClearColor", (GLfloat r, GLfloat g, GLfloat b, GLfloat a), (r, g, b, a))
  VGPU_MESA_FN(void, Clear, "glClear", (GLbitfield m), (m))
  VGPU_MESA_FN(void, Viewport, "glViewport", (GLint x, GLint y, GLsizei w, GLsizei h), (x, y, w, h))
  VGPU_MESA_FN(void, PolygonMode, "glPolygonMode", (GLenum f, GLenum m), (f, m))
  VGPU_MESA_FN(void, DepthFunc, "glDepthFunc", (GLenum f), (f))
  VGPU_MESA_FN(void, DrawArrays, "glDrawArrays", (GLenum m, GLint f, GLsizei c), (m, f, c))
  VGPU_MESA_FN(void, ArrayElement, "glArrayElement", (GLint i), (i))
  VGPU_MESA_FN(void, InterleavedArrays, "glInterleavedArrays", (GLenum f, GLsizei s, const void* p), (f, s, p))
  VGPU_MESA_FN(void, EnableClientState, "glEnableClientState", (GLenum a), (a))
  VGPU_MESA_FN(void, DisableClientState, "glDisableClientState", (GLenum a), (a))
  VGPU_MESA_FN(void, PushAttrib, "glPushAttrib", (GLbitfield m), (m))
  VGPU_MESA_FN(void, PopAttrib, "glPopAttrib", (), ())
  VGPU_MESA_FN(void, Finish, "glFinish", (), ())
  VGPU_MESA_FN(GLenum, GetError, "glGetError", (), ())
  VGPU_MESA_FN(void, GetFloatv, "glGetFloatv", (GLenum p, GLfloat* v), (p, v))
  VGPU_MESA_FN(void, GetIntegerv, "glGetIntegerv", (GLenum p, GLint* v), (p, v))
  VGPU_MESA_FN(void, GetBooleanv, "glGetBooleanv", (GLenum p, GLboolean* v), (p, v))
  VGPU_MESA_FN(void, GetDoublev, "glGetDoublev", (GLenum p, GLdouble* v), (p, v))
  VGPU_MESA_FN(GLboolean, IsEnabled, "glIsEnabled", (GLenum c), (c))
  VGPU_MESA_FN(void, PushClientAttrib, "glPushClientAttrib", (GLbitfield m), (m))
  VGPU_MESA_FN(void, PopClientAttrib, "glPopClientAttrib", (), ())
  VGPU_MESA_FN(void, PixelStorei, "glPixelStorei", (GLenum p, GLint v), (p, v))
  VGPU_MESA_FN(void, GetLightfv, "glGetLightfv", (GLenum l, GLenum p, GLfloat* v), (l, p, v))
  VGPU_MESA_FN(void, GetMaterialfv, "glGetMaterialfv", (GLenum f, GLenum p, GLfloat* v), (f, p, v))
  VGPU_MESA_FN(void, GetTexEnvfv, "glGetTexEnvfv", (GLenum t, GLenum p, GLfloat* v), (t, p, v))
  VGPU_MESA_FN(void, GetTexGenfv, "glGetTexGenfv", (GLenum c, GLenum p, GLfloat* v), (c, p, v))
  VGPU_MESA_FN(void, GetClipPlane, "glGetClipPlane", (GLenum p, GLdouble* v), (p, v))
  VGPU_MESA_FN(void, BlendFuncSeparate, "glBlendFuncSeparate", (GLenum a, GLenum b, GLenum c, GLenum d), (a, b, c, d))
  VGPU_MESA_FN(void, BlendEquationSeparate, "glBlendEquationSeparate", (GLenum a, GLenum b), (a, b))
  VGPU_MESA_FN(void, BlendColor, "glBlendColor", (GLfloat r, GLfloat g, GLfloat b, GLfloat a), (r, g, b, a))
  VGPU_MESA_FN(void, StencilFunc, "glStencilFunc", (GLenum f, GLint r, GLuint m), (f, r, m))
  VGPU_MESA_FN(void, StencilOp, "glStencilOp", (GLenum a, GLenum b, GLenum c), (a, b, c))
  VGPU_MESA_FN(void, StencilMask, "glStencilMask", (GLuint m), (m))
  VGPU_MESA_FN(void, DepthMask, "glDepthMask", (GLboolean m), (m))
  VGPU_MESA_FN(void, DepthRange, "glDepthRange", (GLdouble n, GLdouble f), (n, f))
  VGPU_MESA_FN(void, ColorMask, "glColorMask", (GLboolean r, GLboolean g, GLboolean b, GLboolean a), (r, g, b, a))
  VGPU_MESA_FN(void, Scissor, "glScissor", (GLint x, GLint y, GLsizei w, GLsizei h), (x, y, w, h))
  VGPU_MESA_FN(void, CullFace, "glCullFace", (GLenum m), (m))
  VGPU_MESA_FN(void, FrontFace, "glFrontFace", (GLenum m), (m))
  VGPU_MESA_FN(void, PolygonOffset, "glPolygonOffset", (GLfloat f, GLfloat u), (f, u))
  VGPU_MESA_FN(void, PointSize, "glPointSize", (GLfloat s), (s))
  VGPU_MESA_FN(void, LineWidth, "glLineWidth", (GLfloat w), (w))
  VGPU_MESA_FN(void, AlphaFunc, "glAlphaFunc", (GLenum f, GLfloat r), (f, r))
  VGPU_MESA_FN(void, LogicOp, "glLogicOp", (GLenum o), (o))
  VGPU_MESA_FN(void, Hint, "glHint", (GLenum t, GLenum m), (t, m))
  VGPU_MESA_FN(void, Fogfv, "glFogfv", (GLenum p, const GLfloat* v), (p, v))
  VGPU_MESA_FN(void, LightModelfv, "glLightModelfv", (GLenum p, const GLfloat* v), (p, v))
  VGPU_MESA_FN(void, ColorMaterial, "glColorMaterial", (GLenum f, GLenum m), (f, m))
  VGPU_MESA_FN(void, TexEnvfv, "glTexEnvfv", (GLenum t, GLenum p, const GLfloat* v), (t, p, v))
  VGPU_MESA_FN(void, TexGenfv, "glTexGenfv", (GLenum c, GLenum p, const GLfloat* v), (c, p, v))
  VGPU_MESA_FN(void, ClipPlane, "glClipPlane", (GLenum p, const GLdouble* e), (p, e))
  VGPU_MESA_FN(void, ClearDepth, "glClearDepth", (GLdouble d), (d))
  VGPU_MESA_FN(void, ClearStencil, "glClearStencil", (GLint s), (s))
  VGPU_MESA_FN(void, ActiveTexture, "glActiveTexture", (GLenum u), (u))
  VGPU_MESA_FN(void, ClientActiveTexture, "glClientActiveTexture", (GLenum u), (u))
  VGPU_MESA_FN(void, SecondaryColor3f, "glSecondaryColor3f", (GLfloat r, GLfloat g, GLfloat b), (r, g, b))
  VGPU_MESA_FN(void, FogCoordf, "glFogCoordf", (GLfloat f), (f))
  VGPU_MESA_FN(void, PointParameterfv, "glPointParameterfv", (GLenum p, const GLfloat* v), (p, v))
  VGPU_MESA_FN(void, RasterPos4f, "glRasterPos4f", (GLfloat x, GLfloat y, GLfloat z, GLfloat w), (x, y, z, w))
  VGPU_MESA_FN(void, WindowPos3f, "glWindowPos3f", (GLfloat x, GLfloat y, GLfloat z), (x, y, z))
  VGPU_MESA_FN(void, Bitmap, "glBitmap",
               (GLsizei w, GLsizei h, GLfloat xo, GLfloat yo, GLfloat xm, GLfloat ym, const GLubyte* b),
               (w, h, xo, yo, xm, ym, b))
  VGPU_MESA_FN(void, DrawPixels, "glDrawPixels", (GLsizei w, GLsizei h, GLenum f, GLenum t, const void* p),
               (w, h, f, t, p))
  VGPU_MESA_FN(void, ReadPixels, "glReadPixels", (GLint x, GLint y, GLsizei w, GLsizei h, GLenum f, GLenum t, void* p),
               (x, y, w, h, f, t, p))
  VGPU_MESA_FN(void, CopyPixels, "glCopyPixels", (GLint x, GLint y, GLsizei w, GLsizei h, GLenum t), (x, y, w, h, t))
  VGPU_MESA_FN(void, PixelTransferf, "glPixelTransferf", (GLenum p, GLfloat v), (p, v))
  VGPU_MESA_FN(void, PixelZoom, "glPixelZoom", (GLfloat x, GLfloat y), (x, y))
  VGPU_MESA_FN(void, Accum, "glAccum", (GLenum o, GLfloat v), (o, v))
  VGPU_MESA_FN(void, ClearAccum, "glClearAccum", (GLfloat r, GLfloat g, GLfloat b, GLfloat a), (r, g, b, a))
#undef VGPU_MESA_FN
  void LegacyArrayPointer(GLenum array, GLint size, GLenum type, GLsizei stride, const void* p) {
    using V = void (*)(GLint, GLenum, GLsizei, const void*);
    using N = void (*)(GLenum, GLsizei, const void*);
    switch (array) {
      case GL_VERTEX_ARRAY: r_.fn<V>("glVertexPointer")(size, type, stride, p); break;
      case GL_COLOR_ARRAY: r_.fn<V>("glColorPointer")(size, type, stride, p); break;
      case GL_TEXTURE_COORD_ARRAY: r_.fn<V>("glTexCoordPointer")(size, type, stride, p); break;
      case GL_NORMAL_ARRAY: r_.fn<N>("glNormalPointer")(type, stride, p); break;
      default: break;
    }
  }

 private:
  const OSMesaReference& r_;
};

}  // namespace vgpu::testing

namespace vgpu::testing {

// Runs `scene` (a generic callable taking the GL as MesaGL or ctx::Context) on Mesa and on
// vgpu, both on a w x h window, and expects the same pixels (a step of 1 in 255 is rounding)
// and at least `minDrawn` pixels other than `background`. Skips without libOSMesa. `Mesa` is
// MesaGL or a class derived from it with more of Mesa's functions.
template <class Mesa = MesaGL, class Scene>
void expectSameAsMesa(Scene scene, int w, int h, std::array<int, 4> background, int minDrawn) {
  OSMesaReference mesa(w, h);
  if (!mesa.available()) VGPU_MISSING_DEPENDENCY("Mesa's libOSMesa (Debian libosmesa6)");
  Mesa m(mesa);
  scene(m);
  m.Finish();  // llvmpipe draws asynchronously: the buffer holds the image after glFinish
  ASSERT_EQ(m.GetError(), 0u);
  auto c = makeContext(w, h);
  scene(*c);
  ASSERT_EQ(c->GetError(), 0u);
  auto ours = pixels(*c, w, h);
  EXPECT_EQ(countDifferent(ours, mesa.pixels(), 1), 0) << "against " << mesa.renderer();
  EXPECT_GT(countNot(ours, background), minDrawn);
}

}  // namespace vgpu::testing
