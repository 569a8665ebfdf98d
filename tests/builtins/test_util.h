// Shared helpers for the builtins tests.
#pragma once

#define GL_GLEXT_PROTOTYPES 0
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <glm/glm.hpp>

namespace vgpu::builtins::test {

inline void expectNear(const glm::mat4& a, const glm::mat4& b, float eps = 1e-5f) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], eps) << "column " << c << " row " << r;
}

template <int N>
inline void expectNear(const glm::vec<N, float>& a, const glm::vec<N, float>& b, float eps = 1e-5f) {
  for (int i = 0; i < N; ++i) EXPECT_NEAR(a[i], b[i], eps) << "component " << i;
}

}  // namespace vgpu::builtins::test
