// The fixed-function state of GL 2.1: matrices, lights and materials, fog, texture
// environments, texture coordinate generation, point parameters and current attributes.
#include <cmath>

#include "../context.h"

using vgpu::gl::device;
using vgpu::gl::recordError;

namespace {

void toFloat(const GLdouble* d, GLfloat* f, int n) {
  for (int i = 0; i < n; ++i) f[i] = GLfloat(d[i]);
}

void transpose(const GLfloat* m, GLfloat* t) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) t[c * 4 + r] = m[r * 4 + c];
}

// Integer colour components map the integer range onto [-1, 1] (GL 2.1, table 2.9).
GLfloat intColor(GLint v) { return GLfloat((2.0 * v + 1.0) / 4294967295.0); }

bool isColorParam(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_EMISSION: case GL_AMBIENT_AND_DIFFUSE:
    case GL_LIGHT_MODEL_AMBIENT: case GL_FOG_COLOR: case GL_TEXTURE_ENV_COLOR:
      return true;
    default: return false;
  }
}

// The four values an integer vector parameter stands for.
void intParams(GLenum pname, const GLint* p, GLfloat* out, int n) {
  for (int i = 0; i < n; ++i) out[i] = isColorParam(pname) ? intColor(p[i]) : GLfloat(p[i]);
}

}  // namespace

// --- matrices -----------------------------------------------------------------------

VGPU_GL_IMPL void vgpu_glMatrixMode(GLenum mode) {
  if (vgpu::GLApi* gl = device()) gl->MatrixMode(mode);
}
VGPU_GL_IMPL void vgpu_glLoadIdentity(void) {
  if (vgpu::GLApi* gl = device()) gl->LoadIdentity();
}
VGPU_GL_IMPL void vgpu_glLoadMatrixf(const GLfloat* m) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!m) return recordError(GL_INVALID_VALUE);
  gl->LoadMatrixf(m);
}
VGPU_GL_IMPL void vgpu_glLoadMatrixd(const GLdouble* m) {
  if (!m) return recordError(GL_INVALID_VALUE);
  GLfloat f[16];
  toFloat(m, f, 16);
  vgpu_glLoadMatrixf(f);
}
VGPU_GL_IMPL void vgpu_glMultMatrixf(const GLfloat* m) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!m) return recordError(GL_INVALID_VALUE);
  gl->MultMatrixf(m);
}
VGPU_GL_IMPL void vgpu_glMultMatrixd(const GLdouble* m) {
  if (!m) return recordError(GL_INVALID_VALUE);
  GLfloat f[16];
  toFloat(m, f, 16);
  vgpu_glMultMatrixf(f);
}
VGPU_GL_IMPL void vgpu_glLoadTransposeMatrixf(const GLfloat* m) {
  if (!m) return recordError(GL_INVALID_VALUE);
  GLfloat t[16];
  transpose(m, t);
  vgpu_glLoadMatrixf(t);
}
VGPU_GL_IMPL void vgpu_glLoadTransposeMatrixd(const GLdouble* m) {
  if (!m) return recordError(GL_INVALID_VALUE);
  GLfloat f[16];
  toFloat(m, f, 16);
  vgpu_glLoadTransposeMatrixf(f);
}
VGPU_GL_IMPL void vgpu_glMultTransposeMatrixf(const GLfloat* m) {
  if (!m) return recordError(GL_INVALID_VALUE);
  GLfloat t[16];
  transpose(m, t);
  vgpu_glMultMatrixf(t);
}
VGPU_GL_IMPL void vgpu_glMultTransposeMatrixd(const GLdouble* m) {
  if (!m) return recordError(GL_INVALID_VALUE);
  GLfloat f[16];
  toFloat(m, f, 16);
  vgpu_glMultTransposeMatrixf(f);
}
VGPU_GL_IMPL void vgpu_glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  if (vgpu::GLApi* gl = device()) gl->Translatef(x, y, z);
}
VGPU_GL_IMPL void vgpu_glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  vgpu_glTranslatef(GLfloat(x), GLfloat(y), GLfloat(z));
}
VGPU_GL_IMPL void vgpu_glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
  if (vgpu::GLApi* gl = device()) gl->Rotatef(angle, x, y, z);
}
VGPU_GL_IMPL void vgpu_glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) {
  vgpu_glRotatef(GLfloat(angle), GLfloat(x), GLfloat(y), GLfloat(z));
}
VGPU_GL_IMPL void vgpu_glScalef(GLfloat x, GLfloat y, GLfloat z) {
  if (vgpu::GLApi* gl = device()) gl->Scalef(x, y, z);
}
VGPU_GL_IMPL void vgpu_glScaled(GLdouble x, GLdouble y, GLdouble z) {
  vgpu_glScalef(GLfloat(x), GLfloat(y), GLfloat(z));
}
VGPU_GL_IMPL void vgpu_glOrtho(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble zNear,
                               GLdouble zFar) {
  if (vgpu::GLApi* gl = device()) gl->Ortho(left, right, bottom, top, zNear, zFar);
}
VGPU_GL_IMPL void vgpu_glFrustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble zNear,
                                 GLdouble zFar) {
  if (vgpu::GLApi* gl = device()) gl->Frustum(left, right, bottom, top, zNear, zFar);
}
VGPU_GL_IMPL void vgpu_glPushMatrix(void) {
  if (vgpu::GLApi* gl = device()) gl->PushMatrix();
}
VGPU_GL_IMPL void vgpu_glPopMatrix(void) {
  if (vgpu::GLApi* gl = device()) gl->PopMatrix();
}

// --- lights and materials ---------------------------------------------------------------

VGPU_GL_IMPL void vgpu_glLightfv(GLenum light, GLenum pname, const GLfloat* params) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  gl->Lightfv(light, pname, params);
}
VGPU_GL_IMPL void vgpu_glLightf(GLenum light, GLenum pname, GLfloat param) {
  const GLfloat p[4] = {param, 0, 0, 0};
  vgpu_glLightfv(light, pname, p);
}
VGPU_GL_IMPL void vgpu_glLightiv(GLenum light, GLenum pname, const GLint* params) {
  if (!params) return recordError(GL_INVALID_VALUE);
  GLfloat p[4] = {};
  const int n = pname == GL_SPOT_DIRECTION ? 3 : (isColorParam(pname) || pname == GL_POSITION) ? 4 : 1;
  intParams(pname, params, p, n);
  vgpu_glLightfv(light, pname, p);
}
VGPU_GL_IMPL void vgpu_glLighti(GLenum light, GLenum pname, GLint param) { vgpu_glLightf(light, pname, GLfloat(param)); }

VGPU_GL_IMPL void vgpu_glLightModelfv(GLenum pname, const GLfloat* params) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  gl->LightModelfv(pname, params);
}
VGPU_GL_IMPL void vgpu_glLightModelf(GLenum pname, GLfloat param) {
  const GLfloat p[4] = {param, 0, 0, 0};
  vgpu_glLightModelfv(pname, p);
}
VGPU_GL_IMPL void vgpu_glLightModeliv(GLenum pname, const GLint* params) {
  if (!params) return recordError(GL_INVALID_VALUE);
  GLfloat p[4] = {};
  intParams(pname, params, p, isColorParam(pname) ? 4 : 1);
  vgpu_glLightModelfv(pname, p);
}
VGPU_GL_IMPL void vgpu_glLightModeli(GLenum pname, GLint param) { vgpu_glLightModelf(pname, GLfloat(param)); }

VGPU_GL_IMPL void vgpu_glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  gl->Materialfv(face, pname, params);
}
VGPU_GL_IMPL void vgpu_glMaterialf(GLenum face, GLenum pname, GLfloat param) {
  const GLfloat p[4] = {param, 0, 0, 0};
  vgpu_glMaterialfv(face, pname, p);
}
VGPU_GL_IMPL void vgpu_glMaterialiv(GLenum face, GLenum pname, const GLint* params) {
  if (!params) return recordError(GL_INVALID_VALUE);
  GLfloat p[4] = {};
  intParams(pname, params, p, isColorParam(pname) ? 4 : pname == GL_COLOR_INDEXES ? 3 : 1);
  vgpu_glMaterialfv(face, pname, p);
}
VGPU_GL_IMPL void vgpu_glMateriali(GLenum face, GLenum pname, GLint param) {
  vgpu_glMaterialf(face, pname, GLfloat(param));
}
VGPU_GL_IMPL void vgpu_glColorMaterial(GLenum face, GLenum mode) {
  if (vgpu::GLApi* gl = device()) gl->ColorMaterial(face, mode);
}

// --- fog, texture environments, texgen, points ---------------------------------------------

VGPU_GL_IMPL void vgpu_glFogfv(GLenum pname, const GLfloat* params) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  gl->Fogfv(pname, params);
}
VGPU_GL_IMPL void vgpu_glFogf(GLenum pname, GLfloat param) {
  const GLfloat p[4] = {param, 0, 0, 0};
  vgpu_glFogfv(pname, p);
}
VGPU_GL_IMPL void vgpu_glFogiv(GLenum pname, const GLint* params) {
  if (!params) return recordError(GL_INVALID_VALUE);
  GLfloat p[4] = {};
  intParams(pname, params, p, isColorParam(pname) ? 4 : 1);
  vgpu_glFogfv(pname, p);
}
VGPU_GL_IMPL void vgpu_glFogi(GLenum pname, GLint param) { vgpu_glFogf(pname, GLfloat(param)); }

VGPU_GL_IMPL void vgpu_glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  gl->TexEnvfv(target, pname, params);
}
VGPU_GL_IMPL void vgpu_glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  const GLfloat p[4] = {param, 0, 0, 0};
  vgpu_glTexEnvfv(target, pname, p);
}
VGPU_GL_IMPL void vgpu_glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  if (!params) return recordError(GL_INVALID_VALUE);
  GLfloat p[4] = {};
  intParams(pname, params, p, isColorParam(pname) ? 4 : 1);
  vgpu_glTexEnvfv(target, pname, p);
}
VGPU_GL_IMPL void vgpu_glTexEnvi(GLenum target, GLenum pname, GLint param) {
  vgpu_glTexEnvf(target, pname, GLfloat(param));
}

VGPU_GL_IMPL void vgpu_glTexGenfv(GLenum coord, GLenum pname, const GLfloat* params) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  gl->TexGenfv(coord, pname, params);
}
VGPU_GL_IMPL void vgpu_glTexGenf(GLenum coord, GLenum pname, GLfloat param) {
  const GLfloat p[4] = {param, 0, 0, 0};
  vgpu_glTexGenfv(coord, pname, p);
}
VGPU_GL_IMPL void vgpu_glTexGeni(GLenum coord, GLenum pname, GLint param) {
  vgpu_glTexGenf(coord, pname, GLfloat(param));
}
VGPU_GL_IMPL void vgpu_glTexGend(GLenum coord, GLenum pname, GLdouble param) {
  vgpu_glTexGenf(coord, pname, GLfloat(param));
}
VGPU_GL_IMPL void vgpu_glTexGeniv(GLenum coord, GLenum pname, const GLint* params) {
  if (!params) return recordError(GL_INVALID_VALUE);
  const int n = pname == GL_TEXTURE_GEN_MODE ? 1 : 4;
  GLfloat p[4] = {};
  for (int i = 0; i < n; ++i) p[i] = GLfloat(params[i]);
  vgpu_glTexGenfv(coord, pname, p);
}
VGPU_GL_IMPL void vgpu_glTexGendv(GLenum coord, GLenum pname, const GLdouble* params) {
  if (!params) return recordError(GL_INVALID_VALUE);
  GLfloat p[4] = {};
  toFloat(params, p, pname == GL_TEXTURE_GEN_MODE ? 1 : 4);
  vgpu_glTexGenfv(coord, pname, p);
}

VGPU_GL_IMPL void vgpu_glPointParameterfv(GLenum pname, const GLfloat* params) {
  vgpu::GLApi* gl = device();
  if (!gl) return;
  if (!params) return recordError(GL_INVALID_VALUE);
  gl->PointParameterfv(pname, params);
}
VGPU_GL_IMPL void vgpu_glPointParameterf(GLenum pname, GLfloat param) {
  const GLfloat p[3] = {param, 0, 0};
  vgpu_glPointParameterfv(pname, p);
}
VGPU_GL_IMPL void vgpu_glPointParameteriv(GLenum pname, const GLint* params) {
  if (!params) return recordError(GL_INVALID_VALUE);
  GLfloat p[3] = {GLfloat(params[0]), 0, 0};
  if (pname == GL_POINT_DISTANCE_ATTENUATION) p[1] = GLfloat(params[1]), p[2] = GLfloat(params[2]);
  vgpu_glPointParameterfv(pname, p);
}
VGPU_GL_IMPL void vgpu_glPointParameteri(GLenum pname, GLint param) { vgpu_glPointParameterf(pname, GLfloat(param)); }
