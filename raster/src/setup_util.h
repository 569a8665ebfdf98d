// Set-up helpers shared by triangle, line and point set-up.
#pragma once

#include <algorithm>
#include <cmath>

#include "internal.h"

namespace vgpu::raster::detail {

// Depth of one polygon-offset unit: what llvmpipe applies to a 24-bit depth buffer (2^-23,
// twice the buffer's step), so offset polygons land on the same D24 values as on Mesa.
constexpr double kOffsetUnit = 1.0 / 8388608.0;


struct Win {
  double x, y, z, iw;
};

inline Win toWindow(const SetupParams& sp, const float* r) {
  double iw = 1.0 / double(r[3]);
  return {sp.offsetX + double(r[0]) * iw * sp.scaleX, sp.offsetY + double(r[1]) * iw * sp.scaleY,
          sp.offsetZ + double(r[2]) * iw * sp.scaleZ, iw};
}

inline int64_t snap(double v) { return std::llrint(v * kSubpixel); }

// A triangle vertex's window x and y snapped as llvmpipe snaps them: its draw module takes 1/w,
// multiplies, then scales and offsets with a fused multiply-add, all in single precision. A
// centre within a subpixel of an edge is inside or outside as the rounding of these decides,
// so rounding them in double instead loses pixels Mesa covers (where two faces meet on a
// silhouette) and covers others. `w` is the same vertex in double precision, already checked
// by usable(). Clipping only keeps w > 0: below 2^-128, 1/w overflows single precision (inf,
// or NaN times 0), and the double-precision coordinates are snapped instead.
inline void snapWindowXY(const SetupParams& sp, const float* r, const Win& w, int64_t* x, int64_t* y) {
  const float iw = 1.0f / r[3];
  const float wx = std::fma(r[0] * iw, float(sp.scaleX), float(sp.offsetX));
  const float wy = std::fma(r[1] * iw, float(sp.scaleY), float(sp.offsetY));
  const bool inRange = std::fabs(wx) <= kGuardBand + 1.0f && std::fabs(wy) <= kGuardBand + 1.0f;  // false for NaN
  *x = inRange ? std::llrint(double(wx) * kSubpixel) : snap(w.x);
  *y = inRange ? std::llrint(double(wy) * kSubpixel) : snap(w.y);
}

// Clipping keeps finite vertices inside the guard band; NaN or infinite input is dropped here.
inline bool usable(const Win& w) {
  return std::fabs(w.x) <= kGuardBand + 1.0 && std::fabs(w.y) <= kGuardBand + 1.0 && std::isfinite(w.z) &&
         std::isfinite(w.iw);
}

inline int64_t floorDiv(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// Edge from (xi,yi) to (xj,yj) of a counter-clockwise (y up) polygon. A centre exactly on an edge
// belongs to the polygon when the edge is a left edge (going down) or a horizontal edge with the
// polygon above it (going right). That is the top-left rule in y-down memory order, which is what
// Mesa applies to GL's y-up window coordinates (bottom_edge_rule), so shared edges match Mesa.
inline void setEdge(Prim& p, int e, int64_t xi, int64_t yi, int64_t xj, int64_t yj) {
  int64_t A = yi - yj, B = xj - xi;
  int64_t C = -(A * xi + B * yi);
  bool topLeft = (yj < yi) || (yj == yi && xj > xi);
  if (!topLeft) C -= 1;
  p.A[e] = A;
  p.B[e] = B;
  p.C[e] = C;
}

inline void setPlane(float out[3], double a0, double dadx, double dady) {
  out[0] = float(a0);
  out[1] = float(dadx);
  out[2] = float(dady);
}

inline void setPlane(double out[3], double a0, double dadx, double dady) {
  out[0] = a0;
  out[1] = dadx;
  out[2] = dady;
}

// Pixel bounds of a fixed-point box (centres, or samples, inside [min, max]), clipped to the draw rectangle.
inline bool setBounds(Prim& p, const DrawContext& ctx, int64_t minX, int64_t minY, int64_t maxX, int64_t maxY, int clipX0,
               int clipY0, int clipX1, int clipY1) {
  // Per-sample coverage reaches pixels whose centre is outside the box but a sample is not.
  const int64_t half = kSubpixel / 2, reach = ctx.perSample ? kSampleReach : 0;
  int64_t x0 = floorDiv(minX - half - reach + kSubpixel - 1, kSubpixel), x1 = floorDiv(maxX - half + reach, kSubpixel);
  int64_t y0 = floorDiv(minY - half - reach + kSubpixel - 1, kSubpixel), y1 = floorDiv(maxY - half + reach, kSubpixel);
  x0 = std::max<int64_t>({x0, ctx.clipMinX, clipX0});
  y0 = std::max<int64_t>({y0, ctx.clipMinY, clipY0});
  x1 = std::min<int64_t>({x1, ctx.clipMaxX, clipX1});
  y1 = std::min<int64_t>({y1, ctx.clipMaxY, clipY1});
  if (x0 > x1 || y0 > y1) return false;
  p.minX = int(x0);
  p.minY = int(y0);
  p.maxX = int(x1);
  p.maxY = int(y1);
  return true;
}

inline void emit(DrawContext& ctx, Prim& p) {
  for (int i = 0; i < 3; ++i) p.zf[i] = float(p.z[i]);
  if (p.kind == PrimKind::Point) ctx.anyPoints = true;
  uint32_t index = uint32_t(ctx.prims.size());
  p.source = ctx.source;
  ctx.prims.push_back(p);
  for (int ty = p.minY / kTileSize; ty <= p.maxY / kTileSize; ++ty)
    for (int tx = p.minX / kTileSize; tx <= p.maxX / kTileSize; ++tx) ctx.bins[size_t(ty) * ctx.tilesX + tx].push_back(index);
}

inline void pushAttrs(DrawContext& ctx, const SetupParams& sp, const VertexLayout& layout, bool front, const float* r0,
               const float* r1, const float* r2) {
  const std::vector<uint16_t>& src = front ? sp.frontSource : sp.backSource;
  const int vo = layout.varyingOffset();
  for (int v = 0; v < layout.numVaryings; ++v) {
    int s = vo + src[v];
    float base = r0[s];
    ctx.attrs.push_back(base);
    ctx.attrs.push_back(r1 ? r1[s] - base : 0.0f);
    ctx.attrs.push_back(r2 ? r2[s] - base : 0.0f);
  }
}

// Convex polygon of 4 fixed-point corners, in either winding.
inline bool setQuadEdges(Prim& p, int64_t X[4], int64_t Y[4]) {
  int64_t area = 0;
  for (int i = 0; i < 4; ++i) area += X[i] * Y[(i + 1) % 4] - X[(i + 1) % 4] * Y[i];
  if (area == 0) return false;
  int order[4] = {0, 1, 2, 3};
  if (area < 0) std::swap(order[1], order[3]);
  for (int e = 0; e < 4; ++e) setEdge(p, e, X[order[e]], Y[order[e]], X[order[(e + 1) % 4]], Y[order[(e + 1) % 4]]);
  p.numEdges = 4;
  return true;
}


}  // namespace vgpu::raster::detail
