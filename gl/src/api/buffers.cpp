// Buffer objects (GL 1.5, ARB_vertex_buffer_object).
#include "../context.h"
#include "context/context.h"

using vgpu::gl::device;
using vgpu::gl::recordError;

VGPU_GL_IMPL void vgpu_glGenBuffers(GLsizei n, GLuint* buffers) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (n < 0) return recordError(GL_INVALID_VALUE);
  if (n && !buffers) return recordError(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i) buffers[i] = gl->GenBuffer();
}

VGPU_GL_IMPL void vgpu_glDeleteBuffers(GLsizei n, const GLuint* buffers) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (n < 0) return recordError(GL_INVALID_VALUE);
  if (n && !buffers) return recordError(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i)
    if (buffers[i]) gl->DeleteBuffer(buffers[i]);
}

VGPU_GL_IMPL void vgpu_glBindBuffer(GLenum target, GLuint buffer) {
  if (vgpu::GLApi* gl = device()) gl->BindBuffer(target, buffer);
}

VGPU_GL_IMPL void vgpu_glBufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  switch (usage) {
    case GL_STREAM_DRAW: case GL_STREAM_READ: case GL_STREAM_COPY: case GL_STATIC_DRAW: case GL_STATIC_READ:
    case GL_STATIC_COPY: case GL_DYNAMIC_DRAW: case GL_DYNAMIC_READ: case GL_DYNAMIC_COPY: break;
    default: return recordError(GL_INVALID_ENUM);
  }
  gl->BufferData(target, size, data, usage);
}

VGPU_GL_IMPL void vgpu_glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (size > 0 && !data) return recordError(GL_INVALID_VALUE);
  gl->BufferSubData(target, offset, size, data);
}

VGPU_GL_IMPL GLboolean vgpu_glIsBuffer(GLuint buffer) {
  vgpu::ctx::Context* c = vgpu::gl::vgpuContext();
  return c ? c->IsBuffer(buffer) : GL_FALSE;
}
VGPU_GL_IMPL void vgpu_glGetBufferParameteriv(GLenum target, GLenum pname, GLint* params) {
  vgpu::ctx::Context* c = vgpu::gl::vgpuContext();
  if (!c) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  c->GetBufferParameteriv(target, pname, params);
}
VGPU_GL_IMPL void vgpu_glGetBufferPointerv(GLenum target, GLenum pname, void** params) {
  vgpu::ctx::Context* c = vgpu::gl::vgpuContext();
  if (!c) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  c->GetBufferPointerv(target, pname, params);
}
VGPU_GL_IMPL void vgpu_glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void* data) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->GetBufferSubData(target, offset, size, data);
}
VGPU_GL_IMPL void* vgpu_glMapBuffer(GLenum target, GLenum access) {
  vgpu::ctx::Context* c = vgpu::gl::vgpuContext();
  return c ? c->MapBuffer(target, access) : nullptr;
}
VGPU_GL_IMPL GLboolean vgpu_glUnmapBuffer(GLenum target) {
  vgpu::ctx::Context* c = vgpu::gl::vgpuContext();
  return c ? c->UnmapBuffer(target) : GL_FALSE;
}
