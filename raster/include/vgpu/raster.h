// vgpu raster: the draw pipeline after vertex shading. Primitive assembly,
// clipping, setup, binning into tiles, rasterization into 2x2 quads,
// interpolation, batched fragment shading through a callback, per-fragment
// operations in GL order, and the framebuffer they write.
//
// raster knows nothing about GLSL or the VM: the caller shades vertices
// (in whatever batches it likes) before draw() and shades fragments inside
// draw() through FragmentShader objects, one per worker thread.
//
// Coordinates are GL window coordinates: origin bottom-left, y up, pixel
// centres at half-integers. Framebuffer rows are stored bottom-up, so row 0
// is GL's y = 0 and read-backs come out in glReadPixels order.
//
// Enumerations that mirror a GL token carry that token's value, so a GL
// front end can static_cast from GLenum (after checking it is valid).
//
// Errors: raster's callers are the device, not users, so a broken contract (a framebuffer
// size out of range, an array with negative strides, a shader factory that returns nothing)
// throws std::invalid_argument / std::runtime_error with a "raster: ..." message, and an
// exception from a fragment shader reaches draw()'s caller; the device turns them into GL
// errors or device messages. Valid input never throws.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace vgpu::raster {

constexpr int kMaxColorAttachments = 8;  // gl_FragData[0..7]
constexpr int kMaxClipDistances = 8;
constexpr int kMaxLanes = 64;  // lanes per fragment batch: 16 quads
constexpr int kSubpixelBits = 8;
constexpr int kTileSize = 64;
constexpr int kMaxSamples = 4;  // samples per pixel of a multisampled framebuffer

// --- framebuffer -------------------------------------------------------------

enum class ColorFormat : uint8_t { RGBA8, RGBA32F };

struct Rect {
  int x = 0, y = 0, width = 0, height = 0;  // GL window coordinates, bottom-left corner
};

// Colour attachments, a 24-bit unorm depth buffer and an 8-bit stencil buffer
// (stored together as D24S8, as GL's window has them). Depth values are
// quantised to 24 bits on every write, so equality tests behave as on Mesa.
//
// A framebuffer of kMaxSamples samples holds colour, depth and stencil per sample, at the
// standard 4x positions of Direct3D and Vulkan (those Mesa's llvmpipe uses), relative to a
// pixel's bottom-left corner with y upward as rows are stored: (0.375, 0.125), (0.875, 0.375),
// (0.125, 0.625), (0.625, 0.875). Each raw array then holds one plane per sample: sample s
// of pixel p at index p + s * width * height (in the units given below).
class Framebuffer {
 public:
  // colorCount: 1..kMaxColorAttachments, all of one format; samples: 1 or kMaxSamples. Sizes must
  // be 1..16384 (throws std::invalid_argument otherwise).
  Framebuffer(int width, int height, ColorFormat format = ColorFormat::RGBA8, int colorCount = 1, int samples = 1);

  int width() const { return width_; }
  int height() const { return height_; }
  ColorFormat format() const { return format_; }
  int colorCount() const { return colorCount_; }
  int samples() const { return samples_; }
  size_t planeSize() const { return size_t(width_) * size_t(height_); }  // pixels of one sample plane

  // Clears attachment `index` (channels with mask[c] false keep their value) inside `scissor`
  // (null: everything), every sample. Values are clamped to [0,1] for RGBA8.
  void clearColor(int index, const float rgba[4], const bool mask[4] = nullptr, const Rect* scissor = nullptr);
  void clearDepth(double depth, const Rect* scissor = nullptr);                  // depth clamped to [0,1]
  void clearStencil(uint8_t value, uint8_t writeMask = 0xff, const Rect* scissor = nullptr);

  // Read-backs of a rectangle (clipped to the framebuffer; pixels outside are left untouched),
  // rows bottom to top, tightly packed: 4 values per pixel for colour, 1 for depth/stencil.
  // `sample` -1 reads each pixel's resolved value: the mean of its samples for colour (each
  // channel's values, unorm8 ones times the float nearest 1/255, summed in float in sample order
  // and scaled by 1/samples, as llvmpipe's resolve computes it; rounded to unorm8 with ties to
  // even by the uint8 overload) and sample 0 for depth and stencil. A sample number reads that
  // sample.
  void readColor(int index, int x, int y, int w, int h, float* rgba, int sample = -1) const;
  void readColor(int index, int x, int y, int w, int h, uint8_t* rgba, int sample = -1) const;
  void readDepth(int x, int y, int w, int h, float* depth, int sample = -1) const;
  void readStencil(int x, int y, int w, int h, uint8_t* stencil, int sample = -1) const;

  // Float depth in [0,1] -> the stored 24-bit value (round to nearest).
  static uint32_t quantizeDepth(double z);

  // Raw storage, row-major bottom-up, then sample planes. RGBA8: one uint32 per pixel, bytes
  // R,G,B,A in memory order. RGBA32F: 4 floats per pixel. Depth/stencil: depth in bits 0..23,
  // stencil in 24..31.
  uint32_t* color8(int index) { return reinterpret_cast<uint32_t*>(color_[index].data()); }
  float* color32f(int index) { return reinterpret_cast<float*>(color_[index].data()); }
  const uint32_t* color8(int index) const { return color_[index].data(); }
  const float* color32f(int index) const { return reinterpret_cast<const float*>(color_[index].data()); }
  uint32_t* depthStencil() { return depthStencil_.data(); }
  const uint32_t* depthStencil() const { return depthStencil_.data(); }

 private:
  int width_, height_;
  ColorFormat format_;
  int colorCount_;
  int samples_;
  std::vector<std::vector<uint32_t>> color_;  // per attachment; RGBA32F uses 4 words per pixel
  std::vector<uint32_t> depthStencil_;
};

// --- state -------------------------------------------------------------------

enum class PrimitiveMode : uint16_t {
  Points = 0x0000, Lines = 0x0001, LineLoop = 0x0002, LineStrip = 0x0003,
  Triangles = 0x0004, TriangleStrip = 0x0005, TriangleFan = 0x0006,
  Quads = 0x0007, QuadStrip = 0x0008, Polygon = 0x0009,
};

enum class CompareFunc : uint16_t {
  Never = 0x0200, Less = 0x0201, Equal = 0x0202, LEqual = 0x0203,
  Greater = 0x0204, NotEqual = 0x0205, GEqual = 0x0206, Always = 0x0207,
};

enum class StencilOp : uint16_t {
  Zero = 0x0000, Keep = 0x1E00, Replace = 0x1E01, Incr = 0x1E02, Decr = 0x1E03,
  Invert = 0x150A, IncrWrap = 0x8507, DecrWrap = 0x8508,
};

enum class BlendFactor : uint16_t {
  Zero = 0x0000, One = 0x0001,
  SrcColor = 0x0300, OneMinusSrcColor = 0x0301, SrcAlpha = 0x0302, OneMinusSrcAlpha = 0x0303,
  DstAlpha = 0x0304, OneMinusDstAlpha = 0x0305, DstColor = 0x0306, OneMinusDstColor = 0x0307,
  SrcAlphaSaturate = 0x0308,
  ConstantColor = 0x8001, OneMinusConstantColor = 0x8002, ConstantAlpha = 0x8003, OneMinusConstantAlpha = 0x8004,
};

enum class BlendEquation : uint16_t {
  Add = 0x8006, Min = 0x8007, Max = 0x8008, Subtract = 0x800A, ReverseSubtract = 0x800B,
};

enum class LogicOp : uint16_t {
  Clear = 0x1500, And = 0x1501, AndReverse = 0x1502, Copy = 0x1503, AndInverted = 0x1504, Noop = 0x1505,
  Xor = 0x1506, Or = 0x1507, Nor = 0x1508, Equiv = 0x1509, Invert = 0x150A, OrReverse = 0x150B,
  CopyInverted = 0x150C, OrInverted = 0x150D, Nand = 0x150E, Set = 0x150F,
};

enum class Face : uint16_t { Front = 0x0404, Back = 0x0405, FrontAndBack = 0x0408 };
enum class FrontFace : uint16_t { CW = 0x0900, CCW = 0x0901 };
enum class PolygonMode : uint16_t { Point = 0x1B00, Line = 0x1B01, Fill = 0x1B02 };
enum class ProvokingVertex : uint16_t { First = 0x8E4D, Last = 0x8E4E };
enum class PointSpriteOrigin : uint16_t { LowerLeft = 0x8CA1, UpperLeft = 0x8CA2 };

enum class Interpolation : uint8_t { Smooth, Flat, NoPerspective };

struct StencilFace {
  CompareFunc func = CompareFunc::Always;
  uint8_t ref = 0, valueMask = 0xff, writeMask = 0xff;
  StencilOp sfail = StencilOp::Keep, dpfail = StencilOp::Keep, dppass = StencilOp::Keep;
};

struct BlendState {
  bool enable = false;
  BlendFactor srcRGB = BlendFactor::One, dstRGB = BlendFactor::Zero;
  BlendFactor srcAlpha = BlendFactor::One, dstAlpha = BlendFactor::Zero;
  BlendEquation eqRGB = BlendEquation::Add, eqAlpha = BlendEquation::Add;
};

// Everything a draw needs besides vertices and the shader. Plain data: the caller keeps
// one per context and passes it to each draw.
//
// Primitive assembly follows llvmpipe too: quads split along v0-v2 (v1-v3 under the
// first-vertex convention or when a varying is flat) with the quad's last vertex provoking,
// polygons fan around v0 with v0 provoking. Polygon edges use the top-left rule of y-down
// memory order (in GL's y-up window coordinates: left and bottom edges own their centres).
struct DrawState {
  // Transform. Viewport width/height > 0; depth range as glDepthRange (clamped to [0,1]).
  Rect viewport;
  double depthNear = 0.0, depthFar = 1.0;
  bool depthClamp = false;  // GL_DEPTH_CLAMP: no near/far clipping, fragment depth clamped to the range

  // Primitive processing.
  ProvokingVertex provoking = ProvokingVertex::Last;
  bool cullEnable = false;
  Face cullFace = Face::Back;
  FrontFace frontFace = FrontFace::CCW;
  PolygonMode polygonModeFront = PolygonMode::Fill, polygonModeBack = PolygonMode::Fill;
  bool offsetFill = false, offsetLine = false, offsetPoint = false;  // GL_POLYGON_OFFSET_{FILL,LINE,POINT}
  float offsetFactor = 0.0f, offsetUnits = 0.0f;
  uint8_t clipDistanceMask = 0;  // bit i: clip against distance i (GL_CLIP_PLANEi / GL_CLIP_DISTANCEi)

  // Lines and points, rasterized as Mesa's llvmpipe does for a compatibility context: lines
  // with GL's diamond-exit end pixels and an integer width (rounded, >= 1) along the minor
  // axis; points without sprites as GL 2.1's integer squares; sprites as exact squares.
  // Lines and points clip against the view volume, so wide ones spill past the viewport.
  float lineWidth = 1.0f;
  // GL_LINE_STIPPLE: a line's fragment at stipple counter s (pixels along the major axis) is
  // drawn when bit (s / factor) % 16 of the pattern is set. The counter resets at each point,
  // independent line, strip or loop and polygon, and carries on along a strip. Lines are cut
  // into their drawn pieces before set-up, as Mesa's draw module cuts them.
  bool lineStipple = false;
  uint16_t lineStipplePattern = 0xffff;
  int lineStippleFactor = 1;  // 1..256
  // GL_POLYGON_STIPPLE: a filled polygon's fragment at window (x, y) is drawn when bit x % 32 of
  // row y % 32 is set (rows bottom-up, bit 0 leftmost).
  bool polygonStipple = false;
  std::array<uint32_t, 32> polygonStippleRows = [] {
    std::array<uint32_t, 32> r;
    r.fill(0xffffffffu);
    return r;
  }();
  float pointSize = 1.0f;        // used when the vertices carry no point size; clamped to [1, 255]
  bool pointSprite = false;      // GL_POINT_SPRITE
  // GL_LINE_SMOOTH / GL_POINT_SMOOTH, as Mesa's draw module draws them for llvmpipe: each
  // line or point becomes a quad whose fragments have colour 0's alpha scaled by coverage.
  bool lineSmooth = false, pointSmooth = false;
  PointSpriteOrigin pointSpriteOrigin = PointSpriteOrigin::UpperLeft;  // of gl_PointCoord.t

  // Per-fragment operations, in GL order.
  bool scissorEnable = false;
  Rect scissor;
  bool alphaTest = false;
  CompareFunc alphaFunc = CompareFunc::Always;
  float alphaRef = 0.0f;
  bool stencilTest = false;
  StencilFace stencilFront, stencilBack;
  bool depthTest = false;
  CompareFunc depthFunc = CompareFunc::Less;
  bool depthWrite = true;
  BlendState blend;  // applies to every attachment (GL 2.1 has one blend state)
  std::array<float, 4> blendColor = {0, 0, 0, 0};
  bool logicOpEnable = false;  // RGBA8 attachments only (GL ignores it for float buffers)
  LogicOp logicOp = LogicOp::Copy;
  std::array<std::array<bool, 4>, kMaxColorAttachments> colorMask = [] {
    std::array<std::array<bool, 4>, kMaxColorAttachments> m{};
    for (auto& a : m) a = {true, true, true, true};
    return m;
  }();
  // False: no colour buffer is written (glDrawBuffer(GL_NONE)); depth and stencil still are.
  bool colorWrites = true;
  // RGBA8 attachments always clamp. Float attachments clamp only when this is set
  // (GL_CLAMP_FRAGMENT_COLOR = TRUE).
  bool clampFloatColor = false;

  // Multisampling, for a framebuffer of kMaxSamples samples (ignored for one sample). With
  // `multisample` (GL_MULTISAMPLE), coverage, depth and stencil are decided per sample, the
  // fragment shader runs once per pixel (inputs at the pixel centre, as llvmpipe runs it without
  // sample shading), its colour goes to every covered sample that passes, and GL_LINE_SMOOTH and
  // GL_POINT_SMOOTH are ignored (GL 2.1 section 3.2.1); lines are rectangles of their width around
  // the segment and points squares of their size around the vertex. Without it, the pixel centre
  // decides for all samples.
  // The multisample fragment operations (GL 2.1 section 4.1.3) come before the alpha test:
  // alpha-to-coverage keeps sample i where colour 0's alpha * 4 > i (the first ceil(alpha * 4)
  // samples), as llvmpipe does;
  // glSampleCoverage keeps the first floor(value * 4) samples (the others when inverted), as
  // Mesa's state tracker does; alpha-to-one then sets the alpha of every output to 1.
  bool multisample = true;
  bool alphaToCoverage = false, alphaToOne = false, sampleCoverage = false;
  float sampleCoverageValue = 1.0f;
  bool sampleCoverageInvert = false;
};

// --- vertices ----------------------------------------------------------------

// A float array of `count` vertices x `components` values. Element (vertex v, component c)
// is at data[v * vertexStride + c * componentStride]: AoS has (components, 1), SoA (1, count).
// With block > 0 the array is blocked SoA, as a vertex shader run in batches of `block` lanes
// writes it: data[(v / block) * block * components + c * block + v % block] (strides unused).
struct VertexArray {
  const float* data = nullptr;
  int components = 0;
  int vertexStride = 0;
  int componentStride = 1;
  int block = 0;
  float at(int v, int c) const {
    if (block > 0)
      return data[size_t(v / block) * size_t(block) * size_t(components) + size_t(c) * size_t(block) + size_t(v % block)];
    return data[size_t(v) * size_t(vertexStride) + size_t(c) * size_t(componentStride)];
  }
};

// Post-vertex-shader vertices of one draw.
struct Vertices {
  int count = 0;
  VertexArray position;                 // clip-space x, y, z, w (4 components)
  VertexArray varyings;                 // the fragment shader's inputs ("interpolants")
  std::vector<Interpolation> interpolation;  // one per varying component; missing entries are Smooth
  VertexArray pointSize;                // 1 component, or data == null: DrawState::pointSize
  VertexArray clipDistances;            // up to kMaxClipDistances; used where DrawState::clipDistanceMask says
  // Two-sided colour: on a back-facing polygon the shader sees varying `back` in varying `front`.
  struct SidePair { int front, back, components; };
  std::vector<SidePair> twoSided;
  // Edge flags (glEdgeFlag), one per vertex, of GL_TRIANGLES, GL_QUADS and GL_POLYGON: a zero
  // hides the polygon edge that starts at the vertex, and the vertex itself, in polygon modes
  // LINE and POINT. Null: every edge is a boundary edge.
  const uint8_t* edgeFlags = nullptr;
};

// --- fragment shading --------------------------------------------------------

// The primitive of the draw a fragment comes from, by positions in the draw's vertex sequence
// (indices into the draw's index list, or vertex numbers without one): a point's vertex, a line's
// two, a triangle's three (for a quad or a polygon: the triangle of it raster drew), then the
// provoking vertex when it is none of those (a quad's, whose flat values come from it).
struct PrimitiveSource {
  int count = 0;
  int vertices[4] = {0, 0, 0, 0};
};

// Lanes of a batch come in 2x2 quads: lane 4q+0 is (x, y), 4q+1 (x+1, y), 4q+2 (x, y+1), 4q+3 (x+1, y+1),
// with y upward, so dFdx = lane1 - lane0 and dFdy = lane2 - lane0. All arrays are SoA with kMaxLanes
// entries per component; only the first `lanes` are valid. A batch may mix quads of several primitives.
struct FragmentBatch {
  int lanes = 0;           // multiple of 4, <= kMaxLanes
  uint64_t coverage = 0;   // bit i: lane i is inside the primitive and will be written; others are helpers
  uint64_t frontFacing = 0;  // bit i: lane i belongs to a front-facing primitive (always set for points and lines)
  const float* fragCoord = nullptr;  // gl_FragCoord as SoA vec4: x, y, z, w rows of kMaxLanes (the four below)
  const float* x = nullptr;   // gl_FragCoord.x (pixel centre)
  const float* y = nullptr;   // gl_FragCoord.y
  const float* z = nullptr;   // gl_FragCoord.z (window depth, offset applied)
  const float* w = nullptr;   // gl_FragCoord.w (1 / clip w)
  const float* varyings = nullptr;  // varyings[i * kMaxLanes + lane]
  int varyingCount = 0;
  const float* pointCoord = nullptr;  // gl_PointCoord: s at [lane], t at [kMaxLanes + lane]; (0,0) for lines, polygons
  const PrimitiveSource* const* primitive = nullptr;  // [lane / 4]: the primitive quad lane / 4 belongs to
};

// Where the shader writes its results. Raster owns the storage (per worker) and reads it after shade().
struct FragmentOutput {
  float* color = nullptr;   // output o channel c lane i at color[(o * 4 + c) * kMaxLanes + i]
  float* depth = nullptr;   // [lane], read when DrawShader::writesDepth (window depth, clamped to [0,1])
  uint64_t discarded = 0;   // the shader sets bit i to discard lane i (starts at 0)
};

// One shading context, used by one worker thread at a time for the whole draw.
class FragmentShader {
 public:
  virtual ~FragmentShader() = default;
  // Shades the batch. Must write every colour output of every covered lane; helper lanes'
  // outputs are ignored. An exception thrown here stops the draw and is rethrown by draw().
  virtual void shade(const FragmentBatch& batch, FragmentOutput& out) = 0;
  // For a DrawShader with uniformOutputs: accounts for one more batch as shade() would (the
  // VM's instruction budget, say) and returns true if the outputs of the last shade() stand for
  // it; false: raster calls shade() instead. The default never repeats.
  virtual bool repeat() { return false; }
};

// What draw() knows about the fragment stage.
struct DrawShader {
  // Called once per worker that takes part in the draw (from that worker's thread, at most
  // `Pipeline::threads()` times, worker in [0, threads)), before its first batch.
  std::function<std::unique_ptr<FragmentShader>(int worker)> create;
  int outputs = 1;              // colour outputs written (gl_FragData[0..outputs-1]); output i -> attachment i
  bool broadcastOutput0 = false;  // gl_FragColor: output 0 goes to every attachment
  bool writesDepth = false;     // gl_FragDepth
  bool mayDiscard = false;      // contains discard: no early depth/stencil test
  // The shader reads nothing of the batch (no varyings, gl_FragCoord, gl_FrontFacing,
  // gl_PointCoord or helper state), never discards and writes no depth, so every lane of every
  // batch gets the same colours. The vector paths then shade one full batch per worker and
  // draw, and reuse its colours for the next batches (FragmentShader::repeat).
  bool uniformOutputs = false;
};

// Wraps a callable as a DrawShader (each worker calls the same callable, which must be thread-safe).
DrawShader lambdaShader(std::function<void(const FragmentBatch&, FragmentOutput&)> fn, int outputs = 1);

// --- feedback and selection --------------------------------------------------

// A vertex of a primitive as GL's feedback and selection modes see it (GL 2.1 sections 5.2-5.3):
// after assembly, culling, polygon mode and clipping against the view volume and the clip
// planes, in window coordinates; `w` is the clip w. `varyings` are the vertex's (flat ones from
// the provoking vertex; a back-facing polygon's two-sided pairs give the back ones).
struct FeedbackVertex {
  double x = 0, y = 0, z = 0, w = 1;
  const float* varyings = nullptr;
};

// Receives the primitives of Pipeline::feedback, in the order they would be rasterized.
class PrimitiveSink {
 public:
  virtual ~PrimitiveSink() = default;
  virtual void point(const FeedbackVertex& v) = 0;
  // `reset`: the line stipple counter was reset for this segment (GL_LINE_RESET_TOKEN).
  virtual void line(const FeedbackVertex& a, const FeedbackVertex& b, bool reset) = 0;
  // A polygon (a triangle of the draw, clipped) of n >= 3 vertices.
  virtual void polygon(const FeedbackVertex* v, int n) = 0;
};

// --- the pipeline ------------------------------------------------------------

struct DrawStats {
  uint64_t primitives = 0;   // after assembly, before clipping and culling
  uint64_t rasterized = 0;   // triangles/lines/points sent to tiles
  uint64_t quads = 0;        // 2x2 quads shaded
  uint64_t fragments = 0;    // covered lanes shaded
  uint64_t batches = 0;
  // Fragments (samples, in a multisampled framebuffer) that passed the per-fragment tests up to
  // and including the depth test (scissor, alpha, stencil, depth; a disabled test passes): GL's
  // samples-passed count (occlusion queries).
  uint64_t samplesPassed = 0;
};

// Owns the worker threads and per-draw scratch. One draw at a time: draw() is not re-entrant
// and a Pipeline must not be shared by threads that draw concurrently.
class Pipeline {
 public:
  // threads: worker count; 0 = one per core, 1 = draw on the calling thread only.
  explicit Pipeline(int threads = 0);
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  int threads() const;

  // Runs job(worker, item) for every item in [0, count) on the pipeline's threads (the caller's
  // is worker 0, the others 1 .. threads() - 1), each item once, taken in order by whichever
  // worker is free; returns when all are done. After an exception the workers take no more
  // items and the first exception is rethrown. Not reentrant, and not during a draw.
  void parallelFor(int count, const std::function<void(int worker, int item)>& job);

  // The scalar reference paths instead of the vector ones (batches of whole 8x8 blocks,
  // interpolation and colour packing four lanes a step, two-pixel stores). Both give the
  // same image; tests compare them.
  void setReference(bool reference);

  // Draws `indexCount` indices (null `indices`: 0, 1, 2, ...) of `mode`. Throws std::invalid_argument
  // on bad input (index out of range, missing position, too many varyings) before touching the
  // framebuffer; rethrows what a FragmentShader throws. The image does not depend on the thread count.
  DrawStats draw(Framebuffer& fb, const DrawState& state, PrimitiveMode mode, const Vertices& vertices,
                 const uint32_t* indices, int indexCount, const DrawShader& shader);

  // The primitives draw() would rasterize, given to `sink` instead (no fragment is made). Takes
  // the same input and throws as draw() does; the stats count primitives.
  DrawStats feedback(const DrawState& state, PrimitiveMode mode, const Vertices& vertices, const uint32_t* indices,
                     int indexCount, PrimitiveSink& sink);

  static constexpr int kMaxVaryings = 256;  // varying float components

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vgpu::raster
