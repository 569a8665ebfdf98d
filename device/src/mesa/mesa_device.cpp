// The Mesa device: GLApi forwarded to a real GL compatibility context, made with EGL on the
// surfaceless platform and drawing into a framebuffer object (as piglit's -fbo mode does).
#define GL_GLEXT_PROTOTYPES 1
#define EGL_EGLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>
#include <cstring>
#include <vector>

#include "vgpu/device.h"

namespace vgpu {
namespace {

class MesaDevice final : public GLApi {
 public:
  MesaDevice(EGLDisplay dpy, EGLContext ctx) : dpy_(dpy), ctx_(ctx) {
    // GLApi's client memory is tightly packed.
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  }
  ~MesaDevice() override {
    deleteFramebuffer();
    eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(dpy_, ctx_);
    eglTerminate(dpy_);
  }

  std::string deviceName() const override {
    const GLubyte* r = glGetString(GL_RENDERER);
    return std::string("mesa: ") + (r ? reinterpret_cast<const char*>(r) : "unknown");
  }
  void createFramebuffer(int width, int height, bool floatColor) override {
    deleteFramebuffer();
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glGenRenderbuffers(1, &color_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, floatColor ? GL_RGBA32F : GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glViewport(0, 0, width, height);
    // Start from a known image, whatever the driver's fresh renderbuffers hold.
    GLfloat cc[4];
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glClearColor(cc[0], cc[1], cc[2], cc[3]);
  }

  GLenum GetError() override { return glGetError(); }
  void GetIntegerv(GLenum p, GLint* d) override { glGetIntegerv(p, d); }
  void GetFloatv(GLenum p, GLfloat* d) override { glGetFloatv(p, d); }
  std::string GetString(GLenum name) override {
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "";
  }
  GLboolean IsEnabled(GLenum cap) override { return glIsEnabled(cap); }
  void Finish() override { glFinish(); }

  GLuint CreateShader(GLenum type) override { return glCreateShader(type); }
  void ShaderSource(GLuint shader, const std::vector<std::string>& strings) override {
    std::vector<const GLchar*> p;
    std::vector<GLint> len;
    for (const std::string& s : strings) {
      p.push_back(s.c_str());
      len.push_back(static_cast<GLint>(s.size()));
    }
    glShaderSource(shader, static_cast<GLsizei>(p.size()), p.data(), len.data());
  }
  void CompileShader(GLuint s) override { glCompileShader(s); }
  void GetShaderiv(GLuint s, GLenum p, GLint* v) override { glGetShaderiv(s, p, v); }
  std::string GetShaderInfoLog(GLuint s) override {
    GLint n = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &n);
    std::string log(n > 0 ? n : 1, '\0');
    glGetShaderInfoLog(s, static_cast<GLsizei>(log.size()), nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    return log;
  }
  void DeleteShader(GLuint s) override { glDeleteShader(s); }
  GLuint CreateProgram() override { return glCreateProgram(); }
  void AttachShader(GLuint p, GLuint s) override { glAttachShader(p, s); }
  void DetachShader(GLuint p, GLuint s) override { glDetachShader(p, s); }
  void BindAttribLocation(GLuint p, GLuint i, const std::string& n) override { glBindAttribLocation(p, i, n.c_str()); }
  void LinkProgram(GLuint p) override { glLinkProgram(p); }
  void ValidateProgram(GLuint p) override { glValidateProgram(p); }
  void GetProgramiv(GLuint p, GLenum n, GLint* v) override { glGetProgramiv(p, n, v); }
  std::string GetProgramInfoLog(GLuint p) override {
    GLint n = 0;
    glGetProgramiv(p, GL_INFO_LOG_LENGTH, &n);
    std::string log(n > 0 ? n : 1, '\0');
    glGetProgramInfoLog(p, static_cast<GLsizei>(log.size()), nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    return log;
  }
  void UseProgram(GLuint p) override { glUseProgram(p); }
  void DeleteProgram(GLuint p) override { glDeleteProgram(p); }
  GLint GetUniformLocation(GLuint p, const std::string& n) override { return glGetUniformLocation(p, n.c_str()); }
  GLint GetAttribLocation(GLuint p, const std::string& n) override { return glGetAttribLocation(p, n.c_str()); }
  void GetActiveUniform(GLuint p, GLuint i, GLint* size, GLenum* type, std::string* name) override {
    active(p, i, size, type, name, GL_ACTIVE_UNIFORM_MAX_LENGTH, glGetActiveUniform);
  }
  void GetActiveAttrib(GLuint p, GLuint i, GLint* size, GLenum* type, std::string* name) override {
    active(p, i, size, type, name, GL_ACTIVE_ATTRIBUTE_MAX_LENGTH, glGetActiveAttrib);
  }
  void Uniformfv(GLint loc, int n, GLsizei count, const GLfloat* v) override {
    switch (n) {
      case 1: glUniform1fv(loc, count, v); break;
      case 2: glUniform2fv(loc, count, v); break;
      case 3: glUniform3fv(loc, count, v); break;
      case 4: glUniform4fv(loc, count, v); break;
      default: invalidValue(); break;
    }
  }
  void Uniformiv(GLint loc, int n, GLsizei count, const GLint* v) override {
    switch (n) {
      case 1: glUniform1iv(loc, count, v); break;
      case 2: glUniform2iv(loc, count, v); break;
      case 3: glUniform3iv(loc, count, v); break;
      case 4: glUniform4iv(loc, count, v); break;
      default: invalidValue(); break;
    }
  }
  void Uniformuiv(GLint loc, int n, GLsizei count, const GLuint* v) override {
    switch (n) {
      case 1: glUniform1uiv(loc, count, v); break;
      case 2: glUniform2uiv(loc, count, v); break;
      case 3: glUniform3uiv(loc, count, v); break;
      case 4: glUniform4uiv(loc, count, v); break;
      default: invalidValue(); break;
    }
  }
  void UniformMatrixfv(GLint loc, int c, int r, GLsizei count, GLboolean t, const GLfloat* v) override {
    switch (c * 10 + r) {
      case 22: glUniformMatrix2fv(loc, count, t, v); break;
      case 23: glUniformMatrix2x3fv(loc, count, t, v); break;
      case 24: glUniformMatrix2x4fv(loc, count, t, v); break;
      case 32: glUniformMatrix3x2fv(loc, count, t, v); break;
      case 33: glUniformMatrix3fv(loc, count, t, v); break;
      case 34: glUniformMatrix3x4fv(loc, count, t, v); break;
      case 42: glUniformMatrix4x2fv(loc, count, t, v); break;
      case 43: glUniformMatrix4x3fv(loc, count, t, v); break;
      case 44: glUniformMatrix4fv(loc, count, t, v); break;
      default: invalidValue(); break;
    }
  }

  GLuint GenBuffer() override {
    GLuint b = 0;
    glGenBuffers(1, &b);
    return b;
  }
  void BindBuffer(GLenum t, GLuint b) override { glBindBuffer(t, b); }
  void BufferData(GLenum t, GLsizeiptr s, const void* d, GLenum u) override { glBufferData(t, s, d, u); }
  void BufferSubData(GLenum t, GLintptr o, GLsizeiptr s, const void* d) override { glBufferSubData(t, o, s, d); }
  void DeleteBuffer(GLuint b) override { glDeleteBuffers(1, &b); }
  void VertexAttribPointer(GLuint i, GLint s, GLenum t, GLboolean n, GLsizei st, const void* p) override {
    glVertexAttribPointer(i, s, t, n, st, p);
  }
  void EnableVertexAttribArray(GLuint i) override { glEnableVertexAttribArray(i); }
  void DisableVertexAttribArray(GLuint i) override { glDisableVertexAttribArray(i); }
  void VertexAttrib4fv(GLuint i, const GLfloat* v) override { glVertexAttrib4fv(i, v); }
  void LegacyArrayPointer(GLenum array, GLint size, GLenum type, GLsizei stride, const void* p) override {
    switch (array) {
      case GL_VERTEX_ARRAY: glVertexPointer(size, type, stride, p); break;
      case GL_NORMAL_ARRAY:
        if (size != 3) invalidValue();
        else glNormalPointer(type, stride, p);
        break;
      case GL_COLOR_ARRAY: glColorPointer(size, type, stride, p); break;
      case GL_SECONDARY_COLOR_ARRAY: glSecondaryColorPointer(size, type, stride, p); break;
      case GL_FOG_COORD_ARRAY:
        if (size != 1) invalidValue();
        else glFogCoordPointer(type, stride, p);
        break;
      case GL_TEXTURE_COORD_ARRAY: glTexCoordPointer(size, type, stride, p); break;
      default: glEnableClientState(0); break;  // records GL_INVALID_ENUM
    }
  }
  void EnableClientState(GLenum a) override { glEnableClientState(a); }
  void DisableClientState(GLenum a) override { glDisableClientState(a); }
  void ClientActiveTexture(GLenum t) override { glClientActiveTexture(t); }
  void Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) override { glColor4f(r, g, b, a); }
  void SecondaryColor3f(GLfloat r, GLfloat g, GLfloat b) override { glSecondaryColor3f(r, g, b); }
  void Normal3f(GLfloat x, GLfloat y, GLfloat z) override { glNormal3f(x, y, z); }
  void MultiTexCoord4f(GLenum t, GLfloat s, GLfloat tt, GLfloat r, GLfloat q) override {
    glMultiTexCoord4f(t, s, tt, r, q);
  }
  void FogCoordf(GLfloat f) override { glFogCoordf(f); }
  void DrawArrays(GLenum m, GLint f, GLsizei c) override { glDrawArrays(m, f, c); }
  void DrawElements(GLenum m, GLsizei c, GLenum t, const void* i) override { glDrawElements(m, c, t, i); }

  void Enable(GLenum c) override { glEnable(c); }
  void Disable(GLenum c) override { glDisable(c); }
  void Viewport(GLint x, GLint y, GLsizei w, GLsizei h) override { glViewport(x, y, w, h); }
  void Scissor(GLint x, GLint y, GLsizei w, GLsizei h) override { glScissor(x, y, w, h); }
  void DepthRange(GLdouble n, GLdouble f) override { glDepthRange(n, f); }
  void DepthFunc(GLenum f) override { glDepthFunc(f); }
  void DepthMask(GLboolean f) override { glDepthMask(f); }
  void ColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) override { glColorMask(r, g, b, a); }
  void StencilFunc(GLenum f, GLint r, GLuint m) override { glStencilFunc(f, r, m); }
  void StencilOp(GLenum a, GLenum b, GLenum c) override { glStencilOp(a, b, c); }
  void StencilMask(GLuint m) override { glStencilMask(m); }
  void ClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) override { glClearColor(r, g, b, a); }
  void ClearDepth(GLdouble d) override { glClearDepth(d); }
  void ClearStencil(GLint s) override { glClearStencil(s); }
  void Clear(GLbitfield m) override { glClear(m); }
  void BlendFuncSeparate(GLenum a, GLenum b, GLenum c, GLenum d) override { glBlendFuncSeparate(a, b, c, d); }
  void BlendEquationSeparate(GLenum a, GLenum b) override { glBlendEquationSeparate(a, b); }
  void BlendColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) override { glBlendColor(r, g, b, a); }
  void LogicOp(GLenum op) override { glLogicOp(op); }
  void AlphaFunc(GLenum f, GLfloat r) override { glAlphaFunc(f, r); }
  void CullFace(GLenum m) override { glCullFace(m); }
  void FrontFace(GLenum m) override { glFrontFace(m); }
  void PolygonMode(GLenum f, GLenum m) override { glPolygonMode(f, m); }
  void PolygonOffset(GLfloat f, GLfloat u) override { glPolygonOffset(f, u); }
  void PointSize(GLfloat s) override { glPointSize(s); }
  void LineWidth(GLfloat w) override { glLineWidth(w); }
  void ShadeModel(GLenum m) override { glShadeModel(m); }
  void ProvokingVertex(GLenum m) override { glProvokingVertex(m); }
  void Hint(GLenum t, GLenum m) override { glHint(t, m); }
  void ClipPlane(GLenum p, const GLdouble* e) override { glClipPlane(p, e); }

  void MatrixMode(GLenum m) override { glMatrixMode(m); }
  void LoadIdentity() override { glLoadIdentity(); }
  void LoadMatrixf(const GLfloat* m) override { glLoadMatrixf(m); }
  void MultMatrixf(const GLfloat* m) override { glMultMatrixf(m); }
  void Translatef(GLfloat x, GLfloat y, GLfloat z) override { glTranslatef(x, y, z); }
  void Rotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) override { glRotatef(a, x, y, z); }
  void Scalef(GLfloat x, GLfloat y, GLfloat z) override { glScalef(x, y, z); }
  void Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) override {
    glOrtho(l, r, b, t, n, f);
  }
  void Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) override {
    glFrustum(l, r, b, t, n, f);
  }
  void PushMatrix() override { glPushMatrix(); }
  void PopMatrix() override { glPopMatrix(); }
  void Lightfv(GLenum l, GLenum p, const GLfloat* v) override { glLightfv(l, p, v); }
  void LightModelfv(GLenum p, const GLfloat* v) override { glLightModelfv(p, v); }
  void Materialfv(GLenum f, GLenum p, const GLfloat* v) override { glMaterialfv(f, p, v); }
  void ColorMaterial(GLenum f, GLenum m) override { glColorMaterial(f, m); }
  void Fogfv(GLenum p, const GLfloat* v) override { glFogfv(p, v); }
  void TexEnvfv(GLenum t, GLenum p, const GLfloat* v) override { glTexEnvfv(t, p, v); }
  void TexGenfv(GLenum c, GLenum p, const GLfloat* v) override { glTexGenfv(c, p, v); }
  void PointParameterfv(GLenum p, const GLfloat* v) override { glPointParameterfv(p, v); }

  GLuint GenTexture() override {
    GLuint t = 0;
    glGenTextures(1, &t);
    return t;
  }
  void DeleteTexture(GLuint t) override { glDeleteTextures(1, &t); }
  void ActiveTexture(GLenum u) override { glActiveTexture(u); }
  void BindTexture(GLenum t, GLuint tex) override { glBindTexture(t, tex); }
  void TexImage(GLenum target, GLint level, GLint internalFormat, GLsizei w, GLsizei h, GLsizei d, GLint border,
                GLenum format, GLenum type, const void* pixels) override {
    switch (target) {
      case GL_TEXTURE_1D:
      case GL_PROXY_TEXTURE_1D:
        glTexImage1D(target, level, internalFormat, w, border, format, type, pixels);
        break;
      case GL_TEXTURE_3D:
      case GL_PROXY_TEXTURE_3D:
      case GL_TEXTURE_2D_ARRAY:
        glTexImage3D(target, level, internalFormat, w, h, d, border, format, type, pixels);
        break;
      default:
        glTexImage2D(target, level, internalFormat, w, h, border, format, type, pixels);
        break;
    }
  }
  void TexParameteri(GLenum t, GLenum p, GLint v) override { glTexParameteri(t, p, v); }
  void TexParameterfv(GLenum t, GLenum p, const GLfloat* v) override { glTexParameterfv(t, p, v); }
  void GenerateMipmap(GLenum t) override { glGenerateMipmap(t); }

  void PixelStorei(GLenum pname, GLint param) override {
    // ReadPixels' rows stay tightly packed, as GLApi says.
    if (pname < GL_PACK_SWAP_BYTES || pname > GL_PACK_ALIGNMENT) glPixelStorei(pname, param);
  }
  void ReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum f, GLenum t, void* d) override {
    glReadPixels(x, y, w, h, f, t, d);
  }

 private:
  template <typename Fn>
  static void active(GLuint p, GLuint i, GLint* size, GLenum* type, std::string* name, GLenum maxLen, Fn fn) {
    GLint n = 0;
    glGetProgramiv(p, maxLen, &n);
    std::string buf(n > 0 ? n : 1, '\0');
    GLsizei len = 0;
    fn(p, i, static_cast<GLsizei>(buf.size()), &len, size, type, buf.data());
    buf.resize(len > 0 ? static_cast<size_t>(len) : 0);
    if (name) *name = buf;
  }
  static void invalidValue() { glUniform1i(-2, 0); }  // records GL_INVALID_OPERATION, as a bad call should
  void deleteFramebuffer() {
    if (!fbo_) return;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &color_);
    glDeleteRenderbuffers(1, &depth_);
    fbo_ = color_ = depth_ = 0;
  }

  EGLDisplay dpy_;
  EGLContext ctx_;
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
};

std::string eglErrorName(EGLint e) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "EGL error 0x%04X", e);
  return buf;
}

}  // namespace

std::unique_ptr<GLApi> createMesaContext(std::string* error) {
  auto fail = [&](const std::string& why) -> std::unique_ptr<GLApi> {
    if (error) *error = "mesa: " + why;
    return nullptr;
  };
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay) return fail("EGL has no eglGetPlatformDisplayEXT");
  EGLDisplay dpy = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (dpy == EGL_NO_DISPLAY) return fail("no EGL display on the surfaceless platform (" + eglErrorName(eglGetError()) + ")");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(dpy, &major, &minor)) return fail("eglInitialize failed (" + eglErrorName(eglGetError()) + ")");
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(dpy);
    return fail("EGL cannot bind the desktop OpenGL API");
  }
  // No version or profile asked: Mesa then gives its highest compatibility-profile version,
  // which is what piglit's shader_runner runs on.
  EGLContext ctx = eglCreateContext(dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, nullptr);
  if (ctx == EGL_NO_CONTEXT) {
    EGLint e = eglGetError();
    eglTerminate(dpy);
    return fail("eglCreateContext failed (" + eglErrorName(e) + ")");
  }
  if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    EGLint e = eglGetError();
    eglDestroyContext(dpy, ctx);
    eglTerminate(dpy);
    return fail("eglMakeCurrent without a surface failed (" + eglErrorName(e) + ")");
  }
  return std::make_unique<MesaDevice>(dpy, ctx);
}

}  // namespace vgpu
