// Built instead of mesa_device.cpp where CMake found no EGL or GL.
#include "vgpu/device.h"

namespace vgpu {

std::unique_ptr<GLApi> createMesaContext(std::string* error) {
  if (error) *error = "mesa: this vgpu was built without EGL and OpenGL (install libegl-dev and libgl-dev, then reconfigure)";
  return nullptr;
}

}  // namespace vgpu
