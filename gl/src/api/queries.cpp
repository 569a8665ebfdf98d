// Occlusion queries (GL 1.5, GL_ARB_occlusion_query): vgpu's Context keeps the query objects and
// counts the samples; the ARB names are the same functions. A null result pointer is
// GL_INVALID_VALUE, as for the other getters of the library.
#include "../context.h"
#include "context/context.h"

using vgpu::gl::recordError;
using vgpu::gl::vgpuContext;

VGPU_GL_IMPL void vgpu_glGenQueries(GLsizei n, GLuint* ids) {
  vgpu::ctx::Context* c = vgpuContext();
  if (!c) return;
  if (n > 0 && !ids) return recordError(GL_INVALID_VALUE);
  c->GenQueries(n, ids);
}
VGPU_GL_IMPL void vgpu_glDeleteQueries(GLsizei n, const GLuint* ids) {
  vgpu::ctx::Context* c = vgpuContext();
  if (!c) return;
  if (n > 0 && !ids) return recordError(GL_INVALID_VALUE);
  c->DeleteQueries(n, ids);
}
VGPU_GL_IMPL GLboolean vgpu_glIsQuery(GLuint id) {
  vgpu::ctx::Context* c = vgpuContext();
  return c ? c->IsQuery(id) : GLboolean(GL_FALSE);
}
VGPU_GL_IMPL void vgpu_glBeginQuery(GLenum target, GLuint id) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->BeginQuery(target, id);
}
VGPU_GL_IMPL void vgpu_glEndQuery(GLenum target) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->EndQuery(target);
}
VGPU_GL_IMPL void vgpu_glGetQueryiv(GLenum target, GLenum pname, GLint* params) {
  vgpu::ctx::Context* c = vgpuContext();
  if (!c) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  c->GetQueryiv(target, pname, params);
}
VGPU_GL_IMPL void vgpu_glGetQueryObjectiv(GLuint id, GLenum pname, GLint* params) {
  vgpu::ctx::Context* c = vgpuContext();
  if (!c) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  c->GetQueryObjectiv(id, pname, params);
}
VGPU_GL_IMPL void vgpu_glGetQueryObjectuiv(GLuint id, GLenum pname, GLuint* params) {
  vgpu::ctx::Context* c = vgpuContext();
  if (!c) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  c->GetQueryObjectuiv(id, pname, params);
}
