// Coverage over the piglit GLSL 1.10/1.20 corpus: every stage that the frontend
// compiles must load into the VM without an "unsupported" error.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "vgpu/frontend.h"
#include "vgpu/vm.h"

namespace {

const char* kPiglit = "/usr/lib/x86_64-linux-gnu/piglit";
const char* kList = VGPU_CONFORMANCE_LIST;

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

}  // namespace

TEST(VmCorpus, EveryCompiledStageLoads) {
  std::ifstream list(kList);
  if (!list || !std::ifstream(std::string(kPiglit) + "/generated_tests/spec/glsl-1.10/execution/built-in-functions/fs-abs-float.shader_test"))
    GTEST_SKIP() << "piglit corpus not installed (" << kPiglit << ", " << kList << ")";
  std::string line;
  std::map<std::string, int> unsupported;
  std::map<std::string, std::string> example;
  int files = 0, stages = 0, compiled = 0, loaded = 0, otherErrors = 0, crashed = 0;
  std::set<std::string> unsupportedStages;
  while (std::getline(list, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::string rel = line.substr(0, line.find('\t'));
    std::ifstream f(std::string(kPiglit) + "/" + rel);
    if (!f) continue;
    std::stringstream ss;
    ss << f.rdbuf();
    files++;
    Stages st = parseShaderTest(rel, ss.str());
    // glslang can crash on some inputs: each file is compiled in a child process
    // that reports one line per stage.
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      close(fds[0]);
      std::string report;
      for (int k = 0; k < 2; k++) {
        auto& srcs = k == 0 ? st.vs : st.fs;
        if (srcs.empty()) continue;
        vgpu::frontend::Options opt;
        opt.defaultVersion = st.version;
        auto c = vgpu::frontend::compile(k == 0 ? vgpu::frontend::Stage::Vertex : vgpu::frontend::Stage::Fragment, srcs, opt);
        if (!c.ok()) { report += "nocompile\n"; continue; }
        auto r = vgpu::vm::Program::load(c.shader->spirv);
        if (r.ok()) report += "loaded\n";
        else if (r.unsupported.empty()) report += "error " + r.error + "\n";
        else for (const std::string& u : r.unsupported) report += "unsupported " + u + "\n";
      }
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
    stages += int(!st.vs.empty()) + int(!st.fs.empty());
    if (!WIFEXITED(status)) {
      crashed++;
      std::printf("  frontend crashed on %s\n", rel.c_str());
    }
    std::istringstream rs(out);
    std::string l;
    bool stageDone = false;
    (void)stageDone;
    while (std::getline(rs, l)) {
      if (l == "nocompile") continue;
      if (l == "loaded") { compiled++; loaded++; continue; }
      if (l.rfind("error ", 0) == 0) {
        compiled++;
        otherErrors++;
        ADD_FAILURE() << rel << ": " << l.substr(6);
        continue;
      }
      if (l.rfind("unsupported ", 0) == 0) {
        std::string u = l.substr(12);
        unsupported[u]++;
        example.emplace(u, rel);
        unsupportedStages.insert(rel);
      }
    }
  }
  compiled += int(unsupportedStages.size());
  std::printf("corpus: %d files, %d stages, %d compiled, %d loaded, %d files with load errors, %d frontend crashes\n",
              files, stages, compiled, loaded, compiled - loaded, crashed);
  for (auto& [op, n] : unsupported) std::printf("  unsupported %-40s %5d  (e.g. %s)\n", op.c_str(), n, example[op].c_str());
  EXPECT_GT(files, 2000);
  EXPECT_TRUE(unsupported.empty());
  EXPECT_EQ(otherErrors, 0);
  EXPECT_EQ(compiled, loaded);
}
