// Derived matrices, recomputed only when the matrix they come from changed.
#include <cmath>

#include "gl_enums.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {

namespace {

template <typename M>
bool finite(const M& m) {
  for (int c = 0; c < M::length(); ++c)
    for (int r = 0; r < M::col_type::length(); ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// Mesa gives a singular matrix the identity as its inverse; so do we.
template <typename M>
M safeInverse(const M& m) {
  if (glm::determinant(m) == 0.0f) return M(1.0f);
  M inv = glm::inverse(m);
  return finite(inv) ? inv : M(1.0f);
}

}  // namespace

const glm::mat4& GLState::modelViewInverse() const {
  if (derived_.modelView != versions_[kGroupModelView]) {
    derived_.modelView = versions_[kGroupModelView];
    const glm::mat4& m = modelView();
    derived_.modelViewInverse = safeInverse(m);
    glm::mat3 inv3 = safeInverse(glm::mat3(m));
    derived_.normalMatrix = glm::transpose(inv3);
    // GL 2.1 eq. 2.x: f = 1 / |(m31, m32, m33)|, the third row of the inverse.
    float len2 = inv3[0][2] * inv3[0][2] + inv3[1][2] * inv3[1][2] + inv3[2][2] * inv3[2][2];
    derived_.normalScale = len2 < 1e-12f ? 1.0f : 1.0f / std::sqrt(len2);
  }
  return derived_.modelViewInverse;
}

const glm::mat3& GLState::normalMatrix() const {
  modelViewInverse();
  return derived_.normalMatrix;
}

float GLState::normalScale() const {
  modelViewInverse();
  return derived_.normalScale;
}

const glm::mat4& GLState::projectionInverse() const {
  if (derived_.projection != versions_[kGroupProjection]) {
    derived_.projection = versions_[kGroupProjection];
    derived_.projectionInverse = safeInverse(projection());
  }
  return derived_.projectionInverse;
}

const glm::mat4& GLState::modelViewProjection() const {
  if (derived_.mvpModelView != versions_[kGroupModelView] ||
      derived_.mvpProjection != versions_[kGroupProjection]) {
    derived_.mvpModelView = versions_[kGroupModelView];
    derived_.mvpProjection = versions_[kGroupProjection];
    derived_.mvp = projection() * modelView();
  }
  return derived_.mvp;
}

const glm::mat4& GLState::modelViewProjectionInverse() const {
  if (derived_.mvpInvModelView != versions_[kGroupModelView] ||
      derived_.mvpInvProjection != versions_[kGroupProjection]) {
    derived_.mvpInvModelView = versions_[kGroupModelView];
    derived_.mvpInvProjection = versions_[kGroupProjection];
    derived_.mvpInverse = safeInverse(modelViewProjection());
  }
  return derived_.mvpInverse;
}

const glm::mat4& GLState::textureMatrixInverse(int unit) const {
  if (derived_.texture[unit] != versions_[kGroupTexMatrix]) {
    derived_.texture[unit] = versions_[kGroupTexMatrix];
    derived_.textureInverse[unit] = safeInverse(textureMatrix(unit));
  }
  return derived_.textureInverse[unit];
}

}  // namespace vgpu::builtins
