// vgpu glslparsertest FILE pass|fail [GLSL_VERSION] [--check-link] [EXTENSION...]
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "commands.h"
#include "vgpu/tools.h"

namespace vgpu::cli {

int glslparsertest(int argc, char** argv) {
  const char* usage =
      "usage: vgpu glslparsertest FILE.vert|FILE.frag pass|fail [GLSL_VERSION] [--check-link] [EXTENSION...]\n"
      "  piglit's glslparsertest on vgpu: compiles the file as one unit (and links it alone with\n"
      "  --check-link) and prints piglit's result line: pass when the compiler's verdict is the\n"
      "  expected one. A GLSL version above 1.20 or a required extension is a skip (exit status 77).\n";
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "-h") || !std::strcmp(argv[i], "--help")) {
      std::cout << usage;
      return 0;
    }
    args.push_back(argv[i]);
  }
  return runParserTest(args, std::cout);
}

}  // namespace vgpu::cli
