// The vector path of Texture::sample (sample_avx2.cpp): eight lanes per step for the
// common case of a 2D texture of an 8-bit unorm format filtered LINEAR within a level
// or between two (LINEAR, LINEAR_MIPMAP_NEAREST, LINEAR_MIPMAP_LINEAR), with REPEAT or
// CLAMP_TO_EDGE wrapping. It computes the same bits as the per-lane
// reference in sample.cpp (tests/builtins/texture_vector_test.cpp checks it).
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <vector>

#include "vgpu/builtins.h"

namespace vgpu::builtins::detail {

// A level's 8-bit texels with a border of one texel on every side, so that the two
// texels of a bilinear pair along s are neighbours in memory (one 64-bit load) and so
// are its two rows: padded column 0 and width + 1 hold the texels that wrapping puts
// left of column 0 and right of column width - 1 (REPEAT: the last and the first column,
// CLAMP_TO_EDGE: the first and the last), padded column x + 1 holds column x, and rows
// likewise along t.
struct VectorLevel {
  const uint32_t* texels = nullptr;  // to8 of R, G, B, A in bytes 0..3, padded rows of `stride`
  int width = 0, height = 0;         // unpadded
  int stride = 0;                    // width + 2
};

// What the sampler state and the texture decide for every lane of every call.
struct VectorSampler {
  VectorLevel levels[kMaxTextureLevels];
  int base = 0, last = 0;   // the base level and q, the last one the chain uses
  bool mipNearest = false;  // minification is LINEAR_MIPMAP_NEAREST
  bool mipLinear = false;   // minification is LINEAR_MIPMAP_LINEAR; neither: LINEAR at the base level
  bool repeatS = false, repeatT = false;  // otherwise CLAMP_TO_EDGE
  float sizeS = 0, sizeT = 0;             // the base level's size, for rho
  float lodBias = 0, minLod = 0, maxLod = 0;
};

// The levels of face 0 as 8-bit texels (to8 of each float component) and the vector
// path's sampler, for the texture generation they were made from (any change of the
// images or the sampler state bumps it). Built by the first draw that samples the
// texture after it changed; draws never run while a texture changes.
struct Unorm8Levels {
  std::mutex mutex;
  std::atomic<uint64_t> generation{0};
  std::vector<uint32_t> levels[kMaxTextureLevels];  // padded (VectorLevel), base to q
  bool vector = false;                 // the vector path takes the texture and its state
  VectorSampler sampler;               // when it does
};

// The lanes of one call (SoA, as SampleInput has them): the LOD comes from `lod` when
// set, else from the four derivatives when set, else it is 0.
struct VectorLanes {
  const float* s = nullptr;
  const float* t = nullptr;
  const float* lod = nullptr;
  const float* bias = nullptr;
  const float* dsdx = nullptr;
  const float* dtdx = nullptr;
  const float* dsdy = nullptr;
  const float* dtdy = nullptr;
  bool quadDerivatives = false;  // the derivatives of lane 4k are those of lanes 4k + 1..3
  float unitLodBias = 0;
  const uint8_t* active = nullptr;  // null: all
  float* out[4] = {};
};

// Samples the lanes [first, first + 8 * groups), eight a step. Returns a bit for each
// group of eight it wrote nothing for because a lane needs what the vector path leaves to the
// reference: lanes of different mipmap levels, a LOD past 2^20, or a denormal rho.
// groups is at most 64.
uint64_t sampleAvx2(const VectorSampler& vs, const VectorLanes& in, int first, int groups);

// Whether the CPU runs sample8Avx2 (and VGPU_ISA does not ask for the baseline).
bool avx2Available();

}  // namespace vgpu::builtins::detail
