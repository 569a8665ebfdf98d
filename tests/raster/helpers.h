// Small builders for raster tests: vertex lists, default state, shaders as lambdas.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "vgpu/raster.h"

namespace rt {

using namespace vgpu::raster;

// AoS vertices: clip position and `n` varyings each.
struct Mesh {
  int varyings = 0;
  std::vector<float> pos, vary, psize;
  std::vector<Interpolation> interp;

  explicit Mesh(int n = 0) : varyings(n) {}
  Mesh& add(float x, float y, float z = 0.0f, float w = 1.0f, std::vector<float> v = {}) {
    pos.insert(pos.end(), {x, y, z, w});
    v.resize(varyings, 0.0f);
    vary.insert(vary.end(), v.begin(), v.end());
    return *this;
  }
  int count() const { return int(pos.size() / 4); }
  Vertices vertices() const {
    Vertices v;
    v.count = count();
    v.position = {pos.data(), 4, 4, 1};
    if (varyings) v.varyings = {vary.data(), varyings, varyings, 1};
    if (!psize.empty()) v.pointSize = {psize.data(), 1, 1, 1};
    v.interpolation = interp;
    return v;
  }
};

inline DrawState stateFor(const Framebuffer& fb) {
  DrawState s;
  s.viewport = {0, 0, fb.width(), fb.height()};
  return s;
}

// Window coordinates (pixels) -> clip space for a full-framebuffer viewport with w = 1.
inline float ndcX(const Framebuffer& fb, float x) { return x / float(fb.width()) * 2.0f - 1.0f; }
inline float ndcY(const Framebuffer& fb, float y) { return y / float(fb.height()) * 2.0f - 1.0f; }

// Constant colour shader.
inline DrawShader solid(float r, float g, float b, float a = 1.0f) {
  return lambdaShader([=](const FragmentBatch& in, FragmentOutput& out) {
    for (int l = 0; l < in.lanes; ++l) {
      out.color[0 * kMaxLanes + l] = r;
      out.color[1 * kMaxLanes + l] = g;
      out.color[2 * kMaxLanes + l] = b;
      out.color[3 * kMaxLanes + l] = a;
    }
  });
}

// Varyings 0..3 (missing ones 0, alpha 1) as the colour.
inline DrawShader varyingColor() {
  return lambdaShader([](const FragmentBatch& in, FragmentOutput& out) {
    for (int c = 0; c < 4; ++c)
      for (int l = 0; l < in.lanes; ++l)
        out.color[c * kMaxLanes + l] = c < in.varyingCount ? in.varyings[c * kMaxLanes + l] : (c == 3 ? 1.0f : 0.0f);
  });
}

inline std::array<float, 4> pixel(const Framebuffer& fb, int x, int y, int attachment = 0) {
  std::array<float, 4> p{};
  fb.readColor(attachment, x, y, 1, 1, p.data());
  return p;
}

inline std::array<uint8_t, 4> pixel8(const Framebuffer& fb, int x, int y) {
  std::array<uint8_t, 4> p{};
  fb.readColor(0, x, y, 1, 1, p.data());
  return p;
}

// Red channel of every pixel as 0/1 (bottom-up rows).
inline std::vector<int> redMask(const Framebuffer& fb) {
  std::vector<uint8_t> px(size_t(fb.width()) * fb.height() * 4);
  fb.readColor(0, 0, 0, fb.width(), fb.height(), px.data());
  std::vector<int> m(size_t(fb.width()) * fb.height());
  for (size_t i = 0; i < m.size(); ++i) m[i] = px[i * 4] > 127 ? 1 : 0;
  return m;
}

}  // namespace rt
