// libFuzzer target: one GLSL compilation unit through the frontend (glslang, vgpu's legacy passes,
// SPIR-V validation, reflection), then into the VM and one batch run.
// Input: the first byte's low bit picks the stage (1 vertex, 0 fragment), the rest is the source.
#include <vgpu/frontend.h>
#include <vgpu/vm.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_util.h"

namespace fe = vgpu::frontend;
namespace vm = vgpu::vm;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const fe::Stage stage = (data[0] & 1) ? fe::Stage::Vertex : fe::Stage::Fragment;
  std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  fe::CompileResult r = fe::compile(stage, {{"fuzz.glsl", text}});
  if (!r.ok()) {
    // A refused source always says why.
    bool error = false;
    for (const fe::Diagnostic& d : r.diagnostics) error |= d.kind != fe::Diagnostic::Kind::Warning;
    if (!error) {
      std::fprintf(stderr, "compile failed without an error\n");
      std::abort();
    }
    return 0;
  }
  // The frontend promises modules that pass SPIRV-Tools' validator.
  std::string invalid = fe::validate(r.shader->spirv);
  if (!invalid.empty()) {
    std::fprintf(stderr, "the frontend produced an invalid module: %s\n", invalid.c_str());
    std::abort();
  }
  vm::LoadOptions lo;
  lo.validate = false;  // validated above
  vm::LoadResult lr = vm::Program::load(r.shader->spirv, lo);
  if (!lr.ok()) {
    if (lr.error.empty()) std::abort();
    return 0;  // unsupported by the VM, with a message
  }
  vgpu::fuzz::runOnce(lr.program);
  return 0;
}
