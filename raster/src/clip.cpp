// Clipping in clip space: near/far (or w > 0 under depth clamp), the x/y guard
// band and the enabled clip distances. Every record component, varyings
// included, is interpolated linearly in clip space.
#include <algorithm>
#include <bit>
#include <cstring>

#include "internal.h"
#include "simd.h"

namespace vgpu::raster::detail {

namespace {

float distance(const ClipPlanes& p, int i, const VertexLayout& layout, const float* rec) {
  if (p.distance[i] >= 0) return rec[layout.clipOffset() + p.distance[i]];
  return p.coef[i][0] * rec[0] + p.coef[i][1] * rec[1] + p.coef[i][2] * rec[2] + p.coef[i][3] * rec[3] + p.offset[i];
}

void lerp(const VertexLayout& layout, const float* a, const float* b, float t, float* out) {
  for (int k = 0, n = layout.stride(); k < n; ++k) out[k] = a[k] + (b[k] - a[k]) * t;
}

void addPlane(ClipPlanes& p, float a, float b, float c, float d, bool guard = false, bool view = false) {
  p.coef[p.count][0] = a;
  p.coef[p.count][1] = b;
  p.coef[p.count][2] = c;
  p.coef[p.count][3] = d;
  p.distance[p.count] = -1;
  p.offset[p.count] = 0.0f;
  if (guard) p.guardMask |= 1u << p.count;
  if (view) p.viewMask |= 1u << p.count;
  ++p.count;
}

}  // namespace

ClipPlanes makeClipPlanes(const DrawState& st, const VertexLayout& layout) {
  ClipPlanes p;
  if (st.depthClamp) {
    // No near/far clipping, but what lies behind the eye must still go: keep w >= a tiny
    // positive value so every surviving vertex can be projected.
    addPlane(p, 0, 0, 0, 1);
    p.offset[0] = -1e-6f;
  } else {
    addPlane(p, 0, 0, 1, 1);   // z >= -w
    addPlane(p, 0, 0, -1, 1);  // z <= w
  }
  // Guard band: keep window coordinates inside +-kGuardBand so fixed point cannot overflow.
  double hw = st.viewport.width * 0.5, hh = st.viewport.height * 0.5;
  double cx = st.viewport.x + hw, cy = st.viewport.y + hh;
  addPlane(p, -1, 0, 0, float((kGuardBand - cx) / hw), true);
  addPlane(p, 1, 0, 0, float((kGuardBand + cx) / hw), true);
  addPlane(p, 0, -1, 0, float((kGuardBand - cy) / hh), true);
  addPlane(p, 0, 1, 0, float((kGuardBand + cy) / hh), true);
  addPlane(p, -1, 0, 0, 1, false, true);
  addPlane(p, 1, 0, 0, 1, false, true);
  addPlane(p, 0, -1, 0, 1, false, true);
  addPlane(p, 0, 1, 0, 1, false, true);
  for (int i = 0; i < layout.numClip; ++i) {
    if (!(st.clipDistanceMask & (1u << i))) continue;
    p.distance[p.count] = i;
    p.offset[p.count] = 0.0f;
    ++p.count;
  }
  for (int i = 0; i < p.count; ++i) {
    if (p.distance[i] >= 0) {
      p.userMask |= 1u << i;
      continue;
    }
    for (int k = 0; k < 4; ++k) p.group[i / 4][k][i % 4] = p.coef[i][k];
    p.group[i / 4][4][i % 4] = p.offset[i];
  }
  return p;
}

uint32_t outcode(const ClipPlanes& planes, const VertexLayout& layout, const float* rec) {
  using namespace simd;
  // distance()'s products and sums in its order, four planes a step.
  const f4 x = splat(rec[0]), y = splat(rec[1]), z = splat(rec[2]), w = splat(rec[3]);
  uint32_t code = 0;
  for (int g = 0; 4 * g < planes.count; ++g) {
    const auto& c = planes.group[g];
    const f4 d = load(c[0]) * x + load(c[1]) * y + load(c[2]) * z + load(c[3]) * w + load(c[4]);
    code |= (~signMask(d >= splat(0.0f)) & 0xfu) << (4 * g);  // NaN counts as outside
  }
  code &= planes.count >= 32 ? ~0u : (1u << planes.count) - 1;
  code &= ~planes.userMask;
  for (uint32_t m = planes.userMask; m; m &= m - 1) {
    const int i = std::countr_zero(m);
    if (!(distance(planes, i, layout, rec) >= 0.0f)) code |= 1u << i;
  }
  // A vertex exactly at w = 0 passes near/far (z = 0) but cannot be projected.
  if (!(rec[3] > 0.0f)) code |= 1u;
  return code;
}

int clipPolygon(const ClipPlanes& planes, uint32_t mask, const VertexLayout& layout, float* poly, int n,
                float* scratch) {
  const int stride = layout.stride();
  float* in = poly;
  float* out = scratch;
  for (int i = 0; i < planes.count && n > 0; ++i) {
    if (!(mask & (1u << i))) continue;
    int m = 0;
    for (int k = 0; k < n; ++k) {
      const float* a = in + k * stride;
      const float* b = in + ((k + 1) % n) * stride;
      float da = distance(planes, i, layout, a), db = distance(planes, i, layout, b);
      bool ina = da >= 0.0f, inb = db >= 0.0f;
      if (ina) std::memcpy(out + (m++) * stride, a, stride * sizeof(float));
      if (ina != inb) {
        // Interpolate from the inside vertex so shared edges of neighbours clip identically.
        if (ina)
          lerp(layout, a, b, da / (da - db), out + (m++) * stride);
        else
          lerp(layout, b, a, db / (db - da), out + (m++) * stride);
      }
    }
    std::swap(in, out);
    n = m;
  }
  if (in != poly) std::memcpy(poly, in, size_t(n) * stride * sizeof(float));
  // w = 0 exactly on the near plane of a depth-clamped draw cannot be projected.
  for (int k = 0; k < n; ++k)
    if (!(poly[k * stride + 3] > 0.0f)) return 0;
  return n;
}

bool clipLine(const ClipPlanes& planes, uint32_t mask, const VertexLayout& layout, float* a, float* b) {
  float t0 = 0.0f, t1 = 1.0f;
  for (int i = 0; i < planes.count; ++i) {
    if (!(mask & (1u << i))) continue;
    float da = distance(planes, i, layout, a), db = distance(planes, i, layout, b);
    if (da < 0.0f && db < 0.0f) return false;
    if (da < 0.0f) t0 = std::max(t0, da / (da - db));
    if (db < 0.0f) t1 = std::min(t1, da / (da - db));
    if (!(t0 <= t1)) return false;
  }
  const int stride = layout.stride();
  float na[5 + kMaxClipDistances + Pipeline::kMaxVaryings], nb[5 + kMaxClipDistances + Pipeline::kMaxVaryings];
  lerp(layout, a, b, t0, na);
  lerp(layout, a, b, t1, nb);
  std::memcpy(a, na, stride * sizeof(float));
  std::memcpy(b, nb, stride * sizeof(float));
  return a[3] > 0.0f && b[3] > 0.0f;
}

}  // namespace vgpu::raster::detail
