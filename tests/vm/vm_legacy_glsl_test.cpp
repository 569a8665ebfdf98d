// GLSL 1.10/1.20 that Mesa compiles one way and glslang alone another: the
// frontend's rewrites must make the VM compute what the GLSL spec (and Mesa)
// give. Each shader writes values the test reads back from gl_FragColor.
#include "vm_test_util.h"

using namespace vmtest;

namespace {

// Runs a fragment shader once and returns gl_FragColor of lane 0.
std::vector<float> fragColor(const std::string& src, int version, const std::map<std::string, int>& ints = {}) {
  std::string err;
  auto p = loadFS(src, &err, version);
  EXPECT_TRUE(p) << err << "\n" << src;
  if (!p) return {};
  Runner r(p);
  for (const auto& [name, v] : ints) r.uniformI(name, {v});
  auto res = r.run();
  EXPECT_TRUE(res.ok) << res.error << "\n" << src;
  if (!res.ok) return {};
  return {r.out("gl_FragColor", 0, 0), r.out("gl_FragColor", 1, 0), r.out("gl_FragColor", 2, 0),
          r.out("gl_FragColor", 3, 0)};
}

}  // namespace

TEST(LegacyGlsl, FloatLiteralsFoldInSinglePrecision) {
  // 3.1415926535 rounds to the float 3.14159274, whose degrees() is just above 180;
  // folded from the double literal it would be 179.99999998 and truncate to 179.
  auto c = fragColor(
      "#version 120\nvoid main() {\n  const int x = int(degrees(3.1415926535));\n"
      "  gl_FragColor = vec4(float(x), degrees(3.1415926535) - 180.0, 0.1, 1.0);\n}\n",
      120);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0], 180.0f);
  EXPECT_GT(c[1], 0.0f);
  EXPECT_EQ(c[2], 0.1f);
}

TEST(LegacyGlsl, FloatSuffixAcceptedBefore120) {
  auto c = fragColor("void main() { gl_FragColor = vec4(1.5f, 2e1F, .25f, 1.0); }\n", 110);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0], 1.5f);
  EXPECT_EQ(c[1], 20.0f);
  EXPECT_EQ(c[2], 0.25f);
}

TEST(LegacyGlsl, DoWhileBodyIsItsOwnScope) {
  // The `i` in the condition is the outer one (17): the loop runs once.
  auto c = fragColor(
      "#version 120\nvoid main() {\n  int i = 17;\n  int j = -2;\n  do\n    // a comment\n"
      "    int i = (j++, 0);\n  while (i <= 0 && j < 3);\n  gl_FragColor = vec4(float(j), float(i), 0.0, 1.0);\n}\n",
      120);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0], -1.0f);
  EXPECT_EQ(c[1], 17.0f);
}

TEST(LegacyGlsl, NestedAndCompoundDoWhileBodiesUnchanged) {
  auto c = fragColor(
      "void main() {\n  int n = 0; int m = 0;\n  do do n++; while (n < 3); while (++m < 2);\n"
      "  do { n += 10; } while (false);\n  gl_FragColor = vec4(float(n), float(m), 0.0, 1.0);\n}\n",
      110);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0], 14.0f);
  EXPECT_EQ(c[1], 2.0f);
}

TEST(LegacyGlsl, ConstBuiltInsGlslangDoesNotFold) {
  auto c = fragColor(
      "#version 120\nvoid main() {\n  const mat2 m1 = mat2(1.0, 2.0, 4.0, 8.0);\n"
      "  const mat2 m2 = matrixCompMult(m1, mat2(1.0, 0.5, 0.25, 0.125));\n  const mat2 t = transpose(m1);\n"
      "  gl_FragColor = vec4(m2[0][1], m2[1][0], t[0][1], t[1][0]);\n}\n",
      120);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0], 1.0f);
  EXPECT_EQ(c[1], 1.0f);
  EXPECT_EQ(c[2], 4.0f);
  EXPECT_EQ(c[3], 2.0f);
}

TEST(LegacyGlsl, IntegerMinMaxClampAbsSignBefore130) {
  // GLSL 1.30's integer overloads, which Mesa also offers to 1.10 and 1.20 shaders.
  for (int version : {110, 120}) {
    SCOPED_TRACE(version);
    auto c = fragColor(
        "uniform int u;\nvoid main() {\n  ivec3 v = ivec3(u, -u, 2 * u);\n"
        "  ivec3 c = clamp(v, -1, 4) + abs(v) * 10 + sign(v) * 100;\n"
        "  int m = min(u, 2) + max(u, 5) * 10;\n"
        "  gl_FragColor = vec4(c, float(m) + float(max(ivec2(u), ivec2(7)).y) * 100.0);\n}\n",
        version, {{"u", 3}});
    ASSERT_EQ(c.size(), 4u);
    EXPECT_EQ(c[0], 3.0f + 30.0f + 100.0f);
    EXPECT_EQ(c[1], -1.0f + 30.0f - 100.0f);
    EXPECT_EQ(c[2], 4.0f + 60.0f + 100.0f);
    EXPECT_EQ(c[3], 2.0f + 50.0f + 700.0f);
  }
}

TEST(LegacyGlsl, IntArgumentsConvertInFloatBuiltInCalls120) {
  // GLSL 1.20's implicit int-to-float conversion applies to built-in calls; the integer
  // overloads declared for shaders before 1.30 must not hide the float built-ins.
  auto c = fragColor(
      "#version 120\nuniform int u;\nvoid main() {\n  float x = float(u) * 0.75;\n  vec3 v = vec3(-x, x, 2.0 * x);\n"
      "  vec3 cl = clamp(v, 0, 2) + min(v, 1) * 10.0 + max(v, ivec3(1, 2, 3)) * 100.0;\n"
      "  float s = min(x, 1) + max(0, x) * 10.0 + clamp(x, 0.0, 2) * 100.0 + float(min(u, 4)) * 1000.0;\n"
      "  gl_FragColor = vec4(cl, s);\n}\n",
      120, {{"u", 2}});
  ASSERT_EQ(c.size(), 4u);
  // x = 1.5, v = (-1.5, 1.5, 3.0)
  EXPECT_EQ(c[0], 0.0f - 15.0f + 100.0f);
  EXPECT_EQ(c[1], 1.5f + 10.0f + 200.0f);
  EXPECT_EQ(c[2], 2.0f + 10.0f + 300.0f);
  EXPECT_EQ(c[3], 1.0f + 15.0f + 150.0f + 2000.0f);
}

TEST(LegacyGlsl, ConstInitializersFoldInSinglePrecision) {
  // 2^24 + 1 rounds to 2^24 in single precision (Mesa's folding); in double it would not.
  auto c = fragColor(
      "#version 120\nconst float big = 16777216.0;\nconst float x = big + 1.0 - big;\n"
      "const vec2 v = vec2(1.0, 3.0) / 3.0;\nconst mat2 t = transpose(mat2(1.0, 2.0, 3.0, 4.0));\n"
      "const bool same = (v == vec2(1.0 / 3.0, 1.0)) == true;\n"
      "void main() { gl_FragColor = vec4(x, v.y, t[0][1], float(same)); }\n",
      120);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0], 0.0f);
  EXPECT_EQ(c[1], 1.0f);
  EXPECT_EQ(c[2], 3.0f);
  EXPECT_EQ(c[3], 1.0f);
}

TEST(LegacyGlsl, OwnIntegerOverloadIsKept) {
  auto c = fragColor(
      "uniform int u;\nint min(int a, int b) { return a + b; }\n"
      "void main() { gl_FragColor = vec4(float(min(u, 2)), min(1.5, 0.5), 0.0, 1.0); }\n",
      110, {{"u", 3}});
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0], 5.0f);
  EXPECT_EQ(c[1], 0.5f);
}

TEST(LegacyGlsl, OutArgumentIndexIsTheOneBeforeTheCall) {
  // The int out argument is converted to float on copy-out; its index is still the
  // value i had when f was called (1), not the one f left (0).
  auto c = fragColor(
      "#version 120\nuniform int u;\nvoid f(inout int i, out int x) { x = 4; i = 0; }\n"
      "void g(inout int i, out int x) { x = 7; i = 2; }\n"
      "void main() {\n  vec4 value = vec4(0.0);\n  int i = u;\n  f(i, value[i]);\n"
      "  mat2 m = mat2(0.0);\n  int j = u;\n  g(j, m[j - 1][j]);\n"
      "  gl_FragColor = vec4(value.x, value.y, m[0][1], float(i + j));\n}\n",
      120, {{"u", 1}});
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0], 0.0f);
  EXPECT_EQ(c[1], 4.0f);
  EXPECT_EQ(c[2], 7.0f);
  EXPECT_EQ(c[3], 2.0f);
}
