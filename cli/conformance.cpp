// vgpu conformance [--backend vgpu|mesa] [-j N] [--list FILE] [--root DIR] [--expectations FILE]
//                  [--json OUT] [--timeout S] [--filter TEXT]... [--update-expectations] [--no-progress]
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "commands.h"
#include "vgpu/runtime.h"

namespace vgpu::cli {

int conformance(int argc, char** argv) {
  const char* usage =
      "usage: vgpu conformance [options]\n"
      "  Runs the piglit corpus (conformance/expectations.tsv by default), each test in its own process.\n"
      "  --backend vgpu|mesa     the device (default vgpu)\n"
      "  -j N                    tests run at once (default: one per core)\n"
      "  --list FILE             tests to run: paths in the first column of a TSV\n"
      "  --root DIR              piglit's directory (default /usr/lib/x86_64-linux-gnu/piglit, or $VGPU_PIGLIT_DIR)\n"
      "  --expectations FILE     expected results (path, mesa, vgpu)\n"
      "  --json OUT              write a JSON report of every test\n"
      "  --timeout S             seconds a test may take (default 60)\n"
      "  --filter TEXT           only tests whose path contains TEXT (repeatable)\n"
      "  --update-expectations   write this run's results into the backend's column\n"
      "  --progress / --no-progress  the progress bar (default: on a terminal)\n"
      "  Last line: N passed, N warned, N failed, N skipped. Exit status 1 when a test expected to pass did not.\n";
  ConformanceOptions o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&](std::string* dst) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "vgpu conformance: %s needs a value\n", a.c_str());
        return false;
      }
      *dst = argv[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") {
      std::fputs(usage, stdout);
      return 0;
    } else if (a == "--backend") {
      if (!value(&o.backend)) return 2;
    } else if (a == "-j" || a.rfind("-j", 0) == 0) {
      if (a == "-j") {
        if (!value(&v)) return 2;
      } else {
        v = a.substr(2);
      }
      o.jobs = std::atoi(v.c_str());
      if (o.jobs <= 0) {
        std::fprintf(stderr, "vgpu conformance: -j takes a positive number\n");
        return 2;
      }
    } else if (a == "--list") {
      if (!value(&o.list)) return 2;
    } else if (a == "--root") {
      if (!value(&o.root)) return 2;
    } else if (a == "--expectations") {
      if (!value(&o.expectations)) return 2;
    } else if (a == "--json") {
      if (!value(&o.jsonPath)) return 2;
    } else if (a == "--timeout") {
      if (!value(&v)) return 2;
      o.timeoutSeconds = std::atof(v.c_str());
      if (o.timeoutSeconds <= 0) {
        std::fprintf(stderr, "vgpu conformance: --timeout takes a positive number of seconds\n");
        return 2;
      }
    } else if (a == "--filter") {
      if (!value(&v)) return 2;
      o.filters.push_back(v);
    } else if (a == "--update-expectations") {
      o.updateExpectations = true;
    } else if (a == "--progress") {
      o.progress = 1;
    } else if (a == "--no-progress") {
      o.progress = 0;
    } else {
      std::fprintf(stderr, "vgpu conformance: unknown argument '%s'\n%s", a.c_str(), usage);
      return 2;
    }
  }
  if (o.backend != "vgpu" && o.backend != "mesa") {
    std::fprintf(stderr, "vgpu conformance: unknown backend '%s' (vgpu or mesa)\n", o.backend.c_str());
    return 2;
  }
  return runConformance(o, std::cout);
}

}  // namespace vgpu::cli
