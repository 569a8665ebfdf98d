// Texture objects, units and images.
#include "../context.h"

using vgpu::gl::device;
using vgpu::gl::recordError;

VGPU_GL_IMPL void vgpu_glGenTextures(GLsizei n, GLuint* textures) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (n < 0 || (n && !textures)) return recordError(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i) textures[i] = gl->GenTexture();
}
VGPU_GL_IMPL void vgpu_glDeleteTextures(GLsizei n, const GLuint* textures) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (n < 0 || (n && !textures)) return recordError(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i) gl->DeleteTexture(textures[i]);
}
VGPU_GL_IMPL void vgpu_glBindTexture(GLenum target, GLuint texture) {
  if (vgpu::GLApi* gl = device()) gl->BindTexture(target, texture);
}
VGPU_GL_IMPL void vgpu_glActiveTexture(GLenum texture) {
  if (vgpu::GLApi* gl = device()) gl->ActiveTexture(texture);
}
VGPU_GL_IMPL void vgpu_glTexImage1D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLint border,
                                    GLenum format, GLenum type, const void* pixels) {
  if (vgpu::GLApi* gl = device())
    gl->TexImage(target, level, internalformat, width, 1, 1, border, format, type, pixels);
}
VGPU_GL_IMPL void vgpu_glTexImage2D(GLenum target, GLint level, GLint internalformat, GLsizei width,
                                    GLsizei height, GLint border, GLenum format, GLenum type, const void* pixels) {
  if (vgpu::GLApi* gl = device())
    gl->TexImage(target, level, internalformat, width, height, 1, border, format, type, pixels);
}
VGPU_GL_IMPL void vgpu_glTexImage3D(GLenum target, GLint level, GLint internalformat, GLsizei width,
                                    GLsizei height, GLsizei depth, GLint border, GLenum format, GLenum type,
                                    const void* pixels) {
  if (vgpu::GLApi* gl = device())
    gl->TexImage(target, level, internalformat, width, height, depth, border, format, type, pixels);
}
VGPU_GL_IMPL void vgpu_glTexParameteri(GLenum target, GLenum pname, GLint param) {
  if (vgpu::GLApi* gl = device()) gl->TexParameteri(target, pname, param);
}
VGPU_GL_IMPL void vgpu_glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  if (vgpu::GLApi* gl = device()) gl->TexParameterfv(target, pname, &param);
}
VGPU_GL_IMPL void vgpu_glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  gl->TexParameterfv(target, pname, params);
}
VGPU_GL_IMPL void vgpu_glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  if (pname == GL_TEXTURE_BORDER_COLOR) {
    // Integer colours map the integer range onto [-1, 1].
    GLfloat c[4];
    for (int i = 0; i < 4; ++i) c[i] = GLfloat((2.0 * params[i] + 1.0) / 4294967295.0);
    return gl->TexParameterfv(target, pname, c);
  }
  gl->TexParameteri(target, pname, params[0]);
}
VGPU_GL_IMPL void vgpu_glGenerateMipmap(GLenum target) {
  if (vgpu::GLApi* gl = device()) gl->GenerateMipmap(target);
}
