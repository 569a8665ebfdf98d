// glGetError, glGetString and the state queries: the glGet{Boolean,Integer,Float,Double}v family
// and the getters of lights, materials, texture environments and coordinate generation, texture
// parameters, clip planes and vertex attributes. vgpu's Context holds the state tables and the
// conversions of GL 2.1 section 6.1.2; a null result pointer is GL_INVALID_VALUE here.
#include "../context.h"
#include "context/context.h"

using vgpu::gl::recordError;
using vgpu::gl::vgpuContext;

namespace {

// Runs `query` on the current context when there is one and `data` is not null.
template <class T, class Query>
void get(T* data, Query query) {
  vgpu::ctx::Context* c = vgpuContext();
  if (!c) return;
  if (!data) return recordError(GL_INVALID_VALUE);
  query(*c);
}

}  // namespace

VGPU_GL_IMPL GLenum vgpu_glGetError(void) {
  vgpu::gl::Context* c = vgpu::gl::current();
  if (!c) return GL_NO_ERROR;
  if (GLenum e = c->error) {
    c->error = 0;
    return e;
  }
  return c->device->GetError();
}

VGPU_GL_IMPL const GLubyte* vgpu_glGetString(GLenum name) {
  vgpu::gl::Context* c = vgpu::gl::current();
  if (!c) return nullptr;
  if (name != GL_VENDOR && name != GL_RENDERER && name != GL_VERSION && name != GL_SHADING_LANGUAGE_VERSION &&
      name != GL_EXTENSIONS) {
    recordError(GL_INVALID_ENUM);
    return nullptr;
  }
  std::string& s = c->strings[name];
  if (s.empty()) s = c->device->GetString(name);
  return reinterpret_cast<const GLubyte*>(s.c_str());
}

VGPU_GL_IMPL void vgpu_glGetBooleanv(GLenum pname, GLboolean* data) {
  get(data, [&](vgpu::ctx::Context& c) { c.GetBooleanv(pname, data); });
}
VGPU_GL_IMPL void vgpu_glGetIntegerv(GLenum pname, GLint* data) {
  get(data, [&](vgpu::ctx::Context& c) { c.GetIntegerv(pname, data); });
}
VGPU_GL_IMPL void vgpu_glGetFloatv(GLenum pname, GLfloat* data) {
  get(data, [&](vgpu::ctx::Context& c) { c.GetFloatv(pname, data); });
}
VGPU_GL_IMPL void vgpu_glGetDoublev(GLenum pname, GLdouble* data) {
  get(data, [&](vgpu::ctx::Context& c) { c.GetDoublev(pname, data); });
}
VGPU_GL_IMPL void vgpu_glGetPointerv(GLenum pname, void** params) {
  get(params, [&](vgpu::ctx::Context& c) { c.GetPointerv(pname, params); });
}

VGPU_GL_IMPL void vgpu_glGetLightfv(GLenum light, GLenum pname, GLfloat* params) {
  get(params, [&](vgpu::ctx::Context& c) { c.GetLightfv(light, pname, params); });
}
VGPU_GL_IMPL void vgpu_glGetLightiv(GLenum light, GLenum pname, GLint* params) {
  get(params, [&](vgpu::ctx::Context& c) { c.GetLightiv(light, pname, params); });
}
VGPU_GL_IMPL void vgpu_glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
  get(params, [&](vgpu::ctx::Context& c) { c.GetMaterialfv(face, pname, params); });
}
VGPU_GL_IMPL void vgpu_glGetMaterialiv(GLenum face, GLenum pname, GLint* params) {
  get(params, [&](vgpu::ctx::Context& c) { c.GetMaterialiv(face, pname, params); });
}
VGPU_GL_IMPL void vgpu_glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
  get(params, [&](vgpu::ctx::Context& c) { c.GetTexEnvfv(target, pname, params); });
}
VGPU_GL_IMPL void vgpu_glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
  get(params, [&](vgpu::ctx::Context& c) { c.GetTexEnviv(target, pname, params); });
}
VGPU_GL_IMPL void vgpu_glGetTexGendv(GLenum coord, GLenum pname, GLdouble* params) {
  get(params, [&](vgpu::ctx::Context& c) { c.GetTexGendv(coord, pname, params); });
}
VGPU_GL_IMPL void vgpu_glGetTexGenfv(GLenum coord, GLenum pname, GLfloat* params) {
  get(params, [&](vgpu::ctx::Context& c) { c.GetTexGenfv(coord, pname, params); });
}
VGPU_GL_IMPL void vgpu_glGetTexGeniv(GLenum coord, GLenum pname, GLint* params) {
  get(params, [&](vgpu::ctx::Context& c) { c.GetTexGeniv(coord, pname, params); });
}
VGPU_GL_IMPL void vgpu_glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  get(params, [&](vgpu::ctx::Context& c) { c.GetTexParameterfv(target, pname, params); });
}
VGPU_GL_IMPL void vgpu_glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
  get(params, [&](vgpu::ctx::Context& c) { c.GetTexParameteriv(target, pname, params); });
}
VGPU_GL_IMPL void vgpu_glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat* params) {
  get(params, [&](vgpu::ctx::Context& c) { c.GetTexLevelParameterfv(target, level, pname, params); });
}
VGPU_GL_IMPL void vgpu_glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params) {
  get(params, [&](vgpu::ctx::Context& c) { c.GetTexLevelParameteriv(target, level, pname, params); });
}
VGPU_GL_IMPL void vgpu_glGetClipPlane(GLenum plane, GLdouble* equation) {
  get(equation, [&](vgpu::ctx::Context& c) { c.GetClipPlane(plane, equation); });
}
VGPU_GL_IMPL void vgpu_glGetVertexAttribdv(GLuint index, GLenum pname, GLdouble* params) {
  get(params, [&](vgpu::ctx::Context& c) { c.GetVertexAttribdv(index, pname, params); });
}
VGPU_GL_IMPL void vgpu_glGetVertexAttribfv(GLuint index, GLenum pname, GLfloat* params) {
  get(params, [&](vgpu::ctx::Context& c) { c.GetVertexAttribfv(index, pname, params); });
}
VGPU_GL_IMPL void vgpu_glGetVertexAttribiv(GLuint index, GLenum pname, GLint* params) {
  get(params, [&](vgpu::ctx::Context& c) { c.GetVertexAttribiv(index, pname, params); });
}
VGPU_GL_IMPL void vgpu_glGetVertexAttribPointerv(GLuint index, GLenum pname, void** pointer) {
  get(pointer, [&](vgpu::ctx::Context& c) { c.GetVertexAttribPointerv(index, pname, pointer); });
}
