// Helpers shared by the texture sources (not part of the public API).
#pragma once

#include "vgpu/builtins.h"

namespace vgpu::builtins::detail {

// One component rounded to the internal format's precision (clamped for normalised formats).
float quantize(float v, const InternalFormat& f);
// Expands stored components (R,G,B,A as table 3.15 selects them) to what sampling returns.
void expand(GLenum base, const float in[4], float out[4]);

}  // namespace vgpu::builtins::detail
