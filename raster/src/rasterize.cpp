// Tile rasterization: primitives of one tile, in submission order, into 2x2
// quads; quads into batches of up to 16; interpolation, shading, and the
// fragment operations in lane order (which is primitive order per pixel).
#include <bit>
#include <cmath>

#include <cstdlib>
#include <cstring>
#include <string_view>

#include "avx2.h"
#include "fragment_ops.h"
#include "simd.h"
#include "worker.h"

namespace vgpu::raster::detail {

bool avx2Paths() {
  static const bool on = [] {
#if defined(__x86_64__) || defined(__i386__)
    const char* isa = std::getenv("VGPU_ISA");
    return !(isa && std::string_view(isa) == "baseline") && __builtin_cpu_supports("avx2");
#else
    return false;
#endif
  }();
  return on;
}

WorkerState* createWorkerState() { return new WorkerState(); }
void destroyWorkerState(WorkerState* w) { delete w; }

namespace {

inline float evalPlane(const float p[3], float dx, float dy) { return p[0] + p[1] * dx + p[2] * dy; }

inline float sat(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

// Alpha factors of lanes [a, b) of a smooth line or point (smooth.cpp), and the lanes a
// point's circle leaves out.
void smoothCoverage(const Prim& p, WorkerState& w, int a, int b) {
  for (int l = a; l < b; ++l) {
    const float dx = w.x[l] - p.x0, dy = w.y[l] - p.y0;
    const float u = evalPlane(p.su, dx, dy), v = evalPlane(p.sv, dx, dy);
    if (p.smooth == 1) {
      w.smoothCoverage[l] = sat(p.sa - std::fabs(u)) * sat(p.sb - std::fabs(v));
    } else {
      const float d = u * u + v * v;
      if (d > 1.0f) w.smoothKill |= uint64_t(1) << l;
      w.smoothCoverage[l] = p.sb >= d ? (1.0f / (1.0f - p.sb)) * (1.0f - d) : 1.0f;
    }
  }
}

// Calls f(prim, firstLane, endLane) for each run of the batch's quads from one primitive.
template <class F>
void forEachRun(const WorkerState& w, F f) {
  for (int q = 0; q < w.quads;) {
    const Prim& p = *w.quadPrim[q];
    int e = q + 1;
    while (e < w.quads && w.quadPrim[e] == &p) ++e;
    f(p, 4 * q, 4 * e);
    q = e;
  }
}

// gl_PointCoord of a batch without points: zeros, written once until a point comes.
void zeroPointCoord(WorkerState& w) {
  if (!w.pointCoordZero) {
    std::fill(w.pointCoord, w.pointCoord + 2 * kMaxLanes, 0.0f);
    w.pointCoordZero = true;
  }
}

// Interpolation per run of quads from one primitive, as loops over the run's lanes
// (the reference: interpolateVector computes the same bits four lanes at a time).
void interpolateReference(const DrawContext& ctx, WorkerState& w) {
  if (ctx.anySmooth) {
    std::fill(w.smoothCoverage, w.smoothCoverage + 4 * w.quads, 1.0f);
    w.smoothKill = 0;
  }
  if (ctx.anyPoints) w.pointCoordZero = false;
  else zeroPointCoord(w);
  forEachRun(w, [&](const Prim& p, int a, int b) {
    const float zMin = float(ctx.zMin), zMax = float(ctx.zMax);
    for (int l = a; l < b; ++l) {
      float dx = w.x[l] - p.x0, dy = w.y[l] - p.y0;
      w.z[l] = std::max(zMin, std::min(evalPlane(p.zf, dx, dy), zMax));  // NaN -> zMin
      float iw = evalPlane(p.iw, dx, dy);
      float r = 1.0f / iw;
      w.w[l] = iw;
      w.pb1[l] = evalPlane(p.p1, dx, dy) * r;
      w.pb2[l] = evalPlane(p.p2, dx, dy) * r;
      w.sb1[l] = evalPlane(p.s1, dx, dy);
      w.sb2[l] = evalPlane(p.s2, dx, dy);
    }
    if (!ctx.anyPoints) {
      // No point in the draw: the coordinates stay zero from the last fill.
    } else if (p.kind == PrimKind::Point) {
      const float sign = ctx.upperLeftOrigin ? -1.0f : 1.0f;
      for (int l = a; l < b; ++l) {
        w.pointCoord[l] = 0.5f + (w.x[l] - p.pointCenter[0]) * p.pointInvSize;
        w.pointCoord[kMaxLanes + l] = 0.5f + sign * (w.y[l] - p.pointCenter[1]) * p.pointInvSize;
      }
    } else {
      std::fill(w.pointCoord + a, w.pointCoord + b, 0.0f);
      std::fill(w.pointCoord + kMaxLanes + a, w.pointCoord + kMaxLanes + b, 0.0f);
    }
    if (p.smooth) smoothCoverage(p, w, a, b);
    const float* attrs = p.attrs;
    for (uint16_t v : ctx.smoothVaryings) {
      const float a0 = attrs[3 * v], d1 = attrs[3 * v + 1], d2 = attrs[3 * v + 2];
      float* out = w.varyings + v * kMaxLanes;
      for (int l = a; l < b; ++l) out[l] = a0 + w.pb1[l] * d1 + w.pb2[l] * d2;
    }
    for (uint16_t v : ctx.noPerspVaryings) {
      const float a0 = attrs[3 * v], d1 = attrs[3 * v + 1], d2 = attrs[3 * v + 2];
      float* out = w.varyings + v * kMaxLanes;
      for (int l = a; l < b; ++l) out[l] = a0 + w.sb1[l] * d1 + w.sb2[l] * d2;
    }
    for (uint16_t v : ctx.flatVaryings) {
      float* out = w.varyings + v * kMaxLanes;
      std::fill(out + a, out + b, attrs[3 * v]);
    }
  });
}

// interpolateReference's planes for lanes [a, b) of one primitive, four lanes a step.
void interpolateRun(const DrawContext& ctx, WorkerState& w, const Prim& p, int a, int b) {
  using namespace simd;
  const f4 x0 = splat(p.x0), y0 = splat(p.y0), zMin = splat(float(ctx.zMin)), zMax = splat(float(ctx.zMax));
  const f4 z0 = splat(p.zf[0]), z1 = splat(p.zf[1]), z2 = splat(p.zf[2]);
  const f4 w0 = splat(p.iw[0]), w1 = splat(p.iw[1]), w2 = splat(p.iw[2]);
  const f4 a0 = splat(p.p1[0]), a1 = splat(p.p1[1]), a2 = splat(p.p1[2]);
  const f4 b0 = splat(p.p2[0]), b1 = splat(p.p2[1]), b2 = splat(p.p2[2]);
  const f4 c0 = splat(p.s1[0]), c1 = splat(p.s1[1]), c2 = splat(p.s1[2]);
  const f4 d0 = splat(p.s2[0]), d1 = splat(p.s2[1]), d2 = splat(p.s2[2]);
  const bool persp = !ctx.smoothVaryings.empty(), screen = !ctx.noPerspVaryings.empty();
  for (int l = a; l < b; l += 4) {
    const f4 dx = load(w.x + l) - x0, dy = load(w.y + l) - y0;
    store(w.z + l, maxOf(zMin, minOf(z0 + z1 * dx + z2 * dy, zMax)));
    const f4 iw = w0 + w1 * dx + w2 * dy;
    store(w.w + l, iw);
    if (persp) {
      const f4 r = splat(1.0f) / iw;
      store(w.pb1 + l, (a0 + a1 * dx + a2 * dy) * r);
      store(w.pb2 + l, (b0 + b1 * dx + b2 * dy) * r);
    }
    if (screen) {
      store(w.sb1 + l, c0 + c1 * dx + c2 * dy);
      store(w.sb2 + l, d0 + d1 * dx + d2 * dy);
    }
  }
  const float* attrs = p.attrs;
  for (uint16_t v : ctx.smoothVaryings) {
    const f4 e0 = splat(attrs[3 * v]), e1 = splat(attrs[3 * v + 1]), e2 = splat(attrs[3 * v + 2]);
    float* out = w.varyings + v * kMaxLanes;
    for (int l = a; l < b; l += 4) store(out + l, e0 + load(w.pb1 + l) * e1 + load(w.pb2 + l) * e2);
  }
  for (uint16_t v : ctx.noPerspVaryings) {
    const f4 e0 = splat(attrs[3 * v]), e1 = splat(attrs[3 * v + 1]), e2 = splat(attrs[3 * v + 2]);
    float* out = w.varyings + v * kMaxLanes;
    for (int l = a; l < b; l += 4) store(out + l, e0 + load(w.sb1 + l) * e1 + load(w.sb2 + l) * e2);
  }
  for (uint16_t v : ctx.flatVaryings) {
    float* out = w.varyings + v * kMaxLanes;
    std::fill(out + a, out + b, attrs[3 * v]);
  }
}

// What interpolateReference computes for the rows the batch reads (pb and sb only when
// a varying uses them), with the planes four lanes a step.
void interpolateVector(const DrawContext& ctx, WorkerState& w) {
  if (ctx.anyPoints || ctx.anySmooth) {
    interpolateReference(ctx, w);
    return;
  }
  zeroPointCoord(w);
  if (avx2Paths()) forEachRun(w, [&](const Prim& p, int a, int b) { avx2::interpolateRun(ctx, w, p, a, b); });
  else forEachRun(w, [&](const Prim& p, int a, int b) { interpolateRun(ctx, w, p, a, b); });
}

// Interpolates and shades the batch; `fill`: every lane, for DrawContext::uniformOutputs.
void shadeBatch(const DrawContext& ctx, WorkerState& w, FragmentShader& shader, FragmentOutput& out, int lanes,
                bool fill) {
  if (ctx.reference) interpolateReference(ctx, w);
  else if (!ctx.uniformOutputs) interpolateVector(ctx, w);
  FragmentBatch batch;
  batch.lanes = fill ? kMaxLanes : lanes;
  batch.coverage = fill ? ~uint64_t(0) : w.coverage;
  batch.frontFacing = w.front;
  batch.fragCoord = w.x;
  batch.x = w.x;
  batch.y = w.y;
  batch.z = w.z;
  batch.w = w.w;
  batch.varyings = w.varyings;
  batch.varyingCount = ctx.numVaryings;
  batch.pointCoord = w.pointCoord;
  // (Lanes past the batch's quads, shaded for uniform outputs, belong to no primitive.)
  static const PrimitiveSource none;
  for (int q = 0; q < kMaxQuads; ++q) w.quadSource[q] = q < w.quads ? &w.quadPrim[q]->source : &none;
  batch.primitive = w.quadSource;
  if (ctx.shader->writesDepth) std::copy(w.z, w.z + lanes, w.depth);
  shader.shade(batch, out);
  w.uniformDraw = fill ? ctx.drawSerial : 0;
}

void flush(const DrawContext& ctx, WorkerState& w, FragmentShader& shader, DrawStats& stats) {
  if (w.quads == 0) return;
  const int lanes = w.quads * 4;
  FragmentOutput out;
  out.color = w.color;
  out.depth = w.depth;
  out.discarded = 0;
  // A shader with uniform outputs shades every lane of one batch per worker (the batch's
  // inputs are not read; no lane is a helper), and the batches after reuse its colours.
  const bool ready = ctx.uniformOutputs && w.uniformDraw == ctx.drawSerial;
  const bool refused = w.repeatRefused;
  w.repeatRefused = false;
  if (!ready || refused || !shader.repeat()) shadeBatch(ctx, w, shader, out, lanes, ctx.uniformOutputs && !ready);
  if (ctx.anySmooth) {
    // Mesa scales the shader's colour 0 alpha, before the alpha test and blending.
    float* alpha = w.color + 3 * kMaxLanes;
    for (int l = 0; l < lanes; ++l) alpha[l] *= w.smoothCoverage[l];
    out.discarded |= w.smoothKill;
  }
  ++stats.batches;
  stats.quads += uint64_t(w.quads);
  stats.fragments += uint64_t(std::popcount(w.coverage));
  stats.samplesPassed += uint64_t(resolveBatch(ctx, w, out.discarded));
  w.quads = 0;
  w.coverage = 0;
  w.front = 0;
  w.blockX = -1;
  if (++w.batchId == 0) {
    std::memset(w.stamp, 0, sizeof(w.stamp));
    w.batchId = 1;
  }
}

// Window depth clamped to the draw's range (NaN -> its minimum), as stored in D24.
inline uint32_t quantizeClamped(const DrawContext& ctx, double z) {
  z = z > ctx.zMin ? (z < ctx.zMax ? z : ctx.zMax) : ctx.zMin;
  return uint32_t(z * 16777215.0 + 0.5);
}

// Quantised depth of a quad's four pixels for the depth test, from the plane in double:
// exact enough that a one-unit polygon offset changes the D24 value. (The shader's float
// z comes in flush().)
// `zd` (if given) receives the unquantised depths, from which samples' depths are offset.
inline void quadDepth(const DrawContext& ctx, const Prim& p, int qx, int qy, uint32_t zq[4], double* zd = nullptr) {
  const double dx0 = double(qx) + 0.5 - double(p.x0), dy0 = double(qy) + 0.5 - double(p.y0);
  const double zBase = p.z[0] + p.z[1] * dx0 + p.z[2] * dy0;
  const double z[4] = {zBase, zBase + p.z[1], zBase + p.z[2], zBase + p.z[1] + p.z[2]};
  for (int l = 0; l < 4; ++l) zq[l] = quantizeClamped(ctx, z[l]);
  if (zd) std::copy(z, z + 4, zd);
}

// Early depth/stencil of a multisampled quad: each covered sample against its own plane.
unsigned earlyTestsPerSample(const DrawContext& ctx, const Prim& p, const uint32_t pixels[4], uint8_t sm[4],
                             const uint32_t zqs[kMaxSamples][4]) {
  uint32_t* ds = ctx.fb->depthStencil();
  const size_t plane = ctx.fb->planeSize();
  unsigned mask = 0;
  for (int l = 0; l < 4; ++l) {
    for (int s = 0; s < kMaxSamples; ++s) {
      if (!(sm[l] & (1u << s))) continue;
      uint32_t& d = ds[size_t(s) * plane + pixels[l]];
      const bool pass = ctx.state->stencilTest ? depthStencilTest(*ctx.state, d, zqs[s][l], p.front)
                                               : depthOnlyTest(*ctx.state, d, zqs[s][l]);
      if (!pass) sm[l] = uint8_t(sm[l] & ~(1u << s));
    }
    if (sm[l]) mask |= 1u << l;
  }
  return mask;
}

// quadDepth's quantised depths (without the unquantised ones), two pixels a step: the same
// sums, products, clamp and conversion per pixel.
inline simd::u4 quadDepth4(const DrawContext& ctx, const Prim& p, int qx, int qy) {
  using namespace simd;
  const double dx0 = double(qx) + 0.5 - double(p.x0), dy0 = double(qy) + 0.5 - double(p.y0);
  const double zBase = p.z[0] + p.z[1] * dx0 + p.z[2] * dy0;
  const d2 bottom = {zBase, zBase + p.z[1]}, top = bottom + splat2(p.z[2]);
  const d2 zMin = splat2(ctx.zMin), zMax = splat2(ctx.zMax);
  auto quantize = [&](d2 z) {
    // quantizeClamped's clamp as a max then a min (NaN -> zMin; zMin <= zMax, and where
    // they are equal either one quantises alike).
#if defined(__SSE2__)
    z = __builtin_ia32_minpd(__builtin_ia32_maxpd(z, zMin), zMax);
#else
    z = z > zMin ? (z < zMax ? z : zMax) : zMin;
#endif
    return z * splat2(16777215.0) + splat2(0.5);
  };
  const d2 b = quantize(bottom), t = quantize(top);
  // (In [0, 16777215.5]: the 32-bit signed conversion truncates as the unsigned one.)
  return u4{uint32_t(int32_t(b[0])), uint32_t(int32_t(b[1])), uint32_t(int32_t(t[0])), uint32_t(int32_t(t[1]))};
}

// The early depth test (no stencil) of a quad's lanes in `mask` whose four pixels are inside
// the framebuffer, at once: depthOnlyTest's compare and write per pixel. Returns the lanes
// that pass.
inline unsigned earlyDepthQuad(const DrawState& st, uint32_t* ds, size_t width, simd::u4 zq, unsigned mask) {
  using namespace simd;
  u4 d;
  std::memcpy(&d, ds, 8);
  std::memcpy(reinterpret_cast<uint32_t*>(&d) + 2, ds + width, 8);
  // Both sides are 24-bit values: signed compares order them as unsigned ones do.
  const i4 z = i4(zq), stored = i4(d & 0xffffffu);
  i4 pass;
  switch (st.depthFunc) {
    case CompareFunc::Never: pass = i4{0, 0, 0, 0}; break;
    case CompareFunc::Less: pass = z < stored; break;
    case CompareFunc::Equal: pass = z == stored; break;
    case CompareFunc::LEqual: pass = z <= stored; break;
    case CompareFunc::Greater: pass = z > stored; break;
    case CompareFunc::NotEqual: pass = z != stored; break;
    case CompareFunc::GEqual: pass = z >= stored; break;
    default: pass = i4{-1, -1, -1, -1}; break;
  }
  const i4 lanes = (i4{1, 2, 4, 8} & i4{int(mask), int(mask), int(mask), int(mask)}) != 0;
  pass &= lanes;
  const unsigned passed = signMask(pass);
  if (passed && st.depthWrite) {
    const u4 written = u4(pass) ? ((d & 0xff000000u) | zq) : d;
    std::memcpy(ds, &written, 8);
    std::memcpy(ds + width, reinterpret_cast<const uint32_t*>(&written) + 2, 8);
  }
  return passed;
}

// addQuad for a framebuffer of one sample on the vector paths (addQuadScalar is their reference).
void addQuadSingle(const DrawContext& ctx, WorkerState& w, const Prim& p, int qx, int qy, unsigned mask, int tx0,
                   int ty0, FragmentShader& shader, DrawStats& stats) {
  using namespace simd;
  u4 zq = {0, 0, 0, 0};
  if (ctx.state->depthTest) zq = quadDepth4(ctx, p, qx, qy);
  const int width = ctx.fb->width();
  const uint32_t pixel0 = uint32_t(qy) * uint32_t(width) + uint32_t(qx);
  const u4 pixels = {pixel0, pixel0 + 1, pixel0 + uint32_t(width), pixel0 + uint32_t(width) + 1};
  if (ctx.earlyDepthStencil) {
    uint32_t* ds = ctx.fb->depthStencil();
    if (!ctx.state->stencilTest && qx + 1 < width && qy + 1 < ctx.fb->height()) {
      mask = earlyDepthQuad(*ctx.state, ds + pixel0, size_t(width), zq, mask);
    } else if (!ctx.state->stencilTest) {
      for (int l = 0; l < 4; ++l)
        if ((mask & (1u << l)) && !depthOnlyTest(*ctx.state, ds[pixels[l]], zq[l])) mask &= ~(1u << l);
    } else {
      for (int l = 0; l < 4; ++l)
        if ((mask & (1u << l)) && !depthStencilTest(*ctx.state, ds[pixels[l]], zq[l], p.front)) mask &= ~(1u << l);
    }
    if (!mask) return;
  }
  const int qi = ((qy - ty0) >> 1) * (kTileSize / 2) + ((qx - tx0) >> 1);
  if (w.quads == kMaxQuads || (w.stamp[qi] == w.batchId && (w.stampMask[qi] & mask))) flush(ctx, w, shader, stats);
  if (w.stamp[qi] != w.batchId) {
    w.stamp[qi] = w.batchId;
    w.stampMask[qi] = 0;
  }
  w.stampMask[qi] = uint8_t(w.stampMask[qi] | mask);
  const int q = w.quads++;
  w.quadPrim[q] = &p;
  w.quadX[q] = qx;
  w.quadY[q] = qy;
  w.coverage |= uint64_t(mask) << (4 * q);
  if (p.front) w.front |= uint64_t(0xf) << (4 * q);
  const float x0 = float(qx) + 0.5f, x1 = float(qx + 1) + 0.5f, y0 = float(qy) + 0.5f, y1 = float(qy + 1) + 0.5f;
  store(w.x + 4 * q, f4{x0, x1, x0, x1});
  store(w.y + 4 * q, f4{y0, y0, y1, y1});
  store(w.zq + 4 * q, zq);
  store(w.pixel + 4 * q, pixels);
}

// A quad one lane at a time: multisampled framebuffers, and the reference of addQuadSingle.
// `sm`: each lane's covered samples when the framebuffer is multisampled (null: the lanes of
// `mask` cover every sample).
void addQuadScalar(const DrawContext& ctx, WorkerState& w, const Prim& p, int qx, int qy, unsigned mask, int tx0,
                   int ty0, FragmentShader& shader, DrawStats& stats, const uint8_t* sm) {
  uint32_t zq[4] = {0, 0, 0, 0};
  double zd[4] = {0, 0, 0, 0};
  if (ctx.state->depthTest) quadDepth(ctx, p, qx, qy, zq, zd);
  const int width = ctx.fb->width();
  const uint32_t pixel0 = uint32_t(qy) * uint32_t(width) + uint32_t(qx);
  const uint32_t pixels[4] = {pixel0, pixel0 + 1, pixel0 + uint32_t(width), pixel0 + uint32_t(width) + 1};
  uint8_t samples[4] = {0, 0, 0, 0};
  uint32_t zqs[kMaxSamples][4];
  if (ctx.samples > 1) {
    for (int l = 0; l < 4; ++l) samples[l] = !(mask & (1u << l)) ? uint8_t(0) : sm ? sm[l] : uint8_t(0xf);
    for (int s = 0; s < kMaxSamples; ++s)
      for (int l = 0; l < 4; ++l)
        zqs[s][l] = ctx.perSample && ctx.state->depthTest
                        ? quantizeClamped(ctx, zd[l] + (p.z[1] * kSampleDX[s] + p.z[2] * kSampleDY[s]) / kSubpixel)
                        : zq[l];
    if (ctx.earlyDepthStencil) {
      mask = earlyTestsPerSample(ctx, p, pixels, samples, zqs);
      if (!mask) return;
    }
  } else if (ctx.earlyDepthStencil) {
    uint32_t* ds = ctx.fb->depthStencil();
    if (!ctx.state->stencilTest) {
      for (int l = 0; l < 4; ++l)
        if ((mask & (1u << l)) && !depthOnlyTest(*ctx.state, ds[pixels[l]], zq[l])) mask &= ~(1u << l);
    } else {
      for (int l = 0; l < 4; ++l)
        if ((mask & (1u << l)) && !depthStencilTest(*ctx.state, ds[pixels[l]], zq[l], p.front)) mask &= ~(1u << l);
    }
    if (!mask) return;
  }
  const int qi = ((qy - ty0) >> 1) * (kTileSize / 2) + ((qx - tx0) >> 1);
  // Two primitives' quads at one place in a batch cover different pixels (an edge shared
  // inside a quad): they need no flush between them. Samples stay per quad.
  const unsigned pixelsUsed = ctx.samples > 1 ? 0xfu : mask;
  if (w.quads == kMaxQuads || (w.stamp[qi] == w.batchId && (w.stampMask[qi] & pixelsUsed)))
    flush(ctx, w, shader, stats);
  if (w.stamp[qi] != w.batchId) {
    w.stamp[qi] = w.batchId;
    w.stampMask[qi] = 0;
  }
  w.stampMask[qi] = uint8_t(w.stampMask[qi] | pixelsUsed);
  int q = w.quads++;
  w.quadPrim[q] = &p;
  w.quadX[q] = qx;
  w.quadY[q] = qy;
  w.coverage |= uint64_t(mask) << (4 * q);
  if (p.front) w.front |= uint64_t(0xf) << (4 * q);
  for (int l = 0; l < 4; ++l) {
    int lane = 4 * q + l;
    w.x[lane] = float(qx + (l & 1)) + 0.5f;
    w.y[lane] = float(qy + (l >> 1)) + 0.5f;
    w.zq[lane] = zq[l];
    w.pixel[lane] = pixels[l];
  }
  if (ctx.samples > 1)
    for (int l = 0; l < 4; ++l) {
      const int lane = 4 * q + l;
      w.sampleMask[lane] = samples[l];
      for (int s = 0; s < kMaxSamples; ++s) w.zqs[s][lane] = zqs[s][l];
    }
}

inline void addQuad(const DrawContext& ctx, WorkerState& w, const Prim& p, int qx, int qy, unsigned mask, int tx0,
                    int ty0, FragmentShader& shader, DrawStats& stats, const uint8_t* sm = nullptr) {
  if (p.kind == PrimKind::Triangle && ctx.state->polygonStipple) {
    const auto& rows = ctx.state->polygonStippleRows;
    const uint32_t r0 = rows[size_t(qy) & 31], r1 = rows[size_t(qy + 1) & 31];
    const unsigned x0 = unsigned(qx) & 31, x1 = unsigned(qx + 1) & 31;
    mask &= unsigned(r0 >> x0 & 1) | unsigned(r0 >> x1 & 1) << 1 | unsigned(r1 >> x0 & 1) << 2 |
            unsigned(r1 >> x1 & 1) << 3;
    if (!mask) return;
  }
  if (ctx.samples == 1 && !ctx.reference) addQuadSingle(ctx, w, p, qx, qy, mask, tx0, ty0, shader, stats);
  else addQuadScalar(ctx, w, p, qx, qy, mask, tx0, ty0, shader, stats, sm);
}

// Lane l of a block batch: quad l / 4 in rows of kBlock / 2 quads, pixel l % 4 in the quad.
struct BlockLanes {
  int32_t dx[kMaxLanes], dy[kMaxLanes];
  constexpr BlockLanes() : dx(), dy() {
    for (int l = 0; l < kMaxLanes; ++l) {
      const int q = l / 4;
      dx[l] = 2 * (q % (kBlock / 2)) + (l & 1);
      dy[l] = 2 * (q / (kBlock / 2)) + (l >> 1 & 1);
    }
  }
};
constexpr BlockLanes kBlockLanes;

// A fully covered 8x8 block into an empty batch: the 16 quads addQuad would add, at once,
// shaded at once (a full batch is flushed before the next quad in any case). No early
// depth or stencil test here: those drop quads one by one.
void addBlock(const DrawContext& ctx, WorkerState& w, const Prim& p, int bx, int by, FragmentShader& shader,
              DrawStats& stats) {
  using namespace simd;
  const uint32_t width = uint32_t(ctx.fb->width());
  for (int q = 0; q < kMaxQuads; ++q) {
    w.quadPrim[q] = &p;
    w.quadX[q] = bx + 2 * (q % (kBlock / 2));
    w.quadY[q] = by + 2 * (q / (kBlock / 2));
  }
  // Each lane's pixel is the block's first plus its offset in the block, dy * width + dx
  // (kept per width).
  if (w.blockOffsetWidth != width) {
    for (int l = 0; l < kMaxLanes; ++l)
      w.blockOffset[l] = uint32_t(kBlockLanes.dy[l]) * width + uint32_t(kBlockLanes.dx[l]);
    w.blockOffsetWidth = width;
  }
  const uint32_t first = uint32_t(by) * width + uint32_t(bx);
  const u4 firstv = {first, first, first, first};
  for (int l = 0; l < kMaxLanes; l += 4) {
    u4 offset;
    std::memcpy(&offset, w.blockOffset + l, sizeof offset);
    store(w.pixel + l, firstv + offset);
  }
  if (!ctx.uniformOutputs) {  // gl_FragCoord; a shader of uniform outputs reads none
    const i4 bxv = {bx, bx, bx, bx}, byv = {by, by, by, by};
    for (int l = 0; l < kMaxLanes; l += 4) {
      i4 dx, dy;
      std::memcpy(&dx, kBlockLanes.dx + l, sizeof dx);
      std::memcpy(&dy, kBlockLanes.dy + l, sizeof dy);
      store(w.x + l, __builtin_convertvector(bxv + dx, f4) + splat(0.5f));
      store(w.y + l, __builtin_convertvector(byv + dy, f4) + splat(0.5f));
    }
  }
  if (ctx.state->depthTest)
    for (int q = 0; q < kMaxQuads; ++q) quadDepth(ctx, p, w.quadX[q], w.quadY[q], w.zq + 4 * q);
  w.quads = kMaxQuads;
  w.blockX = bx;
  w.blockY = by;
  w.coverage = ~uint64_t(0);
  w.front = p.front ? ~uint64_t(0) : 0;
  flush(ctx, w, shader, stats);
}

// A block inside the primitive and its bounds. `fills`: blockFills(ctx); then a block whose
// colours the worker holds (uniform outputs shaded once) is stored without a batch when the
// shader agrees to repeat them.
void fullBlock(const DrawContext& ctx, WorkerState& w, const Prim& p, int bx, int by, int tx0, int ty0, bool fills,
               FragmentShader& shader, DrawStats& stats) {
  const bool stippled = ctx.state->polygonStipple && p.kind == PrimKind::Triangle;  // addQuad masks it
  if (!ctx.reference && !ctx.earlyDepthStencil && w.quads == 0 && ctx.samples == 1 && !stippled) {
    if (fills && w.uniformDraw == ctx.drawSerial) {
      if (shader.repeat()) {
        fillBlock(ctx, w, bx, by, stats);
        return;
      }
      w.repeatRefused = true;  // flush() shades the block without asking again
    }
    addBlock(ctx, w, p, bx, by, shader, stats);
    return;
  }
  for (int qy = by; qy < by + kBlock; qy += 2)
    for (int qx = bx; qx < bx + kBlock; qx += 2) addQuad(ctx, w, p, qx, qy, 0xf, tx0, ty0, shader, stats);
}

// Edge e of p at the centre of pixel (x, y), and its least and greatest values over the pixel
// centres up to dx, dy pixels further (an edge is linear: they are at the rectangle's corners),
// each widened by `reach` sub-pixels in x and y (per-sample coverage's largest offset).
struct EdgeSpan {
  int64_t at, lo, hi;
};
inline EdgeSpan edgeSpan(const Prim& p, int e, int x, int y, int dx, int dy, int64_t reach) {
  const int64_t step = kSubpixel;
  const int64_t at = p.A[e] * (int64_t(x) * step + step / 2) + p.B[e] * (int64_t(y) * step + step / 2) + p.C[e];
  const int64_t ax = p.A[e] * step * dx, ay = p.B[e] * step * dy;
  const int64_t spread = reach * (std::abs(p.A[e]) + std::abs(p.B[e]));
  return {at, at + std::min<int64_t>(ax, 0) + std::min<int64_t>(ay, 0) - spread,
          at + std::max<int64_t>(ax, 0) + std::max<int64_t>(ay, 0) + spread};
}

// Which samples of the quad at (qx, qy) the primitive covers, per lane in `sm`; returns the lanes
// that cover any. E0 holds the edges at the centre of the pixel (dx, dy) pixels before the quad.
unsigned sampleCoverage(const Prim& p, const int64_t E0[4], int dx, int dy, int qx, int qy, uint8_t sm[4]) {
  unsigned mask = 0;
  for (int l = 0; l < 4; ++l) {
    const int lx = dx + (l & 1), ly = dy + (l >> 1);
    unsigned bits = 0xf;
    for (int e = 0; e < p.numEdges; ++e) {
      const int64_t centre = E0[e] + p.A[e] * kSubpixel * lx + p.B[e] * kSubpixel * ly;
      for (int s = 0; s < kMaxSamples; ++s)
        if (centre + p.A[e] * kSampleDX[s] + p.B[e] * kSampleDY[s] < 0) bits &= ~(1u << s);
    }
    // Pixels outside the primitive's clipped bounds (window, scissor, viewport) are helpers.
    const int x = qx + (l & 1), y = qy + (l >> 1);
    if (x < p.minX || x > p.maxX || y < p.minY || y > p.maxY) bits = 0;
    sm[l] = uint8_t(bits);
    if (bits) mask |= 1u << l;
  }
  return mask;
}

// The quads in [qx0, qx1] x [qy0, qy1] (of the block at (bx, by), or of a narrow primitive's
// rectangle there) that the primitive covers, as rasterizeTile's 64-bit loop finds them, for
// edge values that fit in int32: E0 holds the edges at the centre of pixel (bx, by). NE: the
// primitive's edge count.
template <int NE>
void partialQuads32(const DrawContext& ctx, WorkerState& w, const Prim& p, const int64_t E0[4], int bx, int by,
                    int qx0, int qy0, int qx1, int qy1, int tx0, int ty0, FragmentShader& shader, DrawStats& stats) {
  using namespace simd;
  // Unsigned arithmetic: steps and sums wrap where they pass int32 (past the block's last
  // quad, say), and every value tested is an edge value in range, which they give exactly.
  u4 row[NE], stepX[NE], stepY[NE];
  for (int e = 0; e < NE; ++e) {
    const uint32_t a = uint32_t(p.A[e] * kSubpixel), b = uint32_t(p.B[e] * kSubpixel);
    // The edge at the first quad's four pixel centres.
    const uint32_t first = uint32_t(E0[e] + p.A[e] * kSubpixel * (qx0 - bx) + p.B[e] * kSubpixel * (qy0 - by));
    row[e] = u4{first, first + a, first + b, first + a + b};
    stepX[e] = u4{2 * a, 2 * a, 2 * a, 2 * a};
    stepY[e] = u4{2 * b, 2 * b, 2 * b, 2 * b};
  }
  for (int qy = qy0; qy <= qy1; qy += 2) {
    u4 v[NE];
    for (int e = 0; e < NE; ++e) v[e] = row[e];
    unsigned rowMask = 0xf;
    // Lanes outside the primitive's clipped bounds (window, scissor, viewport) are helpers.
    if (qy < p.minY) rowMask &= 0b1100;
    if (qy + 1 > p.maxY) rowMask &= 0b0011;
    for (int qx = qx0; qx <= qx1; qx += 2) {
      u4 negative = v[0];
      for (int e = 1; e < NE; ++e) negative |= v[e];
      unsigned mask = rowMask & ~signMask(i4(negative));
      for (int e = 0; e < NE; ++e) v[e] += stepX[e];
      if (qx < p.minX) mask &= 0b1010;
      if (qx + 1 > p.maxX) mask &= 0b0101;
      if (mask) addQuad(ctx, w, p, qx, qy, mask, tx0, ty0, shader, stats);
    }
    for (int e = 0; e < NE; ++e) row[e] += stepY[e];
  }
}

}  // namespace

void rasterizeTile(const DrawContext& ctx, int tile, WorkerState& w, FragmentShader& shader, DrawStats& stats) {
  const int tx0 = (tile % ctx.tilesX) * kTileSize, ty0 = (tile / ctx.tilesX) * kTileSize;
  const int tx1 = tx0 + kTileSize - 1, ty1 = ty0 + kTileSize - 1;
  const int64_t step = kSubpixel;
  const int64_t reach = ctx.perSample ? kSampleReach : 0;
  const bool fills = !ctx.reference && blockFills(ctx);
  for (const DrawContext* part : ctx.parts)
  for (uint32_t index : part->bins[tile]) {
    const Prim& p = part->prims[index];
    const int x0 = std::max(p.minX, tx0) & ~1, y0 = std::max(p.minY, ty0) & ~1;
    const int x1 = std::min(p.maxX, tx1), y1 = std::min(p.maxY, ty1);
    const int ne = p.numEdges;
    // A primitive narrower than a block (in this tile) has no fully covered block: its quads
    // go through one 32-bit pass over its rectangle when the edges' values there fit, in rows
    // rather than block by block (the same quads and masks).
    if (!ctx.reference && !ctx.perSample && (ne == 3 || ne == 4) && (x1 - std::max(p.minX, tx0) < kBlock - 1 ||
                                                   y1 - std::max(p.minY, ty0) < kBlock - 1)) {
      int64_t E0[4];
      bool narrow = true;
      for (int e = 0; e < ne; ++e) {
        // The pixel centres of the rectangle's quads lie in [x0, x1 + 1] x [y0, y1 + 1].
        const EdgeSpan s = edgeSpan(p, e, x0, y0, x1 + 1 - x0, y1 + 1 - y0, 0);
        E0[e] = s.at;
        if (s.lo < INT32_MIN || s.hi > INT32_MAX) narrow = false;
      }
      if (narrow) {
        if (ne == 3) partialQuads32<3>(ctx, w, p, E0, x0, y0, x0, y0, x1, y1, tx0, ty0, shader, stats);
        else partialQuads32<4>(ctx, w, p, E0, x0, y0, x0, y0, x1, y1, tx0, ty0, shader, stats);
        continue;
      }
    }
    // The blocks' rectangle first: an edge negative at all its corners leaves every block
    // outside, and edges non-negative at all its corners cover every block (each block's
    // values lie between the rectangle's, as the block's lie between its own corners').
    const int bx0 = x0 & ~(kBlock - 1), by0 = y0 & ~(kBlock - 1);
    const int bx1 = x1 & ~(kBlock - 1), by1 = y1 & ~(kBlock - 1);
    // (The reference tests every block.)
    bool covered = !ctx.reference, missed = false;
    for (int e = 0; e < ne && !ctx.reference; ++e) {
      const EdgeSpan s = edgeSpan(p, e, bx0, by0, bx1 + kBlock - 1 - bx0, by1 + kBlock - 1 - by0, reach);
      if (s.hi < 0) missed = true;
      if (s.lo < 0) covered = false;
    }
    if (missed) continue;
    for (int by = by0; by <= y1; by += kBlock) {
      for (int bx = bx0; bx <= x1; bx += kBlock) {
        const bool inBounds = bx >= p.minX && by >= p.minY && bx + kBlock - 1 <= p.maxX && by + kBlock - 1 <= p.maxY;
        if (covered && inBounds) {
          fullBlock(ctx, w, p, bx, by, tx0, ty0, fills, shader, stats);
          continue;
        }
        // Edge values at the block's first pixel centre; min/max over the block's corners.
        // Per-sample coverage widens each pixel's reach by the samples' largest offset.
        int64_t E0[4];
        bool outside = false, full = true, narrow = true;
        for (int e = 0; e < ne; ++e) {
          const EdgeSpan s = edgeSpan(p, e, bx, by, kBlock - 1, kBlock - 1, reach);
          E0[e] = s.at;
          if (s.hi < 0) outside = true;
          if (s.lo < 0) full = false;
          if (s.lo < INT32_MIN || s.hi > INT32_MAX) narrow = false;
        }
        if (outside) continue;
        const int qx0 = std::max(bx, x0), qy0 = std::max(by, y0);
        const int qx1 = std::min(bx + kBlock - 1, x1), qy1 = std::min(by + kBlock - 1, y1);
        if (full && inBounds) {
          fullBlock(ctx, w, p, bx, by, tx0, ty0, fills, shader, stats);
          continue;
        }
        if (ctx.perSample) {
          for (int qy = qy0; qy <= qy1; qy += 2)
            for (int qx = qx0; qx <= qx1; qx += 2) {
              uint8_t sm[4];
              const unsigned mask = sampleCoverage(p, E0, qx - bx, qy - by, qx, qy, sm);
              if (mask) addQuad(ctx, w, p, qx, qy, mask, tx0, ty0, shader, stats, sm);
            }
          continue;
        }
        if (narrow && !ctx.reference && (ne == 3 || ne == 4)) {
          // Every edge value at the block's pixel centres lies between its corners' (lo and
          // hi above), inside int32: the same values in 32 bits, a quad's four at once.
          if (ne == 3) partialQuads32<3>(ctx, w, p, E0, bx, by, qx0, qy0, qx1, qy1, tx0, ty0, shader, stats);
          else partialQuads32<4>(ctx, w, p, E0, bx, by, qx0, qy0, qx1, qy1, tx0, ty0, shader, stats);
          continue;
        }
        for (int qy = qy0; qy <= qy1; qy += 2) {
          for (int qx = qx0; qx <= qx1; qx += 2) {
            unsigned mask = 0xf;
            for (int e = 0; e < ne; ++e) {
              int64_t e0 = E0[e] + p.A[e] * step * (qx - bx) + p.B[e] * step * (qy - by);
              int64_t e1 = e0 + p.A[e] * step, e2 = e0 + p.B[e] * step, e3 = e1 + p.B[e] * step;
              mask &= unsigned(e0 >= 0) | unsigned(e1 >= 0) << 1 | unsigned(e2 >= 0) << 2 | unsigned(e3 >= 0) << 3;
            }
            // Lanes outside the primitive's clipped bounds (window, scissor, viewport) are helpers.
            if (qx < p.minX) mask &= 0b1010;
            if (qx + 1 > p.maxX) mask &= 0b0101;
            if (qy < p.minY) mask &= 0b1100;
            if (qy + 1 > p.maxY) mask &= 0b0011;
            if (mask) addQuad(ctx, w, p, qx, qy, mask, tx0, ty0, shader, stats);
          }
        }
      }
    }
  }
  flush(ctx, w, shader, stats);
}

}  // namespace vgpu::raster::detail
