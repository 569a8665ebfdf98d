// The GL state of the debugged draw as `info draw` and DAP's "GL state" scope show it.
#pragma once

#include <string>
#include <vector>

#include "vgpu/device.h"
#include "vgpu/json.h"

namespace vgpu::debugger {

struct StateField {
  std::string name;   // "depth test", "blend", "texture unit 0", ...
  std::string value;  // "on, GL_LESS, writes depth, range [0, 1]"
};

// The fields in a fixed order: the draw, program, framebuffer, textures, then the pipeline's
// stages in GL's order (rasterization, then the per-fragment operations).
std::vector<StateField> drawStateFields(const DebugDrawState& d);
// ... as one JSON object, name -> value.
Json drawStateJson(const DebugDrawState& d);

}  // namespace vgpu::debugger
