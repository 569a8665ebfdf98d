// runShaderTest: one shader_test on one backend, reported as shader_runner reports it.
#include <ostream>

#include "vgpu/shader_test.h"
#include "vgpu/png.h"

namespace vgpu {

int runShaderTest(const std::string& path, const RunOptions& options, std::ostream& out) {
  std::string err;
  auto device = createDevice(options.backend, &err);
  if (!device) {
    out << err << "\n";
    out << "PIGLIT: {\"result\": \"fail\" }\n";
    return 1;
  }
  shader_test::ExecuteOptions eo;
  // The rlimit of [require] protects the machine from a runaway driver compile.
  eo.applyRlimit = options.backend == "mesa";
  shader_test::Execution ex = shader_test::executeFile(path, *device, out, eo);
  if (!options.pngPath.empty()) {
    if (ex.drew) {
      auto pixels = readFramebuffer(*device, ex.width, ex.height);
      std::string perr;
      if (!writePng(options.pngPath, ex.width, ex.height, pixels.data(), &perr)) {
        out << perr << "\n";
        ex.result = shader_test::Result::Fail;
      }
    } else {
      out << "no image to write to " << options.pngPath << ": the test stopped before drawing\n";
    }
  }
  out << "PIGLIT: {\"result\": \"" << shader_test::resultName(ex.result) << "\" }\n";
  out.flush();
  switch (ex.result) {
    case shader_test::Result::Pass:
    case shader_test::Result::Warn: return 0;
    case shader_test::Result::Skip: return 77;
    case shader_test::Result::Fail: return 1;
  }
  return 1;
}

}  // namespace vgpu
