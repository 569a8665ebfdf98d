// Tests that need something from outside the project (Mesa's device, the piglit corpus, the
// corpus list in ../shared, glslangValidator) skip where it is missing on a user's machine. CI
// sets VGPU_REQUIRE_DEPENDENCIES=1 (tests/run.sh does), and there a missing dependency fails
// the test instead: a skip must never stand in for a pass.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

namespace vgpu::testing {

inline bool dependenciesRequired() {
  const char* e = std::getenv("VGPU_REQUIRE_DEPENDENCIES");
  return e && std::strcmp(e, "1") == 0;
}

}  // namespace vgpu::testing

// Ends the test: a skip that names what is missing, or a failure under VGPU_REQUIRE_DEPENDENCIES=1.
#define VGPU_MISSING_DEPENDENCY(what)                                                              \
  do {                                                                                             \
    if (::vgpu::testing::dependenciesRequired()) GTEST_FAIL() << "missing dependency: " << what;  \
    GTEST_SKIP() << what;                                                                          \
  } while (0)
