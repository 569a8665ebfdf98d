// The few types every layer speaks: the shader stage, and GL's scalar types as <GL/gl.h>
// defines them (so a device forwards GL calls without conversions).
#pragma once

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

}  // namespace vgpu
