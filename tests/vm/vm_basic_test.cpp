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

// Dynamic indices into uniform arrays take one path when the active lanes share the
// index (a loop counter) and another when they differ; both clamp into the array.
// Each lane must read the element its own clamped indices name, whatever the others do.
TEST(VmBasic, UniformArraysIndexedTheSameOrDifferentlyInEachLane) {
  std::string err;
  auto p = loadFS(R"(
varying float k; varying float k2; uniform vec3 a[4]; uniform mat3 M[2];
void main() {
  int i = int(k), j = int(k2);
  gl_FragColor = vec4(a[i], M[i][j].y);
})", &err, 120);
  ASSERT_TRUE(p) << err;
  std::vector<float> a(12), m(18);
  for (int e = 0; e < 12; e++) a[size_t(e)] = 10.0f * float(e / 3) + float(e % 3);  // a[e/3][e%3]
  for (int e = 0; e < 18; e++) m[size_t(e)] = 100.0f + float(e);  // M[e/9] column (e%9)/3, row e%3
  auto clamp = [](int x, int n) { return x < 0 ? 0 : (x >= n ? n - 1 : x); };
  struct Case {
    const char* what;
    vgpu::vm::LaneMask active;
    int (*i)(int lane);
    int (*j)(int lane);
  };
  const Case cases[] = {
      {"the same index everywhere", kAllLanes, [](int) { return 2; }, [](int) { return 1; }},
      {"the same index past the end", kAllLanes, [](int) { return 9; }, [](int) { return 7; }},
      {"the same negative index", kAllLanes, [](int) { return -5; }, [](int) { return -1; }},
      {"an index per lane", kAllLanes, [](int l) { return l % 5 - 1; }, [](int l) { return l % 4; }},
      {"the same in the active lanes only", 0x00ff00ff00ff00ffull, [](int l) { return (l / 8) % 2 ? 3 : 1; },
       [](int l) { return (l / 8) % 2 ? 0 : 2; }},
      {"one lane differs", kAllLanes, [](int l) { return l == 37 ? 0 : 3; }, [](int l) { return l == 37 ? 2 : 0; }},
  };
  for (const Case& c : cases) {
    Runner r(p);
    r.uniform("a", a);
    r.uniform("M", m);
    for (int l = 0; l < kLanes; l++) {
      r.input("k", 0, l, float(c.i(l)));
      r.input("k2", 0, l, float(c.j(l)));
    }
    auto res = r.run(c.active);
    ASSERT_TRUE(res.ok) << res.error;
    for (int l = 0; l < kLanes; l++) {
      if (!(c.active >> l & 1)) continue;
      const int i = clamp(c.i(l), 4), mi = clamp(c.i(l), 2), j = clamp(c.j(l), 3);
      for (int s = 0; s < 3; s++)
        EXPECT_EQ(r.out("gl_FragColor", uint32_t(s), l), 10.0f * float(i) + float(s)) << c.what << ", lane " << l;
      EXPECT_EQ(r.out("gl_FragColor", 3, l), 100.0f + float(9 * mi + 3 * j + 1)) << c.what << ", lane " << l;
    }
  }
}
