// The debug hook: source locations, call stacks, values by name, trace recording, abort.
#include <cmath>

#include "dependencies.h"
#include "vm_test_util.h"

using namespace vmtest;

namespace {

const char* kSrc =
    "varying float k;\n"                         // 1
    "float twice(float x) {\n"                   // 2
    "  float y = x * 2.0;\n"                     // 3
    "  return y;\n"                              // 4
    "}\n"                                        // 5
    "void main() {\n"                            // 6
    "  float acc = 1.0;\n"                       // 7
    "  for (int i = 0; i < 3; i++) {\n"          // 8
    "    acc = acc + twice(k);\n"                // 9
    "  }\n"                                      // 10
    "  gl_FragColor = vec4(acc);\n"              // 11
    "}\n";

struct StopAt : vgpu::vm::DebugHook {
  uint32_t line;
  int seen = 0;
  std::string yValue;
  bool accVisible = false;
  std::vector<std::string> stack;
  bool onInstruction(const vgpu::vm::DebugView& v) override {
    if (v.location().line != line) return true;
    seen++;
    for (int f : v.callStack()) stack.push_back(v.program().functions()[f].name);
    auto acc = v.lookup("acc");  // main's local is not visible inside twice()
    if (acc) accVisible = true;
    auto x = v.lookup("x");
    if (x) yValue = vgpu::vm::formatValue(v.program(), x, 1);
    return false;  // stop the batch here
  }
};

}  // namespace

TEST(VmDebug, TraceHasLinesCallStacksAndValues) {
  std::string err;
  auto p = loadFS(kSrc, &err);
  ASSERT_TRUE(p) << err;
  Runner r(p);
  for (int l = 0; l < kLanes; l++) r.input("k", 0, l, float(l));
  vgpu::vm::TraceRecorder trace;
  auto res = r.run(vgpu::vm::kAllLanes, 0, &trace);
  ASSERT_TRUE(res.ok) << res.error;
  EXPECT_FLOAT_EQ(r.out("gl_FragColor", 0, 5), 1.0f + 3 * 10.0f);
  const auto& steps = trace.steps();
  ASSERT_FALSE(steps.empty());
  std::vector<uint32_t> lines;
  for (const auto& s : steps) lines.push_back(s.location.line);
  // Each of the 3 iterations enters twice() at line 3 with a deeper call stack.
  int inTwice = 0;
  for (const auto& s : steps)
    if (s.location.line == 3) {
      inTwice++;
      ASSERT_EQ(s.callStack.size(), 2u);
      EXPECT_EQ(p->functions()[s.callStack[0]].name, "main");
      EXPECT_EQ(p->functions()[s.callStack[1]].name, "twice");
      EXPECT_EQ(s.location.file, "test.glsl");
    }
  EXPECT_EQ(inTwice, 3);
  EXPECT_EQ(lines.front(), 7u);
  EXPECT_EQ(lines.back(), 11u);
  // At the last step on line 11, acc holds its final value for every lane.
  auto last = trace.stateAt(steps.size() - 1);
  bool found = false;
  for (const auto& v : last)
    if (v.name == "acc") {
      found = true;
      ASSERT_EQ(v.stride, uint32_t(kLanes));
      for (int l = 0; l < kLanes; l++) EXPECT_FLOAT_EQ(flt(v.words[l]), 1.0f + 6.0f * float(l)) << l;
    }
  EXPECT_TRUE(found);
  // Uniform-less globals (inputs) are visible too.
  bool kSeen = false;
  for (const auto& v : last) kSeen |= v.name == "k";
  EXPECT_TRUE(kSeen);
  // Steps record only changes: k (an input) is recorded once, at the first step.
  int kRecords = 0;
  for (const auto& s : steps)
    for (const auto& v : s.changed) kRecords += v.name == "k";
  EXPECT_EQ(kRecords, 1);
  // Reverse stepping: the state at the first step on line 9 has acc == 1 (before the first add).
  for (size_t i = 0; i < steps.size(); i++)
    if (steps[i].location.line == 9) {
      for (const auto& v : trace.stateAt(i))
        if (v.name == "acc") {
          EXPECT_FLOAT_EQ(flt(v.ref().at(0, 3)), 1.0f);
        }
      break;
    }
}

TEST(VmDebug, HookCanStopAndSeesParameters) {
  std::string err;
  auto p = loadFS(kSrc, &err);
  ASSERT_TRUE(p) << err;
  Runner r(p);
  for (int l = 0; l < kLanes; l++) r.input("k", 0, l, float(l) + 0.5f);
  StopAt hook;
  hook.line = 4;
  auto res = r.run(vgpu::vm::kAllLanes, 0, &hook);
  EXPECT_FALSE(res.ok);
  EXPECT_EQ(res.error, "stopped by the debugger");
  EXPECT_EQ(hook.seen, 1);
  ASSERT_EQ(hook.stack.size(), 2u);
  EXPECT_EQ(hook.stack[1], "twice");
  EXPECT_EQ(hook.yValue, "1.5");  // x of lane 1
  EXPECT_FALSE(hook.accVisible) << "main's local acc is visible inside twice()";
  // The executor recovers: the next run without a hook completes.
  res = r.run();
  EXPECT_TRUE(res.ok) << res.error;
  EXPECT_FLOAT_EQ(r.out("gl_FragColor", 0, 1), 1.0f + 3 * 3.0f);
}

TEST(VmDebug, FormatsAggregates) {
  std::string err;
  auto p = loadFS(R"(
struct S { vec2 a; int b; float c; };
uniform S s;
uniform mat2 m;
void main() { gl_FragColor = vec4(s.a, float(s.b), m[1][0]); }
)", &err);
  ASSERT_TRUE(p) << err;
  Runner r(p);
  const uint32_t words[4] = {bits(1.5f), bits(-2.0f), 7u, bits(0.25f)};
  r.exec().bindUniform(p->findVariable("s", vgpu::vm::Storage::Uniform), words, 4);
  auto v = r.exec().variableValue(p->findVariable("s", vgpu::vm::Storage::Uniform));
  EXPECT_EQ(vgpu::vm::formatValue(*p, v, 0), "{a = vec2(1.5, -2), b = 7, c = 0.25}");
  r.uniform("m", {1, 2, 3, 4});
  auto mv = r.exec().variableValue(p->findVariable("m", vgpu::vm::Storage::Uniform));
  EXPECT_EQ(vgpu::vm::formatValue(*p, mv, 0), "mat2x2(vec2(1, 2), vec2(3, 4))");
}

TEST(VmDebug, NonSemanticDebugInfoLocations) {
  // The frontend does not emit NonSemantic.Shader.DebugInfo.100 (glslang crashes on the
  // legacy path); glslangValidator does for #version 450, which exercises DebugLine.
  const char* src =
      "#version 450\n"
      "layout(location=0) in float k;\n"
      "layout(location=0) out vec4 color;\n"
      "float twice(float x) {\n"
      "  float y = x * 2.0;\n"
      "  return y;\n"
      "}\n"
      "void main() {\n"
      "  float acc = 1.0;\n"
      "  for (int i = 0; i < 3; i++) acc = acc + twice(k);\n"
      "  color = vec4(acc);\n"
      "}\n";
  std::vector<uint32_t> words;
  if (!validatorSpirv(src, "-G -gVS", "vm_ns", &words)) VGPU_MISSING_DEPENDENCY("glslangValidator unavailable");
  auto r = vgpu::vm::Program::load(words);
  ASSERT_TRUE(r.ok()) << r.error;
  vgpu::vm::Executor ex(r.program);
  std::vector<float> k(kLanes, 2.0f), out(4 * kLanes);
  ex.bindInput(r.program->findVariable("k", vgpu::vm::Storage::Input), k.data());
  ex.bindOutput(r.program->findVariable("color", vgpu::vm::Storage::Output), out.data());
  vgpu::vm::TraceRecorder trace;
  auto res = ex.run(vgpu::vm::kAllLanes, 0, &trace);
  ASSERT_TRUE(res.ok) << res.error;
  EXPECT_FLOAT_EQ(out[3], 13.0f);
  bool line5 = false, line11 = false;
  for (const auto& s : trace.steps()) {
    EXPECT_NE(s.location.file.find("vm_ns.frag"), std::string::npos) << s.location.file;
    line5 |= s.location.line == 5 && s.callStack.size() == 2;
    line11 |= s.location.line == 11;
  }
  EXPECT_TRUE(line5);
  EXPECT_TRUE(line11);
}

namespace {

// Writes `value` into lane 0's `name` when the batch first reaches `line` (as set var does).
struct WriteAt : vgpu::vm::DebugHook {
  uint32_t line;
  std::string name;
  std::vector<uint32_t> value;
  bool wrote = false;
  bool onInstruction(const vgpu::vm::DebugView& v) override {
    if (wrote || v.location().line != line) return true;
    for (const vgpu::vm::NamedValue& nv : v.visible())
      if (nv.name == name) wrote = v.write(nv.id, 0, value);
    return true;
  }
};

}  // namespace

TEST(VmDebug, AWriteReachesTheLoadsAfterItWithoutLoadForwarding) {
  // Straight-line code: line 4's load of `color` is, with forwarding, line 3's stored register.
  const char* src =
      "varying vec4 c0;\n"              // 1
      "void main() {\n"                 // 2
      "  vec4 color = c0;\n"            // 3
      "  gl_FragColor = color;\n"       // 4
      "}\n";
  auto compiled = vgpu::frontend::compile(vgpu::frontend::Stage::Fragment, {vgpu::frontend::Source{"t.frag", src, 1}});
  ASSERT_TRUE(compiled.ok()) << compiled.log();
  for (bool forward : {true, false}) {
    vgpu::vm::LoadOptions o;
    o.validate = false;
    o.forwardLoads = forward;
    vgpu::vm::LoadResult loaded = vgpu::vm::Program::load(compiled.shader->spirv, o);
    ASSERT_TRUE(loaded.ok()) << loaded.error;
    Runner r(loaded.program);
    for (int l = 0; l < kLanes; l++)
      for (int c = 0; c < 4; c++) r.input("c0", c, l, 0.25f);
    WriteAt hook;
    hook.line = 4;
    hook.name = "color";
    hook.value = {bits(1.0f), bits(0.0f), bits(1.0f), bits(1.0f)};
    auto res = r.run(vgpu::vm::kAllLanes, 0, &hook);
    ASSERT_TRUE(res.ok) << res.error;
    ASSERT_TRUE(hook.wrote);
    // Forwarding stores the register line 3 loaded; without it, line 4 reads the variable.
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 0, 0), forward ? 0.25f : 1.0f) << "forwardLoads " << forward;
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 1, 0), forward ? 0.25f : 0.0f) << "forwardLoads " << forward;
    EXPECT_FLOAT_EQ(r.out("gl_FragColor", 0, 1), 0.25f);  // lane 1 is not written
  }
}

namespace {

struct ValuesAt : vgpu::vm::DebugHook {
  uint32_t line;
  std::string d, e;
  bool onInstruction(const vgpu::vm::DebugView& v) override {
    if (v.location().line != line) return true;
    if (auto x = v.lookup("d")) d = vgpu::vm::formatValue(v.program(), x, 2);
    if (auto x = v.lookup("e")) e = vgpu::vm::formatValue(v.program(), x, 2);
    return false;
  }
};

}  // namespace

// d and e are stored and never loaded (their reads are forwarded inside the block): a run
// without a hook skips those stores, a run with one keeps them, and the debugger sees both.
TEST(VmDebug, AHookSeesLocalsTheShaderNeverReadsBack) {
  std::string err;
  auto p = loadFS(
      "varying float k;\n"             // 1
      "void main() {\n"                // 2
      "  float d = k * 3.0;\n"         // 3
      "  float e = d + 1.0;\n"         // 4
      "  gl_FragColor = vec4(e, d, 0.0, 1.0);\n"  // 5
      "}\n",
      &err);
  ASSERT_TRUE(p) << err;
  Runner r(p);
  for (int l = 0; l < kLanes; l++) r.input("k", 0, l, float(l));
  int dv = p->findVariable("d", vgpu::vm::Storage::Function);
  ASSERT_GE(dv, 0);
  auto res = r.run();
  ASSERT_TRUE(res.ok) << res.error;
  EXPECT_FLOAT_EQ(r.out("gl_FragColor", 0, 2), 7.0f);
  EXPECT_FLOAT_EQ(r.out("gl_FragColor", 1, 2), 6.0f);
  EXPECT_EQ(r.exec().variableValue(dv).at(0, 2), 0u) << "the store of d ran without a hook";
  ValuesAt hook;
  hook.line = 5;
  res = r.run(vgpu::vm::kAllLanes, 0, &hook);
  EXPECT_FALSE(res.ok);
  EXPECT_EQ(hook.d, "6");
  EXPECT_EQ(hook.e, "7");
}
