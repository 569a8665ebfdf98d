// Coverage over the piglit GLSL 1.10/1.20 corpus: every stage must compile (but the few the
// frontend is known to reject, listed below) and every compiled stage must load into the VM
// without an "unsupported" error; a frontend crash on any file fails the test.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "dependencies.h"
#include "vgpu/frontend.h"
#include "vgpu/vm.h"

namespace {

const char* kList = VGPU_CONFORMANCE_LIST;

std::string piglitDir() {
  const char* env = std::getenv("VGPU_PIGLIT_DIR");
  return env && *env ? env : "/usr/lib/x86_64-linux-gnu/piglit";
}

// The stages (file:first line) the frontend does not compile today. A stage that stops
// compiling fails the test, and so does one of these that compiles again (the list must
// shrink with the fix).
const std::set<std::string> kKnownNotCompiling = {
#include "vm_corpus_nocompile.inc"
};

struct Stages {
  int version = 110;
  bool es = false;
  std::vector<vgpu::frontend::Source> vs, fs;
};

Stages parseShaderTest(const std::string& path, const std::string& text) {
  Stages st;
  std::istringstream in(text);
  std::string line, section;
  std::vector<vgpu::frontend::Source>* cur = nullptr;
  int lineNo = 0;
  while (std::getline(in, line)) {
    lineNo++;
    if (!line.empty() && line[0] == '[') {
      section = line.substr(1, line.find(']') - 1);
      cur = nullptr;
      if (section == "vertex shader") cur = &st.vs;
      else if (section == "fragment shader") cur = &st.fs;
      if (cur) cur->push_back({path, "", lineNo + 1});
      continue;
    }
    if (cur) {
      cur->back().text += line + "\n";
    } else if (section == "require") {
      auto p = line.find("GLSL");
      auto ge = line.find(">=");
      if (p != std::string::npos && ge != std::string::npos) {
        st.es = line.find("ES") != std::string::npos;
        double v = std::atof(line.c_str() + ge + 2);
        st.version = int(v * 100 + 0.5);
      }
    }
  }
  return st;
}

// One line per stage: "loaded NAME", "nocompile NAME", "error NAME: MESSAGE" or
// "unsupported NAME: OPCODE" (NAME is file:line of the stage's first line).
// Differential check of the handler builds: the stage runs on the reference (Baseline)
// and on every other build with the same random inputs, uniforms and texels, once on
// all lanes and once on a partial mask, and every output must be the same bits; so must
// the reference build run with a debug hook (the full code, every store, every block through
// the scheduler), without one (Module::fastCode and the entry function's trace) and loaded
// without the trace (LoadOptions::traceUniformFlow), with the same errors, killed lanes and
// budget used. Returns "" or what differs.
struct HashTextures : vgpu::vm::Environment {
  void texture(const vgpu::vm::TextureRequest& q) override {
    for (int l = 0; l < vgpu::vm::kLanes; l++) {
      if (!(q.mask >> l & 1)) continue;
      uint32_t h = 2166136261u ^ uint32_t(q.op);
      auto mix = [&](uint32_t v) { h = (h ^ v) * 16777619u; };
      for (int c = 0; c < q.coordComponents; c++) mix(q.coord ? std::bit_cast<uint32_t>(q.coord[c * 64 + l]) : uint32_t(q.icoord[c * 64 + l]));
      if (q.lod) mix(std::bit_cast<uint32_t>(q.lod[l]));
      if (q.dPdx) mix(std::bit_cast<uint32_t>(q.dPdx[l]) ^ std::bit_cast<uint32_t>(q.dPdy[l]));
      if (q.dref) mix(std::bit_cast<uint32_t>(q.dref[l]));
      for (int c = 0; c < 4; c++) {
        mix(uint32_t(c));
        q.result[c * 64 + l] = q.resultKind == vgpu::vm::ScalarKind::Float ? std::bit_cast<uint32_t>(float(h >> 8) / 16777216.0f) : h % 7;
      }
    }
  }
};

// A debug hook that lets every instruction run.
struct EveryStep : vgpu::vm::DebugHook {
  bool onInstruction(const vgpu::vm::DebugView&) override { return true; }
};

std::string runBuilds(const std::vector<uint32_t>& spirv) {
  using namespace vgpu::vm;
  std::vector<std::shared_ptr<const Program>> builds;
  std::vector<std::string> names;  // what differs from the reference (builds[0]) when build b's run does
  for (Isa isa : {Isa::Baseline, Isa::Avx2, Isa::Avx512}) {
    LoadResult r = Program::load(spirv, {.validate = false, .isa = isa});
    if (!r.ok()) return "does not load as a build of its own: " + r.error;
    if (r.program->isa() != isa) break;  // the CPU has not this build (nor a wider one)
    builds.push_back(r.program);
    names.push_back(isa == Isa::Avx512 ? "the AVX-512 build differs from the reference"
                    : isa == Isa::Avx2 ? "the AVX2 build differs from the reference"
                                       : "the reference");
  }
  // The reference build without the straight-line trace of the entry function's lane-uniform
  // start: every block goes through the scheduler.
  {
    LoadResult r = Program::load(spirv, {.validate = false, .isa = Isa::Baseline, .traceUniformFlow = false});
    if (!r.ok()) return "does not load without the trace: " + r.error;
    builds.push_back(r.program);
    names.push_back("the run without the trace differs from the run with it");
  }
  // The last run is the reference build with a debug hook: it executes every instruction and
  // block, where a run without one leaves out the stores nothing reads back and runs the trace.
  builds.push_back(builds[0]);
  names.push_back("the run with a debug hook (every store) differs from the run without");
  const Program& p = *builds[0];
  uint32_t seed = 12345;
  auto rnd = [&]() { return seed = seed * 1664525u + 1013904223u; };
  std::map<int, std::vector<uint32_t>> inputs, uniforms;
  for (size_t v = 0; v < p.variables().size(); v++) {
    const Variable& var = p.variables()[v];
    if (var.storage != Storage::Input && var.storage != Storage::Uniform) continue;
    uint32_t lanes = var.storage == Storage::Input ? kLanes : 1;
    std::vector<uint32_t>& words = (var.storage == Storage::Input ? inputs : uniforms)[int(v)];
    words.resize(size_t(var.scalars) * lanes);
    for (uint32_t s = 0; s < var.scalars; s++)
      for (uint32_t l = 0; l < lanes; l++) {
        uint32_t x = rnd() >> 8;
        uint32_t w;
        switch (var.kinds[s]) {
          case ScalarKind::Float: w = std::bit_cast<uint32_t>(float(int32_t(x % 2001) - 1000) / 250.0f); break;
          case ScalarKind::Bool: w = x & 1; break;
          default: w = var.storage == Storage::Uniform && var.type < p.types().size() &&
                               p.types()[var.type].kind == TypeInfo::Kind::SampledImage ? 0 : uint32_t(int32_t(x % 9) - 2);
        }
        words[size_t(s) * lanes + l] = w;
      }
  }
  std::string diff;
  for (LaneMask active : {kAllLanes, LaneMask(0x0ff00f0f0ff0f00full)}) {
    std::vector<std::vector<uint32_t>> outputs;
    std::vector<std::string> results;
    for (size_t b = 0; b < builds.size(); b++) {
      const auto& prog = builds[b];
      Executor ex(prog);
      HashTextures env;
      ex.setEnvironment(&env);
      ex.setBudget(uint64_t(1) << 22);
      for (auto& [v, w] : inputs) ex.bindInput(v, w.data());
      for (auto& [v, w] : uniforms) ex.bindUniform(v, w.data(), uint32_t(w.size()));
      EveryStep hook;
      RunResult rr = ex.run(active, 0, b + 1 == builds.size() ? &hook : nullptr);
      std::vector<uint32_t> out;
      for (size_t v = 0; v < p.variables().size(); v++) {
        if (p.variables()[v].storage != Storage::Output) continue;
        ValueRef val = ex.variableValue(int(v));
        for (uint32_t s = 0; s < val.scalars; s++)
          for (int l = 0; l < kLanes; l++) out.push_back(active >> l & 1 ? val.at(s, l) : 0);
      }
      outputs.push_back(std::move(out));
      results.push_back((rr.ok ? "ok" : rr.error) + " killed " + std::to_string(rr.killed) + " used " +
                        std::to_string(ex.budgetUsed()));
    }
    for (size_t b = 1; b < builds.size(); b++)
      if (outputs[b] != outputs[0] || results[b] != results[0])
        diff = names[b] + (active == kAllLanes ? "" : " (partial mask)") + ": " + results[0] + " / " + results[b];
  }
  return diff;
}

std::string compileAndLoad(const Stages& st) {
  std::string report;
  for (int k = 0; k < 2; k++) {
    auto& srcs = k == 0 ? st.vs : st.fs;
    if (srcs.empty()) continue;
    const std::string name = srcs[0].name + ":" + std::to_string(srcs[0].firstLine);
    vgpu::frontend::Options opt;
    opt.defaultVersion = st.version;
    auto c = vgpu::frontend::compile(k == 0 ? vgpu::frontend::Stage::Vertex : vgpu::frontend::Stage::Fragment, srcs, opt);
    if (!c.ok()) {
      report += "nocompile " + name + "\n";
      continue;
    }
    auto r = vgpu::vm::Program::load(c.shader->spirv);
    if (r.ok()) {
      report += "loaded " + name + "\n";
      std::string d = runBuilds(c.shader->spirv);
      if (!d.empty()) report += "differs " + name + ": " + d + "\n";
      else report += "compared " + name + "\n";
    }
    else if (r.unsupported.empty()) report += "error " + name + ": " + r.error + "\n";
    else
      for (const std::string& u : r.unsupported) report += "unsupported " + name + ": " + u + "\n";
  }
  return report;
}

struct Tally {
  int files = 0, stages = 0, loaded = 0, compared = 0;
  std::vector<std::string> differs;  // stages whose handler builds compute different bits
  std::vector<std::string> crashed, errors, notCompiling;
  std::map<std::string, std::vector<std::string>> unsupported;  // opcode -> stages
};

// Runs `stage` on each file's stages in a child process (glslang can crash on some inputs; a
// crash must end only that file's check) and gathers the reports.
Tally scanCorpus(const std::string& root, const std::vector<std::string>& files,
                 const std::function<std::string(const Stages&)>& stage) {
  Tally t;
  for (const std::string& rel : files) {
    std::ifstream f(root + "/" + rel);
    if (!f) {
      t.errors.push_back(rel + ": cannot read it");
      continue;
    }
    std::stringstream ss;
    ss << f.rdbuf();
    t.files++;
    Stages st = parseShaderTest(rel, ss.str());
    t.stages += int(!st.vs.empty()) + int(!st.fs.empty());
    std::fflush(stdout);
    int fds[2];
    if (pipe(fds) != 0) std::abort();
    pid_t pid = fork();
    if (pid < 0) std::abort();
    if (pid == 0) {
      close(fds[0]);
      std::string report = stage(st);
      size_t off = 0;
      while (off < report.size()) {
        ssize_t n = write(fds[1], report.data() + off, report.size() - off);
        if (n <= 0) break;
        off += size_t(n);
      }
      _exit(0);
    }
    close(fds[1]);
    std::string out;
    char buf[4096];
    for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) out.append(buf, size_t(n));
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) t.crashed.push_back(rel);
    std::istringstream rs(out);
    std::string l;
    while (std::getline(rs, l)) {
      size_t sp = l.find(' ');
      std::string kind = l.substr(0, sp), rest = l.substr(sp + 1);
      if (kind == "loaded") t.loaded++;
      else if (kind == "compared") t.compared++;
      else if (kind == "differs") t.differs.push_back(rest);
      else if (kind == "nocompile") t.notCompiling.push_back(rest);
      else if (kind == "error") t.errors.push_back(rest);
      else if (kind == "unsupported") {
        size_t colon = rest.rfind(": ");
        t.unsupported[rest.substr(colon + 2)].push_back(rest.substr(0, colon));
      }
    }
  }
  return t;
}

// What fails the check: crashes, load errors, unsupported instructions, a stage outside
// `knownNotCompiling` that does not compile, or one inside it that does.
std::vector<std::string> problems(const Tally& t, const std::set<std::string>& knownNotCompiling) {
  std::vector<std::string> p;
  for (const std::string& f : t.crashed) p.push_back("the frontend or the VM crashed on " + f);
  for (const std::string& e : t.errors) p.push_back("load error: " + e);
  for (const std::string& d : t.differs) p.push_back("runs differ: " + d);
  for (auto& [op, stages] : t.unsupported)
    p.push_back("unsupported " + op + " in " + std::to_string(stages.size()) + " stages (e.g. " + stages[0] + ")");
  std::set<std::string> failing(t.notCompiling.begin(), t.notCompiling.end());
  for (const std::string& s : failing)
    if (!knownNotCompiling.count(s)) p.push_back("no longer compiles: " + s);
  for (const std::string& s : knownNotCompiling)
    if (!failing.count(s)) p.push_back("compiles now (remove it from the known list): " + s);
  return p;
}

std::vector<std::string> corpusList() {
  std::ifstream list(kList);
  std::vector<std::string> files;
  std::string line;
  while (std::getline(list, line))
    if (!line.empty() && line[0] != '#') files.push_back(line.substr(0, line.find('\t')));
  return files;
}

}  // namespace

TEST(VmCorpus, EveryStageCompilesAndLoads) {
  const std::string root = piglitDir();
  std::vector<std::string> files = corpusList();
  if (files.empty()) VGPU_MISSING_DEPENDENCY("the corpus list " << kList << " is not readable");
  if (!std::ifstream(root + "/" + files[0])) VGPU_MISSING_DEPENDENCY("the piglit corpus is not in " << root);
  Tally t = scanCorpus(root, files, compileAndLoad);
  std::printf("corpus: %d files, %d stages, %zu not compiled, %d loaded, %zu load errors, %zu crashes; "
              "%d run on every handler build, without the trace and with a debug hook with the same bits, %zu differing\n", t.files, t.stages,
              t.notCompiling.size(), t.loaded, t.errors.size(), t.crashed.size(), t.compared, t.differs.size());
  EXPECT_EQ(size_t(t.files), files.size());
  // Every stage is accounted for: loaded, rejected by the frontend, or failed to load.
  size_t unsupportedStages = 0;
  for (auto& kv : t.unsupported) unsupportedStages += kv.second.size();
  EXPECT_LE(size_t(t.loaded) + t.notCompiling.size() + t.errors.size(), size_t(t.stages));
  EXPECT_GE(t.loaded + int(t.notCompiling.size()) + int(t.errors.size()) + int(unsupportedStages), t.stages);
  for (const std::string& p : problems(t, kKnownNotCompiling)) ADD_FAILURE() << p;
  // Where the CPU has AVX2, every loaded stage was run on both builds.
  if (__builtin_cpu_supports("avx2")) {
    EXPECT_EQ(size_t(t.compared) + t.differs.size(), size_t(t.loaded));
  }
}

// The check itself, on a corpus of three files: one whose compile crashes, one that no longer
// compiles, and one that loads.
TEST(VmCorpus, ACrashOrANewCompileFailureFailsTheCheck) {
  const std::string root = ::testing::TempDir() + "vgpu_corpus_check";
  std::system(("mkdir -p '" + root + "'").c_str());
  const std::string vs = "[vertex shader]\nvoid main() { gl_Position = gl_Vertex; }\n";
  std::ofstream(root + "/crash.shader_test") << vs << "[fragment shader]\n// CRASH\nvoid main() {}\n";
  std::ofstream(root + "/broken.shader_test") << vs << "[fragment shader]\nvoid main() { gl_FragColor = 1; }\n";
  std::ofstream(root + "/good.shader_test") << vs << "[fragment shader]\nvoid main() { gl_FragColor = vec4(1.0); }\n";
  auto crashing = [](const Stages& st) {
    if (!st.fs.empty() && st.fs[0].text.find("CRASH") != std::string::npos) std::abort();
    return compileAndLoad(st);
  };
  Tally t = scanCorpus(root, {"crash.shader_test", "broken.shader_test", "good.shader_test"}, crashing);
  EXPECT_EQ(t.files, 3);
  EXPECT_EQ(t.stages, 6);
  EXPECT_EQ(t.loaded, 3);  // broken's and good's vertex shaders, good's fragment shader
  EXPECT_EQ(t.crashed, std::vector<std::string>{"crash.shader_test"});
  EXPECT_EQ(t.notCompiling, std::vector<std::string>{"broken.shader_test:4"});
  std::vector<std::string> p = problems(t, {});
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], "the frontend or the VM crashed on crash.shader_test");
  EXPECT_EQ(p[1], "no longer compiles: broken.shader_test:4");
  // Known as not compiling, broken passes; a known stage that compiles is reported.
  p = problems(t, {"broken.shader_test:4", "good.shader_test:4"});
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[1], "compiles now (remove it from the known list): good.shader_test:4");
  std::system(("rm -rf '" + root + "'").c_str());
}
