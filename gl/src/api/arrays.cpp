// Vertex arrays (generic and legacy) and the array draws.
#include "../context.h"
#include "context/context.h"

using vgpu::gl::device;
using vgpu::gl::vgpuContext;

VGPU_GL_IMPL void vgpu_glVertexAttribPointer(GLuint index, GLint size, GLenum type, GLboolean normalized,
                                             GLsizei stride, const void* pointer) {
  if (vgpu::GLApi* gl = device()) gl->VertexAttribPointer(index, size, type, normalized, stride, pointer);
}
VGPU_GL_IMPL void vgpu_glEnableVertexAttribArray(GLuint index) {
  if (vgpu::GLApi* gl = device()) gl->EnableVertexAttribArray(index);
}
VGPU_GL_IMPL void vgpu_glDisableVertexAttribArray(GLuint index) {
  if (vgpu::GLApi* gl = device()) gl->DisableVertexAttribArray(index);
}

VGPU_GL_IMPL void vgpu_glVertexPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  if (vgpu::GLApi* gl = device()) gl->LegacyArrayPointer(GL_VERTEX_ARRAY, size, type, stride, pointer);
}
VGPU_GL_IMPL void vgpu_glNormalPointer(GLenum type, GLsizei stride, const void* pointer) {
  if (vgpu::GLApi* gl = device()) gl->LegacyArrayPointer(GL_NORMAL_ARRAY, 3, type, stride, pointer);
}
VGPU_GL_IMPL void vgpu_glColorPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  if (vgpu::GLApi* gl = device()) gl->LegacyArrayPointer(GL_COLOR_ARRAY, size, type, stride, pointer);
}
VGPU_GL_IMPL void vgpu_glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  if (vgpu::GLApi* gl = device()) gl->LegacyArrayPointer(GL_SECONDARY_COLOR_ARRAY, size, type, stride, pointer);
}
VGPU_GL_IMPL void vgpu_glFogCoordPointer(GLenum type, GLsizei stride, const void* pointer) {
  if (vgpu::GLApi* gl = device()) gl->LegacyArrayPointer(GL_FOG_COORD_ARRAY, 1, type, stride, pointer);
}
VGPU_GL_IMPL void vgpu_glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  if (vgpu::GLApi* gl = device()) gl->LegacyArrayPointer(GL_TEXTURE_COORD_ARRAY, size, type, stride, pointer);
}
VGPU_GL_IMPL void vgpu_glEnableClientState(GLenum array) {
  if (vgpu::GLApi* gl = device()) gl->EnableClientState(array);
}
VGPU_GL_IMPL void vgpu_glDisableClientState(GLenum array) {
  if (vgpu::GLApi* gl = device()) gl->DisableClientState(array);
}
VGPU_GL_IMPL void vgpu_glClientActiveTexture(GLenum texture) {
  if (vgpu::GLApi* gl = device()) gl->ClientActiveTexture(texture);
}

VGPU_GL_IMPL void vgpu_glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  if (vgpu::GLApi* gl = device()) gl->DrawArrays(mode, first, count);
}
VGPU_GL_IMPL void vgpu_glDrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
  if (vgpu::GLApi* gl = device()) gl->DrawElements(mode, count, type, indices);
}
VGPU_GL_IMPL void vgpu_glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                           const void* indices) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->DrawRangeElements(mode, start, end, count, type, indices);
}
VGPU_GL_IMPL void vgpu_glMultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count, GLsizei drawcount) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->MultiDrawArrays(mode, first, count, drawcount);
}
VGPU_GL_IMPL void vgpu_glMultiDrawElements(GLenum mode, const GLsizei* count, GLenum type,
                                           const void* const* indices, GLsizei drawcount) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->MultiDrawElements(mode, count, type, indices, drawcount);
}
