// The vgpu executable's subcommands. Each parses its own arguments and calls
// into a library; it returns the process exit status.
#pragma once

namespace vgpu::cli {

int compile(int argc, char** argv);
int run(int argc, char** argv);
int compare(int argc, char** argv);
int conformance(int argc, char** argv);
int glslparsertest(int argc, char** argv);
int render(int argc, char** argv);
int debug(int argc, char** argv);
int dap(int argc, char** argv);
int exec(int argc, char** argv);
int replay(int argc, char** argv);
int capture(int argc, char** argv);

}  // namespace vgpu::cli
