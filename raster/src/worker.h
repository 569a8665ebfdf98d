// Per-worker batch storage shared by the tile rasterizer and the batch resolve.
#pragma once

#include <cstddef>
#include <cstdint>

#include "internal.h"

namespace vgpu::raster::detail {

constexpr int kMaxQuads = kMaxLanes / 4;
constexpr int kBlock = 8;  // coverage is first decided for 8x8 blocks
static_assert(kBlock * kBlock == kMaxLanes, "a covered block is one batch");
constexpr int kTileQuads = (kTileSize / 2) * (kTileSize / 2);

struct WorkerState {
  int quads = 0;
  uint64_t coverage = 0, front = 0;
  const Prim* quadPrim[kMaxQuads];
  const PrimitiveSource* quadSource[kMaxQuads];  // FragmentBatch::primitive
  int quadX[kMaxQuads], quadY[kMaxQuads];
  // A batch never holds the same pixel twice (a quad covering a pixel the batch covers
  // flushes first; with several samples, any repeat of a quad does), so the resolve may
  // gather, blend and scatter all lanes at once. stampMask: the pixels of the tile's quad
  // qi that batch stamp[qi] covers.
  uint32_t stamp[kTileQuads];
  uint8_t stampMask[kTileQuads];
  uint32_t batchId = 1;
  bool pointCoordZero = false;   // pointCoord holds zeros in every lane
  // DrawContext::uniformOutputs: color holds the draw's colours in every lane when
  // uniformDraw is the draw's serial.
  uint64_t uniformDraw = 0;
  bool repeatRefused = false;  // the next flush shades its batch: the shader refused to repeat it
  // The batch is one fully covered 8x8 block at (blockX, blockY) (addBlock), or blockX < 0.
  int blockX = -1, blockY = 0;
  // addBlock: each lane's pixel offset from the block's first pixel, for a framebuffer
  // blockOffsetWidth wide.
  uint32_t blockOffsetWidth = 0;
  alignas(64) uint32_t blockOffset[kMaxLanes];
  uint32_t* fbDepth = nullptr;  // the framebuffer's depth-stencil words, set by resolveBatch
  // x, y, z, w back to back: FragmentBatch::fragCoord points at x.
  alignas(64) float x[kMaxLanes], y[kMaxLanes], z[kMaxLanes], w[kMaxLanes];
  alignas(64) float pb1[kMaxLanes], pb2[kMaxLanes], sb1[kMaxLanes], sb2[kMaxLanes];
  alignas(64) uint32_t zq[kMaxLanes];
  // Multisampled framebuffers: each lane's covered samples (bit s: sample s) and their depths.
  alignas(64) uint8_t sampleMask[kMaxLanes];
  alignas(64) uint32_t zqs[kMaxSamples][kMaxLanes];
  alignas(64) uint32_t pixel[kMaxLanes];
  alignas(64) float pointCoord[2 * kMaxLanes];
  alignas(64) float smoothCoverage[kMaxLanes];  // smooth lines and points: alpha factor per lane
  uint64_t smoothKill = 0;                       // lanes outside a smooth point's circle
  alignas(64) float depth[kMaxLanes];
  alignas(64) float color[kMaxColorAttachments * 4 * kMaxLanes];
  alignas(64) float varyings[Pipeline::kMaxVaryings * kMaxLanes];
  // Resolve scratch.
  alignas(64) uint32_t packed[kMaxLanes];
  alignas(64) float dst[4 * kMaxLanes], fs[kMaxLanes], fd[kMaxLanes], blended[4 * kMaxLanes];
};

static_assert(offsetof(WorkerState, y) == offsetof(WorkerState, x) + sizeof(float) * kMaxLanes &&
                  offsetof(WorkerState, z) == offsetof(WorkerState, y) + sizeof(float) * kMaxLanes &&
                  offsetof(WorkerState, w) == offsetof(WorkerState, z) + sizeof(float) * kMaxLanes,
              "gl_FragCoord rows must be contiguous");

// Fragment operations of a shaded batch: late tests, blending, masks, writes. `discarded`
// comes from the shader. Returns the number of fragments that passed the tests.
int resolveBatch(const DrawContext& ctx, WorkerState& w, uint64_t discarded);

// Whether a fully covered block of DrawContext::uniformOutputs' colours may be stored by
// fillBlock: one sample, RGBA8, no alpha, depth or stencil test, no blending or logic op, and
// each written attachment's colour mask all or nothing.
bool blockFills(const DrawContext& ctx);
// What flush() and resolveBatch() do for a fully covered 8x8 block at (bx, by) whose colours
// the worker holds (a repeat of its last batch, FragmentShader::repeat), without a batch:
// each attachment's word into the block's rows, and the batch's statistics.
void fillBlock(const DrawContext& ctx, WorkerState& w, int bx, int by, DrawStats& stats);

}  // namespace vgpu::raster::detail
