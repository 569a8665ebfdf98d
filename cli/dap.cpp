// vgpu dap: a Debug Adapter Protocol server on standard input and output (for editors).
#include <cstdio>
#include <iostream>
#include <string>

#include "commands.h"
#include "vgpu/debugger.h"

namespace vgpu::cli {

int dap(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(
          "usage: vgpu dap\n"
          "  Serves the Debug Adapter Protocol on standard input/output. launch arguments: program (a\n"
          "  shader_test), pixel [x, y] or vertex N, draw K (optional), stopOnEntry.\n",
          stdout);
      return 0;
    }
    std::fprintf(stderr, "vgpu dap: unknown argument '%s' (vgpu dap takes none)\n", a.c_str());
    return 2;
  }
  std::ios::sync_with_stdio(false);
  return serveDebugAdapter(std::cin, std::cout);
}

}  // namespace vgpu::cli
