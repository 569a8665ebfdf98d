// main() of the vgpu executable: dispatches to a subcommand.
#include <cstdio>
#include <cstring>
#include <string>

#include "commands.h"

namespace {

struct Command {
  const char* name;
  int (*fn)(int, char**);
  const char* summary;
};

int usage(const Command* commands, size_t n, FILE* out) {
  std::fprintf(out, "usage: vgpu COMMAND [ARGS...]\n\ncommands:\n");
  for (size_t i = 0; i < n; ++i)
    std::fprintf(out, "  %-12s %s\n", commands[i].name, commands[i].summary);
  std::fprintf(out, "\n'vgpu COMMAND --help' describes a command's arguments.\n");
  return out == stdout ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  const Command commands[] = {
      {"compile", vgpu::cli::compile, "compile GLSL to SPIR-V, link a vertex/fragment pair, print the interface"},
      {"run", vgpu::cli::run, "run a piglit shader_test file"},
      {"compare", vgpu::cli::compare, "render a shader_test with vgpu and Mesa and compare the images"},
      {"conformance", vgpu::cli::conformance, "run the piglit conformance corpus"},
      {"glslparsertest", vgpu::cli::glslparsertest, "run one piglit compiler test (glslparser) as piglit's glslparsertest"},
      {"render", vgpu::cli::render, "draw one full-window rectangle with a fragment shader to a PNG"},
      {"debug", vgpu::cli::debug, "debug one pixel or vertex of a shader_test step by step"},
      {"replay", vgpu::cli::replay, "replay an apitrace trace of a GL program, one PNG per frame"},
      {"capture", vgpu::cli::capture, "run an OSMesa program on vgpu and write its GL calls as an apitrace trace"},
      {"dap", vgpu::cli::dap, "Debug Adapter Protocol server on standard input/output"},
      {"exec", vgpu::cli::exec, "run an OpenGL program on vgpu's libOSMesa.so.8 and libGL.so.1"},
  };
  const size_t n = sizeof(commands) / sizeof(commands[0]);
  if (argc < 2) return usage(commands, n, stderr);
  if (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help"))
    return usage(commands, n, stdout);
  for (size_t i = 0; i < n; ++i) {
    if (std::strcmp(argv[1], commands[i].name) == 0) return commands[i].fn(argc - 1, argv + 1);
  }
  std::fprintf(stderr, "vgpu: unknown command '%s'\n", argv[1]);
  usage(commands, n, stderr);
  return 2;
}
