// The fixed-function state commands that take arrays: their values are copied when a display
// list records them (as many as the parameter name has), then forwarded to builtins' GLState.
#include <algorithm>
#include <array>

#include "context.h"

namespace vgpu::ctx {

namespace {

// Values a glLight/glMaterial/glLightModel/glFog/glTexEnv/glTexGen/glPointParameter/
// glTexParameter pname takes (GL 2.1 tables 2.10-2.12, 3.19, 3.21...); 1 for scalars.
int valueCount(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE: case GL_LIGHT_MODEL_AMBIENT: case GL_FOG_COLOR: case GL_TEXTURE_ENV_COLOR:
    case GL_OBJECT_PLANE: case GL_EYE_PLANE: case GL_TEXTURE_BORDER_COLOR:
      return 4;
    case GL_SPOT_DIRECTION: case GL_COLOR_INDEXES: case GL_POINT_DISTANCE_ATTENUATION: return 3;
    default: return 1;
  }
}

std::array<GLfloat, 4> copyValues(GLenum pname, const GLfloat* p) {
  std::array<GLfloat, 4> v{};
  if (p) std::copy(p, p + valueCount(pname), v.begin());
  return v;
}

}  // namespace

void Context::LoadMatrixf(const GLfloat* m) {
  if (!m) return record(GL_INVALID_VALUE);
  std::array<GLfloat, 16> v;
  std::copy(m, m + 16, v.begin());
  VGPU_COMPILED(LoadMatrixf(v.data()));
  record(ff_.LoadMatrixf(m));
}

void Context::MultMatrixf(const GLfloat* m) {
  if (!m) return record(GL_INVALID_VALUE);
  std::array<GLfloat, 16> v;
  std::copy(m, m + 16, v.begin());
  VGPU_COMPILED(MultMatrixf(v.data()));
  record(ff_.MultMatrixf(m));
}

void Context::ClipPlane(GLenum plane, const GLdouble* equation) {
  if (!equation) return record(GL_INVALID_VALUE);
  std::array<GLdouble, 4> e;
  std::copy(equation, equation + 4, e.begin());
  VGPU_COMPILED(ClipPlane(plane, e.data()));
  record(ff_.ClipPlane(plane, equation));
}

void Context::Lightfv(GLenum light, GLenum pname, const GLfloat* p) {
  if (!p) return record(GL_INVALID_VALUE);
  const auto v = copyValues(pname, p);
  VGPU_COMPILED(Lightfv(light, pname, v.data()));
  record(ff_.Lightfv(light, pname, v.data()));
}

void Context::LightModelfv(GLenum pname, const GLfloat* p) {
  if (!p) return record(GL_INVALID_VALUE);
  const auto v = copyValues(pname, p);
  VGPU_COMPILED(LightModelfv(pname, v.data()));
  record(ff_.LightModelfv(pname, v.data()));
}

void Context::Materialfv(GLenum face, GLenum pname, const GLfloat* p) {
  if (!p) return record(GL_INVALID_VALUE);
  const auto v = copyValues(pname, p);
  // Allowed between glBegin and glEnd; the new material applies to the whole batch.
  VGPU_COMPILED_IN_BEGIN(Materialfv(face, pname, v.data()));
  record(ff_.Materialfv(face, pname, v.data()));
}

void Context::Fogfv(GLenum pname, const GLfloat* p) {
  if (!p) return record(GL_INVALID_VALUE);
  const auto v = copyValues(pname, p);
  VGPU_COMPILED(Fogfv(pname, v.data()));
  record(ff_.Fogfv(pname, v.data()));
}

void Context::TexEnvfv(GLenum target, GLenum pname, const GLfloat* p) {
  if (!p) return record(GL_INVALID_VALUE);
  const auto v = copyValues(pname, p);
  VGPU_COMPILED(TexEnvfv(target, pname, v.data()));
  record(ff_.TexEnvfv(target, pname, v.data()));
}

void Context::TexGenfv(GLenum coord, GLenum pname, const GLfloat* p) {
  if (!p) return record(GL_INVALID_VALUE);
  const auto v = copyValues(pname, p);
  VGPU_COMPILED(TexGenfv(coord, pname, v.data()));
  record(ff_.TexGenfv(coord, pname, v.data()));
}

}  // namespace vgpu::ctx
