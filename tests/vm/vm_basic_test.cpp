// Basic fragment shaders: arithmetic, uniforms, loops, divergent branches, discard.
#include <cmath>

#include "vm_test_util.h"

using namespace vmtest;
using vgpu::vm::kAllLanes;

TEST(VmBasic, LoopOverUniformArrayAndDiscard) {
  std::string err;
  auto p = loadFS(R"(
varying vec3 n; uniform vec3 lpos[3];
void main() {
  vec3 c = n;
  for (int i = 0; i < 3; i++) c += lpos[i];
  if (c.x > 20.0) discard;
  gl_FragColor = vec4(c, 1.0);
})", &err);
  ASSERT_TRUE(p) << err;
  Runner r(p);
  r.uniform("lpos", {1, 2, 3, 4, 5, 6, 7, 8, 9});
  for (int l = 0; l < kLanes; l++)
    for (int c = 0; c < 3; c++) r.input("n", c, l, float(l) * 0.25f + float(c));
  auto res = r.run();
  ASSERT_TRUE(res.ok) << res.error;
  // c.x = l/4 + (1 + 4 + 7): lanes 0..32 keep their colour, lanes 33..63 are discarded.
  EXPECT_EQ(res.killed, ~uint64_t(0) << 33);
  for (int l = 0; l < kLanes; l++) {
    float x = float(l) * 0.25f + 12.0f;
    bool killed = l > 32;
    EXPECT_EQ(bool(res.killed >> l & 1), killed) << l;
    if (killed) continue;
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 0, l), x);
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 1, l), float(l) * 0.25f + 1 + 15);
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 2, l), float(l) * 0.25f + 2 + 18);
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 3, l), 1.0f);
  }
}
