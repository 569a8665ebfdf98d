// Texture objects, units and images.
#include "../context.h"
#include "context/context.h"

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

// --- sub-images, copies from the framebuffer, and the image back -------------------------

VGPU_GL_IMPL void vgpu_glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format,
                                       GLenum type, const void* pixels) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->TexSubImage(target, level, xoffset, 0, 0, width, 1, 1, format, type, pixels);
}
VGPU_GL_IMPL void vgpu_glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                                       GLsizei height, GLenum format, GLenum type, const void* pixels) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->TexSubImage(target, level, xoffset, yoffset, 0, width, height, 1, format, type, pixels);
}
VGPU_GL_IMPL void vgpu_glTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset,
                                       GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type,
                                       const void* pixels) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->TexSubImage(target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels);
}
VGPU_GL_IMPL void vgpu_glCopyTexImage1D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                                        GLsizei width, GLint border) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->CopyTexImage(target, level, internalformat, x, y, width, 1, border);
}
VGPU_GL_IMPL void vgpu_glCopyTexImage2D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                                        GLsizei width, GLsizei height, GLint border) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->CopyTexImage(target, level, internalformat, x, y, width, height, border);
}
VGPU_GL_IMPL void vgpu_glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y,
                                           GLsizei width) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->CopyTexSubImage(target, level, xoffset, 0, 0, x, y, width, 1);
}
VGPU_GL_IMPL void vgpu_glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x,
                                           GLint y, GLsizei width, GLsizei height) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->CopyTexSubImage(target, level, xoffset, yoffset, 0, x, y, width, height);
}
VGPU_GL_IMPL void vgpu_glCopyTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset,
                                           GLint x, GLint y, GLsizei width, GLsizei height) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->CopyTexSubImage(target, level, xoffset, yoffset, zoffset, x, y, width, height);
}
VGPU_GL_IMPL void vgpu_glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, void* pixels) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->GetTexImage(target, level, format, type, pixels);
}
VGPU_GL_IMPL GLboolean vgpu_glIsTexture(GLuint texture) {
  vgpu::ctx::Context* c = vgpu::gl::vgpuContext();
  return c ? c->IsTexture(texture) : GL_FALSE;
}
// Every texture is resident (vgpu has one kind of memory); priorities change nothing.
VGPU_GL_IMPL GLboolean vgpu_glAreTexturesResident(GLsizei n, const GLuint* textures, GLboolean* residences) {
  vgpu::ctx::Context* c = vgpu::gl::vgpuContext();
  if (!c) return GL_FALSE;
  if (n < 0) {
    recordError(GL_INVALID_VALUE);
    return GL_FALSE;
  }
  if (n > 0 && !textures) {
    recordError(GL_INVALID_VALUE);
    return GL_FALSE;
  }
  for (GLsizei i = 0; i < n; ++i)
    if (!c->IsTexture(textures[i])) {
      recordError(GL_INVALID_VALUE);
      return GL_FALSE;
    }
  (void)residences;  // all resident: GL leaves the array unchanged
  return GL_TRUE;
}
VGPU_GL_IMPL void vgpu_glPrioritizeTextures(GLsizei n, const GLuint* textures, const GLfloat* priorities) {
  if (!vgpu::gl::vgpuContext()) return;
  if (n < 0 || (n > 0 && (!textures || !priorities))) return recordError(GL_INVALID_VALUE);
}

// --- compressed images (GL 2.1 section 3.8.3): vgpu offers no compressed format ------------

VGPU_GL_IMPL void vgpu_glCompressedTexImage1D(GLenum, GLint, GLenum, GLsizei, GLint, GLsizei, const void*) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->CompressedTexImage();
}
VGPU_GL_IMPL void vgpu_glCompressedTexImage2D(GLenum, GLint, GLenum, GLsizei, GLsizei, GLint, GLsizei,
                                              const void*) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->CompressedTexImage();
}
VGPU_GL_IMPL void vgpu_glCompressedTexImage3D(GLenum, GLint, GLenum, GLsizei, GLsizei, GLsizei, GLint, GLsizei,
                                              const void*) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->CompressedTexImage();
}
VGPU_GL_IMPL void vgpu_glCompressedTexSubImage1D(GLenum, GLint, GLint, GLsizei, GLenum, GLsizei, const void*) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->CompressedTexSubImage();
}
VGPU_GL_IMPL void vgpu_glCompressedTexSubImage2D(GLenum, GLint, GLint, GLint, GLsizei, GLsizei, GLenum, GLsizei,
                                                 const void*) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->CompressedTexSubImage();
}
VGPU_GL_IMPL void vgpu_glCompressedTexSubImage3D(GLenum, GLint, GLint, GLint, GLint, GLsizei, GLsizei, GLsizei,
                                                 GLenum, GLsizei, const void*) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->CompressedTexSubImage();
}
VGPU_GL_IMPL void vgpu_glGetCompressedTexImage(GLenum target, GLint level, void* img) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->GetCompressedTexImage(target, level, img);
}
