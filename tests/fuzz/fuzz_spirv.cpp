// libFuzzer target: the VM loader on raw SPIR-V words. Built twice: fuzz_spirv_validated loads
// with SPIRV-Tools' validator first (what a module from outside gets), fuzz_spirv_raw hands the
// words straight to the decoder, which must reject what it cannot run rather than trust it.
// A module the loader accepts is run once.
#include <vgpu/vm.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include "fuzz_util.h"

namespace vm = vgpu::vm;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<uint32_t> words(size / 4);
  if (!words.empty()) std::memcpy(words.data(), data, words.size() * 4);
  vm::LoadOptions lo;
  lo.validate = VGPU_FUZZ_VALIDATE != 0;
  vm::LoadResult lr = vm::Program::load(words, lo);
  if (!lr.ok()) {
    if (lr.error.empty()) std::abort();  // a refusal names its reason
    return 0;
  }
  vgpu::fuzz::runOnce(lr.program);
  return 0;
}
