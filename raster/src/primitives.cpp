// Primitive assembly (GL 2.1 modes, provoking vertex, quads and polygons split
// as Mesa's llvmpipe splits them), facing, culling, polygon mode, then clipping
// and set-up.
#include <algorithm>
#include <cmath>
#include <memory>
#include <initializer_list>
#include <cstring>
#include <stdexcept>
#include <string>

#include "setup_util.h"

namespace vgpu::raster::detail {

namespace {

constexpr int kMaxRecord = 5 + kMaxClipDistances + Pipeline::kMaxVaryings;
constexpr int kMaxPolyVerts = 3 + 10 + kMaxClipDistances + 2;

// Edge flags of a triangle from a split quad or polygon: bit i = edge from vertex i to i+1 is
// an edge of the original polygon (drawn in line mode; its first vertex is drawn in point mode).
constexpr uint8_t kAllEdges = 7;

VertexLayout layoutOf(const DrawContext& ctx, const Vertices& v) {
  VertexLayout layout;
  layout.numClip = std::min(v.clipDistances.data ? v.clipDistances.components : 0, kMaxClipDistances);
  layout.numVaryings = ctx.numVaryings;
  return layout;
}

// The records and clip codes of vertices [begin, end) (records and codes already sized);
// true when one of them is outside a clip plane.
bool buildRecords(const DrawState& st, const VertexLayout& layout, const ClipPlanes& planes, const Vertices& v,
                  int begin, int end, float* records, uint32_t* codes) {
  const int stride = layout.stride();
  // Arrays of one record per vertex (components one after another) are copied a record at a time.
  auto packed = [](const VertexArray& a) { return a.block <= 0 && a.componentStride == 1; };
  const bool packedPosition = packed(v.position), packedVaryings = layout.numVaryings > 0 && packed(v.varyings);
  for (int i = begin; i < end; ++i) {
    float* r = &records[size_t(i) * stride];
    if (packedPosition) std::memcpy(r, v.position.data + size_t(i) * size_t(v.position.vertexStride), 4 * sizeof(float));
    else for (int c = 0; c < 4; ++c) r[c] = v.position.at(i, c);
    for (int c = 0; c < layout.numClip; ++c) r[layout.clipOffset() + c] = v.clipDistances.at(i, c);
    r[layout.pointSizeOffset()] = v.pointSize.data ? v.pointSize.at(i, 0) : st.pointSize;
    if (packedVaryings)
      std::memcpy(r + layout.varyingOffset(), v.varyings.data + size_t(i) * size_t(v.varyings.vertexStride),
                  size_t(layout.numVaryings) * sizeof(float));
    else for (int c = 0; c < layout.numVaryings; ++c) r[layout.varyingOffset() + c] = v.varyings.at(i, c);
  }
  bool outside = false;
  for (int i = begin; i < end; ++i) {
    codes[i] = outcode(planes, layout, &records[size_t(i) * stride]);
    outside = outside || codes[i] != 0;
  }
  return outside;
}

class FrontEnd {
 public:
  // `records` and `codes`: the vertex records to build, or (`built`) built already.
  FrontEnd(DrawContext& ctx, const Vertices& v, DrawStats& stats, std::vector<float>& records,
           std::vector<uint32_t>& codes, bool built = false)
      : ctx_(ctx), st_(*ctx.state), stats_(stats), records_(records), codes_(codes), sink_(ctx.sink) {
    layout_ = layoutOf(ctx, v);
    planes_ = makeClipPlanes(st_, layout_);
    if (sink_) feedbackVaryings_.assign(size_t(kMaxPolyVerts) * size_t(std::max(1, layout_.numVaryings)), 0.0f);
    if (!built) {
      records_.resize(size_t(v.count) * layout_.stride());
      codes_.resize(v.count);
      anyOutside_ = buildRecords(st_, layout_, planes_, v, 0, v.count, records_.data(), codes_.data());
    }

    // Flat slots: a back slot of a two-sided pair is flat when its front slot is.
    flat_.assign(layout_.numVaryings, false);
    for (uint16_t f : ctx.flatVaryings) flat_[f] = true;
    sp_.frontSource.resize(layout_.numVaryings);
    sp_.backSource.resize(layout_.numVaryings);
    for (int i = 0; i < layout_.numVaryings; ++i) sp_.frontSource[i] = sp_.backSource[i] = uint16_t(i);
    for (const Vertices::SidePair& pair : v.twoSided)
      for (int c = 0; c < pair.components; ++c) {
        sp_.backSource[pair.front + c] = uint16_t(pair.back + c);
        if (flat_[pair.front + c]) flat_[pair.back + c] = true;
      }
    for (int i = 0; i < layout_.numVaryings; ++i)
      if (flat_[i]) flatList_.push_back(uint16_t(i));

    const Rect& vp = st_.viewport;
    sp_.scaleX = vp.width * 0.5;
    sp_.scaleY = vp.height * 0.5;
    sp_.offsetX = vp.x + vp.width * 0.5;
    sp_.offsetY = vp.y + vp.height * 0.5;
    double n = std::clamp(st_.depthNear, 0.0, 1.0), f = std::clamp(st_.depthFar, 0.0, 1.0);
    sp_.scaleZ = (f - n) * 0.5;
    sp_.offsetZ = (f + n) * 0.5;
    sp_.lineWidth = st_.lineWidth;
    sp_.pointSize = st_.pointSize;
    sp_.pointSizeFromVertex = v.pointSize.data != nullptr;
    // Multisampling ignores GL_LINE_SMOOTH and GL_POINT_SMOOTH (GL 2.1 sections 3.4.3, 3.5.4).
    sp_.lineSmooth = st_.lineSmooth && !ctx_.perSample;
    sp_.pointSmooth = st_.pointSmooth && !st_.pointSprite && !ctx_.perSample;
    sp_.vpMinX = vp.x;
    sp_.vpMinY = vp.y;
    sp_.vpMaxX = int(std::min<int64_t>(int64_t(vp.x) + vp.width - 1, INT32_MAX));
    sp_.vpMaxY = int(std::min<int64_t>(int64_t(vp.y) + vp.height - 1, INT32_MAX));
  }

  // Some vertex of the draw lies outside a clip plane: llvmpipe then sends the whole draw
  // through its draw module's clipping pipeline, which splits quads its own way.
  bool anyOutside() const { return anyOutside_; }
  void useEdgeFlags(const uint8_t* flags) { edgeFlags_ = flags; }
  void point(uint32_t a) {
    ++stats_.primitives;
    stippleCounter_ = 0;
    pointRecord(rec(a), codes_[a] & planes_.linePlanes(), true, 0.0);
  }

  // `reset`: the line stipple counter starts again (an independent line, a strip's first).
  void line(uint32_t a, uint32_t b, uint32_t provoking, bool reset) {
    ++stats_.primitives;
    if (reset) stippleCounter_ = 0;
    lineRecords(rec(a), rec(b), codes_[a] & planes_.linePlanes(), codes_[b] & planes_.linePlanes(), rec(provoking), true,
                0.0, reset);
  }

  // `reset`: the triangle begins a polygon of the draw (its line-mode edges restart the stipple).
  void triangle(uint32_t a, uint32_t b, uint32_t c, uint32_t provoking, uint8_t edges = kAllEdges,
                bool reset = true) {
    ++stats_.primitives;
    if (edgeFlags_) {
      const uint32_t v[3] = {a, b, c};
      for (int e = 0; e < 3; ++e)
        if (!edgeFlags_[v[e]]) edges &= uint8_t(~(1u << e));
    }
    const float* r[3] = {rec(a), rec(b), rec(c)};
    // Facing, culling and polygon mode come first: filled polygons clip against the guard band,
    // their lines and points (polygon mode) against the view volume.
    uint32_t code[3] = {codes_[a], codes_[b], codes_[c]};
    if (code[0] & code[1] & code[2] & planes_.polygonPlanes()) return;  // all outside one plane
    // Facing from the clip-space determinant: its sign is the window-space winding of whatever
    // part survives clipping, even when some w < 0.
    double det = 0.0;
    {
      const float* p0 = r[0];
      const float* p1 = r[1];
      const float* p2 = r[2];
      det = double(p0[0]) * (double(p1[1]) * p2[3] - double(p2[1]) * p1[3]) -
            double(p1[0]) * (double(p0[1]) * p2[3] - double(p2[1]) * p0[3]) +
            double(p2[0]) * (double(p0[1]) * p1[3] - double(p1[1]) * p0[3]);
    }
    if (!(det != 0.0)) return;
    bool ccw = det > 0.0;
    bool front = ccw == (st_.frontFace == FrontFace::CCW);
    if (st_.cullEnable) {
      if (st_.cullFace == Face::FrontAndBack) return;
      if ((st_.cullFace == Face::Front) == front) return;
    }
    PolygonMode mode = front ? st_.polygonModeFront : st_.polygonModeBack;
    const float* prov = rec(provoking);
    if (mode == PolygonMode::Fill) {
      stippleCounter_ = 0;
      fill(r, code, prov, front);
      return;
    }
    double zOffset = 0.0;
    bool offset = mode == PolygonMode::Line ? st_.offsetLine : st_.offsetPoint;
    if (offset && r[0][3] > 0 && r[1][3] > 0 && r[2][3] > 0) {
      double win[3][3];
      for (int i = 0; i < 3; ++i) {
        double iw = 1.0 / r[i][3];
        win[i][0] = sp_.offsetX + r[i][0] * iw * sp_.scaleX;
        win[i][1] = sp_.offsetY + r[i][1] * iw * sp_.scaleY;
        win[i][2] = sp_.offsetZ + r[i][2] * iw * sp_.scaleZ;
      }
      zOffset = polygonOffset(st_, win);
    }
    // Edges (and their first vertices) in the order Mesa's draw module takes them: v2-v0, v0-v1, v1-v2.
    if (reset) stippleCounter_ = 0;
    for (int i : {2, 0, 1}) {
      if (!(edges & (1u << i))) continue;
      if (mode == PolygonMode::Line) {
        lineRecords(r[i], r[(i + 1) % 3], code[i] & planes_.linePlanes(), code[(i + 1) % 3] & planes_.linePlanes(),
                    prov, front, zOffset, reset);
        reset = false;
      } else {
        pointRecord(withFlat(r[i], prov, tmpA_), code[i] & planes_.linePlanes(), front, zOffset);
      }
    }
  }

 private:
  const float* rec(uint32_t i) const { return &records_[size_t(i) * layout_.stride()]; }

  // Copy of `r` with flat varyings taken from the provoking vertex.
  const float* withFlat(const float* r, const float* prov, float* out) const {
    if (flatList_.empty() || r == prov) return r;
    std::memcpy(out, r, layout_.stride() * sizeof(float));
    const int vo = layout_.varyingOffset();
    for (uint16_t f : flatList_) out[vo + f] = prov[vo + f];
    return out;
  }

  // A record as the feedback sink sees it; `slot` picks the scratch of the varyings.
  FeedbackVertex feedbackVertex(const float* r, bool front, int slot) {
    const Win w = toWindow(sp_, r);
    FeedbackVertex v;
    v.x = w.x, v.y = w.y, v.z = w.z, v.w = r[3];
    const int n = layout_.numVaryings, vo = layout_.varyingOffset();
    float* out = &feedbackVaryings_[size_t(slot) * size_t(n)];
    for (int i = 0; i < n; ++i) out[i] = r[vo + (front ? sp_.frontSource[i] : sp_.backSource[i])];
    v.varyings = out;
    return v;
  }

  void fill(const float* r[3], const uint32_t code[3], const float* prov, bool front) {
    const int stride = layout_.stride();
    if (sink_) {
      // Clipped against the view volume too (nothing scissors feedback).
      for (int i = 0; i < 3; ++i) std::memcpy(poly_ + i * stride, withFlat(r[i], prov, tmpA_), stride * sizeof(float));
      const uint32_t mask = (code[0] | code[1] | code[2]) & planes_.linePlanes();
      const int n = mask ? clipPolygon(planes_, mask, layout_, poly_, 3, scratch_) : 3;
      if (n < 3) return;
      FeedbackVertex v[kMaxPolyVerts];
      for (int i = 0; i < n; ++i) v[i] = feedbackVertex(poly_ + i * stride, front, i);
      ++stats_.rasterized;
      sink_->polygon(v, n);
      return;
    }
    const bool offset = st_.offsetFill;
    uint32_t clipMask = (code[0] | code[1] | code[2]) & planes_.polygonPlanes();
    float* poly = poly_;
    for (int i = 0; i < 3; ++i) std::memcpy(poly + i * stride, withFlat(r[i], prov, tmpA_), stride * sizeof(float));
    if (clipMask == 0) {
      ++stats_.rasterized;
      setupTriangle(ctx_, sp_, layout_, poly, poly + stride, poly + 2 * stride, front, offset);
      return;
    }
    int n = clipPolygon(planes_, clipMask, layout_, poly, 3, scratch_);
    for (int i = 1; i + 1 < n; ++i) {
      ++stats_.rasterized;
      setupTriangle(ctx_, sp_, layout_, poly, poly + i * stride, poly + (i + 1) * stride, front, offset);
    }
  }

  void lineRecords(const float* a, const float* b, uint32_t ca, uint32_t cb, const float* prov, bool front,
                   double zOffset, bool reset) {
    if (ca & cb) return;
    const int stride = layout_.stride();
    std::memcpy(lineA_, withFlat(a, prov, tmpA_), stride * sizeof(float));
    std::memcpy(lineB_, withFlat(b, prov, tmpA_), stride * sizeof(float));
    if ((ca | cb) && !clipLine(planes_, ca | cb, layout_, lineA_, lineB_)) return;
    ++stats_.rasterized;
    if (sink_) return sink_->line(feedbackVertex(lineA_, front, 0), feedbackVertex(lineB_, front, 1), reset);
    if (st_.lineStipple) return stippledLine(front, zOffset);
    setupLine(ctx_, sp_, layout_, lineA_, lineB_, front, zOffset);
  }

  // The clipped line lineA_-lineB_ cut into the pieces its stipple draws: the counter steps one
  // pixel along the major axis at a time, and a piece runs over the steps whose bit is set. A
  // piece's ends are interpolated in window space (1/w too), and the counter moves on by the
  // steps taken (the length rounded up), as Mesa's draw module does.
  void stippledLine(bool front, double zOffset) {
    const Win wa = toWindow(sp_, lineA_), wb = toWindow(sp_, lineB_);
    if (!usable(wa) || !usable(wb)) return;
    const float length = std::max(std::fabs(float(wa.x) - float(wb.x)), std::fabs(float(wa.y) - float(wb.y)));
    const int factor = std::clamp(st_.lineStippleFactor, 1, 256);
    const int counter = int(stippleCounter_);
    auto drawn = [&](int i) { return (st_.lineStipplePattern >> (((counter + i) / factor) & 15)) & 1; };
    auto piece = [&](float t0, float t1) {
      const float* a = t0 > 0.0f ? interpolated(wa, wb, t0, pieceA_) : lineA_;
      const float* b = t1 < 1.0f ? interpolated(wa, wb, t1, pieceB_) : lineB_;
      setupLine(ctx_, sp_, layout_, a, b, front, zOffset);
    };
    bool on = false;
    float start = 0.0f;
    int i = 0;
    for (; float(i) < length; ++i) {
      const bool bit = drawn(i);
      if (bit == on) continue;
      if (on && start != float(i)) piece(start / length, float(i) / length);
      if (!on) start = float(i);
      on = bit;
    }
    if (on && start < length) piece(start / length, 1.0f);
    stippleCounter_ += std::ceil(length);
  }

  // The record at t along lineA_-lineB_ in window space, into `out`.
  float* interpolated(const Win& wa, const Win& wb, float t, float* out) const {
    const int stride = layout_.stride();
    const double iw = wa.iw + (wb.iw - wa.iw) * t, w = 1.0 / iw;
    const double ndc[3] = {(wa.x + (wb.x - wa.x) * t - sp_.offsetX) / sp_.scaleX,
                           (wa.y + (wb.y - wa.y) * t - sp_.offsetY) / sp_.scaleY,
                           sp_.scaleZ != 0.0 ? (wa.z + (wb.z - wa.z) * t - sp_.offsetZ) / sp_.scaleZ : 0.0};
    for (int k = 0; k < stride; ++k) out[k] = lineA_[k] + (lineB_[k] - lineA_[k]) * t;
    for (int k = 0; k < 3; ++k) out[k] = float(ndc[k] * w);
    out[3] = float(w);
    if (sp_.scaleZ == 0.0) out[2] = float((wa.z - sp_.offsetZ) * w);  // a zero depth range: any z maps to it
    return out;
  }

  void pointRecord(const float* r, uint32_t code, bool front, double zOffset) {
    // A point goes when its centre is outside a plane (the view volume included); a wide point
    // near the edge keeps its part outside the viewport, as on Mesa.
    if (code) return;
    ++stats_.rasterized;
    if (sink_) return sink_->point(feedbackVertex(r, front, 0));
    setupPoint(ctx_, sp_, layout_, r, front, zOffset);
  }

  DrawContext& ctx_;
  const DrawState& st_;
  DrawStats& stats_;
  VertexLayout layout_;
  ClipPlanes planes_;
  SetupParams sp_;
  std::vector<float>& records_;
  std::vector<uint32_t>& codes_;
  bool anyOutside_ = false;
  std::vector<bool> flat_;
  std::vector<uint16_t> flatList_;
  float poly_[kMaxPolyVerts * kMaxRecord];
  float scratch_[kMaxPolyVerts * kMaxRecord];
  float tmpA_[kMaxRecord];
  float lineA_[kMaxRecord], lineB_[kMaxRecord];
  float pieceA_[kMaxRecord], pieceB_[kMaxRecord];
  float stippleCounter_ = 0.0f;
  PrimitiveSink* sink_;
  const uint8_t* edgeFlags_ = nullptr;  // of the draw's triangles, quads and polygons
  std::vector<float> feedbackVaryings_;  // kMaxPolyVerts vertices' varyings, with a sink
};

// The primitives [begin, last) of the draw (by their number in the draw's sequence) through `fe`.
void assemble(DrawContext& ctx, FrontEnd* fe, PrimitiveMode mode, const Vertices& vertices, const uint32_t* indices,
              int n, int begin, int last);

}  // namespace

void linkAttributes(DrawContext& ctx) {
  for (Prim& p : ctx.prims) p.attrs = ctx.attrs.data() + p.attrOffset;
}

void configureShard(DrawContext& shard, const DrawContext& ctx) {
  shard.state = ctx.state;
  shard.shader = ctx.shader;
  shard.fb = ctx.fb;
  shard.samples = ctx.samples;
  shard.perSample = ctx.perSample;
  shard.numVaryings = ctx.numVaryings;
  shard.smoothVaryings = ctx.smoothVaryings;
  shard.noPerspVaryings = ctx.noPerspVaryings;
  shard.flatVaryings = ctx.flatVaryings;
  shard.prims.clear();
  shard.attrs.clear();
  shard.clipMinX = ctx.clipMinX;
  shard.clipMinY = ctx.clipMinY;
  shard.clipMaxX = ctx.clipMaxX;
  shard.clipMaxY = ctx.clipMaxY;
  shard.zMin = ctx.zMin;
  shard.zMax = ctx.zMax;
  shard.earlyTests = ctx.earlyTests;
  shard.earlyDepthStencil = ctx.earlyDepthStencil;
  shard.pointSprite = ctx.pointSprite;
  shard.anyPoints = false;
  shard.anySmooth = false;
  shard.upperLeftOrigin = ctx.upperLeftOrigin;
  shard.reference = ctx.reference;
  shard.sink = ctx.sink;
  shard.tilesX = ctx.tilesX;
  shard.tilesY = ctx.tilesY;
  shard.bins.resize(ctx.bins.size());
  for (auto& bin : shard.bins) bin.clear();
  shard.parts.clear();
}

void buildPrimitives(DrawContext& ctx, PrimitiveMode mode, const Vertices& vertices, const uint32_t* indices,
                     int n, DrawStats& stats) {
  auto fe = std::make_unique<FrontEnd>(ctx, vertices, stats, ctx.records, ctx.codes);
  assemble(ctx, fe.get(), mode, vertices, indices, n, 0, INT32_MAX);
}

bool buildPrimitivesParallel(DrawContext& ctx, std::vector<std::unique_ptr<DrawContext>>& shards, PrimitiveMode mode,
                             const Vertices& vertices, const uint32_t* indices, int n, DrawStats& stats,
                             const ParallelRun& run) {
  int primitives = 0;
  switch (mode) {
    case PrimitiveMode::Points: primitives = n; break;
    case PrimitiveMode::Lines: primitives = n / 2; break;
    case PrimitiveMode::Triangles: primitives = n / 3; break;
    case PrimitiveMode::TriangleStrip:
    case PrimitiveMode::TriangleFan: primitives = std::max(0, n - 2); break;
    default: return false;  // strips of lines (the stipple), quads and polygons (their split) go on
  }
  if (shards.empty() || ctx.sink) return false;
  const VertexLayout layout = layoutOf(ctx, vertices);
  const ClipPlanes planes = makeClipPlanes(*ctx.state, layout);
  ctx.records.resize(size_t(vertices.count) * layout.stride());
  ctx.codes.resize(size_t(vertices.count));
  // Unindexed lists: a shard's primitives use its own range of vertices, whose records it
  // builds itself. Otherwise the records are built first, in ranges of vertices.
  const int perPrimitive = mode == PrimitiveMode::Points ? 1 : mode == PrimitiveMode::Lines ? 2 : 3;
  const bool ownVertices = !indices && (mode == PrimitiveMode::Points || mode == PrimitiveMode::Lines ||
                                        mode == PrimitiveMode::Triangles);
  if (!ownVertices) {
    constexpr int kVertexChunk = 4096;
    run((vertices.count + kVertexChunk - 1) / kVertexChunk, [&](int, int item) {
      buildRecords(*ctx.state, layout, planes, vertices, item * kVertexChunk,
                   std::min(vertices.count, (item + 1) * kVertexChunk), ctx.records.data(), ctx.codes.data());
    });
  }
  const int parts = int(shards.size());
  std::vector<DrawStats> partStats(static_cast<size_t>(parts));
  run(parts, [&](int, int k) {
    if (!shards[size_t(k)]) shards[size_t(k)] = std::make_unique<DrawContext>();
    DrawContext& shard = *shards[size_t(k)];
    configureShard(shard, ctx);
    const int first = int(int64_t(primitives) * k / parts), last = int(int64_t(primitives) * (k + 1) / parts);
    if (ownVertices)
      buildRecords(*ctx.state, layout, planes, vertices, first * perPrimitive, last * perPrimitive, ctx.records.data(),
                   ctx.codes.data());
    shard.prims.reserve(size_t(last - first));
    auto fe = std::make_unique<FrontEnd>(shard, vertices, partStats[size_t(k)], ctx.records, ctx.codes, true);
    assemble(shard, fe.get(), mode, vertices, indices, n, first, last);
    linkAttributes(shard);
  });
  for (int k = 0; k < parts; ++k) {
    const DrawContext& shard = *shards[size_t(k)];
    ctx.anyPoints = ctx.anyPoints || shard.anyPoints;
    ctx.anySmooth = ctx.anySmooth || shard.anySmooth;
    stats.primitives += partStats[size_t(k)].primitives;
    stats.rasterized += partStats[size_t(k)].rasterized;
  }
  return true;
}

namespace {

void assemble(DrawContext& ctx, FrontEnd* fe, PrimitiveMode mode, const Vertices& vertices, const uint32_t* indices,
              int n, int begin, int last) {
  // Edge flags apply to independent triangles, quads and polygons only (GL 2.1 section 2.6.2).
  if (mode == PrimitiveMode::Triangles || mode == PrimitiveMode::Quads || mode == PrimitiveMode::Polygon)
    fe->useEdgeFlags(vertices.edgeFlags);
  auto idx = [&](int i) -> uint32_t { return indices ? indices[i] : uint32_t(i); };
  // The primitive each call assembles, by sequence positions (FragmentBatch::primitive).
  auto source = [&ctx](std::initializer_list<int> seq, int provoking = -1) {
    PrimitiveSource& s = ctx.source;
    s.count = 0;
    for (int v : seq) s.vertices[s.count++] = v;
    if (provoking >= 0 && std::find(s.vertices, s.vertices + s.count, provoking) == s.vertices + s.count)
      s.vertices[s.count++] = provoking;
  };
  const bool first = ctx.state->provoking == ProvokingVertex::First;
  switch (mode) {
    case PrimitiveMode::Points:
      for (int i = begin; i < n && i < last; ++i) source({i}), fe->point(idx(i));
      break;
    case PrimitiveMode::Lines:
      for (int i = 2 * begin; i + 1 < n && i / 2 < last; i += 2)
        source({i, i + 1}), fe->line(idx(i), idx(i + 1), idx(first ? i : i + 1), true);
      break;
    case PrimitiveMode::LineStrip:
    case PrimitiveMode::LineLoop:
      for (int i = 0; i + 1 < n; ++i) source({i, i + 1}), fe->line(idx(i), idx(i + 1), idx(first ? i : i + 1), i == 0);
      if (mode == PrimitiveMode::LineLoop && n >= 2)
        source({n - 1, 0}), fe->line(idx(n - 1), idx(0), idx(first ? n - 1 : 0), false);
      break;
    case PrimitiveMode::Triangles:
      for (int i = 3 * begin; i + 2 < n && i / 3 < last; i += 3)
        source({i, i + 1, i + 2}), fe->triangle(idx(i), idx(i + 1), idx(i + 2), idx(first ? i : i + 2));
      break;
    case PrimitiveMode::TriangleStrip:
      // Odd triangles swap their first two vertices to keep the strip's winding.
      for (int i = begin; i + 2 < n && i < last; ++i) {
        uint32_t prov = idx(first ? i : i + 2);
        if (i & 1)
          source({i + 1, i, i + 2}), fe->triangle(idx(i + 1), idx(i), idx(i + 2), prov);
        else
          source({i, i + 1, i + 2}), fe->triangle(idx(i), idx(i + 1), idx(i + 2), prov);
      }
      break;
    case PrimitiveMode::TriangleFan:
      for (int i = 1 + begin; i + 1 < n && i - 1 < last; ++i)
        source({0, i, i + 1}), fe->triangle(idx(0), idx(i), idx(i + 1), idx(first ? i : i + 1));
      break;
    case PrimitiveMode::Quads:
      // Quads ignore the provoking-vertex convention: the last vertex is always provoking.
      // Split as Mesa's llvmpipe splits them: along v1-v3 under the first-vertex convention,
      // when a varying is flat or when a vertex of the draw is outside the clip volume (its
      // clipping pipeline splits so), else along v0-v2. Edge flags hide the diagonal in line mode.
      for (int i = 0; i + 3 < n; i += 4) {
        if (first) {
          source({i + 3, i, i + 1}), fe->triangle(idx(i + 3), idx(i), idx(i + 1), idx(i + 3), 0b011);
          source({i + 3, i + 1, i + 2}), fe->triangle(idx(i + 3), idx(i + 1), idx(i + 2), idx(i + 3), 0b110, false);
        } else if (!ctx.flatVaryings.empty() || fe->anyOutside()) {
          source({i, i + 1, i + 3}), fe->triangle(idx(i), idx(i + 1), idx(i + 3), idx(i + 3), 0b101);
          source({i + 1, i + 2, i + 3}), fe->triangle(idx(i + 1), idx(i + 2), idx(i + 3), idx(i + 3), 0b011, false);
        } else {
          source({i, i + 1, i + 2}, i + 3), fe->triangle(idx(i), idx(i + 1), idx(i + 2), idx(i + 3), 0b011);
          source({i, i + 2, i + 3}), fe->triangle(idx(i), idx(i + 2), idx(i + 3), idx(i + 3), 0b110, false);
        }
      }
      break;
    case PrimitiveMode::QuadStrip:
      // Quad k is v2k, v2k+1, v2k+3, v2k+2; its last vertex (v2k+3) is provoking.
      for (int i = 0; i + 3 < n; i += 2) {
        source({i, i + 1, i + 3}), fe->triangle(idx(i), idx(i + 1), idx(i + 3), idx(i + 3), 0b011);
        source({i, i + 3, i + 2}), fe->triangle(idx(i), idx(i + 3), idx(i + 2), idx(i + 3), 0b110, false);
      }
      break;
    case PrimitiveMode::Polygon:
      // A fan around v0; the first vertex is provoking (GL's rule for polygons).
      for (int i = 1; i + 1 < n; ++i) {
        uint8_t edges = 0b010;  // vi -> vi+1
        if (i == 1) edges |= 0b001;
        if (i + 2 == n) edges |= 0b100;
        source({0, i, i + 1}), fe->triangle(idx(0), idx(i), idx(i + 1), idx(0), edges, i == 1);
      }
      break;
    default:
      throw std::invalid_argument("raster: unknown primitive mode " + std::to_string(int(mode)));
  }
}

}  // namespace

}  // namespace vgpu::raster::detail
