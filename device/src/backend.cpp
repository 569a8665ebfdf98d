// createDevice: a backend name to a device; readFramebuffer: a device's colour buffer as RGBA8.
#include <cstring>

#include "vgpu/device.h"

namespace vgpu {

std::unique_ptr<GLApi> createDevice(const std::string& backend, std::string* error) {
  if (backend == "mesa") return createMesaContext(error);
  if (backend == "vgpu") return createContext();
  if (error) *error = "unknown backend '" + backend + "' (vgpu or mesa)";
  return nullptr;
}

std::vector<uint8_t> readFramebuffer(GLApi& gl, int width, int height) {
  const size_t row = static_cast<size_t>(width) * 4;
  std::vector<uint8_t> bottomUp(row * height), topDown(row * height);
  gl.ReadPixels(0, 0, width, height, 0x1908 /* GL_RGBA */, 0x1401 /* GL_UNSIGNED_BYTE */, bottomUp.data());
  for (int y = 0; y < height; ++y)
    std::memcpy(&topDown[row * y], &bottomUp[row * (height - 1 - y)], row);
  return topDown;
}

}  // namespace vgpu
