// Pixel store and transfer state and the pixel rectangles: glReadPixels, glDrawPixels,
// glCopyPixels, glBitmap (at the raster position of glRasterPos*/glWindowPos*, in
// attribute_variants.cpp), glPixelZoom, and the accumulation buffer. vgpu's Context checks the
// arguments and applies the pack and unpack state.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "../context.h"
#include "context/context.h"

using vgpu::gl::device;
using vgpu::gl::recordError;
using vgpu::gl::vgpuContext;

VGPU_GL_IMPL void vgpu_glPixelStorei(GLenum pname, GLint param) {
  if (vgpu::GLApi* gl = device()) gl->PixelStorei(pname, param);
}
VGPU_GL_IMPL void vgpu_glPixelStoref(GLenum pname, GLfloat param) {
  // A boolean parameter is true for any value but 0; an integer one takes the nearest integer.
  const bool boolean = pname == GL_PACK_SWAP_BYTES || pname == GL_PACK_LSB_FIRST || pname == GL_UNPACK_SWAP_BYTES ||
                       pname == GL_UNPACK_LSB_FIRST;
  vgpu_glPixelStorei(pname, boolean ? GLint(param != 0.0f) : vgpu::intFromFloat(param));
}
VGPU_GL_IMPL void vgpu_glPixelTransferf(GLenum pname, GLfloat param) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->PixelTransferf(pname, param);
}
VGPU_GL_IMPL void vgpu_glPixelTransferi(GLenum pname, GLint param) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->PixelTransferf(pname, GLfloat(param));
}
VGPU_GL_IMPL void vgpu_glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->PixelZoom(xfactor, yfactor);
}

VGPU_GL_IMPL void vgpu_glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                                    void* pixels) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  gl->ReadPixels(x, y, width, height, format, type, pixels);
  // Nowhere to write (a null pointer with no pixel pack buffer bound, where it is offset 0):
  // GL_INVALID_VALUE, after the device's own checks of the arguments.
  vgpu::ctx::Context* c = vgpuContext();
  if (!pixels && width > 0 && height > 0 && !(c && c->pixelBufferBound(GL_PIXEL_PACK_BUFFER))) {
    const GLenum e = gl->GetError();
    vgpu::gl::recordError(e ? e : GL_INVALID_VALUE);
  }
}
VGPU_GL_IMPL void vgpu_glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const void* pixels) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->DrawPixels(width, height, format, type, pixels);
}
VGPU_GL_IMPL void vgpu_glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->CopyPixels(x, y, width, height, type);
}
VGPU_GL_IMPL void vgpu_glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove,
                                GLfloat ymove, const GLubyte* bitmap) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->Bitmap(width, height, xorig, yorig, xmove, ymove, bitmap);
}

VGPU_GL_IMPL void vgpu_glAccum(GLenum op, GLfloat value) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->Accum(op, value);
}
VGPU_GL_IMPL void vgpu_glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->ClearAccum(red, green, blue, alpha);
}

// --- pixel maps (GL 2.1 section 3.6.3) --------------------------------------------------

namespace {

bool isColorMap(GLenum map) { return map >= GL_PIXEL_MAP_I_TO_R && map <= GL_PIXEL_MAP_A_TO_A; }

// glPixelMapuiv / usv: colour map entries are unsigned normalized values (table 2.9), index map
// entries integers.
template <class T>
void pixelMapFrom(GLenum map, GLsizei size, const T* values) {
  vgpu::ctx::Context* c = vgpuContext();
  if (!c) return;
  std::vector<GLfloat> v;
  if (size > 0 && size <= vgpu::ctx::PixelMaps::kMaxSize) {
    // From the unpack buffer when one is bound.
    bool failed = false;
    values = reinterpret_cast<const T*>(
        c->pixelBufferRange(GL_PIXEL_UNPACK_BUFFER, values, size_t(size) * sizeof(T), &failed));
    if (failed) return;
  }
  if (values && size > 0 && size <= vgpu::ctx::PixelMaps::kMaxSize) {
    const double scale = isColorMap(map) ? 1.0 / double(std::numeric_limits<T>::max()) : 1.0;
    for (GLsizei i = 0; i < size; ++i) v.push_back(GLfloat(double(values[i]) * scale));
  }
  // (An out-of-range size converts nothing: the device records GL_INVALID_VALUE for it first.)
  c->PixelMapValues(map, size, values ? v.data() : nullptr);
}

// glGetPixelMap*: colour entries converted to the integer range (rounded), index entries as
// integers (GL 2.1 section 6.1.2).
template <class T>
void getPixelMap(GLenum map, T* values) {
  vgpu::ctx::Context* c = vgpuContext();
  if (!c) return;
  const std::vector<float>* m = c->pixelMap(map);
  if (!m) return;
  // Into the pack buffer when one is bound.
  const bool buffer = c->pixelBufferBound(GL_PIXEL_PACK_BUFFER);
  bool failed = false;
  values = reinterpret_cast<T*>(c->pixelBufferRange(GL_PIXEL_PACK_BUFFER, values, m->size() * sizeof(T), &failed));
  if (failed) return;
  if (!values && !buffer) return recordError(GL_INVALID_VALUE);
  for (size_t i = 0; i < m->size(); ++i) {
    const double v = double((*m)[i]);
    if constexpr (std::is_same_v<T, GLfloat>) {
      values[i] = GLfloat(v);
    } else {
      const double max = double(std::numeric_limits<T>::max());
      const double x = isColorMap(map) ? v * max : v;
      values[i] = T(std::clamp(std::nearbyint(x), 0.0, max));
    }
  }
}

}  // namespace

VGPU_GL_IMPL void vgpu_glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat* values) {
  if (vgpu::ctx::Context* c = vgpuContext()) c->PixelMapfv(map, mapsize, values);
}
VGPU_GL_IMPL void vgpu_glPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint* values) {
  pixelMapFrom(map, mapsize, values);
}
VGPU_GL_IMPL void vgpu_glPixelMapusv(GLenum map, GLsizei mapsize, const GLushort* values) {
  pixelMapFrom(map, mapsize, values);
}
VGPU_GL_IMPL void vgpu_glGetPixelMapfv(GLenum map, GLfloat* values) { getPixelMap(map, values); }
VGPU_GL_IMPL void vgpu_glGetPixelMapuiv(GLenum map, GLuint* values) { getPixelMap(map, values); }
VGPU_GL_IMPL void vgpu_glGetPixelMapusv(GLenum map, GLushort* values) { getPixelMap(map, values); }
