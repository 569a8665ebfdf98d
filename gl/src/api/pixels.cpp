// Pixel store state and glReadPixels: the device reads tightly packed rows; the library lays
// them out in the program's memory as GL_PACK_ALIGNMENT, ROW_LENGTH, SKIP_ROWS and SKIP_PIXELS say.
#include <algorithm>
#include <cstring>
#include <vector>

#include "../context.h"

using vgpu::gl::device;
using vgpu::gl::recordError;

namespace {

int components(GLenum format) {
  switch (format) {
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: case GL_INTENSITY:
    case GL_DEPTH_COMPONENT: case GL_STENCIL_INDEX: case GL_COLOR_INDEX:
      return 1;
    case GL_LUMINANCE_ALPHA: case GL_RG: case GL_DEPTH_STENCIL: return 2;
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    default: return 0;
  }
}

// Bytes of one element of `type` (a packed type's element is the whole pixel); 0 if unknown.
size_t elementBytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_HALF_FLOAT: case GL_UNSIGNED_SHORT_5_6_5:
    case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV:
    case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV:
      return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV:
    case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV: case GL_UNSIGNED_INT_24_8:
      return 4;
    default: return 0;
  }
}

bool isPacked(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_HALF_FLOAT:
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT:
      return false;
    default: return true;
  }
}

// Bytes of one pixel of (format, type) in client memory; 0 for an unknown pair.
size_t pixelBytes(GLenum format, GLenum type) {
  const int n = components(format);
  const size_t e = elementBytes(type);
  if (!n || !e) return 0;
  return isPacked(type) ? e : e * size_t(n);
}


}  // namespace

VGPU_GL_IMPL void vgpu_glPixelStorei(GLenum pname, GLint param) {
  if (vgpu::GLApi* gl = device()) gl->PixelStorei(pname, param);
}

VGPU_GL_IMPL void vgpu_glPixelStoref(GLenum pname, GLfloat param) {
  vgpu_glPixelStorei(pname, GLint(param));
}

VGPU_GL_IMPL void vgpu_glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                                    void* pixels) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (width < 0 || height < 0) return recordError(GL_INVALID_VALUE);
  if (!pixelBytes(format, type)) return recordError(GL_INVALID_ENUM);
  if (width == 0 || height == 0) return;
  if (!pixels) return recordError(GL_INVALID_VALUE);
  gl->ReadPixels(x, y, width, height, format, type, pixels);  // the device applies the pack state
}
