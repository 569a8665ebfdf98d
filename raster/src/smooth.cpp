// GL_LINE_SMOOTH and GL_POINT_SMOOTH the way Mesa's draw module gives them to
// llvmpipe (its aaline and aapoint stages), so that images agree with Mesa:
// - a line becomes a quad half_width to each side (1 for widths up to 1,
//   otherwise width / 2 + 1 / 2) and half a pixel longer at each end; colour
//   0's alpha is scaled by sat(hw - |u|) * sat(hl - |v|), where u is the
//   distance across and v along the quad, in pixels from its centre line;
// - a point becomes a square of radius 1 (sizes up to 2) or size / 2; with
//   (s, t) over [-1, 1] and d = s^2 + t^2, fragments with d > 1 are dropped,
//   and alpha is scaled by (1 - d) / (1 - k) where d <= k, k = (1 - 1/r)^2
//   (Mesa's NIR lowering picks that branch, not the falloff ring; vgpu does the same).
// The quads are two triangles each, set up (and filled) as triangles.
#include <cmath>
#include <vector>

#include "setup_util.h"

namespace vgpu::raster::detail {

namespace {

struct Corner {
  double x, y;  // window position
  const float* from;  // the vertex whose attributes it takes
};

// The quad's two triangles, (t[0], t[1], t[2]) and (t[3], t[4], t[5]) of the corners, set up
// from clip-space records that have the corners' window positions; each emitted primitive
// gets its coverage planes from `planes`.
template <class Planes>
void quad(DrawContext& ctx, const SetupParams& sp, const VertexLayout& layout, const Corner (&c)[4],
          const int (&t)[6], bool front, const Planes& planes) {
  const int stride = layout.stride();
  std::vector<float> rows(size_t(4 * stride));
  for (int n = 0; n < 4; ++n) {
    float* r = rows.data() + n * stride;
    std::copy(c[n].from, c[n].from + stride, r);
    r[0] = float((c[n].x - sp.offsetX) / sp.scaleX * double(r[3]));
    r[1] = float((c[n].y - sp.offsetY) / sp.scaleY * double(r[3]));
  }
  for (int tri = 0; tri < 2; ++tri) {
    const size_t before = ctx.prims.size();
    setupTriangle(ctx, sp, layout, rows.data() + t[3 * tri] * stride, rows.data() + t[3 * tri + 1] * stride,
                  rows.data() + t[3 * tri + 2] * stride, front, false);
    if (ctx.prims.size() == before) continue;
    planes(ctx.prims.back());
    ctx.anySmooth = true;
  }
}

}  // namespace

void setupSmoothLine(DrawContext& ctx, const SetupParams& sp, const VertexLayout& layout, const float* a,
                     const float* b, bool front) {
  const Win wa = toWindow(sp, a), wb = toWindow(sp, b);
  if (!usable(wa) || !usable(wb)) return;
  const float dx = float(wb.x - wa.x), dy = float(wb.y - wa.y);
  if (dx == 0.0f && dy == 0.0f) return;
  const float angle = std::atan2(dy, dx);
  const float c = std::cos(angle), s = std::sin(angle);
  const float length = std::sqrt(dx * dx + dy * dy);
  // Short segments: length 0 gives alpha 0 rather than a half-covered dot.
  const float hl = length < 1.0f ? length : 0.5f * length + 0.5f;
  const float hw = sp.lineWidth <= 1.0 ? 1.0f : float(0.5 * sp.lineWidth + 0.5);
  const float tl = 0.5f;
  //  1 +---------------+ 3     corners 0 and 1 at a, 2 and 3 at b, each moved half a pixel
  //    | a           b |       outwards along the line and hw across it
  //  0 +---------------+ 2
  const Corner k[4] = {
      {wa.x + (-tl * c - hw * s), wa.y + (-tl * s + hw * c), a},
      {wa.x + (-tl * c + hw * s), wa.y + (-tl * s - hw * c), a},
      {wb.x + (tl * c - hw * s), wb.y + (tl * s + hw * c), b},
      {wb.x + (tl * c + hw * s), wb.y + (tl * s - hw * c), b},
  };
  // u = -(P - a) . n with n = (-s, c): -hw at corners 0 and 2, +hw at 1 and 3; v runs from
  // -hl at a's end to +hl at b's, over length + 1 pixels.
  const double along = 2.0 * hl / (double(length) + 2.0 * tl);
  auto planes = [&](Prim& p) {
    const double px = double(p.x0) - wa.x, py = double(p.y0) - wa.y;
    setPlane(p.su, s * px - c * py, s, -c);
    setPlane(p.sv, -hl + (c * px + s * py + tl) * along, c * along, s * along);
    p.sa = hw;
    p.sb = hl;
    p.smooth = 1;
  };
  quad(ctx, sp, layout, k, {2, 1, 0, 3, 1, 2}, front, planes);
}

void setupSmoothPoint(DrawContext& ctx, const SetupParams& sp, const VertexLayout& layout, const float* r,
                      double size, bool front) {
  const Win w = toWindow(sp, r);
  if (!usable(w)) return;
  const float radius = size <= 2.0 ? 1.0f : float(0.5 * size);
  float k = 1.0f / radius;
  k = 1.0f - 2.0f * k + k * k;
  const Corner q[4] = {{w.x - radius, w.y - radius, r},
                       {w.x + radius, w.y - radius, r},
                       {w.x + radius, w.y + radius, r},
                       {w.x - radius, w.y + radius, r}};
  auto planes = [&](Prim& p) {
    const double inv = 1.0 / radius;
    setPlane(p.su, (double(p.x0) - w.x) * inv, inv, 0.0);
    setPlane(p.sv, (double(p.y0) - w.y) * inv, 0.0, inv);
    p.sa = 0.0f;
    p.sb = k;
    p.smooth = 2;
  };
  quad(ctx, sp, layout, q, {0, 1, 2, 0, 2, 3}, front, planes);
}

}  // namespace vgpu::raster::detail
