// Tile rasterization: primitives of one tile, in submission order, into 2x2
// quads; quads into batches of up to 16; interpolation, shading, and the
// fragment operations in lane order (which is primitive order per pixel).
#include <bit>
#include <cmath>

#include "fragment_ops.h"
#include "internal.h"

namespace vgpu::raster::detail {

constexpr int kMaxQuads = kMaxLanes / 4;

struct WorkerState {
  int quads = 0;
  uint64_t coverage = 0, front = 0;
  const Prim* quadPrim[kMaxQuads];
  int quadX[kMaxQuads], quadY[kMaxQuads];
  alignas(64) float x[kMaxLanes], y[kMaxLanes], z[kMaxLanes], w[kMaxLanes];
  alignas(64) float pb1[kMaxLanes], pb2[kMaxLanes], sb1[kMaxLanes], sb2[kMaxLanes];
  alignas(64) uint32_t zq[kMaxLanes];
  alignas(64) float pointCoord[2 * kMaxLanes];
  alignas(64) float depth[kMaxLanes];
  alignas(64) float color[kMaxColorAttachments * 4 * kMaxLanes];
  alignas(64) float varyings[Pipeline::kMaxVaryings * kMaxLanes];
};

WorkerState* createWorkerState() { return new WorkerState(); }
void destroyWorkerState(WorkerState* w) { delete w; }

namespace {

inline float evalPlane(const float p[3], float dx, float dy) { return p[0] + p[1] * dx + p[2] * dy; }

void interpolate(const DrawContext& ctx, WorkerState& w) {
  for (int q = 0; q < w.quads; ++q) {
    const Prim& p = *w.quadPrim[q];
    for (int l = 4 * q; l < 4 * q + 4; ++l) {
      float dx = w.x[l] - p.x0, dy = w.y[l] - p.y0;
      float iw = evalPlane(p.iw, dx, dy);
      float r = 1.0f / iw;
      w.w[l] = iw;
      w.pb1[l] = evalPlane(p.p1, dx, dy) * r;
      w.pb2[l] = evalPlane(p.p2, dx, dy) * r;
      w.sb1[l] = evalPlane(p.s1, dx, dy);
      w.sb2[l] = evalPlane(p.s2, dx, dy);
      if (p.kind == PrimKind::Point) {
        float s = 0.5f + (w.x[l] - p.pointCenter[0]) * p.pointInvSize;
        float t = (w.y[l] - p.pointCenter[1]) * p.pointInvSize;
        w.pointCoord[l] = s;
        w.pointCoord[kMaxLanes + l] = ctx.upperLeftOrigin ? 0.5f - t : 0.5f + t;
      } else {
        w.pointCoord[l] = 0.0f;
        w.pointCoord[kMaxLanes + l] = 0.0f;
      }
    }
    const float* attrs = ctx.attrs.data() + p.attrOffset;
    const int base = 4 * q;
    for (uint16_t v : ctx.smoothVaryings) {
      const float* a = attrs + 3 * v;
      float* out = w.varyings + v * kMaxLanes + base;
      for (int l = 0; l < 4; ++l) out[l] = a[0] + w.pb1[base + l] * a[1] + w.pb2[base + l] * a[2];
    }
    for (uint16_t v : ctx.noPerspVaryings) {
      const float* a = attrs + 3 * v;
      float* out = w.varyings + v * kMaxLanes + base;
      for (int l = 0; l < 4; ++l) out[l] = a[0] + w.sb1[base + l] * a[1] + w.sb2[base + l] * a[2];
    }
    for (uint16_t v : ctx.flatVaryings) {
      float* out = w.varyings + v * kMaxLanes + base;
      for (int l = 0; l < 4; ++l) out[l] = attrs[3 * v];
    }
  }
}

void flush(const DrawContext& ctx, WorkerState& w, FragmentShader& shader, DrawStats& stats) {
  if (w.quads == 0) return;
  const int lanes = w.quads * 4;
  interpolate(ctx, w);

  FragmentBatch batch;
  batch.lanes = lanes;
  batch.coverage = w.coverage;
  batch.frontFacing = w.front;
  batch.x = w.x;
  batch.y = w.y;
  batch.z = w.z;
  batch.w = w.w;
  batch.varyings = w.varyings;
  batch.varyingCount = ctx.numVaryings;
  batch.pointCoord = w.pointCoord;
  FragmentOutput out;
  out.color = w.color;
  out.depth = w.depth;
  out.discarded = 0;
  if (ctx.shader->writesDepth)
    for (int l = 0; l < lanes; ++l) w.depth[l] = w.z[l];
  shader.shade(batch, out);
  ++stats.batches;
  stats.quads += uint64_t(w.quads);
  stats.fragments += uint64_t(std::popcount(w.coverage));

  const DrawState& st = *ctx.state;
  Framebuffer& fb = *ctx.fb;
  const int width = fb.width();
  const bool lateTests = !ctx.earlyTests && (st.alphaTest || st.depthTest || st.stencilTest);
  const bool clampAlpha = fb.format() == ColorFormat::RGBA8 || st.clampFloatColor;
  const int attachments = fb.colorCount();
  uint32_t* ds = fb.depthStencil();
  uint64_t live = w.coverage & ~out.discarded;
  while (live) {
    int l = std::countr_zero(live);
    live &= live - 1;
    int q = l >> 2;
    size_t pixel = size_t(w.quadY[q] + ((l >> 1) & 1)) * width + size_t(w.quadX[q] + (l & 1));
    if (lateTests) {
      if (st.alphaTest) {
        float a = w.color[3 * kMaxLanes + l];
        if (!alphaTest(st, clampAlpha ? clamp01(a) : a)) continue;
      }
      if (st.depthTest || st.stencilTest) {
        uint32_t z = w.zq[l];
        if (ctx.shader->writesDepth) {
          float d = w.depth[l];
          z = Framebuffer::quantizeDepth(std::isnan(d) ? 0.0 : double(d));
        }
        if (!depthStencilTest(st, ds[pixel], z, (w.front >> l) & 1)) continue;
      }
    }
    for (int a = 0; a < attachments; ++a) {
      int o = ctx.shader->broadcastOutput0 ? 0 : a;
      if (o >= ctx.shader->outputs) break;
      float src[4];
      for (int c = 0; c < 4; ++c) src[c] = w.color[(o * 4 + c) * kMaxLanes + l];
      if (fb.format() == ColorFormat::RGBA8)
        writeColor8(st, a, fb.color8(a)[pixel], src);
      else
        writeColor32f(st, a, fb.color32f(a) + pixel * 4, src);
    }
  }
  w.quads = 0;
  w.coverage = 0;
  w.front = 0;
}

void addQuad(const DrawContext& ctx, WorkerState& w, const Prim& p, int qx, int qy, unsigned mask,
             FragmentShader& shader, DrawStats& stats) {
  float zl[4];
  uint32_t zq[4];
  for (int l = 0; l < 4; ++l) {
    double dx = double(qx + (l & 1)) + 0.5 - double(p.x0), dy = double(qy + (l >> 1)) + 0.5 - double(p.y0);
    double z = p.z[0] + p.z[1] * dx + p.z[2] * dy;
    z = z > ctx.zMin ? (z < ctx.zMax ? z : ctx.zMax) : ctx.zMin;  // NaN -> zMin
    zl[l] = float(z);
    zq[l] = Framebuffer::quantizeDepth(z);
  }
  const DrawState& st = *ctx.state;
  if (ctx.earlyTests && (st.depthTest || st.stencilTest)) {
    uint32_t* ds = ctx.fb->depthStencil();
    const int width = ctx.fb->width();
    for (int l = 0; l < 4; ++l) {
      if (!(mask & (1u << l))) continue;
      size_t pixel = size_t(qy + (l >> 1)) * width + size_t(qx + (l & 1));
      if (!depthStencilTest(st, ds[pixel], zq[l], p.front)) mask &= ~(1u << l);
    }
    if (!mask) return;
  }
  if (w.quads == kMaxQuads) flush(ctx, w, shader, stats);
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
    w.z[lane] = zl[l];
    w.zq[lane] = zq[l];
  }
}

}  // namespace

void rasterizeTile(const DrawContext& ctx, int tile, WorkerState& w, FragmentShader& shader, DrawStats& stats) {
  const int tx0 = (tile % ctx.tilesX) * kTileSize, ty0 = (tile / ctx.tilesX) * kTileSize;
  const int tx1 = tx0 + kTileSize - 1, ty1 = ty0 + kTileSize - 1;
  for (uint32_t index : ctx.bins[tile]) {
    const Prim& p = ctx.prims[index];
    const int x0 = std::max(p.minX, tx0) & ~1, y0 = std::max(p.minY, ty0) & ~1;
    const int x1 = std::min(p.maxX, tx1), y1 = std::min(p.maxY, ty1);
    const int64_t step = kSubpixel;
    for (int qy = y0; qy <= y1; qy += 2) {
      int64_t E[4];
      for (int e = 0; e < p.numEdges; ++e)
        E[e] = p.A[e] * (int64_t(x0) * kSubpixel + kSubpixel / 2) + p.B[e] * (int64_t(qy) * kSubpixel + kSubpixel / 2) +
               p.C[e];
      for (int qx = x0; qx <= x1; qx += 2) {
        unsigned mask = 0xf;
        for (int e = 0; e < p.numEdges; ++e) {
          int64_t e0 = E[e], e1 = e0 + p.A[e] * step, e2 = e0 + p.B[e] * step, e3 = e1 + p.B[e] * step;
          mask &= unsigned(e0 >= 0) | unsigned(e1 >= 0) << 1 | unsigned(e2 >= 0) << 2 | unsigned(e3 >= 0) << 3;
          E[e] += 2 * step * p.A[e];
        }
        // Lanes outside the primitive's clipped bounds (window, scissor, viewport) are helpers.
        if (qx < p.minX) mask &= 0b1010;
        if (qx + 1 > p.maxX) mask &= 0b0101;
        if (qy < p.minY) mask &= 0b1100;
        if (qy + 1 > p.maxY) mask &= 0b0011;
        if (mask) addQuad(ctx, w, p, qx, qy, mask, shader, stats);
      }
    }
  }
  flush(ctx, w, shader, stats);
}

}  // namespace vgpu::raster::detail
