// Pixel store and transfer state and the pixel rectangles: glReadPixels, glDrawPixels,
// glCopyPixels, glBitmap (at the raster position of glRasterPos*/glWindowPos*, in
// attribute_variants.cpp), glPixelZoom, and the accumulation buffer. vgpu's Context checks the
// arguments and applies the pack and unpack state.
#include "../context.h"
#include "context/context.h"

using vgpu::gl::device;
using vgpu::gl::vgpuContext;

VGPU_GL_IMPL void vgpu_glPixelStorei(GLenum pname, GLint param) {
  if (vgpu::GLApi* gl = device()) gl->PixelStorei(pname, param);
}
VGPU_GL_IMPL void vgpu_glPixelStoref(GLenum pname, GLfloat param) {
  // A boolean parameter is true for any value but 0; an integer one takes the nearest integer.
  const bool boolean = pname == GL_PACK_SWAP_BYTES || pname == GL_PACK_LSB_FIRST || pname == GL_UNPACK_SWAP_BYTES ||
                       pname == GL_UNPACK_LSB_FIRST;
  vgpu_glPixelStorei(pname, boolean ? GLint(param != 0.0f) : vgpu::intFromFloat(param));
}
VGPU_GL_IMPL void vgpu_glPixelTransferf(GLenum pname, GLfloat param) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->PixelTransferf(pname, param);
}
VGPU_GL_IMPL void vgpu_glPixelTransferi(GLenum pname, GLint param) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->PixelTransferf(pname, GLfloat(param));
}
VGPU_GL_IMPL void vgpu_glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->PixelZoom(xfactor, yfactor);
}

VGPU_GL_IMPL void vgpu_glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                                    void* pixels) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  gl->ReadPixels(x, y, width, height, format, type, pixels);
  // Nowhere to write (there are no pixel buffer objects): GL_INVALID_VALUE, after the device's
  // own checks of the arguments.
  if (!pixels && width > 0 && height > 0) {
    const GLenum e = gl->GetError();
    vgpu::gl::recordError(e ? e : GL_INVALID_VALUE);
  }
}
VGPU_GL_IMPL void vgpu_glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const void* pixels) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->DrawPixels(width, height, format, type, pixels);
}
VGPU_GL_IMPL void vgpu_glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->CopyPixels(x, y, width, height, type);
}
VGPU_GL_IMPL void vgpu_glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove,
                                GLfloat ymove, const GLubyte* bitmap) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->Bitmap(width, height, xorig, yorig, xmove, ymove, bitmap);
}

VGPU_GL_IMPL void vgpu_glAccum(GLenum op, GLfloat value) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->Accum(op, value);
}
VGPU_GL_IMPL void vgpu_glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->ClearAccum(red, green, blue, alpha);
}
