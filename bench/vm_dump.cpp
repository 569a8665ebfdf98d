// Development aid: compiles a fragment/vertex shader file, prints its SPIR-V, the
// VM bytecode it lowers to (handler names and source lines) and how many VM
// instructions one full batch executes.
//   vm_dump FILE [vert|frag]
#include <cstdio>
#include <fstream>
#include <sstream>

#include "vgpu/frontend.h"
#include "vgpu/vm.h"

namespace {
struct Counter : vgpu::vm::DebugHook {
  uint64_t n = 0;
  bool onInstruction(const vgpu::vm::DebugView&) override {
    n++;
    return true;
  }
};
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: vm_dump FILE [vert|frag]\n");
    return 2;
  }
  std::ifstream f(argv[1]);
  std::stringstream ss;
  ss << f.rdbuf();
  auto stage = argc > 2 && std::string(argv[2]) == "vert" ? vgpu::frontend::Stage::Vertex : vgpu::frontend::Stage::Fragment;
  auto c = vgpu::frontend::compile(stage, {{argv[1], ss.str()}});
  if (!c.ok()) {
    std::fprintf(stderr, "%s", c.log().c_str());
    return 1;
  }
  std::printf("%s", vgpu::frontend::disassemble(c.shader->spirv).c_str());
  auto r = vgpu::vm::Program::load(c.shader->spirv);
  if (!r.ok()) {
    std::fprintf(stderr, "%s\n", r.error.c_str());
    return 1;
  }
  std::printf("%s", vgpu::vm::formatBytecode(*r.program).c_str());
  std::printf("%s", vgpu::vm::formatTrace(*r.program).c_str());
  vgpu::vm::Executor ex(r.program);
  Counter cnt;
  auto res = ex.run(vgpu::vm::kAllLanes, 0, &cnt);
  std::printf("; batch: %s, %llu instructions dispatched, %llu lane-instructions\n", res.ok ? "ok" : res.error.c_str(),
              (unsigned long long)cnt.n, (unsigned long long)ex.budgetUsed());
  return 0;
}
