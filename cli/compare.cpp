// vgpu compare FILE.shader_test [--diff OUT.png] [--backends A,B]
#include <cstdio>
#include <iostream>
#include <string>

#include "args.h"
#include "commands.h"
#include "vgpu/tools.h"

namespace vgpu::cli {

int compare(int argc, char** argv) {
  const char* usage =
      "usage: vgpu compare FILE.shader_test [--diff OUT.png] [--backends vgpu,mesa]\n"
      "  Renders the test with both backends; prints the largest channel difference, the number of\n"
      "  differing pixels and the PSNR; --diff writes first | second | difference side by side.\n"
      "  Exit status: 0 when the images agree within the test's tolerance, 1 when not, 2 on errors.\n";
  CompareOptions options;
  std::string path;
  Args args("compare", argc, argv, usage);
  while (args.next()) {
    std::string b;
    if (args.help()) return 0;
    if (args.value("--diff", &options.diffPath)) continue;
    if (args.value("--backends", &b)) {
      size_t comma = b.find(',');
      if (args.failed()) break;
      if (comma == std::string::npos) args.fail("--backends takes two names, like vgpu,mesa");
      options.first = b.substr(0, comma);
      options.second = comma == std::string::npos ? "" : b.substr(comma + 1);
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
  return compareShaderTest(path, options, std::cout);
}

}  // namespace vgpu::cli
