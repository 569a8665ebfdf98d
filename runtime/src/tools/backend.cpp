// createDevice: a backend name to a device.
#include "vgpu/runtime.h"

namespace vgpu {

std::unique_ptr<GLApi> createDevice(const std::string& backend, std::string* error) {
  if (backend == "mesa") return createMesaContext(error);
  if (backend == "vgpu") {
    auto device = createContext();
    if (!device && error) *error = "vgpu: this build has no vgpu device (runtime/src/context is not built)";
    return device;
  }
  if (error) *error = "unknown backend '" + backend + "' (vgpu or mesa)";
  return nullptr;
}

}  // namespace vgpu
