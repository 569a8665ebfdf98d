// Divergent control flow, calls with in/out/inout parameters, dynamic indexing,
// switch, phis, the instruction budget.
#include <cmath>

#include "vm_test_util.h"

using namespace vmtest;

namespace {

std::shared_ptr<const vgpu::vm::Program> mustFS(const std::string& src, int version = 110) {
  std::string err;
  auto p = loadFS(src, &err, version);
  EXPECT_TRUE(p) << err;
  return p;
}

}  // namespace

TEST(VmControl, DivergentLoopsBreakContinue) {
  auto p = mustFS(R"(
varying float k;
void main() {
  float acc = 0.0;
  int n = int(k);
  for (int i = 0; i < 100; i++) {
    if (i >= n) break;
    if (i == 2) continue;
    acc += float(i);
  }
  int j = 0;
  while (j < n) { j += 3; }
  gl_FragColor = vec4(acc, float(j), 0.0, 1.0);
})");
  ASSERT_TRUE(p);
  Runner r(p);
  for (int l = 0; l < kLanes; l++) r.input("k", 0, l, float(l % 13));
  auto res = r.run();
  ASSERT_TRUE(res.ok) << res.error;
  for (int l = 0; l < kLanes; l++) {
    int n = l % 13;
    float acc = 0;
    for (int i = 0; i < n; i++)
      if (i != 2) acc += float(i);
    int j = 0;
    while (j < n) j += 3;
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 0, l), acc) << l;
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 1, l), float(j)) << l;
  }
}

TEST(VmControl, FunctionsWithOutInoutAndEarlyReturn) {
  auto p = mustFS(R"(
varying float k;
void split(in float x, out float whole, inout float acc) {
  whole = floor(x);
  acc += x - whole;
}
float pick(float x) {
  if (x > 5.0) return x * 2.0;
  if (x > 2.0) return -x;
  return 7.0;
}
void main() {
  float w; float acc = 1.0;
  split(k * 1.5, w, acc);
  gl_FragColor = vec4(w, acc, pick(k), 1.0);
})");
  ASSERT_TRUE(p);
  Runner r(p);
  for (int l = 0; l < kLanes; l++) r.input("k", 0, l, float(l) * 0.37f);
  auto res = r.run();
  ASSERT_TRUE(res.ok) << res.error;
  for (int l = 0; l < kLanes; l++) {
    float k = float(l) * 0.37f, x = k * 1.5f, w = std::floor(x);
    float pk = k > 5.0f ? k * 2.0f : (k > 2.0f ? -k : 7.0f);
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 0, l), w) << l;
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 1, l), 1.0f + (x - w)) << l;
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 2, l), pk) << l;
  }
}

TEST(VmControl, DynamicIndexGatherScatterClamped) {
  auto p = mustFS(R"(
varying float k;
uniform float table[4];
void main() {
  float a[5];
  for (int i = 0; i < 5; i++) a[i] = float(i) * 10.0;
  int idx = int(k);
  a[idx] = -1.0;            // per-lane scatter (clamped beyond 4)
  vec4 v = vec4(1.0, 2.0, 3.0, 4.0);
  gl_FragColor = vec4(a[idx > 0 ? idx - 1 : 0] + a[4], table[idx], v[idx], 1.0);
})");
  ASSERT_TRUE(p);
  Runner r(p);
  r.uniform("table", {0.5f, 1.5f, 2.5f, 3.5f});
  for (int l = 0; l < kLanes; l++) r.input("k", 0, l, float(l % 8) - 1.0f);  // -1 .. 6
  auto res = r.run();
  ASSERT_TRUE(res.ok) << res.error;
  for (int l = 0; l < kLanes; l++) {
    int idx = l % 8 - 1;
    float a[5];
    for (int i = 0; i < 5; i++) a[i] = float(i) * 10.0f;
    int ci = std::clamp(idx, 0, 4);
    a[ci] = -1.0f;
    int j = idx > 0 ? idx - 1 : 0;
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 0, l), a[std::clamp(j, 0, 4)] + a[4]) << l;
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 1, l), 0.5f + float(std::clamp(idx, 0, 3))) << l;
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 2, l), 1.0f + float(std::clamp(idx, 0, 3))) << l;
  }
}

TEST(VmControl, SwitchAndShortCircuit) {
  auto p = mustFS(R"(#version 130
in float k;
out vec4 color;
void main() {
  int i = int(k);
  float r = 0.0;
  switch (i) {
    case 0: r = 10.0; break;
    case 1: r = 20.0;
    case 2: r += 1.0; break;
    default: r = -1.0;
  }
  bool b = (k > 2.0 && k < 5.0) || k == 0.0;
  color = vec4(r, b ? 1.0 : 0.0, i % 3 == 0 ? 3.0 : 4.0, 1.0);
})", 130);
  ASSERT_TRUE(p);
  Runner r(p);
  for (int l = 0; l < kLanes; l++) r.input("k", 0, l, float(l % 7));
  auto res = r.run();
  ASSERT_TRUE(res.ok) << res.error;
  for (int l = 0; l < kLanes; l++) {
    int i = l % 7;
    float k = float(i);
    float rr = i == 0 ? 10.0f : i == 1 ? 21.0f : i == 2 ? 1.0f : -1.0f;
    bool b = (k > 2 && k < 5) || k == 0;
    EXPECT_FLOAT_EQ(r.out("color", 0, l), rr) << l;
    EXPECT_FLOAT_EQ(r.out("color", 1, l), b ? 1.0f : 0.0f) << l;
    EXPECT_FLOAT_EQ(r.out("color", 2, l), i % 3 == 0 ? 3.0f : 4.0f) << l;
  }
}

TEST(VmControl, IntegerDivisionByZeroIsDefined) {
  auto p = mustFS(R"(#version 130
in float k;
out vec4 color;
void main() {
  int a = int(k) - 3;
  int b = int(k) % 2;       // 0 for even lanes
  uint u = uint(k);
  color = vec4(float(a / b), float(a % b), float(u / uint(b)), float(u % uint(b)));
})", 130);
  ASSERT_TRUE(p);
  Runner r(p);
  for (int l = 0; l < kLanes; l++) r.input("k", 0, l, float(l));
  auto res = r.run();
  ASSERT_TRUE(res.ok) << res.error;
  for (int l = 0; l < kLanes; l++) {
    int a = l - 3, b = l % 2;
    float q = b ? float(a / b) : 0.0f, m = b ? float(a % b) : float(a);
    EXPECT_FLOAT_EQ(r.out("color", 0, l), q) << l;
    EXPECT_FLOAT_EQ(r.out("color", 1, l), m) << l;
    EXPECT_FLOAT_EQ(r.out("color", 2, l), b ? float(uint32_t(l) / 1u) : 0.0f) << l;
    EXPECT_FLOAT_EQ(r.out("color", 3, l), b ? 0.0f : float(l)) << l;
  }
}

TEST(VmControl, BudgetStopsRunawayLoopNamingTheLine) {
  auto p = mustFS("varying float k;\nvoid main() {\n  float x = 0.0;\n  while (k >= 0.0) {\n    x += 1.0;\n  }\n  gl_FragColor = vec4(x);\n}\n");
  ASSERT_TRUE(p);
  Runner r(p);
  r.exec().setBudget(100000);
  auto res = r.run();
  EXPECT_FALSE(res.ok);
  EXPECT_NE(res.error.find("test.glsl:"), std::string::npos) << res.error;
  EXPECT_NE(res.error.find("instruction budget exceeded"), std::string::npos) << res.error;
  // Lines 4-5 hold the loop.
  EXPECT_TRUE(res.error.find(":4:") != std::string::npos || res.error.find(":5:") != std::string::npos) << res.error;
  EXPECT_GE(r.exec().budgetUsed(), 100000u);
  // A reset budget lets the next draw run (lanes with k < 0 finish).
  r.exec().resetBudget();
  for (int l = 0; l < kLanes; l++) r.input("k", 0, l, -1.0f);
  res = r.run();
  EXPECT_TRUE(res.ok) << res.error;
}

// A copy of a large array costs once per 64 scalars it moves, so the budget bounds a loop of them
// as it bounds any loop: 100 copies of 16384 floats are at least 100 * 256 units of 64 lanes.
TEST(VmControl, BudgetCountsTheScalarsALargeCopyMoves) {
  std::string err;
  auto p = loadFS("varying float k;\nuniform float u[16384];\nvoid main() {\n  float a[16384];\n  float s = 0.0;\n"
                  "  for (int i = 0; i < 100; i++) {\n    a = u;\n    s += a[i];\n  }\n  gl_FragColor = vec4(s);\n}\n",
                  &err, 120);
  ASSERT_TRUE(p) << err;
  Runner r(p);
  auto res = r.run();
  ASSERT_TRUE(res.ok) << res.error;
  EXPECT_GE(r.exec().budgetUsed(), 100u * 256u * 64u);
  // ... and a budget of a tenth of that stops it.
  r.exec().resetBudget();
  r.exec().setBudget(100u * 256u * 64u / 10);
  res = r.run();
  EXPECT_FALSE(res.ok);
  EXPECT_NE(res.error.find("instruction budget exceeded"), std::string::npos) << res.error;
}

// What a batch of lanes holds has a limit: three arrays of 2^20 floats in every lane are 768 MiB.
TEST(VmControl, AShaderPastTheStateLimitIsRefusedAtLoad) {
  std::string err;
  auto p = loadFS("varying float k;\nvoid main() {\n  float a[1048576]; float b[1048576]; float c[1048576];\n"
                  "  int i = int(k);\n  a[i] = k; b[i] = a[i + 1]; c[i] = b[i + 2];\n  gl_FragColor = vec4(c[i + 3]);\n}\n",
                  &err);
  EXPECT_FALSE(p);
  EXPECT_NE(err.find("MiB for a batch of 64 lanes, past the limit of 512 MiB"), std::string::npos) << err;
}

TEST(VmControl, VertexTransformAndMatrices) {
  std::string err;
  auto p = loadVS(R"(
uniform mat4 m;
uniform mat3 n3;
varying vec3 t;
void main() {
  gl_Position = m * gl_Vertex;
  t = n3 * gl_Normal + (gl_Vertex.xyz * n3);
})", &err);
  ASSERT_TRUE(p) << err;
  Runner r(p);
  std::vector<float> m(16), n3(9);
  for (int i = 0; i < 16; i++) m[i] = float(i) * 0.5f - 3.0f;
  for (int i = 0; i < 9; i++) n3[i] = float(i * i) * 0.1f;
  r.uniform("m", m);
  r.uniform("n3", n3);
  for (int l = 0; l < kLanes; l++)
    for (int c = 0; c < 4; c++) {
      r.input("gl_Vertex", c, l, float(l + c));
      if (c < 3) r.input("gl_Normal", c, l, float(l - c) * 0.5f);
    }
  auto res = r.run();
  ASSERT_TRUE(res.ok) << res.error;
  int pos = p->findBuiltIn(vgpu::vm::BuiltIn::Position);
  ASSERT_GE(pos, 0);
  auto posv = r.exec().variableValue(pos);
  for (int l = 0; l < kLanes; l++) {
    for (int row = 0; row < 4; row++) {
      float e = 0;
      for (int c = 0; c < 4; c++) e += m[c * 4 + row] * float(l + c);
      EXPECT_NEAR(flt(posv.at(row, l)), e, 1e-3f * std::fabs(e) + 1e-4f);
    }
    for (int row = 0; row < 3; row++) {
      float e = 0;
      for (int c = 0; c < 3; c++) e += n3[c * 3 + row] * float(l - c) * 0.5f;  // n3 * N
      for (int c = 0; c < 3; c++) e += float(l + c) * n3[row * 3 + c];         // v * n3
      EXPECT_NEAR(r.out("t", row, l), e, 1e-3f * std::fabs(e) + 1e-4f);
    }
  }
}

TEST(VmControl, CallChainBehindUntakenBranchCostsNothing) {
  // f0 calls f1 twice, f1 calls f2 twice ... f63: 2^64 calls if the branch were taken.
  std::string src = "varying float k;\nfloat f64(float x) { return x + 1.0; }\n";
  for (int i = 63; i >= 0; i--)
    src += "float f" + std::to_string(i) + "(float x) {\n  if (x > 1e30) { x = f" + std::to_string(i + 1) + "(x) + f" +
           std::to_string(i + 1) + "(x * 0.5); }\n  return x;\n}\n";
  src += "void main() { gl_FragColor = vec4(f0(k)); }\n";
  auto p = mustFS(src);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->functions().size(), 66u);
  Runner r(p);
  for (int l = 0; l < kLanes; l++) r.input("k", 0, l, float(l));
  auto res = r.run();
  ASSERT_TRUE(res.ok) << res.error;
  EXPECT_FLOAT_EQ(r.out("gl_FragColor", 0, 9), 9.0f);
  // Only main and f0's untaken test run: a few dozen instructions per lane.
  EXPECT_LT(r.exec().budgetUsed(), 64u * 100u);
}

TEST(VmControl, PointerParametersArraysStructsAndSamplers) {
  // GLSL 1.20: before it an array cannot be an inout parameter.
  auto p = mustFS(R"(#version 120
struct S { vec2 v; float w[3]; };
uniform sampler2D tex[2];
varying float k;
void bump(inout float a[4], int i) { a[i] += 10.0; a[3 - i] -= 1.0; }
float pickW(S s, int i) { return s.w[i]; }
void scale(inout S s, int i) { s.w[i] *= 3.0; s.v.y = float(i); }
vec4 look(sampler2D t, vec2 uv) { return texture2D(t, uv); }
void main() {
  float a[4];
  for (int j = 0; j < 4; j++) a[j] = float(j);
  int i = int(k);
  bump(a, i);
  S s;
  s.v = vec2(1.0, 2.0); s.w[0] = 5.0; s.w[1] = 6.0; s.w[2] = 7.0;
  scale(s, i > 2 ? 2 : i);
  vec4 t = look(tex[1], vec2(0.0));
  gl_FragColor = vec4(a[0] + 100.0 * a[3], pickW(s, i > 2 ? 2 : i), s.v.y, t.x);
})");
  ASSERT_TRUE(p);
  Runner r(p);
  struct Env : vgpu::vm::Environment {
    void texture(const vgpu::vm::TextureRequest& q) override {
      for (int l = 0; l < kLanes; l++) q.result[l] = bits(float(q.unit[l]));
    }
  } env;
  r.exec().setEnvironment(&env);
  r.uniformI("tex", {3, 8});
  for (int l = 0; l < kLanes; l++) r.input("k", 0, l, float(l % 4));
  auto res = r.run();
  ASSERT_TRUE(res.ok) << res.error;
  for (int l = 0; l < kLanes; l++) {
    int i = l % 4;
    float a[4] = {0, 1, 2, 3};
    a[i] += 10;
    a[3 - i] -= 1;
    float w[3] = {5, 6, 7};
    int si = i > 2 ? 2 : i;
    w[si] *= 3;
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 0, l), a[0] + 100 * a[3]) << l;
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 1, l), w[si]) << l;
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 2, l), float(si)) << l;
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 3, l), 8.0f) << l;
  }
}

// charge() counts what a run of the same cost would, and refuses (counting nothing) what would
// pass the budget: a shader that reads no input charged instead of run again.
TEST(VmControl, ChargeCountsUpToTheBudget) {
  auto p = mustFS("uniform float u;\nvoid main() { gl_FragColor = vec4(u * 2.0); }\n");
  ASSERT_TRUE(p);
  Runner r(p);
  ASSERT_TRUE(r.run().ok);
  const uint64_t cost = r.exec().budgetUsed();
  ASSERT_GT(cost, 0u);
  r.exec().resetBudget();
  r.exec().setBudget(3 * cost);
  EXPECT_TRUE(r.exec().charge(cost));
  EXPECT_TRUE(r.exec().charge(cost));
  EXPECT_EQ(r.exec().budgetUsed(), 2 * cost);
  EXPECT_FALSE(r.exec().charge(cost + 1));
  EXPECT_EQ(r.exec().budgetUsed(), 2 * cost);
  EXPECT_FALSE(r.exec().charge(~uint64_t(0)));
  EXPECT_TRUE(r.run().ok);  // exactly the budget
  EXPECT_EQ(r.exec().budgetUsed(), 3 * cost);
  EXPECT_FALSE(r.run().ok);
}

// laneInvariant: no input and no image read, so every lane computes the same.
TEST(VmControl, LaneInvariantProgramsReadNoInputAndNoImage) {
  auto constant = mustFS("uniform vec4 c;\nvoid main() { vec4 x = c; for (int i = 0; i < 3; i++) x *= c;"
                         " gl_FragColor = x + dFdx(x); }\n");
  auto varying = mustFS("varying float k;\nvoid main() { gl_FragColor = vec4(k); }\n");
  auto coord = mustFS("void main() { gl_FragColor = vec4(gl_FragCoord.x); }\n");
  auto texture = mustFS("uniform sampler2D t;\nvoid main() { gl_FragColor = texture2D(t, vec2(0.5)); }\n");
  ASSERT_TRUE(constant && varying && coord && texture);
  EXPECT_TRUE(constant->laneInvariant());
  EXPECT_FALSE(varying->laneInvariant());
  EXPECT_FALSE(coord->laneInvariant());
  EXPECT_FALSE(texture->laneInvariant());
}

// Loads after the entry block read what the entry block left: inputs and uniforms it loaded,
// and a local it stored once (no instruction loads them again), while a local stored again in
// a loop, one written through a component and one passed to a function are loaded from memory.
TEST(VmControl, EntryBlockValuesReachTheOtherBlocks) {
  auto p = mustFS(R"(
varying float k;
uniform vec2 u;
void bump(inout vec2 x) { x += vec2(1.0); }
void main() {
  vec2 once = vec2(k, u.y);
  vec2 again = vec2(0.0);
  vec2 part = vec2(k);
  vec2 passed = vec2(2.0);
  float acc = 0.0;
  for (int i = 0; i < int(k); i++) {
    acc += once.x + once.y + k * u.x;
    again += vec2(1.0, once.x);
    if (i == 1) part.y = 5.0;
    bump(passed);
  }
  gl_FragColor = vec4(acc, again.y, part.y, passed.x);
})");
  ASSERT_TRUE(p);
  const std::string code = vgpu::vm::formatBytecode(*p);
  auto loadsOf = [&](const std::string& var) {
    size_t n = 0;
    for (size_t at = code.find("= " + var + ", off="); at != std::string::npos; at = code.find("= " + var + ", off=", at + 1)) n++;
    return n;
  };
  EXPECT_EQ(loadsOf("once"), 0u) << code;
  EXPECT_EQ(loadsOf("k"), 1u) << code;
  EXPECT_GE(loadsOf("again"), 1u) << code;
  EXPECT_GE(loadsOf("part"), 1u) << code;
  Runner r(p);
  r.uniform("u", {0.5f, 3.0f});
  for (int l = 0; l < kLanes; l++) r.input("k", 0, l, float(l % 5));
  auto res = r.run();
  ASSERT_TRUE(res.ok) << res.error;
  for (int l = 0; l < kLanes; l++) {
    const float k = float(l % 5);
    float acc = 0, again = 0, part = k, passed = 2;
    for (int i = 0; i < int(k); i++) {
      acc += k + 3.0f + k * 0.5f;
      again += k;
      if (i == 1) part = 5;
      passed += 1;
    }
    EXPECT_EQ(r.out("gl_FragColor", 0, l), acc) << l;
    EXPECT_EQ(r.out("gl_FragColor", 1, l), again) << l;
    EXPECT_EQ(r.out("gl_FragColor", 2, l), part) << l;
    EXPECT_EQ(r.out("gl_FragColor", 3, l), passed) << l;
  }
}
