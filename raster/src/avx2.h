// The raster's eight-lane paths, compiled for AVX2 (avx2.cpp) and chosen at run time: where
// the CPU has AVX2 and the environment does not set VGPU_ISA=baseline. They compute the same
// operations per lane, in the same order, as the four-lane SSE2 paths they stand for (AVX2
// without FMA: no product and sum is fused), so the bits are those paths' bits.
#pragma once

#include <cstdint>

#include "internal.h"

namespace vgpu::raster::detail {

struct WorkerState;

// Whether the eight-lane paths run (decided once per process).
bool avx2Paths();

namespace avx2 {
// interpolateRun (rasterize.cpp): the planes and varyings of lanes [a, b) of one primitive.
void interpolateRun(const DrawContext& ctx, WorkerState& w, const Prim& p, int a, int b);
// packVector (resolve.cpp): n lanes (a multiple of 4) of SoA channels into RGBA8 words.
void packVector(const float* c, uint32_t* out, int n);
}  // namespace avx2

}  // namespace vgpu::raster::detail
