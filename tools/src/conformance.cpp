// vgpu conformance: the piglit corpus, each test in its own process ("vgpu run" for a
// shader_test, a glslparsertest for a compiler test), -j N at a time.
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <thread>

#include "vgpu/json.h"
#include "expectations.h"
#include "glslparser.h"
#include "subprocess.h"
#include "vgpu/tools.h"

#ifndef VGPU_SOURCE_DIR
#define VGPU_SOURCE_DIR "."
#endif

namespace vgpu {
namespace {

using tools::TestRun;

// The exit status "vgpu run" gives each result (see runShaderTest).
int exitStatusOf(const std::string& result) {
  if (result == "pass" || result == "warn") return 0;
  if (result == "skip") return 77;
  return 1;
}

// A test's result from its PIGLIT: line and its exit status: a signal, no PIGLIT: line, or an
// exit status that disagrees with the line (a pass that then exits 1, as a sanitizer report or a
// failing exit handler makes it) is a crash.
std::string classify(const tools::ChildResult& r, std::string* note) {
  if (r.timedOut) return "timeout";
  if (r.signal) {
    *note = "ended by signal " + std::to_string(r.signal);
    return "crash";
  }
  const std::string key = "PIGLIT: {\"result\": \"";
  size_t at = r.output.rfind(key);
  if (at == std::string::npos) {
    *note = "no PIGLIT: result line (exit status " + std::to_string(r.exitCode) + ")";
    return "crash";
  }
  size_t end = r.output.find('"', at + key.size());
  std::string res = r.output.substr(at + key.size(), end - at - key.size());
  if (res != "pass" && res != "fail" && res != "skip" && res != "warn") {
    *note = "unknown result '" + res + "'";
    return "crash";
  }
  if (r.exitCode != exitStatusOf(res)) {
    *note = "reported " + res + " but exited with status " + std::to_string(r.exitCode);
    return "crash";
  }
  return res;
}

// piglit's "warn" (a probe that allows a miss) is counted on its own, not as a pass.
bool passed(const std::string& r) { return r == "pass"; }

std::string directoryOf(const std::string& path) {
  // Four components name a part of the corpus: generated_tests/spec/glsl-1.10/execution.
  size_t pos = 0;
  for (int i = 0; i < 4; ++i) {
    size_t next = path.find('/', pos);
    if (next == std::string::npos || path.find('/', next + 1) == std::string::npos) return path.substr(0, next);
    pos = next + 1;
  }
  return path.substr(0, pos - 1);
}


// The process that runs one test: a shader_test through `vgpu run`, a glslparser test
// (.vert, .frag) through vgpu's glslparsertest or Mesa's (piglit's bin/glslparsertest on EGL).
bool commandFor(const std::string& test, const std::string& root, const std::string& exe,
                const std::string& backend, std::vector<std::string>* argv, std::string* error) {
  const std::string path = root + "/" + test;
  auto endsWith = [&](const char* s) {
    std::string x = s;
    return test.size() >= x.size() && test.compare(test.size() - x.size(), x.size(), x) == 0;
  };
  if (!endsWith(".vert") && !endsWith(".frag")) {
    *argv = {exe, "run", path, "--backend", backend};
    return true;
  }
  tools::ParserTestConfig config;
  if (!tools::readParserTestConfig(path, &config, error)) return false;
  if (backend == "mesa") *argv = {root + "/bin/glslparsertest"};
  else *argv = {exe, "glslparsertest"};
  for (const std::string& a : tools::parserTestArguments(path, config)) argv->push_back(a);
  return true;
}

std::string selfExecutable() {
  char buf[4096];
  ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "vgpu";
  buf[n] = '\0';
  return buf;
}

void drawProgress(size_t done, size_t total, int pass, int fail, int skip, double elapsed) {
  const int width = 30;
  int filled = total ? static_cast<int>(width * done / total) : width;
  double eta = done ? elapsed / done * (total - done) : 0;
  std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu  pass %d  fail %d  skip %d  %.0fs left ", filled,
               "##############################", width - filled, "", done, total, pass, fail, skip, eta);
  std::fflush(stderr);
}

bool writeJson(const std::string& path, const ConformanceOptions& o, const std::vector<TestRun>& runs,
               const std::map<std::string, int>& totals, double seconds, std::string* error) {
  std::ofstream f(path);
  if (!f) {
    *error = path + ": cannot write the JSON report";
    return false;
  }
  f << "{\n  \"backend\": " << jsonQuote(o.backend) << ",\n  \"seconds\": " << seconds << ",\n  \"totals\": {";
  bool first = true;
  for (auto& [k, v] : totals) {
    f << (first ? "" : ", ") << "\"" << k << "\": " << v;
    first = false;
  }
  f << "},\n  \"tests\": [\n";
  for (size_t i = 0; i < runs.size(); ++i) {
    const TestRun& r = runs[i];
    f << "    {\"path\": " << jsonQuote(r.path) << ", \"result\": \"" << r.result << "\", \"expected\": \""
      << r.expected << "\", \"seconds\": " << r.seconds;
    if (!passed(r.result)) f << ", \"output\": " << jsonQuote(r.output);
    f << "}" << (i + 1 < runs.size() ? "," : "") << "\n";
  }
  f << "  ]\n}\n";
  if (!f.flush()) {
    *error = path + ": cannot write the JSON report";
    return false;
  }
  return true;
}

}  // namespace

int runConformance(const ConformanceOptions& o, std::ostream& out) {
  const std::string expectationsPath =
      o.expectations.empty() ? std::string(VGPU_SOURCE_DIR) + "/conformance/expectations.tsv" : o.expectations;
  std::string root = o.root;
  if (root.empty()) {
    const char* env = std::getenv("VGPU_PIGLIT_DIR");
    root = env && *env ? env : "/usr/lib/x86_64-linux-gnu/piglit";
  }
  const std::string exe = o.executable.empty() ? selfExecutable() : o.executable;
  std::string err;

  tools::Expectations exp;
  bool haveExpectations = readExpectations(expectationsPath, &exp, &err);
  if (!haveExpectations && (o.list.empty() || o.updateExpectations || !o.expectations.empty())) {
    out << "vgpu conformance: " << err << "\n";
    return 2;
  }
  std::vector<std::string> tests;
  if (!o.list.empty()) {
    if (!tools::readTestList(o.list, &tests, &err)) {
      out << "vgpu conformance: " << err << "\n";
      return 2;
    }
  } else {
    tests = exp.order;
  }
  if (!o.filters.empty()) {
    std::vector<std::string> kept;
    for (const std::string& t : tests)
      for (const std::string& f : o.filters)
        if (t.find(f) != std::string::npos) {
          kept.push_back(t);
          break;
        }
    tests.swap(kept);
  }
  if (tests.empty()) {
    out << "vgpu conformance: no tests to run\n";
    return 2;
  }
  if (access((root + "/" + tests[0]).c_str(), R_OK) != 0) {
    out << "vgpu conformance: " << root << "/" << tests[0]
        << " is not readable: give piglit's directory with --root (Debian's piglit package installs it in "
           "/usr/lib/x86_64-linux-gnu/piglit)\n";
    return 2;
  }
  // piglit's own glslparsertest (the mesa backend of the compiler tests) runs on EGL.
  setenv("PIGLIT_PLATFORM", "surfaceless_egl", 0);
  int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool progress = o.progress == 1 || (o.progress == -1 && isatty(STDERR_FILENO));
  out << "vgpu conformance: " << tests.size() << " tests on the " << o.backend << " backend, " << jobs
      << " at a time, from " << root << "\n";
  out.flush();

  std::vector<TestRun> runs(tests.size());
  struct Slot {
    tools::Child child;
    size_t index;
  };
  std::vector<Slot> running;
  size_t next = 0, done = 0;
  int npass = 0, nwarn = 0, nfail = 0, nskip = 0;
  const double start = tools::monotonicSeconds();
  auto record = [&](Slot& s) {
    tools::ChildResult r = s.child.finish();
    TestRun& t = runs[s.index];
    t.path = tests[s.index];
    std::string note;
    t.result = classify(r, &note);
    t.output = std::move(r.output);
    if (!note.empty()) t.output += "vgpu conformance: " + note + "\n";
    t.seconds = r.seconds;
    t.expected = exp.expected(t.path, o.backend);
    if (passed(t.result)) ++npass;
    else if (t.result == "warn") ++nwarn;
    else if (t.result == "skip") ++nskip;
    else ++nfail;
    ++done;
  };
  while (done < tests.size()) {
    while (static_cast<int>(running.size()) < jobs && next < tests.size()) {
      Slot s;
      s.index = next++;
      std::vector<std::string> argv;
      if (!commandFor(tests[s.index], root, exe, o.backend, &argv, &err)) {
        // A glslparser test whose [config] cannot be read fails on its own.
        runs[s.index] = {tests[s.index], "fail", exp.expected(tests[s.index], o.backend), err + "\n", 0};
        ++nfail;
        ++done;
        continue;
      }
      if (!s.child.start(argv, o.timeoutSeconds, &err)) {
        out << "vgpu conformance: cannot start a test: " << err << "\n";
        return 2;
      }
      running.push_back(std::move(s));
    }
    std::vector<pollfd> fds;
    for (Slot& s : running) fds.push_back({s.child.fd(), POLLIN, 0});
    poll(fds.data(), fds.size(), 100);
    for (size_t i = 0; i < running.size();) {
      bool open = running[i].child.drain();
      running[i].child.checkDeadline();
      if (!open) {
        record(running[i]);
        running.erase(running.begin() + static_cast<long>(i));
      } else {
        ++i;
      }
    }
    if (progress) drawProgress(done, tests.size(), npass, nfail, nskip, tools::monotonicSeconds() - start);
  }
  const double seconds = tools::monotonicSeconds() - start;
  if (progress) std::fprintf(stderr, "\r%*s\r", 100, "");

  // Summary by directory.
  std::map<std::string, std::map<std::string, int>> byDir;
  std::map<std::string, int> totals;
  for (const TestRun& r : runs) {
    byDir[directoryOf(r.path)][r.result]++;
    totals[r.result]++;
  }
  char line[256];
  std::snprintf(line, sizeof line, "\n%-56s %6s %5s %5s %5s %6s %8s %6s\n", "directory", "pass", "warn", "fail", "skip",
                "crash", "timeout", "total");
  out << line;
  for (auto& [dir, counts] : byDir) {
    int total = 0;
    for (auto& kv : counts) total += kv.second;
    std::snprintf(line, sizeof line, "%-56s %6d %5d %5d %5d %6d %8d %6d\n", dir.c_str(), counts["pass"],
                  counts["warn"], counts["fail"], counts["skip"], counts["crash"], counts["timeout"], total);
    out << line;
  }

  // What differs from the expectations: any change of result fails the run, an unexpected pass
  // as much as a regression (the file must not go stale), and so does a test without an expected
  // result for this backend; --update-expectations is the one way to accept a change.
  size_t differences = tools::reportDifferences(runs, o.backend, out);
  std::snprintf(line, sizeof line, "\n%.1f s with -j%d\n", seconds, jobs);
  out << line;

  if (!o.jsonPath.empty() && !writeJson(o.jsonPath, o, runs, totals, seconds, &err)) out << err << "\n";
  if (o.updateExpectations) {
    for (const TestRun& r : runs) {
      if (!exp.byPath.count(r.path)) {
        exp.order.push_back(r.path);
        exp.byPath[r.path] = {"-", "-"};
      }
      (o.backend == "mesa" ? exp.byPath[r.path].mesa : exp.byPath[r.path].vgpu) = r.result;
    }
    if (!writeExpectations(expectationsPath, exp, &err)) {
      out << err << "\n";
      return 2;
    }
    out << "updated the " << o.backend << " column of " << expectationsPath << "\n";
    differences = 0;
  }
  out << npass << " passed, " << nwarn << " warned, " << nfail << " failed, " << nskip << " skipped\n";
  out.flush();
  return differences == 0 ? 0 : 1;
}

}  // namespace vgpu
