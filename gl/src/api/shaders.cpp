// Shaders, programs and uniforms (GL 2.0), and the ARB_shader_objects calls that are not plain
// aliases of them (one handle space for shaders and programs, as in vgpu's device).
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "../context.h"
#include "context/context.h"

using vgpu::gl::device;
using vgpu::gl::recordError;

namespace {

// Copies `s` into a GL string out-parameter of `bufSize` bytes, always terminated.
void copyString(const std::string& s, GLsizei bufSize, GLsizei* length, GLchar* out) {
  if (bufSize < 0) return recordError(GL_INVALID_VALUE);
  GLsizei n = 0;
  if (out && bufSize > 0) {
    n = GLsizei(std::min<size_t>(s.size(), size_t(bufSize - 1)));
    std::memcpy(out, s.data(), size_t(n));
    out[n] = 0;
  }
  if (length) *length = n;
}

// Whether `object` names a shader (GetShaderiv answers) rather than a program.
bool isShaderObject(vgpu::GLApi& gl, GLuint object) {
  const GLenum pending = gl.GetError();
  GLint type = 0;
  gl.GetShaderiv(object, GL_SHADER_TYPE, &type);
  const bool shader = gl.GetError() == 0;
  if (pending) recordError(pending);
  return shader;
}

}  // namespace

VGPU_GL_IMPL GLuint vgpu_glCreateShader(GLenum type) {
  vgpu::GLApi* gl = device();
  return gl ? gl->CreateShader(type) : 0;
}

VGPU_GL_IMPL void vgpu_glShaderSource(GLuint shader, GLsizei count, const GLchar* const* string,
                                      const GLint* length) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (count < 0 || (count > 0 && !string)) return recordError(GL_INVALID_VALUE);
  std::vector<std::string> strings;
  for (GLsizei i = 0; i < count; ++i) {
    if (!string[i]) return recordError(GL_INVALID_VALUE);
    if (length && length[i] >= 0)
      strings.emplace_back(string[i], size_t(length[i]));
    else
      strings.emplace_back(string[i]);
  }
  gl->ShaderSource(shader, strings);
}

VGPU_GL_IMPL void vgpu_glCompileShader(GLuint shader) {
  if (vgpu::GLApi* gl = device()) gl->CompileShader(shader);
}

VGPU_GL_IMPL void vgpu_glGetShaderiv(GLuint shader, GLenum pname, GLint* params) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  gl->GetShaderiv(shader, pname, params);
}

VGPU_GL_IMPL void vgpu_glGetShaderInfoLog(GLuint shader, GLsizei bufSize, GLsizei* length, GLchar* infoLog) {
  if (vgpu::GLApi* gl = device()) copyString(gl->GetShaderInfoLog(shader), bufSize, length, infoLog);
}

VGPU_GL_IMPL void vgpu_glDeleteShader(GLuint shader) {
  if (vgpu::GLApi* gl = device()) gl->DeleteShader(shader);
}

VGPU_GL_IMPL GLuint vgpu_glCreateProgram(void) {
  vgpu::GLApi* gl = device();
  return gl ? gl->CreateProgram() : 0;
}

VGPU_GL_IMPL void vgpu_glAttachShader(GLuint program, GLuint shader) {
  if (vgpu::GLApi* gl = device()) gl->AttachShader(program, shader);
}

VGPU_GL_IMPL void vgpu_glDetachShader(GLuint program, GLuint shader) {
  if (vgpu::GLApi* gl = device()) gl->DetachShader(program, shader);
}

VGPU_GL_IMPL void vgpu_glBindAttribLocation(GLuint program, GLuint index, const GLchar* name) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!name) return recordError(GL_INVALID_VALUE);
  gl->BindAttribLocation(program, index, name);
}

VGPU_GL_IMPL void vgpu_glLinkProgram(GLuint program) {
  if (vgpu::GLApi* gl = device()) gl->LinkProgram(program);
}

VGPU_GL_IMPL void vgpu_glValidateProgram(GLuint program) {
  if (vgpu::GLApi* gl = device()) gl->ValidateProgram(program);
}

VGPU_GL_IMPL void vgpu_glGetProgramiv(GLuint program, GLenum pname, GLint* params) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  gl->GetProgramiv(program, pname, params);
}

VGPU_GL_IMPL void vgpu_glGetProgramInfoLog(GLuint program, GLsizei bufSize, GLsizei* length, GLchar* infoLog) {
  if (vgpu::GLApi* gl = device()) copyString(gl->GetProgramInfoLog(program), bufSize, length, infoLog);
}

VGPU_GL_IMPL void vgpu_glUseProgram(GLuint program) {
  if (vgpu::GLApi* gl = device()) gl->UseProgram(program);
}

VGPU_GL_IMPL void vgpu_glDeleteProgram(GLuint program) {
  if (vgpu::GLApi* gl = device()) gl->DeleteProgram(program);
}

VGPU_GL_IMPL GLint vgpu_glGetUniformLocation(GLuint program, const GLchar* name) {
  vgpu::GLApi* gl = device();
  if (!gl) return -1;
  if (!name) return recordError(GL_INVALID_VALUE), -1;
  return gl->GetUniformLocation(program, name);
}

VGPU_GL_IMPL GLint vgpu_glGetAttribLocation(GLuint program, const GLchar* name) {
  vgpu::GLApi* gl = device();
  if (!gl) return -1;
  if (!name) return recordError(GL_INVALID_VALUE), -1;
  return gl->GetAttribLocation(program, name);
}

namespace {

// glGetActiveUniform / glGetActiveAttrib through the device's query of that kind.
template <class Query>
void getActive(GLsizei bufSize, GLsizei* length, GLint* size, GLenum* type, GLchar* name, Query query) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  GLint s = 0;
  GLenum t = 0;
  std::string n;
  const GLenum pending = gl->GetError();
  query(*gl, &s, &t, &n);
  const GLenum e = gl->GetError();
  if (pending) recordError(pending);
  if (e) return recordError(e);
  if (size) *size = s;
  if (type) *type = t;
  copyString(n, bufSize, length, name);
}

}  // namespace

VGPU_GL_IMPL void vgpu_glGetActiveUniform(GLuint program, GLuint index, GLsizei bufSize, GLsizei* length,
                                          GLint* size, GLenum* type, GLchar* name) {
  getActive(bufSize, length, size, type, name, [&](vgpu::GLApi& gl, GLint* s, GLenum* t, std::string* n) {
    gl.GetActiveUniform(program, index, s, t, n);
  });
}

VGPU_GL_IMPL void vgpu_glGetActiveAttrib(GLuint program, GLuint index, GLsizei bufSize, GLsizei* length,
                                         GLint* size, GLenum* type, GLchar* name) {
  getActive(bufSize, length, size, type, name, [&](vgpu::GLApi& gl, GLint* s, GLenum* t, std::string* n) {
    gl.GetActiveAttrib(program, index, s, t, n);
  });
}

// --- uniforms ---------------------------------------------------------------------

#define VGPU_UNIFORM_V(suffix, components, T, method)                                       \
  VGPU_GL_IMPL void vgpu_glUniform##suffix(GLint location, GLsizei count, const T* value) { \
    vgpu::GLApi* gl = device();                                                             \
    if (!gl) return;                                                                        \
    if (count < 0) return recordError(GL_INVALID_VALUE);                                    \
    if (count && !value) return recordError(GL_INVALID_VALUE);                              \
    gl->method(location, components, count, value);                                         \
  }
VGPU_UNIFORM_V(1fv, 1, GLfloat, Uniformfv)
VGPU_UNIFORM_V(2fv, 2, GLfloat, Uniformfv)
VGPU_UNIFORM_V(3fv, 3, GLfloat, Uniformfv)
VGPU_UNIFORM_V(4fv, 4, GLfloat, Uniformfv)
VGPU_UNIFORM_V(1iv, 1, GLint, Uniformiv)
VGPU_UNIFORM_V(2iv, 2, GLint, Uniformiv)
VGPU_UNIFORM_V(3iv, 3, GLint, Uniformiv)
VGPU_UNIFORM_V(4iv, 4, GLint, Uniformiv)
#undef VGPU_UNIFORM_V

VGPU_GL_IMPL void vgpu_glUniform1f(GLint location, GLfloat v0) { vgpu_glUniform1fv(location, 1, &v0); }
VGPU_GL_IMPL void vgpu_glUniform2f(GLint location, GLfloat v0, GLfloat v1) {
  const GLfloat v[] = {v0, v1};
  vgpu_glUniform2fv(location, 1, v);
}
VGPU_GL_IMPL void vgpu_glUniform3f(GLint location, GLfloat v0, GLfloat v1, GLfloat v2) {
  const GLfloat v[] = {v0, v1, v2};
  vgpu_glUniform3fv(location, 1, v);
}
VGPU_GL_IMPL void vgpu_glUniform4f(GLint location, GLfloat v0, GLfloat v1, GLfloat v2, GLfloat v3) {
  const GLfloat v[] = {v0, v1, v2, v3};
  vgpu_glUniform4fv(location, 1, v);
}
VGPU_GL_IMPL void vgpu_glUniform1i(GLint location, GLint v0) { vgpu_glUniform1iv(location, 1, &v0); }
VGPU_GL_IMPL void vgpu_glUniform2i(GLint location, GLint v0, GLint v1) {
  const GLint v[] = {v0, v1};
  vgpu_glUniform2iv(location, 1, v);
}
VGPU_GL_IMPL void vgpu_glUniform3i(GLint location, GLint v0, GLint v1, GLint v2) {
  const GLint v[] = {v0, v1, v2};
  vgpu_glUniform3iv(location, 1, v);
}
VGPU_GL_IMPL void vgpu_glUniform4i(GLint location, GLint v0, GLint v1, GLint v2, GLint v3) {
  const GLint v[] = {v0, v1, v2, v3};
  vgpu_glUniform4iv(location, 1, v);
}

#define VGPU_UNIFORM_MATRIX(suffix, columns, rows)                                                        \
  VGPU_GL_IMPL void vgpu_glUniformMatrix##suffix(GLint location, GLsizei count, GLboolean transpose,     \
                                                  const GLfloat* value) {                                 \
    vgpu::GLApi* gl = device();                                                                           \
    if (!gl) return;                                                                                      \
    if (count < 0 || (count && !value)) return recordError(GL_INVALID_VALUE);                             \
    gl->UniformMatrixfv(location, columns, rows, count, transpose, value);                                \
  }
VGPU_UNIFORM_MATRIX(2fv, 2, 2)
VGPU_UNIFORM_MATRIX(3fv, 3, 3)
VGPU_UNIFORM_MATRIX(4fv, 4, 4)
VGPU_UNIFORM_MATRIX(2x3fv, 2, 3)
VGPU_UNIFORM_MATRIX(3x2fv, 3, 2)
VGPU_UNIFORM_MATRIX(2x4fv, 2, 4)
VGPU_UNIFORM_MATRIX(4x2fv, 4, 2)
VGPU_UNIFORM_MATRIX(3x4fv, 3, 4)
VGPU_UNIFORM_MATRIX(4x3fv, 4, 3)
#undef VGPU_UNIFORM_MATRIX

// --- ARB_shader_objects: calls that take either kind of object ----------------------

VGPU_GL_IMPL void vgpu_glGetObjectParameterivARB(GLhandleARB obj, GLenum pname, GLint* params) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  const bool shader = isShaderObject(*gl, obj);
  if (pname == GL_OBJECT_TYPE_ARB) {
    *params = shader ? GL_SHADER_OBJECT_ARB : GL_PROGRAM_OBJECT_ARB;
    return;
  }
  if (pname == GL_OBJECT_SUBTYPE_ARB) pname = GL_SHADER_TYPE;
  if (shader)
    gl->GetShaderiv(obj, pname, params);
  else
    gl->GetProgramiv(obj, pname, params);
}

VGPU_GL_IMPL void vgpu_glGetObjectParameterfvARB(GLhandleARB obj, GLenum pname, GLfloat* params) {
  if (!params) return recordError(GL_INVALID_VALUE);
  GLint v = 0;
  vgpu_glGetObjectParameterivARB(obj, pname, &v);
  *params = GLfloat(v);
}

VGPU_GL_IMPL void vgpu_glGetInfoLogARB(GLhandleARB obj, GLsizei maxLength, GLsizei* length, GLcharARB* infoLog) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  copyString(isShaderObject(*gl, obj) ? gl->GetShaderInfoLog(obj) : gl->GetProgramInfoLog(obj), maxLength, length,
             infoLog);
}

VGPU_GL_IMPL void vgpu_glDeleteObjectARB(GLhandleARB obj) {
  vgpu::GLApi* gl = device();
  if (!gl || !obj) return;
  if (isShaderObject(*gl, obj))
    gl->DeleteShader(obj);
  else
    gl->DeleteProgram(obj);
}

VGPU_GL_IMPL GLhandleARB vgpu_glGetHandleARB(GLenum pname) {
  vgpu::GLApi* gl = device();
  if (!gl) return 0;
  if (pname != GL_PROGRAM_OBJECT_ARB) return recordError(GL_INVALID_ENUM), 0;
  GLint program = 0;
  gl->GetIntegerv(GL_CURRENT_PROGRAM, &program);
  return GLhandleARB(program);
}

VGPU_GL_IMPL GLboolean vgpu_glIsProgram(GLuint program) {
  vgpu::ctx::Context* c = vgpu::gl::vgpuContext();
  return c ? c->IsProgram(program) : GL_FALSE;
}
VGPU_GL_IMPL GLboolean vgpu_glIsShader(GLuint shader) {
  vgpu::ctx::Context* c = vgpu::gl::vgpuContext();
  return c ? c->IsShader(shader) : GL_FALSE;
}
VGPU_GL_IMPL void vgpu_glGetShaderSource(GLuint shader, GLsizei bufSize, GLsizei* length, GLchar* source) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->GetShaderSource(shader, bufSize, length, source);
}
VGPU_GL_IMPL void vgpu_glGetAttachedShaders(GLuint program, GLsizei maxCount, GLsizei* count, GLuint* shaders) {
  if (vgpu::ctx::Context* c = vgpu::gl::vgpuContext()) c->GetAttachedShaders(program, maxCount, count, shaders);
}
VGPU_GL_IMPL void vgpu_glGetUniformfv(GLuint program, GLint location, GLfloat* params) {
  vgpu::ctx::Context* c = vgpu::gl::vgpuContext();
  if (!c) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  c->GetUniformfv(program, location, params);
}
VGPU_GL_IMPL void vgpu_glGetUniformiv(GLuint program, GLint location, GLint* params) {
  vgpu::ctx::Context* c = vgpu::gl::vgpuContext();
  if (!c) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  c->GetUniformiv(program, location, params);
}
