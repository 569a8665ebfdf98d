// Helpers shared by the texture sources (not part of the public API).
#pragma once

#include "vgpu/builtins.h"

namespace vgpu::builtins::detail {

// One linear component (channel 0-3 of an expanded texel) rounded to what the internal format
// stores (clamped for normalised formats; an sRGB colour channel to the nearest 8-bit encoding,
// kept as its linear value): mipmap generation's averages.
float quantizeLinear(float v, const InternalFormat& f, int channel);
// Expands stored components (R,G,B,A as table 3.15 selects them) to what sampling returns.
void expand(GLenum base, const float in[4], float out[4]);

}  // namespace vgpu::builtins::detail
