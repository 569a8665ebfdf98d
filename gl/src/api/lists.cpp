// Display lists and the attribute stacks. vgpu's Context records the commands of a list (those
// GL executes at once never reach it) and keeps the stacks.
#include "../context.h"
#include "context/context.h"

using vgpu::gl::vgpuContext;

VGPU_GL_IMPL void vgpu_glNewList(GLuint list, GLenum mode) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->NewList(list, mode);
}
VGPU_GL_IMPL void vgpu_glEndList(void) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->EndList();
}
VGPU_GL_IMPL void vgpu_glCallList(GLuint list) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->CallList(list);
}
VGPU_GL_IMPL void vgpu_glCallLists(GLsizei n, GLenum type, const void* lists) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->CallLists(n, type, lists);
}
VGPU_GL_IMPL void vgpu_glListBase(GLuint base) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->ListBase(base);
}
VGPU_GL_IMPL GLuint vgpu_glGenLists(GLsizei range) {
  vgpu::ctx::Context* c = vgpuContext();
  return c ? c->GenLists(range) : 0;
}
VGPU_GL_IMPL void vgpu_glDeleteLists(GLuint list, GLsizei range) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->DeleteLists(list, range);
}
VGPU_GL_IMPL GLboolean vgpu_glIsList(GLuint list) {
  vgpu::ctx::Context* c = vgpuContext();
  return c ? c->IsList(list) : GL_FALSE;
}

VGPU_GL_IMPL void vgpu_glPushAttrib(GLbitfield mask) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->PushAttrib(mask);
}
VGPU_GL_IMPL void vgpu_glPopAttrib(void) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->PopAttrib();
}
VGPU_GL_IMPL void vgpu_glPushClientAttrib(GLbitfield mask) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->PushClientAttrib(mask);
}
VGPU_GL_IMPL void vgpu_glPopClientAttrib(void) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->PopClientAttrib();
}
