// Matrix stacks and the GL matrix operations on the current stack.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl_enums.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {

GLenum MatrixStack::push() {
  if (depth() >= maxDepth_) return GL_STACK_OVERFLOW;
  stack_.push_back(stack_.back());
  return GL_NO_ERROR;
}

GLenum MatrixStack::pop() {
  if (depth() <= 1) return GL_STACK_UNDERFLOW;
  stack_.pop_back();
  return GL_NO_ERROR;
}

GLenum GLState::MatrixMode(GLenum mode) {
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) return GL_INVALID_ENUM;
  matrixMode_ = mode;
  return GL_NO_ERROR;
}

const MatrixStack& GLState::stack(GLenum mode, int unit) const {
  if (mode == GL_PROJECTION) return projection_;
  if (mode == GL_TEXTURE) return units_[unit].matrix;
  return modelView_;
}

MatrixStack* GLState::current() {
  if (matrixMode_ == GL_PROJECTION) return &projection_;
  if (matrixMode_ == GL_TEXTURE) return &units_[activeUnit_].matrix;
  return &modelView_;
}

StateGroup GLState::currentGroup() const {
  if (matrixMode_ == GL_PROJECTION) return kGroupProjection;
  if (matrixMode_ == GL_TEXTURE) return kGroupTexMatrix;
  return kGroupModelView;
}

GLenum GLState::LoadIdentity() {
  current()->load(glm::mat4(1.0f));
  touch(currentGroup());
  return GL_NO_ERROR;
}

GLenum GLState::LoadMatrixf(const GLfloat* m) {
  current()->load(glm::make_mat4(m));
  touch(currentGroup());
  return GL_NO_ERROR;
}

GLenum GLState::MultMatrixf(const GLfloat* m) {
  current()->mult(glm::make_mat4(m));
  touch(currentGroup());
  return GL_NO_ERROR;
}

GLenum GLState::Translatef(GLfloat x, GLfloat y, GLfloat z) {
  current()->mult(glm::translate(glm::mat4(1.0f), glm::vec3(x, y, z)));
  touch(currentGroup());
  return GL_NO_ERROR;
}

GLenum GLState::Rotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
  glm::vec3 axis(x, y, z);
  // GL leaves a zero axis undefined; Mesa leaves the matrix unchanged.
  if (glm::length(axis) <= 1.0e-4f) return GL_NO_ERROR;
  current()->mult(glm::rotate(glm::mat4(1.0f), glm::radians(angle), glm::normalize(axis)));
  touch(currentGroup());
  return GL_NO_ERROR;
}

GLenum GLState::Scalef(GLfloat x, GLfloat y, GLfloat z) {
  current()->mult(glm::scale(glm::mat4(1.0f), glm::vec3(x, y, z)));
  touch(currentGroup());
  return GL_NO_ERROR;
}

GLenum GLState::Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  if (l == r || b == t || n == f) return GL_INVALID_VALUE;
  // Mesa computes the matrix in single precision; so do we.
  glm::mat4 m = glm::ortho(float(l), float(r), float(b), float(t), float(n), float(f));
  current()->mult(m);
  touch(currentGroup());
  return GL_NO_ERROR;
}

GLenum GLState::Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  if (n <= 0 || f <= 0 || l == r || b == t || n == f) return GL_INVALID_VALUE;
  glm::mat4 m = glm::frustum(float(l), float(r), float(b), float(t), float(n), float(f));
  current()->mult(m);
  touch(currentGroup());
  return GL_NO_ERROR;
}

GLenum GLState::PushMatrix() {
  GLenum e = current()->push();
  if (e == GL_NO_ERROR) touch(currentGroup());
  return e;
}

GLenum GLState::PopMatrix() {
  GLenum e = current()->pop();
  if (e == GL_NO_ERROR) touch(currentGroup());
  return e;
}

}  // namespace vgpu::builtins
