// vgpu run FILE.shader_test [--backend vgpu|mesa] [--png OUT.png]
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "commands.h"
#include "vgpu/runtime.h"

namespace vgpu::cli {

int run(int argc, char** argv) {
  const char* usage =
      "usage: vgpu run FILE.shader_test [--backend vgpu|mesa] [--png OUT.png]\n"
      "  Runs a piglit shader_test as Mesa's shader_runner does. Exit status: 0 pass, 77 skip, 1 fail.\n";
  RunOptions options;
  std::string path;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(usage, stdout);
      return 0;
    } else if ((a == "--backend" || a == "--png") && i + 1 < argc) {
      (a == "--backend" ? options.backend : options.pngPath) = argv[++i];
    } else if (a.rfind("--backend=", 0) == 0) {
      options.backend = a.substr(10);
    } else if (a.rfind("--png=", 0) == 0) {
      options.pngPath = a.substr(6);
    } else if (a == "-auto" || a == "-fbo") {
      // shader_runner's flags: vgpu always runs unattended into a framebuffer object.
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "vgpu run: unknown option '%s'\n%s", a.c_str(), usage);
      return 2;
    } else if (path.empty()) {
      path = a;
    } else {
      std::fprintf(stderr, "vgpu run: one test file at a time\n%s", usage);
      return 2;
    }
  }
  if (path.empty()) {
    std::fputs(usage, stderr);
    return 2;
  }
  return runShaderTest(path, options, std::cout);
}

}  // namespace vgpu::cli
