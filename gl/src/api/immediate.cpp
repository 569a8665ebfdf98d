// Immediate mode (glBegin/glEnd and the vertex of glVertex*, in attribute_variants.cpp), edge
// flags, glArrayElement, glRect and glInterleavedArrays: vgpu's Context does the work.
#include "../context.h"
#include "context/context.h"

using vgpu::gl::recordError;
using vgpu::gl::vgpuContext;

VGPU_GL_IMPL void vgpu_glBegin(GLenum mode) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->Begin(mode);
}
VGPU_GL_IMPL void vgpu_glEnd(void) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->End();
}
VGPU_GL_IMPL void vgpu_glEdgeFlag(GLboolean flag) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->EdgeFlag(flag);
}
VGPU_GL_IMPL void vgpu_glEdgeFlagv(const GLboolean* flag) {
  if (!vgpuContext()) return;
  if (!flag) return recordError(GL_INVALID_VALUE);
  vgpu_glEdgeFlag(*flag);
}
VGPU_GL_IMPL void vgpu_glArrayElement(GLint i) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->ArrayElement(i);
}
VGPU_GL_IMPL void vgpu_glInterleavedArrays(GLenum format, GLsizei stride, const void* pointer) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->InterleavedArrays(format, stride, pointer);
}

// --- glRect: a polygon of the two corners, in every type --------------------------------

namespace {

template <class T>
void rect(T x1, T y1, T x2, T y2) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->Rectf(GLfloat(x1), GLfloat(y1), GLfloat(x2), GLfloat(y2));
}
template <class T>
void rectv(const T* v1, const T* v2) {
  if (!vgpuContext()) return;
  if (!v1 || !v2) return recordError(GL_INVALID_VALUE);
  rect(v1[0], v1[1], v2[0], v2[1]);
}

}  // namespace

VGPU_GL_IMPL void vgpu_glRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2) { rect(x1, y1, x2, y2); }
VGPU_GL_IMPL void vgpu_glRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) { rect(x1, y1, x2, y2); }
VGPU_GL_IMPL void vgpu_glRecti(GLint x1, GLint y1, GLint x2, GLint y2) { rect(x1, y1, x2, y2); }
VGPU_GL_IMPL void vgpu_glRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2) { rect(x1, y1, x2, y2); }
VGPU_GL_IMPL void vgpu_glRectdv(const GLdouble* v1, const GLdouble* v2) { rectv(v1, v2); }
VGPU_GL_IMPL void vgpu_glRectfv(const GLfloat* v1, const GLfloat* v2) { rectv(v1, v2); }
VGPU_GL_IMPL void vgpu_glRectiv(const GLint* v1, const GLint* v2) { rectv(v1, v2); }
VGPU_GL_IMPL void vgpu_glRectsv(const GLshort* v1, const GLshort* v2) { rectv(v1, v2); }
