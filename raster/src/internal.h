// Shared between the pipeline stages: the clip-space vertex record, the set-up
// primitive that tiles rasterize, and the per-draw context.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "vgpu/raster.h"

namespace vgpu::raster::detail {

// Window coordinates never leave +-kGuardBand pixels, so fixed-point edge
// functions stay within int64 (coordinates 24 bits, products 48 bits).
constexpr double kGuardBand = 32768.0 - 256.0;
constexpr int kSubpixel = 1 << kSubpixelBits;
// The standard 4x sample positions (raster.h) as offsets from the pixel centre, in subpixels, y up.
constexpr int kSampleDX[kMaxSamples] = {-32, 96, -96, 32};
constexpr int kSampleDY[kMaxSamples] = {-96, -32, 32, 96};
constexpr int kSampleReach = 96;  // the largest |offset|

// A vertex as clipping sees it: one float record, laid out as
// [x y z w | clip distances (numClip) | point size | varyings (numVaryings)].
struct VertexLayout {
  int numClip = 0;
  int numVaryings = 0;
  int stride() const { return 5 + numClip + numVaryings; }
  int clipOffset() const { return 4; }
  int pointSizeOffset() const { return 4 + numClip; }
  int varyingOffset() const { return 5 + numClip; }
};

enum class PrimKind : uint8_t { Triangle, Line, Point };

// A primitive ready for tiles: up to 4 fixed-point edges (inside iff every
// E = A*X + B*Y + C >= 0 at the pixel centre, in 1/kSubpixel units) and the
// planes interpolation needs, all relative to the reference point (x0, y0).
struct Prim {
  int64_t A[4], B[4], C[4];
  int numEdges;
  int minX, minY, maxX, maxY;  // inclusive pixel bounds, already clipped to the draw's rectangle
  float x0, y0;
  double z[3];  // window depth plane: value at (x0,y0), d/dx, d/dy (offset included); double so that
                // a one-unit polygon offset survives 24-bit quantisation
  float zf[3];  // the same plane in float, for gl_FragCoord.z
  float iw[3];  // 1/w plane
  float p1[3], p2[3];  // perspective barycentric numerators (b/w)
  float s1[3], s2[3];  // screen-space barycentrics
  float pointCenter[2], pointInvSize;  // points only
  // Smooth lines and points: coverage from two planes (line: across and along the line, in
  // pixels; point: s and t over the unit circle) and two constants (line: half width and
  // half length; point: k, where the falloff starts).
  uint8_t smooth = 0;  // 0 none, 1 line, 2 point
  float su[3], sv[3], sa, sb;
  bool front;
  PrimKind kind;
  uint32_t attrOffset;  // into DrawContext::attrs: 3 floats per varying (base, d1, d2)
  const float* attrs;   // the same, as a pointer, once the draw's set-up is done (linkAttributes)
  PrimitiveSource source;  // the draw's primitive this one was set up for
};

// Fragment ops configuration derived once per draw.
struct DrawContext {
  const DrawState* state = nullptr;
  const DrawShader* shader = nullptr;
  Framebuffer* fb = nullptr;
  int samples = 1;         // the framebuffer's
  bool perSample = false;  // samples > 1 and DrawState::multisample: coverage and depth per sample
  int numVaryings = 0;
  std::vector<uint16_t> smoothVaryings, noPerspVaryings, flatVaryings;
  std::vector<Prim> prims;
  PrimitiveSource source;  // the primitive being assembled: every Prim set up for it gets it
  std::vector<float> attrs;
  // Front-end scratch, kept across draws: vertex records and their clip codes.
  std::vector<float> records;
  std::vector<uint32_t> codes;
  // Draw rectangle: framebuffer intersected with the scissor (inclusive bounds).
  int clipMinX = 0, clipMinY = 0, clipMaxX = -1, clipMaxY = -1;
  double zMin = 0.0, zMax = 1.0;  // fragment depth clamp range
  bool earlyTests = false;         // depth/stencil before shading (no discard, depth write, alpha test)
  bool earlyDepthStencil = false;  // earlyTests with depth or stencil enabled
  bool pointSprite = false;
  bool anyPoints = false;  // some primitive is a point: gl_PointCoord varies
  bool anySmooth = false;  // some primitive is a smooth line or point
  bool upperLeftOrigin = true;
  bool reference = false;  // Pipeline::setReference: the scalar paths the vector ones are checked against
  // DrawShader::uniformOutputs on the vector paths, one sample, no smooth primitive: batches
  // after a worker's first reuse its colours.
  bool uniformOutputs = false;
  uint64_t drawSerial = 0;  // counts draws, so that workers tell a new draw from the last
  // Feedback and selection: primitives go here instead of set-up (Pipeline::feedback).
  PrimitiveSink* sink = nullptr;
  // Tile bins: primitive indices per tile, in submission order.
  int tilesX = 0, tilesY = 0;
  std::vector<std::vector<uint32_t>> bins;
  // What tiles rasterize, in order: the prims and bins of this context, or those of the
  // shards a parallel front end set the draw's consecutive ranges of primitives up into.
  std::vector<const DrawContext*> parts;
};

// Points each primitive of `ctx` at its attributes (Prim::attrs).
void linkAttributes(DrawContext& ctx);
// A shard of `ctx` for the parallel front end: the same draw configuration, no primitives.
void configureShard(DrawContext& shard, const DrawContext& ctx);

// Clip planes of a draw: view-volume planes as coefficients on (x, y, z, w), user planes as
// indices of clip distances. A vertex is inside a plane when its distance is >= 0.
struct ClipPlanes {
  int count = 0;
  float coef[10 + kMaxClipDistances][4];
  float offset[10 + kMaxClipDistances];  // distance = coef . (x, y, z, w) + offset
  int distance[10 + kMaxClipDistances];  // -1: use coef
  // The same planes four at a time for outcode: group g's coefficients and offsets of planes
  // 4g..4g+3 (zero for user planes and past count), and the user planes as a mask.
  static constexpr int kGroups = (10 + kMaxClipDistances + 3) / 4;
  float group[kGroups][5][4] = {};
  uint32_t userMask = 0;
  uint32_t guardMask = 0;  // the x/y guard band: polygons clip against it (the viewport scissors them)
  uint32_t viewMask = 0;   // the x/y view volume: lines and points clip against it, as on Mesa
  uint32_t polygonPlanes() const { return ~viewMask; }
  uint32_t linePlanes() const { return ~guardMask; }
};
ClipPlanes makeClipPlanes(const DrawState& st, const VertexLayout& layout);
uint32_t outcode(const ClipPlanes& planes, const VertexLayout& layout, const float* rec);
// Sutherland-Hodgman against the planes in `mask`. `poly` holds n records and room for
// n + popcount(mask) more; `scratch` as much. Returns the vertex count of the result in poly.
int clipPolygon(const ClipPlanes& planes, uint32_t mask, const VertexLayout& layout, float* poly, int n,
                float* scratch);
// Clips the segment a-b in place; false when nothing is left.
bool clipLine(const ClipPlanes& planes, uint32_t mask, const VertexLayout& layout, float* a, float* b);

// Viewport transform and set-up parameters.
struct SetupParams {
  double scaleX, scaleY, scaleZ, offsetX, offsetY, offsetZ;
  double lineWidth, pointSize;
  bool pointSizeFromVertex;
  bool lineSmooth, pointSmooth;
  // Triangles may not leave the viewport (x/y clipping is done by this rectangle, inclusive bounds).
  int vpMinX, vpMinY, vpMaxX, vpMaxY;
  // Varying sources per face: the front slot of a two-sided pair reads the back slot on back faces.
  std::vector<uint16_t> frontSource, backSource;
};
// Set-up of clipped primitives into DrawContext::prims (records are in clip space).
void setupTriangle(DrawContext& ctx, const SetupParams& sp, const VertexLayout& layout, const float* r0,
                   const float* r1, const float* r2, bool front, bool offset);
void setupLine(DrawContext& ctx, const SetupParams& sp, const VertexLayout& layout, const float* a, const float* b,
               bool front, double zOffset);
void setupPoint(DrawContext& ctx, const SetupParams& sp, const VertexLayout& layout, const float* r, bool front,
                double zOffset);
// GL_LINE_SMOOTH and GL_POINT_SMOOTH: the quads Mesa's draw module draws (smooth.cpp).
void setupSmoothLine(DrawContext& ctx, const SetupParams& sp, const VertexLayout& layout, const float* a,
                     const float* b, bool front);
void setupSmoothPoint(DrawContext& ctx, const SetupParams& sp, const VertexLayout& layout, const float* r,
                      double size, bool front);
// Window depth offset of a triangle (GL polygon offset), from its window-space vertices.
double polygonOffset(const DrawState& st, const double win[3][3]);

// Front end (single-threaded): assembly, clipping, culling, setup, binning.
void buildPrimitives(DrawContext& ctx, PrimitiveMode mode, const Vertices& vertices, const uint32_t* indices,
                     int indexCount, DrawStats& stats);

// The same front end on several threads, for the modes where primitives are independent
// (points, lines, triangles, triangle strips and fans): `run(items, job)` runs job(worker, item)
// for each item on the threads. The vertex records are built in ranges of vertices, then
// shard k sets up the k-th of shards.size() consecutive ranges of primitives, each in order,
// with its own prims, attributes, bins and stats; they are summed into `stats`, and tiles take
// the shards in order (ctx.parts), so that every tile sees the primitives in draw order and
// the image is the serial front end's. False (nothing done) for the other modes.
using ParallelRun = std::function<void(int items, const std::function<void(int worker, int item)>& job)>;
bool buildPrimitivesParallel(DrawContext& ctx, std::vector<std::unique_ptr<DrawContext>>& shards, PrimitiveMode mode,
                             const Vertices& vertices, const uint32_t* indices, int indexCount, DrawStats& stats,
                             const ParallelRun& run);

// Per-worker scratch used by the tile rasterizer.
struct WorkerState;
WorkerState* createWorkerState();
void destroyWorkerState(WorkerState* w);
// Rasterizes and shades one tile. `shader` is this worker's shading context.
void rasterizeTile(const DrawContext& ctx, int tile, WorkerState& w, FragmentShader& shader, DrawStats& stats);

}  // namespace vgpu::raster::detail
