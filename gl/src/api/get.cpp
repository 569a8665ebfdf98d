// glGetError, glGetString and the glGet{Boolean,Integer,Float,Double}v family over the device's
// integer and float queries.
#include <cmath>
#include <cstring>

#include "../context.h"

using vgpu::gl::device;

namespace {

// How many values glGet* writes for `pname` (the GL 2.1 state tables); 1 for the rest.
int valueCount(GLenum pname) {
  switch (pname) {
    case GL_MODELVIEW_MATRIX: case GL_PROJECTION_MATRIX: case GL_TEXTURE_MATRIX: case GL_COLOR_MATRIX:
    case GL_TRANSPOSE_MODELVIEW_MATRIX: case GL_TRANSPOSE_PROJECTION_MATRIX: case GL_TRANSPOSE_TEXTURE_MATRIX:
    case GL_TRANSPOSE_COLOR_MATRIX:
      return 16;
    case GL_VIEWPORT: case GL_SCISSOR_BOX: case GL_COLOR_CLEAR_VALUE: case GL_COLOR_WRITEMASK:
    case GL_CURRENT_COLOR: case GL_CURRENT_SECONDARY_COLOR: case GL_CURRENT_TEXTURE_COORDS:
    case GL_CURRENT_RASTER_COLOR: case GL_CURRENT_RASTER_SECONDARY_COLOR: case GL_CURRENT_RASTER_POSITION:
    case GL_CURRENT_RASTER_TEXTURE_COORDS: case GL_FOG_COLOR: case GL_LIGHT_MODEL_AMBIENT: case GL_BLEND_COLOR:
    case GL_ACCUM_CLEAR_VALUE: case GL_MAP2_GRID_DOMAIN:
      return 4;
    case GL_CURRENT_NORMAL: case GL_POINT_DISTANCE_ATTENUATION:
      return 3;
    case GL_DEPTH_RANGE: case GL_MAX_VIEWPORT_DIMS: case GL_ALIASED_POINT_SIZE_RANGE:
    case GL_SMOOTH_POINT_SIZE_RANGE: case GL_ALIASED_LINE_WIDTH_RANGE: case GL_SMOOTH_LINE_WIDTH_RANGE:
    case GL_POLYGON_MODE: case GL_MAP1_GRID_DOMAIN: case GL_MAP2_GRID_SEGMENTS:
      return 2;
    default: return 1;
  }
}

// Colours and normals read as integers map [-1, 1] to the whole integer range (GL 2.1, 6.1.2).
bool isColorOrNormal(GLenum pname) {
  switch (pname) {
    case GL_COLOR_CLEAR_VALUE: case GL_CURRENT_COLOR: case GL_CURRENT_SECONDARY_COLOR: case GL_CURRENT_NORMAL:
    case GL_CURRENT_RASTER_COLOR: case GL_CURRENT_RASTER_SECONDARY_COLOR: case GL_FOG_COLOR:
    case GL_LIGHT_MODEL_AMBIENT: case GL_BLEND_COLOR: case GL_ACCUM_CLEAR_VALUE:
      return true;
    default: return false;
  }
}

// Runs a device query that may not know `pname`: true when it answered. An error the program
// has not read yet survives the probe.
template <class Query>
bool probe(vgpu::GLApi& gl, Query query) {
  const GLenum pending = gl.GetError();
  query();
  const GLenum e = gl.GetError();
  if (pending) vgpu::gl::recordError(pending);
  if (e && e != GL_INVALID_ENUM) vgpu::gl::recordError(e);
  return e == 0;
}

// The value of `pname` as floats (16 of room): the device's float query, or its integer one.
bool getAsFloats(vgpu::GLApi& gl, GLenum pname, GLfloat* out) {
  return probe(gl, [&] { gl.GetFloatv(pname, out); });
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
    vgpu::gl::recordError(GL_INVALID_ENUM);
    return nullptr;
  }
  std::string& s = c->strings[name];
  if (s.empty()) s = c->device->GetString(name);
  return reinterpret_cast<const GLubyte*>(s.c_str());
}

VGPU_GL_IMPL void vgpu_glGetIntegerv(GLenum pname, GLint* data) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!data) return vgpu::gl::recordError(GL_INVALID_VALUE);
  GLint ints[16] = {};
  if (probe(*gl, [&] { gl->GetIntegerv(pname, ints); })) {
    std::memcpy(data, ints, sizeof(GLint) * size_t(valueCount(pname)));
    return;
  }
  GLfloat f[16] = {};
  if (!getAsFloats(*gl, pname, f)) return vgpu::gl::recordError(GL_INVALID_ENUM);
  for (int i = 0; i < valueCount(pname); ++i) {
    if (isColorOrNormal(pname)) {
      const double v = std::fmax(-1.0, std::fmin(1.0, double(f[i])));
      data[i] = GLint(std::lround(v * 2147483647.0));
    } else {
      data[i] = GLint(std::lround(f[i]));
    }
  }
}

VGPU_GL_IMPL void vgpu_glGetFloatv(GLenum pname, GLfloat* data) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!data) return vgpu::gl::recordError(GL_INVALID_VALUE);
  GLfloat f[16] = {};
  if (!getAsFloats(*gl, pname, f)) return vgpu::gl::recordError(GL_INVALID_ENUM);
  std::memcpy(data, f, sizeof(GLfloat) * size_t(valueCount(pname)));
}

VGPU_GL_IMPL void vgpu_glGetDoublev(GLenum pname, GLdouble* data) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!data) return vgpu::gl::recordError(GL_INVALID_VALUE);
  GLfloat f[16] = {};
  if (!getAsFloats(*gl, pname, f)) return vgpu::gl::recordError(GL_INVALID_ENUM);
  for (int i = 0; i < valueCount(pname); ++i) data[i] = f[i];
}

VGPU_GL_IMPL void vgpu_glGetBooleanv(GLenum pname, GLboolean* data) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!data) return vgpu::gl::recordError(GL_INVALID_VALUE);
  GLfloat f[16] = {};
  if (!getAsFloats(*gl, pname, f)) {
    // A capability reads as its enable state.
    GLboolean on = GL_FALSE;
    if (!probe(*gl, [&] { on = gl->IsEnabled(pname); })) return vgpu::gl::recordError(GL_INVALID_ENUM);
    *data = on;
    return;
  }
  for (int i = 0; i < valueCount(pname); ++i) data[i] = f[i] != 0.0f ? GL_TRUE : GL_FALSE;
}
