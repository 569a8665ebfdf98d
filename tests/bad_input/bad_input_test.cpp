// Inputs the fuzzers of tests/fuzz/ found a fault with, run the way the normal build runs them:
// SPIR-V (spirv/*.spv) through the VM loader with and without SPIRV-Tools' validator, GLSL
// (glsl/*.vert, *.frag) through the frontend; what loads is run once under the instruction
// budget. None may crash (the sanitized build checks memory too); each refusal has a message.
#include <gtest/gtest.h>
#include <vgpu/frontend.h>
#include <vgpu/vm.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
namespace vm = vgpu::vm;
namespace fe = vgpu::frontend;

namespace {

std::string readFile(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

class ZeroTextures : public vm::Environment {
 public:
  void texture(const vm::TextureRequest& r) override { std::memset(r.result, 0, sizeof(uint32_t) * 4 * vm::kLanes); }
};

// Runs a loaded program over one batch; a stopped run names its reason.
void runOnce(const std::shared_ptr<const vm::Program>& p) {
  vm::Executor ex(p);
  ZeroTextures env;
  ex.setEnvironment(&env);
  ex.setBudget(1u << 20);
  vm::RunResult r = ex.run(vm::kAllLanes);
  if (!r.ok) {
    EXPECT_FALSE(r.error.empty());
  }
}

std::vector<fs::path> inputs(const char* sub, std::initializer_list<const char*> exts) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(VGPU_BAD_INPUT_DIR) / sub))
    for (const char* x : exts)
      if (e.path().extension() == x) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(BadInput, SpirvIsRefusedOrRuns) {
  auto files = inputs("spirv", {".spv"});
  ASSERT_FALSE(files.empty());
  for (const fs::path& p : files) {
    SCOPED_TRACE(p.filename().string());
    std::string bytes = readFile(p);
    std::vector<uint32_t> words(bytes.size() / 4);
    std::memcpy(words.data(), bytes.data(), words.size() * 4);
    for (bool validate : {true, false}) {
      vm::LoadOptions o;
      o.validate = validate;
      vm::LoadResult r = vm::Program::load(words, o);
      if (!r.ok()) {
        EXPECT_FALSE(r.error.empty());
        continue;
      }
      runOnce(r.program);
    }
  }
}

TEST(BadInput, GlslIsRefusedWithAMessageOrRuns) {
  auto files = inputs("glsl", {".vert", ".frag"});
  ASSERT_FALSE(files.empty());
  for (const fs::path& p : files) {
    SCOPED_TRACE(p.filename().string());
    fe::Stage stage = p.extension() == ".vert" ? fe::Stage::Vertex : fe::Stage::Fragment;
    fe::CompileResult r = fe::compile(stage, {{p.filename().string(), readFile(p)}});
    if (!r.ok()) {
      EXPECT_FALSE(r.diagnostics.empty());
      continue;
    }
    vm::LoadOptions o;
    o.validate = false;
    vm::LoadResult lr = vm::Program::load(r.shader->spirv, o);
    if (!lr.ok()) {
      EXPECT_FALSE(lr.error.empty());
      continue;
    }
    runOnce(lr.program);
  }
}

// The budget stops a runaway loop in every execution tier (the baseline and AVX2 handler builds,
// each plain and under a debug hook), on a batch with one active lane as soon as on a full one:
// a block costs the batch's width.
TEST(BadInput, BudgetStopsALoopOnOneLaneInEveryTier) {
  fe::CompileResult c = fe::compile(fe::Stage::Fragment, {{"loop.frag", "uniform float stop;\nvoid main() {\n"
                                                                         "  float x = 0.0;\n  while (x >= stop) x += 1.0;\n"
                                                                         "  gl_FragColor = vec4(x);\n}\n"}});
  ASSERT_TRUE(c.ok()) << c.log();
  for (vm::Isa isa : {vm::Isa::Baseline, vm::Isa::Avx2, vm::Isa::Avx512}) {
    for (bool debug : {false, true}) {
      SCOPED_TRACE(std::string(isa == vm::Isa::Baseline ? "baseline" : isa == vm::Isa::Avx2 ? "avx2" : "avx512") +
                   (debug ? ", debug hook" : ""));
      vm::LoadOptions o;
      o.validate = false;
      o.isa = isa;
      vm::LoadResult lr = vm::Program::load(c.shader->spirv, o);
      ASSERT_TRUE(lr.ok()) << lr.error;
      vm::Executor ex(lr.program);
      ZeroTextures env;
      ex.setEnvironment(&env);
      const uint64_t budget = 64 * 100000;
      ex.setBudget(budget);
      vm::TraceRecorder trace(1000);
      vm::RunResult r = ex.run(0xf, 0xe, debug ? &trace : nullptr);  // one quad, one lane not a helper
      EXPECT_FALSE(r.ok);
      EXPECT_NE(r.error.find("loop.frag:4: error: instruction budget exceeded"), std::string::npos) << r.error;
      EXPECT_EQ(ex.budgetUsed(), budget);
    }
  }
}
