// The few types every layer speaks: the shader stage, and GL's scalar types as <GL/gl.h>
// defines them (so a device forwards GL calls without conversions).
#pragma once

#include <cmath>
#include <cstdint>

namespace vgpu {

enum class Stage { Vertex, Fragment };

using GLenum = uint32_t;
using GLuint = uint32_t;
using GLint = int32_t;
using GLsizei = int32_t;
using GLfloat = float;
using GLdouble = double;
using GLboolean = uint8_t;
using GLbitfield = uint32_t;
using GLsizeiptr = intptr_t;
using GLintptr = intptr_t;

// An enum given as a float (glTexParameterf, glFogf, glLightModelf, ...): the value itself when
// it is a whole number an enum can be, else 0, which names no enum (GL_INVALID_ENUM follows).
inline GLenum enumFromFloat(double v) {
  return std::isfinite(v) && v >= 0 && v <= 4294967295.0 && v == std::floor(v) ? GLenum(v) : 0;
}
// An integer parameter given as a float: the nearest integer, saturated to GLint's range (NaN
// gives 0), as GL converts floating-point values to integer state (GL 2.1 section 2.3).
inline GLint intFromFloat(double v) {
  if (std::isnan(v)) return 0;
  if (v >= 2147483647.0) return 2147483647;
  if (v <= -2147483648.0) return -2147483647 - 1;
  return GLint(std::lround(v));
}

}  // namespace vgpu
