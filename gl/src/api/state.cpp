// Enables, per-fragment and rasterization state, the draw and read buffers, clears, flush and finish.
#include "../context.h"
#include "context/context.h"

using vgpu::gl::device;

VGPU_GL_IMPL void vgpu_glEnable(GLenum cap) {
  if (vgpu::GLApi* gl = device()) gl->Enable(cap);
}
VGPU_GL_IMPL void vgpu_glDisable(GLenum cap) {
  if (vgpu::GLApi* gl = device()) gl->Disable(cap);
}
VGPU_GL_IMPL GLboolean vgpu_glIsEnabled(GLenum cap) {
  vgpu::GLApi* gl = device();
  return gl ? gl->IsEnabled(cap) : GLboolean(GL_FALSE);
}
VGPU_GL_IMPL void vgpu_glSampleCoverage(GLfloat value, GLboolean invert) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->SampleCoverage(value, invert);
}
VGPU_GL_IMPL void vgpu_glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  if (vgpu::GLApi* gl = device()) gl->Viewport(x, y, width, height);
}
VGPU_GL_IMPL void vgpu_glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  if (vgpu::GLApi* gl = device()) gl->Scissor(x, y, width, height);
}
VGPU_GL_IMPL void vgpu_glDepthRange(GLdouble n, GLdouble f) {
  if (vgpu::GLApi* gl = device()) gl->DepthRange(n, f);
}
VGPU_GL_IMPL void vgpu_glDepthFunc(GLenum func) {
  if (vgpu::GLApi* gl = device()) gl->DepthFunc(func);
}
VGPU_GL_IMPL void vgpu_glDepthMask(GLboolean flag) {
  if (vgpu::GLApi* gl = device()) gl->DepthMask(flag);
}
VGPU_GL_IMPL void vgpu_glColorMask(GLboolean red, GLboolean green, GLboolean blue, GLboolean alpha) {
  if (vgpu::GLApi* gl = device()) gl->ColorMask(red, green, blue, alpha);
}
VGPU_GL_IMPL void vgpu_glStencilFunc(GLenum func, GLint ref, GLuint mask) {
  if (vgpu::GLApi* gl = device()) gl->StencilFunc(func, ref, mask);
}
VGPU_GL_IMPL void vgpu_glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
  if (vgpu::GLApi* gl = device()) gl->StencilOp(fail, zfail, zpass);
}
VGPU_GL_IMPL void vgpu_glStencilMask(GLuint mask) {
  if (vgpu::GLApi* gl = device()) gl->StencilMask(mask);
}
VGPU_GL_IMPL void vgpu_glClearColor(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  if (vgpu::GLApi* gl = device()) gl->ClearColor(red, green, blue, alpha);
}
VGPU_GL_IMPL void vgpu_glClearDepth(GLdouble depth) {
  if (vgpu::GLApi* gl = device()) gl->ClearDepth(depth);
}
VGPU_GL_IMPL void vgpu_glClearStencil(GLint s) {
  if (vgpu::GLApi* gl = device()) gl->ClearStencil(s);
}
VGPU_GL_IMPL void vgpu_glClear(GLbitfield mask) {
  if (vgpu::GLApi* gl = device()) gl->Clear(mask);
}
VGPU_GL_IMPL void vgpu_glBlendFunc(GLenum sfactor, GLenum dfactor) {
  if (vgpu::GLApi* gl = device()) gl->BlendFuncSeparate(sfactor, dfactor, sfactor, dfactor);
}
VGPU_GL_IMPL void vgpu_glBlendFuncSeparate(GLenum sfactorRGB, GLenum dfactorRGB, GLenum sfactorAlpha,
                                           GLenum dfactorAlpha) {
  if (vgpu::GLApi* gl = device()) gl->BlendFuncSeparate(sfactorRGB, dfactorRGB, sfactorAlpha, dfactorAlpha);
}
VGPU_GL_IMPL void vgpu_glBlendEquation(GLenum mode) {
  if (vgpu::GLApi* gl = device()) gl->BlendEquationSeparate(mode, mode);
}
VGPU_GL_IMPL void vgpu_glBlendEquationSeparate(GLenum modeRGB, GLenum modeAlpha) {
  if (vgpu::GLApi* gl = device()) gl->BlendEquationSeparate(modeRGB, modeAlpha);
}
VGPU_GL_IMPL void vgpu_glBlendColor(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  if (vgpu::GLApi* gl = device()) gl->BlendColor(red, green, blue, alpha);
}
VGPU_GL_IMPL void vgpu_glLogicOp(GLenum opcode) {
  if (vgpu::GLApi* gl = device()) gl->LogicOp(opcode);
}
VGPU_GL_IMPL void vgpu_glAlphaFunc(GLenum func, GLfloat ref) {
  if (vgpu::GLApi* gl = device()) gl->AlphaFunc(func, ref);
}
VGPU_GL_IMPL void vgpu_glCullFace(GLenum mode) {
  if (vgpu::GLApi* gl = device()) gl->CullFace(mode);
}
VGPU_GL_IMPL void vgpu_glFrontFace(GLenum mode) {
  if (vgpu::GLApi* gl = device()) gl->FrontFace(mode);
}
VGPU_GL_IMPL void vgpu_glPolygonMode(GLenum face, GLenum mode) {
  if (vgpu::GLApi* gl = device()) gl->PolygonMode(face, mode);
}
VGPU_GL_IMPL void vgpu_glPolygonOffset(GLfloat factor, GLfloat units) {
  if (vgpu::GLApi* gl = device()) gl->PolygonOffset(factor, units);
}
VGPU_GL_IMPL void vgpu_glPointSize(GLfloat size) {
  if (vgpu::GLApi* gl = device()) gl->PointSize(size);
}
VGPU_GL_IMPL void vgpu_glLineWidth(GLfloat width) {
  if (vgpu::GLApi* gl = device()) gl->LineWidth(width);
}
VGPU_GL_IMPL void vgpu_glShadeModel(GLenum mode) {
  if (vgpu::GLApi* gl = device()) gl->ShadeModel(mode);
}
VGPU_GL_IMPL void vgpu_glProvokingVertexEXT(GLenum mode) {
  if (vgpu::GLApi* gl = device()) gl->ProvokingVertex(mode);
}
VGPU_GL_IMPL void vgpu_glHint(GLenum target, GLenum mode) {
  if (vgpu::GLApi* gl = device()) gl->Hint(target, mode);
}
VGPU_GL_IMPL void vgpu_glClipPlane(GLenum plane, const GLdouble* equation) {
  if (!equation) return vgpu::gl::recordError(GL_INVALID_VALUE);
  if (vgpu::GLApi* gl = device()) gl->ClipPlane(plane, equation);
}

// The device renders when called; flush and finish hand the image to the caller's buffer, as
// Mesa's OSMesa does.
VGPU_GL_IMPL void vgpu_glFlush(void) {
  if (vgpu::gl::Context* c = vgpu::gl::current()) c->writeBack();
}
VGPU_GL_IMPL void vgpu_glFinish(void) {
  if (vgpu::gl::Context* c = vgpu::gl::current()) {
    c->device->Finish();
    c->writeBack();
  }
}

VGPU_GL_IMPL void vgpu_glDrawBuffer(GLenum buf) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->DrawBuffer(buf);
}
VGPU_GL_IMPL void vgpu_glReadBuffer(GLenum src) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->ReadBuffer(src);
}

VGPU_GL_IMPL void vgpu_glStencilFuncSeparate(GLenum face, GLenum func, GLint ref, GLuint mask) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->StencilFuncSeparate(face, func, ref, mask);
}
VGPU_GL_IMPL void vgpu_glStencilOpSeparate(GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->StencilOpSeparate(face, sfail, dpfail, dppass);
}
VGPU_GL_IMPL void vgpu_glStencilMaskSeparate(GLenum face, GLuint mask) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->StencilMaskSeparate(face, mask);
}

VGPU_GL_IMPL void vgpu_glLineStipple(GLint factor, GLushort pattern) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->LineStipple(factor, pattern);
}
VGPU_GL_IMPL void vgpu_glPolygonStipple(const GLubyte* mask) {
  vgpu::ctx::Context* c = vgpu::gl::vgpuContext();
  if (!c) return;
  if (!mask && !c->pixelBufferBound(GL_PIXEL_UNPACK_BUFFER)) return vgpu::gl::recordError(GL_INVALID_VALUE);
  c->PolygonStipple(mask);
}
VGPU_GL_IMPL void vgpu_glGetPolygonStipple(GLubyte* mask) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->GetPolygonStipple(mask);
}
