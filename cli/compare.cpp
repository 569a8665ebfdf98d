// vgpu compare FILE.shader_test [--diff OUT.png] [--backends A,B]
#include <cstdio>
#include <iostream>
#include <string>

#include "commands.h"
#include "vgpu/runtime.h"

namespace vgpu::cli {

int compare(int argc, char** argv) {
  const char* usage =
      "usage: vgpu compare FILE.shader_test [--diff OUT.png] [--backends vgpu,mesa]\n"
      "  Renders the test with both backends; prints the largest channel difference, the number of\n"
      "  differing pixels and the PSNR; --diff writes first | second | difference side by side.\n"
      "  Exit status: 0 when the images agree within the test's tolerance, 1 when not, 2 on errors.\n";
  CompareOptions options;
  std::string path;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(usage, stdout);
      return 0;
    } else if (a == "--diff" && i + 1 < argc) {
      options.diffPath = argv[++i];
    } else if (a.rfind("--diff=", 0) == 0) {
      options.diffPath = a.substr(7);
    } else if (a == "--backends" && i + 1 < argc) {
      std::string b = argv[++i];
      size_t comma = b.find(',');
      if (comma == std::string::npos) {
        std::fprintf(stderr, "vgpu compare: --backends takes two names, like vgpu,mesa\n");
        return 2;
      }
      options.first = b.substr(0, comma);
      options.second = b.substr(comma + 1);
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "vgpu compare: unknown option '%s'\n%s", a.c_str(), usage);
      return 2;
    } else if (path.empty()) {
      path = a;
    } else {
      std::fprintf(stderr, "vgpu compare: one test file at a time\n%s", usage);
      return 2;
    }
  }
  if (path.empty()) {
    std::fputs(usage, stderr);
    return 2;
  }
  return compareShaderTest(path, options, std::cout);
}

}  // namespace vgpu::cli
