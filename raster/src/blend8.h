// RGBA8 blending in 8-bit fixed point (llvmpipe's arithmetic).
#pragma once

#include <cstdint>

#include "vgpu/raster.h"

namespace vgpu::raster::detail {

// out[l] = blend(src lane l (SoA floats, rows of kMaxLanes), dst[l] (packed RGBA8)) for l < n.
void blendUnorm8(const DrawState& st, const float* src, const uint32_t* dst, uint32_t* out, int n);

}  // namespace vgpu::raster::detail
