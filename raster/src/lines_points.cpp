// Set-up of lines and points, with the pixel rules Mesa's llvmpipe applies to a
// GL compatibility context (checked pixel for pixel against it):
// - lines: a parallelogram of integer width along the minor axis whose end caps
//   are moved so each end pixel follows GL's diamond-exit rule; attributes are
//   interpolated along the major axis; multisampled, the rectangle of the line's
//   width around the segment;
// - points without GL_POINT_SPRITE: GL 2.1's rule, an integer-sized square around
//   the pixel holding the centre (odd sizes) or the nearest pixel corner (even);
//   multisampled, a square of the exact size as for sprites;
// - point sprites: a square of the exact size with the fill rule of polygons.
#include <algorithm>
#include <cmath>

#include "setup_util.h"

namespace vgpu::raster::detail {

namespace {

// Offset of v from the centre of the pixel holding it, in [-0.5, 0.5).
inline float centreOffset(float v) { return v - std::floor(v) - 0.5f; }
inline float fraction(float v) { return v - std::floor(v); }
inline bool nonNegative(float v) { return v >= 0.0f; }

struct LineEnd {
  float x, y;      // window position
  float ox = 0.0f, oy = 0.0f;  // where the end cap moves
};

// Moves the end caps of a line from s to e so that the first pixel is drawn when the line
// leaves its diamond and the last pixel when the line leaves the last diamond before e.
// Decisions are made in float, as Mesa's set-up makes them, so ties fall the same way.
void diamondExit(LineEnd& s, LineEnd& e, bool xMajor) {
  const float dx = s.x - e.x, dy = s.y - e.y;  // start minus end
  float sx = centreOffset(s.x), sy = centreOffset(s.y), ex = centreOffset(e.x), ey = centreOffset(e.y);
  // Major axis a, minor axis b; the rules are the same with the axes swapped.
  const float da = xMajor ? dx : dy, db = xMajor ? dy : dx;
  float& sa = xMajor ? sx : sy;
  float& sb = xMajor ? sy : sx;
  float& ea = xMajor ? ex : ey;
  float& eb = xMajor ? ey : ex;
  const float slope = db / da;  // minor per major
  const float startMinor = xMajor ? s.y : s.x, endMinor = xMajor ? e.y : e.x;
  if (eb == -0.5f && db < 0.0f) eb = 0.5f;

  bool drawStart;
  if (std::fabs(sx) + std::fabs(sy) < 0.5f) {
    drawStart = true;  // starts inside the diamond: leaves it
  } else if (xMajor ? nonNegative(sa) == nonNegative(-da) : nonNegative(-sa) == nonNegative(da)) {
    drawStart = false;
  } else if (xMajor ? nonNegative(-sb) != nonNegative(db) : nonNegative(sb) != nonNegative(-db)) {
    drawStart = true;
  } else {
    float t = fraction(startMinor) + sa * slope;
    drawStart = t > 0.0f && t < 1.0f;
  }
  bool drawEnd;
  if (std::fabs(ex) + std::fabs(ey) < 0.5f) {
    drawEnd = false;  // ends inside the last diamond: never leaves it
  } else if (xMajor ? nonNegative(ea) != nonNegative(-da) : nonNegative(-ea) != nonNegative(da)) {
    drawEnd = false;
  } else if (xMajor ? nonNegative(-eb) == nonNegative(db) : nonNegative(eb) == nonNegative(-db)) {
    drawEnd = true;
  } else {
    float t = fraction(endMinor) + ea * slope;
    drawEnd = (xMajor ? t > 0.0f : t >= 0.0f) && t < 1.0f;
  }

  // Whether the unmoved cap already includes the end pixel, as Mesa 22's set-up judges it (a
  // centre exactly on a cap counts as drawn for the x-major start going left, for the
  // y-major start going down and for ends travelling towards +axis), and where the cap
  // moves when that disagrees with the diamond rule.
  auto move = [&](LineEnd& end, float offset, bool wouldDraw, bool shouldDraw, float shift) {
    if (wouldDraw == shouldDraw) return;
    float o = -offset + shift;
    if (xMajor) {
      end.ox = o;
      end.oy = o * slope;
    } else {
      end.oy = o;
      end.ox = o * slope;
    }
  };
  if (da < 0.0f) {  // travelling towards +major
    move(s, sa, xMajor ? sa <= 0.0f : sa < 0.0f, drawStart, -0.5f);
    move(e, ea, ea >= 0.0f, drawEnd, -0.5f);
  } else {
    move(s, sa, xMajor ? sa > 0.0f : sa >= 0.0f, drawStart, 0.5f);
    move(e, ea, ea <= 0.0f, drawEnd, 0.5f);
  }
}

}  // namespace

void setupLine(DrawContext& ctx, const SetupParams& sp, const VertexLayout& layout, const float* a, const float* b,
               bool front, double zOffset) {
  if (sp.lineSmooth) return setupSmoothLine(ctx, sp, layout, a, b, front);
  Win wa = toWindow(sp, a), wb = toWindow(sp, b);
  if (!usable(wa) || !usable(wb)) return;
  LineEnd s{float(wa.x), float(wa.y)}, e{float(wb.x), float(wb.y)};
  if (s.x == e.x && s.y == e.y) return;
  const bool xMajor = std::fabs(s.x - e.x) >= std::fabs(s.y - e.y);
  int64_t X[4], Y[4];
  if (ctx.perSample) {
    // Multisampled: the rectangle of the line's width around the segment (GL 2.1 3.4.4).
    const float dx = e.x - s.x, dy = e.y - s.y, len = std::sqrt(dx * dx + dy * dy);
    const float h = std::max(1.0f, float(sp.lineWidth)) * 0.5f;
    const float nx = -dy / len * h, ny = dx / len * h;
    X[0] = snap(s.x + nx), Y[0] = snap(s.y + ny);
    X[1] = snap(s.x - nx), Y[1] = snap(s.y - ny);
    X[2] = snap(e.x - nx), Y[2] = snap(e.y - ny);
    X[3] = snap(e.x + nx), Y[3] = snap(e.y + ny);
  } else {
    diamondExit(s, e, xMajor);
    const int64_t half = int64_t(std::max(1L, std::lrint(sp.lineWidth))) * kSubpixel / 2;
    const int64_t sx = snap(double(s.x + s.ox)), sy = snap(double(s.y + s.oy));
    const int64_t ex = snap(double(e.x + e.ox)), ey = snap(double(e.y + e.oy));
    if (xMajor) {
      X[0] = sx, Y[0] = sy - half;
      X[1] = ex, Y[1] = ey - half;
      X[2] = ex, Y[2] = ey + half;
      X[3] = sx, Y[3] = sy + half;
    } else {
      X[0] = sx - half, Y[0] = sy;
      X[1] = ex - half, Y[1] = ey;
      X[2] = ex + half, Y[2] = ey;
      X[3] = sx + half, Y[3] = sy;
    }
  }
  Prim p{};
  p.kind = PrimKind::Line;
  p.front = front;
  if (!setQuadEdges(p, X, Y)) return;
  if (!setBounds(p, ctx, *std::min_element(X, X + 4), *std::min_element(Y, Y + 4), *std::max_element(X, X + 4),
                 *std::max_element(Y, Y + 4), ctx.clipMinX, ctx.clipMinY, ctx.clipMaxX, ctx.clipMaxY))
    return;
  // Attributes vary along the major axis only (GL's preferred formula for wide lines).
  const double tdx = xMajor ? 1.0 / (wb.x - wa.x) : 0.0, tdy = xMajor ? 0.0 : 1.0 / (wb.y - wa.y);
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
  if (sp.pointSmooth) return setupSmoothPoint(ctx, sp, layout, r, size, front);
  const int64_t cx = snap(w.x), cy = snap(w.y);
  int64_t x0, y0, x1, y1;  // fixed-point square
  if (!ctx.pointSprite && !ctx.perSample) {
    // Whole pixels: an odd width centres on the pixel holding the point, an even one on the
    // nearest pixel corner. Size rounds to the nearest integer, halves down.
    const int64_t width = std::max<int64_t>(1, (snap(size) + kSubpixel / 2 - 1) / kSubpixel);
    int64_t px, py;
    if (width & 1) {
      px = floorDiv(cx, kSubpixel) - (width - 1) / 2;
      py = floorDiv(cy, kSubpixel) - (width - 1) / 2;
    } else {
      px = floorDiv(cx + kSubpixel / 2, kSubpixel) - width / 2;
      py = floorDiv(cy + kSubpixel / 2, kSubpixel) - width / 2;
    }
    x0 = px * kSubpixel, y0 = py * kSubpixel;
    x1 = x0 + width * kSubpixel, y1 = y0 + width * kSubpixel;
  } else {
    const int64_t width = std::max<int64_t>(kSubpixel, snap(size));
    x0 = cx - width / 2, y0 = cy - width / 2;
    x1 = x0 + width, y1 = y0 + width;
  }
  int64_t X[4] = {x0, x1, x1, x0};
  int64_t Y[4] = {y0, y0, y1, y1};
  Prim p{};
  p.kind = PrimKind::Point;
  p.front = front;
  if (!setQuadEdges(p, X, Y)) return;
  if (!setBounds(p, ctx, x0, y0, x1, y1, ctx.clipMinX, ctx.clipMinY, ctx.clipMaxX, ctx.clipMaxY)) return;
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
