// The rest of GL 1.x a program may still call: the colour-index state of an RGBA context (kept
// and queried, no effect on rendering, as Mesa does), edge flag arrays, GL_EXT_polygon_offset,
// the GL_EXT_texture_object names and glGetAttachedObjectsARB.
#include "../context.h"
#include "context/context.h"

using vgpu::gl::recordError;
using vgpu::gl::vgpuContext;

VGPU_GL_IMPL void vgpu_glIndexf(GLfloat c) {
  if (vgpu::ctx::Context* ctx = vgpuContext()) ctx->Indexf(c);
}
VGPU_GL_IMPL void vgpu_glIndexd(GLdouble c) { vgpu_glIndexf(GLfloat(c)); }
VGPU_GL_IMPL void vgpu_glIndexi(GLint c) { vgpu_glIndexf(GLfloat(c)); }
VGPU_GL_IMPL void vgpu_glIndexs(GLshort c) { vgpu_glIndexf(GLfloat(c)); }
VGPU_GL_IMPL void vgpu_glIndexub(GLubyte c) { vgpu_glIndexf(GLfloat(c)); }
// A null pointer is GL_INVALID_VALUE here (GL leaves it undefined).
template <class T>
static void indexFrom(const T* c) {
  if (!vgpuContext()) return;
  if (!c) return recordError(GL_INVALID_VALUE);
  vgpu_glIndexf(GLfloat(*c));
}
VGPU_GL_IMPL void vgpu_glIndexdv(const GLdouble* c) { indexFrom(c); }
VGPU_GL_IMPL void vgpu_glIndexfv(const GLfloat* c) { indexFrom(c); }
VGPU_GL_IMPL void vgpu_glIndexiv(const GLint* c) { indexFrom(c); }
VGPU_GL_IMPL void vgpu_glIndexsv(const GLshort* c) { indexFrom(c); }
VGPU_GL_IMPL void vgpu_glIndexubv(const GLubyte* c) { indexFrom(c); }
VGPU_GL_IMPL void vgpu_glClearIndex(GLfloat c) {
  if (vgpu::ctx::Context* ctx = vgpuContext()) ctx->ClearIndex(c);
}
VGPU_GL_IMPL void vgpu_glIndexMask(GLuint mask) {
  if (vgpu::ctx::Context* ctx = vgpuContext()) ctx->IndexMask(mask);
}
VGPU_GL_IMPL void vgpu_glIndexPointer(GLenum type, GLsizei stride, const void* pointer) {
  vgpu::ctx::Context* c = vgpuContext();
  if (!c) return;
  // GL 2.1 table 2.4: the index array's types.
  if (type != GL_UNSIGNED_BYTE && type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE)
    return recordError(GL_INVALID_ENUM);
  c->LegacyArrayPointer(GL_INDEX_ARRAY, 1, type, stride, pointer);
}
VGPU_GL_IMPL void vgpu_glEdgeFlagPointer(GLsizei stride, const void* pointer) {
  // GLboolean values: one unsigned byte each.
  if (vgpu::ctx::Context* c = vgpuContext()) c->LegacyArrayPointer(GL_EDGE_FLAG_ARRAY, 1, GL_UNSIGNED_BYTE, stride, pointer);
}

// GL_EXT_polygon_offset: the bias is a window depth (offset = factor * m + bias), where GL 1.1's
// units count steps of the depth buffer's resolution (2^-23 here, as llvmpipe's).
VGPU_GL_IMPL void vgpu_glPolygonOffsetEXT(GLfloat factor, GLfloat bias) {
  vgpu_glPolygonOffset(factor, GLfloat(double(bias) * 8388608.0));
}

// GL_EXT_texture_object: the objects of GL 1.1 under their extension names.
VGPU_GL_IMPL void vgpu_glGenTexturesEXT(GLsizei n, GLuint* textures) { vgpu_glGenTextures(n, textures); }
VGPU_GL_IMPL void vgpu_glDeleteTexturesEXT(GLsizei n, const GLuint* textures) { vgpu_glDeleteTextures(n, textures); }
VGPU_GL_IMPL GLboolean vgpu_glIsTextureEXT(GLuint texture) { return vgpu_glIsTexture(texture); }
VGPU_GL_IMPL GLboolean vgpu_glAreTexturesResidentEXT(GLsizei n, const GLuint* textures, GLboolean* residences) {
  return vgpu_glAreTexturesResident(n, textures, residences);
}

// GL_ARB_shader_objects: handles are the program and shader names (GLhandleARB is an unsigned int).
VGPU_GL_IMPL void vgpu_glGetAttachedObjectsARB(GLhandleARB containerObj, GLsizei maxCount, GLsizei* count,
                                               GLhandleARB* obj) {
  static_assert(sizeof(GLhandleARB) == sizeof(GLuint), "GLhandleARB is a GL name");
  vgpu_glGetAttachedShaders(containerObj, maxCount, count, reinterpret_cast<GLuint*>(obj));
}
