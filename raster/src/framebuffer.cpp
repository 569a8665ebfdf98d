// Framebuffer storage, clears and read-backs.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "fragment_ops.h"
#include "vgpu/raster.h"

namespace vgpu::raster {

namespace {

constexpr int kMaxSize = 16384;

struct Span {
  int x0, y0, x1, y1;  // half-open
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

Span clipRect(int width, int height, const Rect* r) {
  if (!r) return {0, 0, width, height};
  Span s{std::max(r->x, 0), std::max(r->y, 0), std::min<int>(std::min<int64_t>(int64_t(r->x) + r->width, width), width),
         std::min<int>(std::min<int64_t>(int64_t(r->y) + r->height, height), height)};
  return s;
}

Span readSpan(int width, int height, int x, int y, int w, int h) {
  return {std::max(x, 0), std::max(y, 0), int(std::min<int64_t>(int64_t(x) + std::max(w, 0), width)),
          int(std::min<int64_t>(int64_t(y) + std::max(h, 0), height))};
}

}  // namespace

Framebuffer::Framebuffer(int width, int height, ColorFormat format, int colorCount, int samples)
    : width_(width), height_(height), format_(format), colorCount_(colorCount), samples_(samples) {
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize)
    throw std::invalid_argument("raster: framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                                " outside 1..16384");
  if (colorCount < 1 || colorCount > kMaxColorAttachments)
    throw std::invalid_argument("raster: colour attachment count " + std::to_string(colorCount) + " outside 1..8");
  if (samples != 1 && samples != kMaxSamples)
    throw std::invalid_argument("raster: " + std::to_string(samples) + " samples per pixel, not 1 or 4");
  size_t pixels = size_t(width) * size_t(height) * size_t(samples);
  size_t words = format == ColorFormat::RGBA8 ? pixels : pixels * 4;
  color_.assign(colorCount, std::vector<uint32_t>(words, 0));
  depthStencil_.assign(pixels, quantizeDepth(1.0));
}

uint32_t Framebuffer::quantizeDepth(double z) {
  if (!(z > 0.0)) return 0;  // also NaN
  if (z >= 1.0) return 0xffffff;
  return uint32_t(z * 16777215.0 + 0.5);
}

void Framebuffer::clearColor(int index, const float rgba[4], const bool mask[4], const Rect* scissor) {
  if (index < 0 || index >= colorCount_) return;
  Span s = clipRect(width_, height_, scissor);
  if (s.empty()) return;
  bool m[4] = {true, true, true, true};
  if (mask) std::copy(mask, mask + 4, m);
  for (int sample = 0; sample < samples_; ++sample) {
    const size_t plane = size_t(sample) * planeSize();
    if (format_ == ColorFormat::RGBA8) {
      uint32_t value = 0, keep = 0;
      for (int c = 0; c < 4; ++c) {
        value |= uint32_t(detail::toUnorm8(rgba[c])) << (8 * c);
        if (!m[c]) keep |= 0xffu << (8 * c);
      }
      uint32_t* base = color8(index) + plane;
      for (int y = s.y0; y < s.y1; ++y) {
        uint32_t* row = base + size_t(y) * width_;
        if (keep == 0) {
          std::fill(row + s.x0, row + s.x1, value);
        } else {
          for (int x = s.x0; x < s.x1; ++x) row[x] = (row[x] & keep) | (value & ~keep);
        }
      }
    } else {
      float* base = color32f(index) + plane * 4;
      for (int y = s.y0; y < s.y1; ++y)
        for (int x = s.x0; x < s.x1; ++x)
          for (int c = 0; c < 4; ++c)
            if (m[c]) base[(size_t(y) * width_ + x) * 4 + c] = rgba[c];
    }
  }
}

void Framebuffer::clearDepth(double depth, const Rect* scissor) {
  Span s = clipRect(width_, height_, scissor);
  uint32_t z = quantizeDepth(depth);
  for (int sample = 0; sample < samples_; ++sample)
    for (int y = s.y0; y < s.y1; ++y)
      for (int x = s.x0; x < s.x1; ++x) {
        uint32_t& p = depthStencil_[size_t(sample) * planeSize() + size_t(y) * width_ + x];
        p = (p & 0xff000000u) | z;
      }
}

void Framebuffer::clearStencil(uint8_t value, uint8_t writeMask, const Rect* scissor) {
  Span s = clipRect(width_, height_, scissor);
  uint32_t keep = ~(uint32_t(writeMask) << 24);
  uint32_t v = (uint32_t(value) & writeMask) << 24;
  for (int sample = 0; sample < samples_; ++sample)
    for (int y = s.y0; y < s.y1; ++y)
      for (int x = s.x0; x < s.x1; ++x) {
        uint32_t& p = depthStencil_[size_t(sample) * planeSize() + size_t(y) * width_ + x];
        p = (p & keep) | v;
      }
}

void Framebuffer::readColor(int index, int x, int y, int w, int h, float* rgba, int sample) const {
  if (index < 0 || index >= colorCount_) return;
  Span s = readSpan(width_, height_, x, y, w, h);
  const int first = sample < 0 ? 0 : std::min(sample, samples_ - 1);
  const int last = sample < 0 ? samples_ : first + 1;
  const float scale = 1.0f / float(last - first);
  for (int py = s.y0; py < s.y1; ++py)
    for (int px = s.x0; px < s.x1; ++px) {
      float* out = rgba + (size_t(py - y) * w + (px - x)) * 4;
      float sum[4] = {0, 0, 0, 0};
      for (int k = first; k < last; ++k) {
        size_t i = size_t(k) * planeSize() + size_t(py) * width_ + px;
        float v[4];
        if (format_ == ColorFormat::RGBA8) {
          // A resolve converts as llvmpipe's does: times the float nearest 1/255, which rounds
          // some means of 4 samples (6.5 of 26 and three zeros) differently from a division.
          uint32_t word = color_[index][i];
          for (int c = 0; c < 4; ++c)
            v[c] = last - first > 1 ? float((word >> (8 * c)) & 0xff) * (1.0f / 255.0f)
                                    : float((word >> (8 * c)) & 0xff) / 255.0f;
        } else {
          std::memcpy(v, &color_[index][i * 4], 16);
        }
        for (int c = 0; c < 4; ++c) sum[c] = k == first ? v[c] : sum[c] + v[c];
      }
      for (int c = 0; c < 4; ++c) out[c] = last - first == 1 ? sum[c] : sum[c] * scale;
    }
}

void Framebuffer::readColor(int index, int x, int y, int w, int h, uint8_t* rgba, int sample) const {
  if (index < 0 || index >= colorCount_) return;
  Span s = readSpan(width_, height_, x, y, w, h);
  if (samples_ > 1 && sample < 0) {
    std::vector<float> f(size_t(s.x1 - s.x0) * 4);
    for (int py = s.y0; py < s.y1; ++py) {
      readColor(index, s.x0, py, s.x1 - s.x0, 1, f.data(), -1);
      for (int px = s.x0; px < s.x1; ++px)
        for (int c = 0; c < 4; ++c)
          rgba[(size_t(py - y) * w + (px - x)) * 4 + c] = detail::toUnorm8(f[size_t(px - s.x0) * 4 + c]);
    }
    return;
  }
  const size_t plane = size_t(std::max(0, std::min(sample, samples_ - 1))) * planeSize();
  for (int py = s.y0; py < s.y1; ++py)
    for (int px = s.x0; px < s.x1; ++px) {
      uint8_t* out = rgba + (size_t(py - y) * w + (px - x)) * 4;
      size_t i = plane + size_t(py) * width_ + px;
      if (format_ == ColorFormat::RGBA8) {
        std::memcpy(out, &color_[index][i], 4);
      } else {
        float f[4];
        std::memcpy(f, &color_[index][i * 4], 16);
        for (int c = 0; c < 4; ++c) out[c] = detail::toUnorm8(f[c]);
      }
    }
}

void Framebuffer::readDepth(int x, int y, int w, int h, float* depth, int sample) const {
  Span s = readSpan(width_, height_, x, y, w, h);
  const size_t plane = size_t(std::max(0, std::min(sample, samples_ - 1))) * planeSize();
  for (int py = s.y0; py < s.y1; ++py)
    for (int px = s.x0; px < s.x1; ++px)
      depth[size_t(py - y) * w + (px - x)] =
          float(double(depthStencil_[plane + size_t(py) * width_ + px] & 0xffffff) / 16777215.0);
}

void Framebuffer::readStencil(int x, int y, int w, int h, uint8_t* stencil, int sample) const {
  Span s = readSpan(width_, height_, x, y, w, h);
  const size_t plane = size_t(std::max(0, std::min(sample, samples_ - 1))) * planeSize();
  for (int py = s.y0; py < s.y1; ++py)
    for (int px = s.x0; px < s.x1; ++px)
      stencil[size_t(py - y) * w + (px - x)] = uint8_t(depthStencil_[plane + size_t(py) * width_ + px] >> 24);
}

}  // namespace vgpu::raster
