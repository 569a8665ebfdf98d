// libFuzzer target: a piglit shader_test file parsed and run on vgpu's device, as `vgpu run` runs
// it, in a 32x32 window (SIZE lines are replaced) with one raster thread and a small instruction
// budget, so that each input runs in milliseconds.
#include <vgpu/device.h>
#include <vgpu/shader_test.h>

#include <algorithm>
#include <sstream>
#include <string>

namespace st = vgpu::shader_test;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  st::Script script;
  std::string error;
  if (!st::parseScript("fuzz.shader_test", text, &script, &error)) {
    if (error.find("error:") == std::string::npos) __builtin_trap();  // a refusal says why
    return 0;
  }
  auto& req = script.require;
  req.erase(std::remove_if(req.begin(), req.end(),
                           [](const st::Line& l) { return l.text.find("SIZE") != std::string::npos; }),
            req.end());
  req.push_back({0, "SIZE 32 32"});
  script.hasRequire = true;
  vgpu::ContextOptions options;
  options.threads = 1;
  options.instructionBudget = 1u << 22;
  auto gl = vgpu::createContext(options);
  std::ostringstream out;
  st::execute(script, *gl, out);
  return 0;
}
