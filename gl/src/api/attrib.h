// What the generated attribute variants (attribute_variants.cpp) call: one function per
// current attribute, taking floats, and the conversions of GL 2.1 table 2.9.
#pragma once

#include "../context.h"

namespace vgpu::gl::attrib {

// Normalized: unsigned integers map [0, max] onto [0, 1], signed ones map [min, max] onto
// [-1, 1] as (2c + 1) / (2^b - 1); floating-point values are themselves.
inline GLfloat unit(GLubyte c) { return GLfloat(c) / 255.0f; }
inline GLfloat unit(GLbyte c) { return (2.0f * GLfloat(c) + 1.0f) / 255.0f; }
inline GLfloat unit(GLushort c) { return GLfloat(c) / 65535.0f; }
inline GLfloat unit(GLshort c) { return (2.0f * GLfloat(c) + 1.0f) / 65535.0f; }
inline GLfloat unit(GLuint c) { return GLfloat(double(c) / 4294967295.0); }
inline GLfloat unit(GLint c) { return GLfloat((2.0 * double(c) + 1.0) / 4294967295.0); }
inline GLfloat unit(GLfloat c) { return c; }
inline GLfloat unit(GLdouble c) { return GLfloat(c); }
// Not normalized: the value as a float.
template <class T>
GLfloat plain(T c) {
  return GLfloat(c);
}

void vertex(GLfloat x, GLfloat y, GLfloat z, GLfloat w);
void texCoord0(GLfloat s, GLfloat t, GLfloat r, GLfloat q);
void texCoord(GLenum unit, GLfloat s, GLfloat t, GLfloat r, GLfloat q);
void color(GLfloat r, GLfloat g, GLfloat b, GLfloat a);
void secondaryColor(GLfloat r, GLfloat g, GLfloat b);
void normal(GLfloat x, GLfloat y, GLfloat z);
void rasterPos(GLfloat x, GLfloat y, GLfloat z, GLfloat w);
void windowPos(GLfloat x, GLfloat y, GLfloat z);
void vertexAttrib(GLuint index, GLfloat x, GLfloat y, GLfloat z, GLfloat w);
void fogCoord(GLfloat f);
// A vector form given a null pointer: GL_INVALID_VALUE (GL itself leaves it undefined).
void nullPointer();

}  // namespace vgpu::gl::attrib
