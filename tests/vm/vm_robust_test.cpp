// Bad input: mutated and truncated modules are rejected or, when still valid,
// load and run without crashing; garbage gets a clear error.

#include "dependencies.h"
#include "vm_test_util.h"

using namespace vmtest;

namespace {

const char* kShaders[] = {
    R"(varying vec3 n; uniform vec3 lpos[3]; uniform sampler2D t;
void main() {
  vec3 c = normalize(n);
  for (int i = 0; i < 3; i++) { if (c.x > 0.5) break; c += lpos[i] * texture2D(t, n.xy).xyz; }
  if (c.y < 0.0) discard;
  gl_FragColor = vec4(c, 1.0);
})",
    R"(uniform mat4 m; varying vec2 uv; attribute vec4 p;
float f(inout float x) { x *= 2.0; return x > 1.0 ? x : -x; }
void main() { float a = p.x; uv = vec2(f(a), a); gl_Position = m * p; })",
};

struct NullEnv : vgpu::vm::Environment {
  void texture(const vgpu::vm::TextureRequest&) override {}
};

}  // namespace

TEST(VmRobust, GarbageIsRejectedWithAMessage) {
  std::vector<uint32_t> junk = {1, 2, 3};
  auto r = vgpu::vm::Program::load(junk);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("error"), std::string::npos) << r.error;
  r = vgpu::vm::Program::load({});
  EXPECT_FALSE(r.ok());
}

TEST(VmRobust, UnsupportedInstructionIsNamed) {
  // A valid module using OpImageGather (GLSL 4.00 textureGather): rejected by name.
  auto c = vgpu::frontend::compile(vgpu::frontend::Stage::Fragment,
                                   {{"g.frag", "#version 400\nuniform sampler2D s; in vec2 uv; out vec4 o;\n"
                                               "void main() { o = textureGather(s, uv); }\n"}});
  ASSERT_TRUE(c.ok()) << c.log();
  auto r = vgpu::vm::Program::load(c.shader->spirv);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error, "unsupported: OpImageGather");
  ASSERT_EQ(r.unsupported.size(), 1u);
}

// Every id operand of every instruction is checked against the bound by the SPIR-V grammar, not
// only result and type ids: here the second operand of an OpFAdd (not a result, not a type).
TEST(VmRobust, AnIdOperandPastTheBoundIsRefusedByTheGrammar) {
  auto c = vgpu::frontend::compile(vgpu::frontend::Stage::Fragment,
                                   {{"f.frag", "uniform float a; void main() { gl_FragColor = vec4(a + a); }\n"}});
  ASSERT_TRUE(c.ok()) << c.log();
  std::vector<uint32_t> w = c.shader->spirv;
  size_t at = 0;
  for (size_t i = 5; i < w.size(); i += w[i] >> 16)
    if ((w[i] & 0xffff) == 129 /* OpFAdd */) at = i;
  ASSERT_GT(at, 0u) << "no OpFAdd";
  ASSERT_TRUE(vgpu::vm::Program::load(w, {.validate = false}).ok());
  w[at + 4] = w[3] + 7;  // the second addend: past the bound
  auto r = vgpu::vm::Program::load(w, {.validate = false});
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error, "error: OpFAdd: invalid SPIR-V: operand 3 names id " + std::to_string(w[3] + 7) +
                         ", past the module's bound of " + std::to_string(w[3]));
  w[at + 4] = 0;  // no id is 0 (the parser says so itself, with the word)
  r = vgpu::vm::Program::load(w, {.validate = false});
  EXPECT_EQ(r.error, "error: OpFAdd: invalid SPIR-V: Id is 0 (the instruction at word " + std::to_string(at) + ")");
  // An instruction one word short of its operands: the grammar says what it expected.
  std::vector<uint32_t> s = c.shader->spirv;
  s[at] = (4u << 16) | 129;  // OpFAdd in 4 words: result type, result, one operand
  s[at + 4] = 1u << 16;      // and its last word an OpNop
  r = vgpu::vm::Program::load(s, {.validate = false});
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error.rfind("error: OpFAdd: invalid SPIR-V: ", 0), 0u) << r.error;
  EXPECT_NE(r.error.find("(the instruction at word " + std::to_string(at) + ")"), std::string::npos) << r.error;
}

// The generic lowerings check operand sizes: an OpFAdd of two vec4s given a float as its second
// operand would read past that float's register.
TEST(VmRobust, AnOperandSmallerThanTheResultIsRefused) {
  auto c = vgpu::frontend::compile(vgpu::frontend::Stage::Fragment,
                                   {{"f.frag", "uniform float a; uniform vec4 b;\n"
                                               "void main() { float f = a * 3.0; gl_FragColor = b + b + vec4(f); }\n"}});
  ASSERT_TRUE(c.ok()) << c.log();
  std::vector<uint32_t> w = c.shader->spirv;
  size_t add = 0;
  uint32_t scalar = 0;
  for (size_t i = 5; i < w.size(); i += w[i] >> 16) {
    if ((w[i] & 0xffff) == 133 /* OpFMul */ && !scalar) scalar = w[i + 2];
    if ((w[i] & 0xffff) == 129 /* OpFAdd */ && !add) add = i;
  }
  ASSERT_TRUE(add && scalar);
  w[add + 4] = scalar;  // b + f
  auto r = vgpu::vm::Program::load(w, {.validate = false});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("OpFAdd: operand 2 has 1 components, not 4"), std::string::npos) << r.error;
}

// The first instruction with this opcode, as a word index into w (0 when there is none).
static size_t firstOf(const std::vector<uint32_t>& w, uint32_t opcode) {
  for (size_t i = 5; i < w.size(); i += w[i] >> 16)
    if ((w[i] & 0xffff) == opcode) return i;
  return 0;
}

TEST(VmRobust, AShuffleComponentPastBothVectorsIsRefused) {
  auto c = vgpu::frontend::compile(vgpu::frontend::Stage::Fragment,
                                   {{"f.frag", "varying vec4 t;\nvoid main() { gl_FragColor = vec4(t.yx, 0.0, 1.0); }\n"}});
  ASSERT_TRUE(c.ok()) << c.log();
  std::vector<uint32_t> w = c.shader->spirv;
  size_t at = firstOf(w, 79 /* OpVectorShuffle */);
  ASSERT_TRUE(at);
  ASSERT_TRUE(vgpu::vm::Program::load(w, {.validate = false}).ok());
  w[at + 5] = 13565952;  // the first component: of t and t, 8 components
  auto r = vgpu::vm::Program::load(w, {.validate = false});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("OpVectorShuffle: component 13565952 is past the 8 components of the two vectors"),
            std::string::npos)
      << r.error;
  w[at + 5] = 7;  // the last component of the second vector is fine
  EXPECT_TRUE(vgpu::vm::Program::load(w, {.validate = false}).ok());
}

TEST(VmRobust, AConstructOfTooManyComponentsIsRefused) {
  auto c = vgpu::frontend::compile(vgpu::frontend::Stage::Fragment,
                                   {{"f.frag", "uniform vec2 a; uniform float b;\n"
                                               "void main() { gl_FragColor = vec4(a, b, b); }\n"}});
  ASSERT_TRUE(c.ok()) << c.log();
  std::vector<uint32_t> w = c.shader->spirv;
  size_t at = firstOf(w, 80 /* OpCompositeConstruct */);
  ASSERT_TRUE(at);
  // glslang spells it vec4(a.x, a.y, b, b): the result type, the result and four floats.
  ASSERT_EQ(w[at] >> 16, 7u);
  size_t x = firstOf(w, 81 /* OpCompositeExtract */);
  ASSERT_TRUE(x);
  ASSERT_TRUE(vgpu::vm::Program::load(w, {.validate = false}).ok());
  std::vector<uint32_t> more = w;
  more[at + 5] = w[x + 3];  // vec4(a.x, a.y, a, b): 5 components
  auto r = vgpu::vm::Program::load(more, {.validate = false});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("OpCompositeConstruct: the constituents have 5 or more components, not the result type's 4"),
            std::string::npos)
      << r.error;
  std::vector<uint32_t> fewer = w;
  fewer[at] = (6u << 16) | 80;  // vec4(a.x, a.y, b): the instruction one word shorter
  fewer.erase(fewer.begin() + long(at) + 6);
  r = vgpu::vm::Program::load(fewer, {.validate = false});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("the constituents have 3 components, not the result type's 4"), std::string::npos) << r.error;
}

TEST(VmRobust, ALoadOrStoreOfAnotherSizeThanItsPointerIsRefused) {
  auto c = vgpu::frontend::compile(vgpu::frontend::Stage::Fragment,
                                   {{"f.frag", "uniform float a;\nvoid main() { gl_FragColor = vec4(a * 2.0); }\n"}});
  ASSERT_TRUE(c.ok()) << c.log();
  const std::vector<uint32_t>& w = c.shader->spirv;
  size_t load = firstOf(w, 61 /* OpLoad */), mul = firstOf(w, 133 /* OpFMul */), store = firstOf(w, 62 /* OpStore */),
         cons = firstOf(w, 80 /* OpCompositeConstruct */);
  ASSERT_TRUE(load && mul && store && cons);
  ASSERT_TRUE(vgpu::vm::Program::load(w, {.validate = false}).ok());
  std::vector<uint32_t> s = w;
  s[store + 2] = w[mul + 2];  // gl_FragColor = a * 2.0: a float stored through a vec4 pointer
  auto r = vgpu::vm::Program::load(s, {.validate = false});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("OpStore: the object has 1 components, the pointer's type 4"), std::string::npos) << r.error;
  std::vector<uint32_t> l = w;
  l[load + 1] = w[cons + 1];  // a loaded as a vec4
  r = vgpu::vm::Program::load(l, {.validate = false});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("OpLoad: the result has 4 components, the pointer's type 1"), std::string::npos) << r.error;
}

TEST(VmRobust, APhiWhoseTypeIsNotATypeIsRefused) {
  auto c = vgpu::frontend::compile(vgpu::frontend::Stage::Fragment,
                                   {{"f.frag", "uniform int a; uniform float b;\n"
                                               "bool f() { return b > 0.5; }\n"
                                               "void main() { gl_FragColor = vec4(a == 9 && f()); }\n"}});
  ASSERT_TRUE(c.ok()) << c.log();
  const std::vector<uint32_t>& w = c.shader->spirv;
  size_t phi = firstOf(w, 245 /* OpPhi */), eq = firstOf(w, 170 /* OpIEqual */);
  ASSERT_TRUE(phi && eq);
  ASSERT_TRUE(vgpu::vm::Program::load(w, {.validate = false}).ok());
  std::vector<uint32_t> t = w;
  t[phi + 1] = w[eq + 4];  // the constant 9 as the phi's result type
  auto r = vgpu::vm::Program::load(t, {.validate = false});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("OpPhi: the result type " + std::to_string(w[eq + 4]) + " is not a type"), std::string::npos)
      << r.error;
}

TEST(VmRobust, ACompositeConstantOfTooFewConstituentsIsRefused) {
  auto c = vgpu::frontend::compile(vgpu::frontend::Stage::Fragment,
                                   {{"f.frag", "uniform float a;\nvoid main() { gl_FragColor = vec4(0.25, 0.5, 0.75, 1.0) * a; }\n"}});
  ASSERT_TRUE(c.ok()) << c.log();
  std::vector<uint32_t> w = c.shader->spirv;
  size_t at = firstOf(w, 44 /* OpConstantComposite */);
  ASSERT_TRUE(at);
  ASSERT_EQ(w[at] >> 16, 7u);  // the result type, the result and four floats
  ASSERT_TRUE(vgpu::vm::Program::load(w, {.validate = false}).ok());
  w[at] = (6u << 16) | 44;  // three floats for a vec4
  w.erase(w.begin() + long(at) + 6);
  auto r = vgpu::vm::Program::load(w, {.validate = false});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("OpConstantComposite: the constituents have 3 components, not the type's 4"), std::string::npos)
      << r.error;
}

// The id of the first float vector type of `count` components (0 when there is none).
static uint32_t floatVector(const std::vector<uint32_t>& w, uint32_t count) {
  uint32_t f = 0;
  for (size_t i = 5; i < w.size(); i += w[i] >> 16) {
    if ((w[i] & 0xffff) == 22 /* OpTypeFloat */) f = w[i + 1];
    if ((w[i] & 0xffff) == 23 /* OpTypeVector */ && w[i + 2] == f && w[i + 3] == count) return w[i + 1];
  }
  return 0;
}

// Each custom lowering compares its operands' sizes with what its handler moves: a module that
// gives one a value of another size is refused with the operand named, not run past a register.
TEST(VmRobust, AnExtractWhoseResultIsNotTheComponentIsRefused) {
  auto c = vgpu::frontend::compile(vgpu::frontend::Stage::Fragment,
                                   {{"f.frag", "uniform vec4 t;\nvoid main() { gl_FragColor = vec4((t * 2.0).x); }\n"}});
  ASSERT_TRUE(c.ok()) << c.log();
  std::vector<uint32_t> w = c.shader->spirv;
  size_t at = firstOf(w, 81 /* OpCompositeExtract */);
  uint32_t vec4 = floatVector(w, 4);
  ASSERT_TRUE(at && vec4);
  ASSERT_TRUE(vgpu::vm::Program::load(w, {.validate = false}).ok());
  w[at + 1] = vec4;  // (t * 2.0).x typed as a vec4: four components copied from the one
  auto r = vgpu::vm::Program::load(w, {.validate = false});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("OpCompositeExtract: the result has 4 components, not 1"), std::string::npos) << r.error;
}

TEST(VmRobust, ACrossProductOfFourComponentsIsRefused) {
  auto c = vgpu::frontend::compile(vgpu::frontend::Stage::Fragment,
                                   {{"f.frag", "uniform vec3 a, b;\nvoid main() { gl_FragColor = vec4(cross(a, b), 1.0); }\n"}});
  ASSERT_TRUE(c.ok()) << c.log();
  std::vector<uint32_t> w = c.shader->spirv;
  size_t at = firstOf(w, 12 /* OpExtInst */);
  uint32_t vec4 = floatVector(w, 4);
  ASSERT_TRUE(at && vec4);
  ASSERT_EQ(w[at + 4], 68u);  // GLSLstd450Cross
  ASSERT_TRUE(vgpu::vm::Program::load(w, {.validate = false}).ok());
  w[at + 1] = vec4;  // the operands stay vec3s: the generic check passes them (4 >= 3 is what it needs of the result)
  auto r = vgpu::vm::Program::load(w, {.validate = false});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("the result type has 4 components, not the 3 of a cross product"), std::string::npos) << r.error;
}

TEST(VmRobust, ACallWhoseArgumentOrResultIsOfAnotherSizeIsRefused) {
  auto c = vgpu::frontend::compile(vgpu::frontend::Stage::Fragment,
                                   {{"f.frag", "uniform float a; uniform vec4 b;\n"
                                               "float f(float x) { return x * 3.0; }\n"
                                               "void main() { gl_FragColor = b * f(a); }\n"}});
  ASSERT_TRUE(c.ok()) << c.log();
  const std::vector<uint32_t>& w = c.shader->spirv;
  size_t call = firstOf(w, 57 /* OpFunctionCall */), ret = firstOf(w, 254 /* OpReturnValue */);
  uint32_t vec4 = floatVector(w, 4);
  ASSERT_TRUE(call && ret && vec4);
  ASSERT_TRUE(vgpu::vm::Program::load(w, {.validate = false}).ok());
  // glslang passes f's argument through a Function variable: the call's operand is a pointer
  // to a float. Typed as the result of a vec4 (OpLoad of b), the result is checked first.
  std::vector<uint32_t> res = w;
  res[call + 1] = vec4;  // f(a) typed as a vec4
  auto r = vgpu::vm::Program::load(res, {.validate = false});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("OpFunctionCall: the result has 4 components, the callee returns 1"), std::string::npos) << r.error;
  // return b (a vec4) from a float function
  std::vector<uint32_t> rv = w;
  size_t load = 0;
  for (size_t i = 5; i < w.size(); i += w[i] >> 16)
    if ((w[i] & 0xffff) == 61 /* OpLoad */ && w[i + 1] == vec4) load = i;
  ASSERT_TRUE(load);
  rv[ret + 1] = w[load + 2];
  r = vgpu::vm::Program::load(rv, {.validate = false});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("OpReturnValue: the returned value has 4 components, the function's type 1"), std::string::npos)
      << r.error;
}

TEST(VmRobust, AMatrixTimesAVectorOfAnotherSizeIsRefused) {
  auto c = vgpu::frontend::compile(vgpu::frontend::Stage::Fragment,
                                   {{"f.frag", "uniform mat4 m; uniform vec4 v; uniform vec3 u;\n"
                                               "void main() { gl_FragColor = m * v + vec4(u, 1.0); }\n"}});
  ASSERT_TRUE(c.ok()) << c.log();
  std::vector<uint32_t> w = c.shader->spirv;
  size_t mv = firstOf(w, 145 /* OpMatrixTimesVector */);
  uint32_t vec3 = floatVector(w, 3);
  size_t load3 = 0;
  for (size_t i = 5; i < w.size(); i += w[i] >> 16)
    if ((w[i] & 0xffff) == 61 /* OpLoad */ && w[i + 1] == vec3) load3 = i;
  ASSERT_TRUE(mv && load3);
  ASSERT_TRUE(vgpu::vm::Program::load(w, {.validate = false}).ok());
  w[mv + 4] = w[load3 + 2];  // m * u: a mat4 times a vec3
  auto r = vgpu::vm::Program::load(w, {.validate = false});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("OpMatrixTimesVector: the vector has 3 components, not 4"), std::string::npos) << r.error;
}

TEST(VmRobust, MutatedModulesNeverCrash) {
  uint32_t seed = 99;
  auto rnd = [&](uint32_t n) {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) % n;
  };
  int loaded = 0, total = 0;
  for (const char* src : kShaders) {
    bool vs = std::string(src).find("gl_Position") != std::string::npos;
    auto c = vgpu::frontend::compile(vs ? vgpu::frontend::Stage::Vertex : vgpu::frontend::Stage::Fragment, {{"m.glsl", src}});
    ASSERT_TRUE(c.ok()) << c.log();
    const auto& base = c.shader->spirv;
    for (int k = 0; k < 1500; k++) {
      std::vector<uint32_t> w = base;
      int edits = 1 + int(rnd(3));
      for (int e = 0; e < edits; e++) {
        size_t at = 5 + rnd(uint32_t(w.size() - 5));
        switch (rnd(4)) {
          case 0: w[at] = rnd(w[3] + 2); break;             // another id
          case 1: w[at] ^= 1u << rnd(32); break;            // a bit flip
          case 2: w.resize(at); break;                      // truncation
          default: w[at] = (w[at] & 0xffff0000u) | rnd(400); // another opcode
        }
        if (w.size() <= 5) break;
      }
      total++;
      auto r = vgpu::vm::Program::load(w);
      if (!r.ok()) {
        EXPECT_FALSE(r.error.empty());
        continue;
      }
      loaded++;
      vgpu::vm::Executor ex(r.program);
      NullEnv env;
      ex.setEnvironment(&env);
      ex.setBudget(1u << 20);
      ex.run(vgpu::vm::kAllLanes);
    }
  }
  std::printf("mutated modules: %d, still valid and run: %d\n", total, loaded);
  EXPECT_GT(total, 0);
}

TEST(VmRobust, SpecializationConstants) {
  // GLSL 1.x has none; ARB_gl_spirv modules do. glslangValidator makes one.
  const char* src =
      "#version 450\n"
      "layout(constant_id = 3) const int N = 4;\n"
      "layout(constant_id = 4) const bool B = true;\n"
      "const int M = N * 3 + 1;\n"
      "layout(location=0) in float k;\n"
      "layout(location=0) out vec4 color;\n"
      "void main() {\n"
      "  float arr[M];\n"
      "  for (int i = 0; i < M; i++) arr[i] = float(i) * 2.0;\n"
      "  color = vec4(float(M), arr[int(k)], B ? 1.0 : 0.0, float(N));\n"
      "}\n";
  std::vector<uint32_t> words;
  if (!validatorSpirv(src, "-G", "vm_sc", &words)) VGPU_MISSING_DEPENDENCY("glslangValidator unavailable");
  auto r = vgpu::vm::Program::load(words);
  ASSERT_TRUE(r.ok()) << r.error;
  vgpu::vm::Executor ex(r.program);
  std::vector<float> k(kLanes), out(4 * kLanes);
  for (int l = 0; l < kLanes; l++) k[l] = float(l % 20);
  ex.bindInput(r.program->findVariable("k", vgpu::vm::Storage::Input), k.data());
  ex.bindOutput(r.program->findVariable("color", vgpu::vm::Storage::Output), out.data());
  auto res = ex.run(vgpu::vm::kAllLanes);
  ASSERT_TRUE(res.ok) << res.error;
  for (int l = 0; l < kLanes; l++) {
    EXPECT_FLOAT_EQ(out[l], 13.0f);
    EXPECT_FLOAT_EQ(out[kLanes + l], 2.0f * float(std::min(l % 20, 12)));  // clamped index
    EXPECT_FLOAT_EQ(out[2 * kLanes + l], 1.0f);
    EXPECT_FLOAT_EQ(out[3 * kLanes + l], 4.0f);
  }
}
