// vgpu run FILE.shader_test [--backend vgpu|mesa] [--png OUT.png]
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "args.h"
#include "commands.h"
#include "vgpu/shader_test.h"

namespace vgpu::cli {

int run(int argc, char** argv) {
  const char* usage =
      "usage: vgpu run FILE.shader_test [--backend vgpu|mesa] [--png OUT.png]\n"
      "  Runs a piglit shader_test as Mesa's shader_runner does. Exit status: 0 pass, 77 skip, 1 fail.\n";
  RunOptions options;
  std::string path;
  Args args("run", argc, argv, usage);
  while (args.next()) {
    if (args.help()) return 0;
    if (args.value("--backend", &options.backend) || args.value("--png", &options.pngPath)) continue;
    if (args.is("-auto") || args.is("-fbo")) {
      // shader_runner's flags: vgpu always runs unattended into a framebuffer object.
    } else if (args.operand() && path.empty()) {
      path = args.arg();
    } else if (args.operand()) {
      args.fail("one test file at a time", true);
    } else {
      args.unknown();
    }
  }
  if (args.failed()) return 2;
  if (path.empty()) return args.usageError();
  return runShaderTest(path, options, std::cout);
}

}  // namespace vgpu::cli
