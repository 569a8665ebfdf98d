// Set-up: clip-space records -> window coordinates -> fixed-point edges and
// interpolation planes; then binning into tiles.
#include <algorithm>
#include <cmath>

#include "setup_util.h"

namespace vgpu::raster::detail {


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
  return double(st.offsetFactor) * m + double(st.offsetUnits) * kOffsetUnit;
}

void setupTriangle(DrawContext& ctx, const SetupParams& sp, const VertexLayout& layout, const float* r0,
                   const float* r1, const float* r2, bool front, bool offset) {
  const float* r[3] = {r0, r1, r2};
  Win w[3];
  int64_t X[3], Y[3];
  for (int i = 0; i < 3; ++i) {
    w[i] = toWindow(sp, r[i]);
    if (!usable(w[i])) return;
    snapWindowXY(sp, r[i], w[i], &X[i], &Y[i]);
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

  // Planes from the exact (unsnapped) positions, as llvmpipe computes them: depth then agrees
  // with Mesa to the unit even on steep slopes, where snapping would move it by hundreds.
  double x0 = w[0].x, y0 = w[0].y;
  double dx1 = w[1].x - x0, dy1 = w[1].y - y0;
  double dx2 = w[2].x - x0, dy2 = w[2].y - y0;
  double det = dx1 * dy2 - dx2 * dy1;
  if (!(det != 0.0)) return;
  double inv = 1.0 / det;
  // Evaluated relative to the snapped first vertex, which float holds exactly.
  const double xr = double(X[0]) / kSubpixel, yr = double(Y[0]) / kSubpixel;
  auto plane = [&](auto& out, double a0, double a1, double a2, double bias = 0.0) {
    double da1 = a1 - a0, da2 = a2 - a0;
    double dadx = (da1 * dy2 - da2 * dy1) * inv, dady = (da2 * dx1 - da1 * dx2) * inv;
    setPlane(out, a0 + bias + dadx * (xr - x0) + dady * (yr - y0), dadx, dady);
  };
  p.x0 = float(xr);
  p.y0 = float(yr);
  plane(p.z, w[0].z, w[1].z, w[2].z);
  if (offset) {
    double m = std::max(std::fabs(p.z[1]), std::fabs(p.z[2]));
    plane(p.z, w[0].z, w[1].z, w[2].z,
          double(ctx.state->offsetFactor) * m + double(ctx.state->offsetUnits) * kOffsetUnit);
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

}  // namespace vgpu::raster::detail
