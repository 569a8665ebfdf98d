// PNG output for the tools.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vgpu/runtime.h"

namespace vgpu::tools {

// Writes 8-bit RGBA rows, top row first. False, with the reason in *error, on failure.
bool writePng(const std::string& path, int width, int height, const uint8_t* rgba, std::string* error);

// Reads the device's colour buffer as 8-bit RGBA, top row first (GL reads bottom up).
std::vector<uint8_t> readFramebuffer(GLApi& gl, int width, int height);

}  // namespace vgpu::tools
