// vgpu conformance [--backend vgpu|mesa] [-j N] [--list FILE] [--root DIR] [--expectations FILE]
//                  [--json OUT] [--timeout S] [--filter TEXT]... [--update-expectations] [--no-progress]
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "args.h"
#include "commands.h"
#include "vgpu/tools.h"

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
      "  Last line: N passed, N warned, N failed, N skipped. Exit status 1 when any test's result differs\n"
      "  from its expectation (a regression, another change, an unexpected pass, a test without one);\n"
      "  --update-expectations accepts the run's results (exit status 0 once written).\n";
  ConformanceOptions o;
  Args args("conformance", argc, argv, usage);
  while (args.next()) {
    std::string v;
    if (args.help()) return 0;
    if (args.value("--backend", &o.backend) || args.integer("-j", 1, &o.jobs) || args.value("--list", &o.list) ||
        args.value("--root", &o.root) || args.value("--expectations", &o.expectations) ||
        args.value("--json", &o.jsonPath))
      continue;
    if (args.value("--timeout", &v)) {
      char* end = nullptr;
      o.timeoutSeconds = std::strtod(v.c_str(), &end);
      if (!args.failed() && (v.empty() || *end || !(o.timeoutSeconds > 0)))
        args.fail("--timeout takes a positive number of seconds, not '" + v + "'");
    } else if (args.value("--filter", &v)) {
      o.filters.push_back(v);
    } else if (args.is("--update-expectations")) {
      o.updateExpectations = true;
    } else if (args.is("--progress") || args.is("--no-progress")) {
      o.progress = args.is("--progress") ? 1 : 0;
    } else {
      args.unknown();
    }
  }
  if (args.failed()) return 2;
  if (o.backend != "vgpu" && o.backend != "mesa") {
    std::fprintf(stderr, "vgpu conformance: unknown backend '%s' (vgpu or mesa)\n", o.backend.c_str());
    return 2;
  }
  return runConformance(o, std::cout);
}

}  // namespace vgpu::cli
