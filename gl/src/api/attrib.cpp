// The current attributes and raster position, as the attribute variants set them. Between
// glBegin and glEnd (and while a display list is compiled) vgpu's Context takes care of what
// GL does with each: a vertex, a recorded command, or the new current value.
#include "attrib.h"

#include "context/context.h"

namespace vgpu::gl::attrib {

void vertex(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  if (ctx::Context* c = vgpuContext()) c->Vertex4f(x, y, z, w);
}
void texCoord0(GLfloat s, GLfloat t, GLfloat r, GLfloat q) { texCoord(GL_TEXTURE0, s, t, r, q); }
void texCoord(GLenum unit, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  if (GLApi* gl = device()) gl->MultiTexCoord4f(unit, s, t, r, q);
}
void color(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  if (GLApi* gl = device()) gl->Color4f(r, g, b, a);
}
void secondaryColor(GLfloat r, GLfloat g, GLfloat b) {
  if (GLApi* gl = device()) gl->SecondaryColor3f(r, g, b);
}
void normal(GLfloat x, GLfloat y, GLfloat z) {
  if (GLApi* gl = device()) gl->Normal3f(x, y, z);
}
void rasterPos(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  if (ctx::Context* c = vgpuContext()) c->RasterPos4f(x, y, z, w);
}
void windowPos(GLfloat x, GLfloat y, GLfloat z) {
  if (ctx::Context* c = vgpuContext()) c->WindowPos3f(x, y, z);
}
void vertexAttrib(GLuint index, GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  const GLfloat v[4] = {x, y, z, w};
  if (GLApi* gl = device()) gl->VertexAttrib4fv(index, v);
}
void fogCoord(GLfloat f) {
  if (GLApi* gl = device()) gl->FogCoordf(f);
}
void nullPointer() {
  if (device()) recordError(GL_INVALID_VALUE);
}

}  // namespace vgpu::gl::attrib
