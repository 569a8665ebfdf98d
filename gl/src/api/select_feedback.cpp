// Selection and feedback (glRenderMode, the name stack, glFeedbackBuffer, glPassThrough): vgpu's
// Context keeps the modes and writes the application's buffers.
#include "../context.h"
#include "context/context.h"

using vgpu::gl::vgpuContext;

VGPU_GL_IMPL GLint vgpu_glRenderMode(GLenum mode) {
  vgpu::ctx::Context* c = vgpuContext();
  return c ? c->RenderMode(mode) : 0;
}
VGPU_GL_IMPL void vgpu_glSelectBuffer(GLsizei size, GLuint* buffer) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->SelectBuffer(size, buffer);
}
VGPU_GL_IMPL void vgpu_glInitNames(void) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->InitNames();
}
VGPU_GL_IMPL void vgpu_glLoadName(GLuint name) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->LoadName(name);
}
VGPU_GL_IMPL void vgpu_glPushName(GLuint name) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->PushName(name);
}
VGPU_GL_IMPL void vgpu_glPopName(void) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->PopName();
}
VGPU_GL_IMPL void vgpu_glFeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->FeedbackBuffer(size, type, buffer);
}
VGPU_GL_IMPL void vgpu_glPassThrough(GLfloat token) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->PassThrough(token);
}
