// Evaluators (GL 2.1 section 5.1): glMap1/glMap2, glEvalCoord, glMapGrid, glEvalMesh,
// glEvalPoint and glGetMap. vgpu's Context (evaluators.cpp) checks, records and evaluates.
#include <cmath>
#include <vector>

#include "../context.h"
#include "context/context.h"

using vgpu::gl::recordError;
using vgpu::gl::vgpuContext;

VGPU_GL_IMPL void vgpu_glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* points) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->Map1(target, u1, u2, stride, order, points, nullptr);
}
VGPU_GL_IMPL void vgpu_glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order,
                               const GLdouble* points) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->Map1(target, u1, u2, stride, order, nullptr, points);
}
VGPU_GL_IMPL void vgpu_glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1,
                               GLfloat v2, GLint vstride, GLint vorder, const GLfloat* points) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->Map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points, nullptr);
}
VGPU_GL_IMPL void vgpu_glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1,
                               GLdouble v2, GLint vstride, GLint vorder, const GLdouble* points) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->Map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, nullptr, points);
}

VGPU_GL_IMPL void vgpu_glEvalCoord1f(GLfloat u) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->EvalCoord1f(u);
}
VGPU_GL_IMPL void vgpu_glEvalCoord1d(GLdouble u) { vgpu_glEvalCoord1f(GLfloat(u)); }
VGPU_GL_IMPL void vgpu_glEvalCoord2f(GLfloat u, GLfloat v) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->EvalCoord2f(u, v);
}
VGPU_GL_IMPL void vgpu_glEvalCoord2d(GLdouble u, GLdouble v) { vgpu_glEvalCoord2f(GLfloat(u), GLfloat(v)); }
// A null pointer is GL_INVALID_VALUE here (GL leaves it undefined).
template <class T>
static void evalCoordv(int dims, const T* u) {
  if (!vgpuContext()) return;
  if (!u) return recordError(GL_INVALID_VALUE);
  if (dims == 1) vgpu_glEvalCoord1f(GLfloat(u[0]));
  else vgpu_glEvalCoord2f(GLfloat(u[0]), GLfloat(u[1]));
}
VGPU_GL_IMPL void vgpu_glEvalCoord1fv(const GLfloat* u) { evalCoordv(1, u); }
VGPU_GL_IMPL void vgpu_glEvalCoord1dv(const GLdouble* u) { evalCoordv(1, u); }
VGPU_GL_IMPL void vgpu_glEvalCoord2fv(const GLfloat* u) { evalCoordv(2, u); }
VGPU_GL_IMPL void vgpu_glEvalCoord2dv(const GLdouble* u) { evalCoordv(2, u); }

VGPU_GL_IMPL void vgpu_glMapGrid1f(GLint un, GLfloat u1, GLfloat u2) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->MapGrid1f(un, u1, u2);
}
VGPU_GL_IMPL void vgpu_glMapGrid1d(GLint un, GLdouble u1, GLdouble u2) { vgpu_glMapGrid1f(un, GLfloat(u1), GLfloat(u2)); }
VGPU_GL_IMPL void vgpu_glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->MapGrid2f(un, u1, u2, vn, v1, v2);
}
VGPU_GL_IMPL void vgpu_glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2) {
  vgpu_glMapGrid2f(un, GLfloat(u1), GLfloat(u2), vn, GLfloat(v1), GLfloat(v2));
}
VGPU_GL_IMPL void vgpu_glEvalMesh1(GLenum mode, GLint i1, GLint i2) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->EvalMesh1(mode, i1, i2);
}
VGPU_GL_IMPL void vgpu_glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->EvalMesh2(mode, i1, i2, j1, j2);
}
VGPU_GL_IMPL void vgpu_glEvalPoint1(GLint i) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->EvalPoint1(i);
}
VGPU_GL_IMPL void vgpu_glEvalPoint2(GLint i, GLint j) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->EvalPoint2(i, j);
}

// glGetMap: the values as doubles, converted to the caller's type (integers rounded, as the
// glGet conversions of GL 2.1 section 6.1.2 do for floating-point state).
template <class T>
static void getMap(GLenum target, GLenum query, T* v) {
  vgpu::ctx::Context* c = vgpuContext();
  if (!c) return;
  std::vector<double> values;
  if (!c->getMap(target, query, &values)) return;
  if (!v) return recordError(GL_INVALID_VALUE);
  for (size_t i = 0; i < values.size(); ++i) {
    if constexpr (std::is_same_v<T, GLint>) v[i] = GLint(std::lround(values[i]));
    else v[i] = T(values[i]);
  }
}
VGPU_GL_IMPL void vgpu_glGetMapdv(GLenum target, GLenum query, GLdouble* v) { getMap(target, query, v); }
VGPU_GL_IMPL void vgpu_glGetMapfv(GLenum target, GLenum query, GLfloat* v) { getMap(target, query, v); }
VGPU_GL_IMPL void vgpu_glGetMapiv(GLenum target, GLenum query, GLint* v) { getMap(target, query, v); }
