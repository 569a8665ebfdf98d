// Set-up: clip-space records -> window coordinates -> fixed-point edges and
// interpolation planes; then binning into tiles.
#include <algorithm>
#include <cmath>

#include "internal.h"

namespace vgpu::raster::detail {

namespace {

struct Win {
  double x, y, z, iw;
};

Win toWindow(const SetupParams& sp, const float* r) {
  double iw = 1.0 / double(r[3]);
  return {sp.offsetX + double(r[0]) * iw * sp.scaleX, sp.offsetY + double(r[1]) * iw * sp.scaleY,
          sp.offsetZ + double(r[2]) * iw * sp.scaleZ, iw};
}

int64_t snap(double v) { return std::llrint(v * kSubpixel); }

// Clipping keeps finite vertices inside the guard band; NaN or infinite input is dropped here.
bool usable(const Win& w) {
  return std::fabs(w.x) <= kGuardBand + 1.0 && std::fabs(w.y) <= kGuardBand + 1.0 && std::isfinite(w.z) &&
         std::isfinite(w.iw);
}

int64_t floorDiv(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// Edge from (xi,yi) to (xj,yj) of a counter-clockwise (y up) polygon. A centre exactly on an edge
// belongs to the polygon when the edge is a left edge (going down) or a horizontal edge with the
// polygon above it (going right). That is the top-left rule in y-down memory order, which is what
// Mesa applies to GL's y-up window coordinates (bottom_edge_rule), so shared edges match Mesa.
void setEdge(Prim& p, int e, int64_t xi, int64_t yi, int64_t xj, int64_t yj) {
  int64_t A = yi - yj, B = xj - xi;
  int64_t C = -(A * xi + B * yi);
  bool topLeft = (yj < yi) || (yj == yi && xj > xi);
  if (!topLeft) C -= 1;
  p.A[e] = A;
  p.B[e] = B;
  p.C[e] = C;
}

void setPlane(float out[3], double a0, double dadx, double dady) {
  out[0] = float(a0);
  out[1] = float(dadx);
  out[2] = float(dady);
}

void setPlane(double out[3], double a0, double dadx, double dady) {
  out[0] = a0;
  out[1] = dadx;
  out[2] = dady;
}

// Pixel bounds of a fixed-point box (centres inside [min, max]), clipped to the draw rectangle.
bool setBounds(Prim& p, const DrawContext& ctx, int64_t minX, int64_t minY, int64_t maxX, int64_t maxY, int clipX0,
               int clipY0, int clipX1, int clipY1) {
  int64_t half = kSubpixel / 2;
  int64_t x0 = floorDiv(minX - half + kSubpixel - 1, kSubpixel), x1 = floorDiv(maxX - half, kSubpixel);
  int64_t y0 = floorDiv(minY - half + kSubpixel - 1, kSubpixel), y1 = floorDiv(maxY - half, kSubpixel);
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

void emit(DrawContext& ctx, Prim& p) {
  for (int i = 0; i < 3; ++i) p.zf[i] = float(p.z[i]);
  if (p.kind == PrimKind::Point) ctx.anyPoints = true;
  uint32_t index = uint32_t(ctx.prims.size());
  ctx.prims.push_back(p);
  for (int ty = p.minY / kTileSize; ty <= p.maxY / kTileSize; ++ty)
    for (int tx = p.minX / kTileSize; tx <= p.maxX / kTileSize; ++tx) ctx.bins[size_t(ty) * ctx.tilesX + tx].push_back(index);
}

void pushAttrs(DrawContext& ctx, const SetupParams& sp, const VertexLayout& layout, bool front, const float* r0,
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
bool setQuadEdges(Prim& p, int64_t X[4], int64_t Y[4]) {
  int64_t area = 0;
  for (int i = 0; i < 4; ++i) area += X[i] * Y[(i + 1) % 4] - X[(i + 1) % 4] * Y[i];
  if (area == 0) return false;
  int order[4] = {0, 1, 2, 3};
  if (area < 0) std::swap(order[1], order[3]);
  for (int e = 0; e < 4; ++e) setEdge(p, e, X[order[e]], Y[order[e]], X[order[(e + 1) % 4]], Y[order[(e + 1) % 4]]);
  p.numEdges = 4;
  return true;
}

}  // namespace

double polygonOffset(const DrawState& st, const double win[3][3]) {
  double dx1 = win[1][0] - win[0][0], dy1 = win[1][1] - win[0][1];
  double dx2 = win[2][0] - win[0][0], dy2 = win[2][1] - win[0][1];
  double det = dx1 * dy2 - dx2 * dy1;
  double m = 0.0;
  if (det != 0.0) {
    double dz1 = win[1][2] - win[0][2], dz2 = win[2][2] - win[0][2];
    double dzdx = (dz1 * dy2 - dz2 * dy1) / det, dzdy = (dz2 * dx1 - dz1 * dx2) / det;
    m = std::max(std::fabs(dzdx), std::fabs(dzdy));
  }
  // r: the smallest difference a 24-bit unorm depth buffer resolves.
  return double(st.offsetFactor) * m + double(st.offsetUnits) / 16777215.0;
}

void setupTriangle(DrawContext& ctx, const SetupParams& sp, const VertexLayout& layout, const float* r0,
                   const float* r1, const float* r2, bool front, bool offset) {
  const float* r[3] = {r0, r1, r2};
  Win w[3];
  int64_t X[3], Y[3];
  for (int i = 0; i < 3; ++i) {
    w[i] = toWindow(sp, r[i]);
    if (!usable(w[i])) return;
    X[i] = snap(w[i].x);
    Y[i] = snap(w[i].y);
  }
  int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  if (area == 0) return;
  Prim p{};
  p.kind = PrimKind::Triangle;
  p.front = front;
  int o[3] = {0, 1, 2};
  if (area < 0) std::swap(o[1], o[2]);
  for (int e = 0; e < 3; ++e) setEdge(p, e, X[o[e]], Y[o[e]], X[o[(e + 1) % 3]], Y[o[(e + 1) % 3]]);
  p.numEdges = 3;
  if (!setBounds(p, ctx, std::min({X[0], X[1], X[2]}), std::min({Y[0], Y[1], Y[2]}), std::max({X[0], X[1], X[2]}),
                 std::max({Y[0], Y[1], Y[2]}), sp.vpMinX, sp.vpMinY, sp.vpMaxX, sp.vpMaxY))
    return;

  // Planes from the snapped positions, so interpolation agrees with coverage.
  double x0 = double(X[0]) / kSubpixel, y0 = double(Y[0]) / kSubpixel;
  double dx1 = double(X[1] - X[0]) / kSubpixel, dy1 = double(Y[1] - Y[0]) / kSubpixel;
  double dx2 = double(X[2] - X[0]) / kSubpixel, dy2 = double(Y[2] - Y[0]) / kSubpixel;
  double inv = 1.0 / (dx1 * dy2 - dx2 * dy1);
  auto plane = [&](auto& out, double a0, double a1, double a2) {
    double da1 = a1 - a0, da2 = a2 - a0;
    setPlane(out, a0, (da1 * dy2 - da2 * dy1) * inv, (da2 * dx1 - da1 * dx2) * inv);
  };
  p.x0 = float(x0);
  p.y0 = float(y0);
  plane(p.z, w[0].z, w[1].z, w[2].z);
  if (offset) {
    double m = std::max(std::fabs(p.z[1]), std::fabs(p.z[2]));
    p.z[0] = w[0].z + double(ctx.state->offsetFactor) * m + double(ctx.state->offsetUnits) / 16777215.0;
  }
  plane(p.iw, w[0].iw, w[1].iw, w[2].iw);
  plane(p.p1, 0.0, w[1].iw, 0.0);
  plane(p.p2, 0.0, 0.0, w[2].iw);
  plane(p.s1, 0.0, 1.0, 0.0);
  plane(p.s2, 0.0, 0.0, 1.0);
  p.attrOffset = uint32_t(ctx.attrs.size());
  pushAttrs(ctx, sp, layout, front, r0, r1, r2);
  emit(ctx, p);
}

void setupLine(DrawContext& ctx, const SetupParams& sp, const VertexLayout& layout, const float* a, const float* b,
               bool front, double zOffset) {
  Win wa = toWindow(sp, a), wb = toWindow(sp, b);
  if (!usable(wa) || !usable(wb)) return;
  double dx = wb.x - wa.x, dy = wb.y - wa.y;
  double len2 = dx * dx + dy * dy;
  if (!(len2 > 0.0)) return;
  double half = std::max(1.0, std::round(sp.lineWidth)) * 0.5;
  bool xMajor = std::fabs(dx) >= std::fabs(dy);
  // Ends are half-open in the direction of travel (first pixel drawn, last not, as GL's
  // diamond-exit rule gives): both caps move back by one sub-pixel unit.
  int64_t ax = snap(wa.x), ay = snap(wa.y), bx = snap(wb.x), by = snap(wb.y);
  if (xMajor) {
    int64_t s = dx > 0 ? -1 : 1;
    ax += s;
    bx += s;
  } else {
    int64_t s = dy > 0 ? -1 : 1;
    ay += s;
    by += s;
  }
  int64_t h = snap(half);
  int64_t X[4], Y[4];
  if (xMajor) {
    X[0] = ax; Y[0] = ay - h;
    X[1] = bx; Y[1] = by - h;
    X[2] = bx; Y[2] = by + h;
    X[3] = ax; Y[3] = ay + h;
  } else {
    X[0] = ax - h; Y[0] = ay;
    X[1] = bx - h; Y[1] = by;
    X[2] = bx + h; Y[2] = by;
    X[3] = ax + h; Y[3] = ay;
  }
  Prim p{};
  p.kind = PrimKind::Line;
  p.front = front;
  if (!setQuadEdges(p, X, Y)) return;
  if (!setBounds(p, ctx, *std::min_element(X, X + 4), *std::min_element(Y, Y + 4), *std::max_element(X, X + 4),
                 *std::max_element(Y, Y + 4), ctx.clipMinX, ctx.clipMinY, ctx.clipMaxX, ctx.clipMaxY))
    return;
  double tdx = dx / len2, tdy = dy / len2;
  p.x0 = float(wa.x);
  p.y0 = float(wa.y);
  setPlane(p.z, wa.z + zOffset, (wb.z - wa.z) * tdx, (wb.z - wa.z) * tdy);
  setPlane(p.iw, wa.iw, (wb.iw - wa.iw) * tdx, (wb.iw - wa.iw) * tdy);
  setPlane(p.p1, 0.0, wb.iw * tdx, wb.iw * tdy);
  setPlane(p.p2, 0.0, 0.0, 0.0);
  setPlane(p.s1, 0.0, tdx, tdy);
  setPlane(p.s2, 0.0, 0.0, 0.0);
  p.attrOffset = uint32_t(ctx.attrs.size());
  pushAttrs(ctx, sp, layout, front, a, b, nullptr);
  emit(ctx, p);
}

void setupPoint(DrawContext& ctx, const SetupParams& sp, const VertexLayout& layout, const float* r, bool front,
                double zOffset) {
  Win w = toWindow(sp, r);
  if (!usable(w)) return;
  double size = sp.pointSizeFromVertex ? double(r[layout.pointSizeOffset()]) : sp.pointSize;
  if (!(size >= 1.0)) size = 1.0;  // also NaN
  size = std::min(size, 255.0);
  int64_t cx = snap(w.x), cy = snap(w.y), h = snap(size * 0.5);
  int64_t X[4] = {cx - h, cx + h, cx + h, cx - h};
  int64_t Y[4] = {cy - h, cy - h, cy + h, cy + h};
  Prim p{};
  p.kind = PrimKind::Point;
  p.front = front;
  if (!setQuadEdges(p, X, Y)) return;
  if (!setBounds(p, ctx, X[0], Y[0], X[1], Y[2], ctx.clipMinX, ctx.clipMinY, ctx.clipMaxX, ctx.clipMaxY)) return;
  p.x0 = float(w.x);
  p.y0 = float(w.y);
  setPlane(p.z, w.z + zOffset, 0.0, 0.0);
  setPlane(p.iw, w.iw, 0.0, 0.0);
  setPlane(p.p1, 0.0, 0.0, 0.0);
  setPlane(p.p2, 0.0, 0.0, 0.0);
  setPlane(p.s1, 0.0, 0.0, 0.0);
  setPlane(p.s2, 0.0, 0.0, 0.0);
  p.pointCenter[0] = float(w.x);
  p.pointCenter[1] = float(w.y);
  p.pointInvSize = float(1.0 / size);
  p.attrOffset = uint32_t(ctx.attrs.size());
  pushAttrs(ctx, sp, layout, front, r, nullptr, nullptr);
  emit(ctx, p);
}

}  // namespace vgpu::raster::detail
