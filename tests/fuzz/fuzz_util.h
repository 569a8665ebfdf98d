// What the libFuzzer targets share: running a loaded VM program once over a batch, with a small
// instruction budget and a texture environment that answers zeros.
#pragma once

#include <vgpu/vm.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace vgpu::fuzz {

// Every sampling request returns zeros (the VM's side of the texture interface is what is fuzzed).
class ZeroTextures : public vm::Environment {
 public:
  void texture(const vm::TextureRequest& r) override {
    if (r.result) std::memset(r.result, 0, sizeof(uint32_t) * 4 * vm::kLanes);
  }
};

// A program the loader accepted must run: one batch of every lane (whole quads for fragments),
// unbound inputs reading zeros, stopped by the instruction budget rather than by its loops.
inline void runOnce(const std::shared_ptr<const vm::Program>& program, uint64_t budget = 1u << 18) {
  vm::Executor ex(program);
  ZeroTextures env;
  ex.setEnvironment(&env);
  ex.setBudget(budget);
  vm::RunResult r = ex.run(vm::kAllLanes, program->stage() == vm::Stage::Fragment ? 0x8888888888888888ull : 0);
  if (!r.ok && r.error.empty()) {
    std::fprintf(stderr, "a failed run has no error message\n");
    std::abort();
  }
}

}  // namespace vgpu::fuzz
