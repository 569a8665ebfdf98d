// Framebuffer objects (GL_ARB_framebuffer_object, GL_EXT_framebuffer_object and
// GL_EXT_framebuffer_blit) and glDrawBuffers: vgpu's Context holds the objects and the rules; a
// null array argument is GL_INVALID_VALUE here.
#include "../context.h"
#include "context/context.h"

using vgpu::gl::recordError;
using vgpu::gl::vgpuContext;

namespace {

template <class Call>
void names(GLsizei n, const void* array, Call call) {
  vgpu::ctx::Context* c = vgpuContext();
  if (!c) return;
  if (n > 0 && !array) return recordError(GL_INVALID_VALUE);
  call(*c);
}

}  // namespace

VGPU_GL_IMPL void vgpu_glGenFramebuffers(GLsizei n, GLuint* framebuffers) {
  names(n, framebuffers, [&](vgpu::ctx::Context& c) { c.GenFramebuffers(n, framebuffers); });
}
VGPU_GL_IMPL void vgpu_glDeleteFramebuffers(GLsizei n, const GLuint* framebuffers) {
  names(n, framebuffers, [&](vgpu::ctx::Context& c) { c.DeleteFramebuffers(n, framebuffers); });
}
VGPU_GL_IMPL void vgpu_glBindFramebuffer(GLenum target, GLuint framebuffer) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->BindFramebuffer(target, framebuffer);
}
VGPU_GL_IMPL void vgpu_glBindFramebufferEXT(GLenum target, GLuint framebuffer) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->BindFramebuffer(target, framebuffer);
}
VGPU_GL_IMPL GLboolean vgpu_glIsFramebuffer(GLuint framebuffer) {
  vgpu::ctx::Context* c = vgpuContext();
  return c ? c->IsFramebuffer(framebuffer) : GL_FALSE;
}
VGPU_GL_IMPL void vgpu_glGenRenderbuffers(GLsizei n, GLuint* renderbuffers) {
  names(n, renderbuffers, [&](vgpu::ctx::Context& c) { c.GenRenderbuffers(n, renderbuffers); });
}
VGPU_GL_IMPL void vgpu_glDeleteRenderbuffers(GLsizei n, const GLuint* renderbuffers) {
  names(n, renderbuffers, [&](vgpu::ctx::Context& c) { c.DeleteRenderbuffers(n, renderbuffers); });
}
VGPU_GL_IMPL void vgpu_glBindRenderbuffer(GLenum target, GLuint renderbuffer) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->BindRenderbuffer(target, renderbuffer);
}
VGPU_GL_IMPL void vgpu_glBindRenderbufferEXT(GLenum target, GLuint renderbuffer) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->BindRenderbuffer(target, renderbuffer);
}
VGPU_GL_IMPL GLboolean vgpu_glIsRenderbuffer(GLuint renderbuffer) {
  vgpu::ctx::Context* c = vgpuContext();
  return c ? c->IsRenderbuffer(renderbuffer) : GL_FALSE;
}
VGPU_GL_IMPL void vgpu_glRenderbufferStorage(GLenum target, GLenum internalformat, GLsizei width, GLsizei height) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->RenderbufferStorageMultisample(target, 0, internalformat, width, height);
}
VGPU_GL_IMPL void vgpu_glRenderbufferStorageMultisample(GLenum target, GLsizei samples, GLenum internalformat,
                                                        GLsizei width, GLsizei height) {
  if (vgpu::ctx::Context* c = vgpuContext())
    c->RenderbufferStorageMultisample(target, samples, internalformat, width, height);
}
VGPU_GL_IMPL void vgpu_glGetRenderbufferParameteriv(GLenum target, GLenum pname, GLint* params) {
  vgpu::ctx::Context* c = vgpuContext();
  if (!c) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  c->GetRenderbufferParameteriv(target, pname, params);
}
VGPU_GL_IMPL void vgpu_glFramebufferRenderbuffer(GLenum target, GLenum attachment, GLenum renderbuffertarget,
                                                 GLuint renderbuffer) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->FramebufferRenderbuffer(target, attachment, renderbuffertarget, renderbuffer);
}
VGPU_GL_IMPL void vgpu_glFramebufferTexture1D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                                              GLint level) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->FramebufferTexture(1, target, attachment, textarget, texture, level, 0);
}
VGPU_GL_IMPL void vgpu_glFramebufferTexture2D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                                              GLint level) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->FramebufferTexture(2, target, attachment, textarget, texture, level, 0);
}
VGPU_GL_IMPL void vgpu_glFramebufferTexture3D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                                              GLint level, GLint zoffset) {
  if (vgpu::ctx::Context* c = vgpuContext())
    c->FramebufferTexture(3, target, attachment, textarget, texture, level, zoffset);
}
VGPU_GL_IMPL void vgpu_glFramebufferTextureLayer(GLenum target, GLenum attachment, GLuint texture, GLint level,
                                                 GLint layer) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->FramebufferTexture(0, target, attachment, 0, texture, level, layer);
}
VGPU_GL_IMPL GLenum vgpu_glCheckFramebufferStatus(GLenum target) {
  vgpu::ctx::Context* c = vgpuContext();
  return c ? c->CheckFramebufferStatus(target) : 0;
}
VGPU_GL_IMPL void vgpu_glGetFramebufferAttachmentParameteriv(GLenum target, GLenum attachment, GLenum pname,
                                                             GLint* params) {
  vgpu::ctx::Context* c = vgpuContext();
  if (!c) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  c->GetFramebufferAttachmentParameteriv(target, attachment, pname, params);
}
VGPU_GL_IMPL void vgpu_glBlitFramebuffer(GLint srcX0, GLint srcY0, GLint srcX1, GLint srcY1, GLint dstX0, GLint dstY0,
                                         GLint dstX1, GLint dstY1, GLbitfield mask, GLenum filter) {
  if (vgpu::ctx::Context* c = vgpuContext())
    c->BlitFramebuffer(srcX0, srcY0, srcX1, srcY1, dstX0, dstY0, dstX1, dstY1, mask, filter);
}
VGPU_GL_IMPL void vgpu_glDrawBuffers(GLsizei n, const GLenum* bufs) {
  names(n, bufs, [&](vgpu::ctx::Context& c) { c.DrawBuffers(n, bufs); });
}
