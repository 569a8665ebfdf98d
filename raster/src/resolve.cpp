// Batch resolve: the fragment operations after shading for a whole batch.
// Lanes of a batch cover distinct pixels, so colour work runs as plain loops
// over all lanes (which the compiler vectorises) and only the final stores
// look at the live mask. Late depth/stencil stays per fragment, in lane order.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "avx2.h"
#include "blend8.h"
#include "fragment_ops.h"
#include "simd.h"
#include "worker.h"

namespace vgpu::raster::detail {

namespace {

// Packs SoA channels (rows of kMaxLanes) into RGBA8 words with unorm rounding.
void pack(const float* c, uint32_t* out, int n) {
  for (int l = 0; l < n; ++l) {
    uint32_t r = toUnorm8(c[l]);
    uint32_t g = toUnorm8(c[kMaxLanes + l]);
    uint32_t b = toUnorm8(c[2 * kMaxLanes + l]);
    uint32_t a = toUnorm8(c[3 * kMaxLanes + l]);
    out[l] = r | (g << 8) | (b << 16) | (a << 24);
  }
}

// pack, four lanes a step: toUnorm8's clamp, scale, round and bias per lane.
void packVector(const float* c, uint32_t* out, int n) {
  using namespace simd;
  auto unorm8 = [](f4 v) {
    const f4 biased = simd::clamp01(v) * splat(255.0f) + splat(12582912.0f);
    return u4(__builtin_convertvector(biased, i4) - 12582912);
  };
  for (int l = 0; l < n; l += 4) {
    const u4 r = unorm8(load(c + l)), g = unorm8(load(c + kMaxLanes + l));
    const u4 b = unorm8(load(c + 2 * kMaxLanes + l)), a = unorm8(load(c + 3 * kMaxLanes + l));
    store(out + l, r | (g << 8) | (b << 16) | (a << 24));
  }
}

// Stores the live lanes' words, a quad's two rows as two 8-byte stores where all four
// pixels are live (lanes 4q..4q+3 are the pixels p, p+1, p+width, p+width+1).
void storeQuads(uint32_t* base, const WorkerState& w, uint64_t live, int n) {
  for (int q = 0; 4 * q < n; ++q) {
    const unsigned m = unsigned(live >> (4 * q)) & 0xf;
    if (m == 0xf) {
      std::memcpy(base + w.pixel[4 * q], w.packed + 4 * q, 8);
      std::memcpy(base + w.pixel[4 * q + 2], w.packed + 4 * q + 2, 8);
    } else {
      for (unsigned k = m; k; k &= k - 1) {
        const int l = 4 * q + std::countr_zero(k);
        base[w.pixel[l]] = w.packed[l];
      }
    }
  }
}

// Stores DrawContext::uniformOutputs' colour (the same in every lane of `src`) into the live
// lanes' pixels: a fully covered block a row of eight pixels at a time.
void storeUniform(const DrawContext& ctx, uint32_t* base, WorkerState& w, const float* src, uint64_t live) {
  packVector(src, w.packed, 4);
  const uint32_t word = w.packed[0];
  if (w.blockX >= 0 && live == ~uint64_t(0)) {
    const size_t width = size_t(ctx.fb->width());
    uint32_t* row = base + size_t(w.blockY) * width + size_t(w.blockX);
    for (int r = 0; r < kBlock; ++r, row += width) std::fill_n(row, kBlock, word);
    return;
  }
  for (uint64_t m = live; m; m &= m - 1) base[w.pixel[std::countr_zero(m)]] = word;
}

// `plane`: the offset of the sample plane written (0 for one sample).
void writeRgba8(const DrawContext& ctx, WorkerState& w, int attachment, const float* src, uint64_t live, int n,
                size_t plane = 0) {
  const DrawState& st = *ctx.state;
  uint32_t* base = ctx.fb->color8(attachment) + plane;
  uint32_t keep = 0;
  for (int c = 0; c < 4; ++c)
    if (!st.colorMask[attachment][c]) keep |= 0xffu << (8 * c);
  if (keep == 0xffffffffu || !st.colorWrites) return;
  if (ctx.uniformOutputs && keep == 0 && !st.blend.enable && !st.logicOpEnable) {
    storeUniform(ctx, base, w, src, live);
    return;
  }
  if (st.blend.enable && !st.logicOpEnable) {  // a logic op replaces blending
    alignas(64) uint32_t dst[kMaxLanes];
    for (int l = 0; l < n; ++l) dst[l] = ((live >> l) & 1) ? base[w.pixel[l]] : 0;
    blendUnorm8(st, src, dst, w.packed, n);
  } else if (ctx.reference) {
    pack(src, w.packed, n);
  } else if (avx2Paths()) {
    avx2::packVector(src, w.packed, n);
  } else {
    packVector(src, w.packed, n);
  }
  if (st.logicOpEnable) {
    for (uint64_t m = live; m; m &= m - 1) {
      int l = std::countr_zero(m);
      uint32_t& d = base[w.pixel[l]];
      d = (d & keep) | (logicOp(st.logicOp, w.packed[l], d) & ~keep);
    }
    return;
  }
  if (keep == 0 && !ctx.reference) {
    storeQuads(base, w, live, n);
  } else if (keep == 0) {
    for (uint64_t m = live; m; m &= m - 1) {
      int l = std::countr_zero(m);
      base[w.pixel[l]] = w.packed[l];
    }
  } else {
    for (uint64_t m = live; m; m &= m - 1) {
      int l = std::countr_zero(m);
      uint32_t& d = base[w.pixel[l]];
      d = (d & keep) | (w.packed[l] & ~keep);
    }
  }
}

template <class Cmp>
uint64_t lateDepthWith(uint32_t* ds, const WorkerState& w, uint64_t live, bool write, Cmp cmp) {
  for (uint64_t m = live; m; m &= m - 1) {
    int l = std::countr_zero(m);
    uint32_t& d = ds[w.pixel[l]];
    if (!cmp(w.zq[l], d & 0xffffffu))
      live &= ~(uint64_t(1) << l);
    else if (write)
      d = (d & 0xff000000u) | w.zq[l];
  }
  return live;
}

// Depth test alone after shading, with the compare hoisted out of the lane loop.
uint64_t lateDepth(const DrawState& st, WorkerState& w, uint64_t live) {
  uint32_t* ds = w.fbDepth;
  const bool write = st.depthWrite;
  switch (st.depthFunc) {
    case CompareFunc::Never: return 0;
    case CompareFunc::Less: return lateDepthWith(ds, w, live, write, [](uint32_t a, uint32_t b) { return a < b; });
    case CompareFunc::Equal: return lateDepthWith(ds, w, live, write, [](uint32_t a, uint32_t b) { return a == b; });
    case CompareFunc::LEqual: return lateDepthWith(ds, w, live, write, [](uint32_t a, uint32_t b) { return a <= b; });
    case CompareFunc::Greater: return lateDepthWith(ds, w, live, write, [](uint32_t a, uint32_t b) { return a > b; });
    case CompareFunc::NotEqual: return lateDepthWith(ds, w, live, write, [](uint32_t a, uint32_t b) { return a != b; });
    case CompareFunc::GEqual: return lateDepthWith(ds, w, live, write, [](uint32_t a, uint32_t b) { return a >= b; });
    case CompareFunc::Always: return lateDepthWith(ds, w, live, write, [](uint32_t, uint32_t) { return true; });
  }
  return live;
}

// The fragment operations of a batch for a multisampled framebuffer: the multisample
// operations on each lane's sample mask, the alpha test per lane, depth and stencil per sample,
// then the colour of each lane into each sample it still covers.
// Returns the number of samples that passed the tests.
int resolveMultisample(const DrawContext& ctx, WorkerState& w, uint64_t discarded) {
  const DrawState& st = *ctx.state;
  Framebuffer& fb = *ctx.fb;
  const int n = w.quads * 4;
  const size_t plane = fb.planeSize();
  uint64_t live = w.coverage & ~discarded;
  if (ctx.perSample && (st.sampleCoverage || st.alphaToCoverage)) {
    unsigned fixed = 0xf;
    if (st.sampleCoverage) {
      const int bits = int(clamp01(st.sampleCoverageValue) * float(kMaxSamples));
      fixed = (1u << bits) - 1;
      if (st.sampleCoverageInvert) fixed = ~fixed & 0xfu;
    }
    for (uint64_t m = live; m; m &= m - 1) {
      const int l = std::countr_zero(m);
      unsigned bits = w.sampleMask[l] & fixed;
      if (st.alphaToCoverage) {
        const float alpha = w.color[3 * kMaxLanes + l];
        for (int s = 0; s < kMaxSamples; ++s)
          if (!(alpha * float(kMaxSamples) > float(s))) bits &= ~(1u << s);
      }
      w.sampleMask[l] = uint8_t(bits);
      if (!bits) live &= ~(uint64_t(1) << l);
    }
  }
  if (ctx.perSample && st.alphaToOne)
    for (int o = 0; o < ctx.shader->outputs; ++o) std::fill_n(w.color + (o * 4 + 3) * kMaxLanes, n, 1.0f);
  const bool lateTests = !ctx.earlyTests && (st.alphaTest || st.depthTest || st.stencilTest);
  if (lateTests) {
    const bool clampAlpha = fb.format() == ColorFormat::RGBA8 || st.clampFloatColor;
    uint32_t* ds = fb.depthStencil();
    for (uint64_t m = live; m; m &= m - 1) {
      const int l = std::countr_zero(m);
      if (st.alphaTest) {
        const float a = w.color[3 * kMaxLanes + l];
        if (!alphaTest(st, clampAlpha ? clamp01(a) : a, fb.format() == ColorFormat::RGBA8)) {
          live &= ~(uint64_t(1) << l);
          continue;
        }
      }
      if (!st.depthTest && !st.stencilTest) continue;
      uint32_t shaderZ = 0;
      if (ctx.shader->writesDepth) {
        const float d = w.depth[l];
        shaderZ = Framebuffer::quantizeDepth(std::isnan(d) ? 0.0 : double(d));
      }
      for (int s = 0; s < kMaxSamples; ++s) {
        if (!(w.sampleMask[l] & (1u << s))) continue;
        const uint32_t z = ctx.shader->writesDepth ? shaderZ : w.zqs[s][l];
        if (!depthStencilTest(st, ds[size_t(s) * plane + w.pixel[l]], z, (w.front >> l) & 1))
          w.sampleMask[l] = uint8_t(w.sampleMask[l] & ~(1u << s));
      }
      if (!w.sampleMask[l]) live &= ~(uint64_t(1) << l);
    }
  }
  if (!live) return 0;
  int passed = 0;
  for (uint64_t m = live; m; m &= m - 1) passed += std::popcount(unsigned(w.sampleMask[std::countr_zero(m)]));
  const int attachments = fb.colorCount();
  for (int s = 0; s < kMaxSamples; ++s) {
    uint64_t liveS = 0;
    for (uint64_t m = live; m; m &= m - 1) {
      const int l = std::countr_zero(m);
      if (w.sampleMask[l] & (1u << s)) liveS |= uint64_t(1) << l;
    }
    if (!liveS) continue;
    for (int a = 0; a < attachments; ++a) {
      const int o = ctx.shader->broadcastOutput0 ? 0 : a;
      if (o >= ctx.shader->outputs) break;
      const float* src = w.color + o * 4 * kMaxLanes;
      if (fb.format() == ColorFormat::RGBA8) {
        writeRgba8(ctx, w, a, src, liveS, n, size_t(s) * plane);
      } else {
        float* base = fb.color32f(a) + size_t(s) * plane * 4;
        float c[4];
        for (uint64_t m = liveS; m; m &= m - 1) {
          const int l = std::countr_zero(m);
          for (int k = 0; k < 4; ++k) c[k] = src[k * kMaxLanes + l];
          writeColor32f(st, a, base + size_t(w.pixel[l]) * 4, c);
        }
      }
    }
  }
  return passed;
}

}  // namespace

bool blockFills(const DrawContext& ctx) {
  const DrawState& st = *ctx.state;
  const Framebuffer& fb = *ctx.fb;
  // No test after shading (DrawContext::uniformOutputs has no discard, no depth write), no
  // blending or logic op: resolveBatch's only work is storeUniform's, per attachment.
  if (!ctx.uniformOutputs || ctx.samples != 1 || fb.format() != ColorFormat::RGBA8 || st.alphaTest ||
      st.depthTest || st.stencilTest || st.blend.enable || st.logicOpEnable)
    return false;
  for (int a = 0; a < fb.colorCount(); ++a) {
    const int o = ctx.shader->broadcastOutput0 ? 0 : a;
    if (o >= ctx.shader->outputs) break;
    bool all = true, none = true;
    for (int c = 0; c < 4; ++c) (st.colorMask[a][c] ? none : all) = false;
    if (!all && !none && st.colorWrites) return false;  // a partial mask keeps some bits of each word
  }
  return true;
}

void fillBlock(const DrawContext& ctx, WorkerState& w, int bx, int by, DrawStats& stats) {
  const DrawState& st = *ctx.state;
  const Framebuffer& fb = *ctx.fb;
  const size_t width = size_t(fb.width());
  for (int a = 0; a < fb.colorCount(); ++a) {
    const int o = ctx.shader->broadcastOutput0 ? 0 : a;
    if (o >= ctx.shader->outputs) break;
    if (!st.colorWrites || !st.colorMask[a][0]) continue;  // blockFills: the mask is all or nothing
    alignas(16) uint32_t word[4];
    packVector(w.color + o * 4 * kMaxLanes, word, 4);
    uint32_t* row = ctx.fb->color8(a) + size_t(by) * width + size_t(bx);
    for (int r = 0; r < kBlock; ++r, row += width) std::fill_n(row, kBlock, word[0]);
  }
  ++stats.batches;
  stats.quads += kMaxQuads;
  stats.fragments += kMaxLanes;
  stats.samplesPassed += kMaxLanes;
}

int resolveBatch(const DrawContext& ctx, WorkerState& w, uint64_t discarded) {
  const DrawState& st = *ctx.state;
  Framebuffer& fb = *ctx.fb;
  if (ctx.samples > 1) return resolveMultisample(ctx, w, discarded);
  const int n = w.quads * 4;
  w.fbDepth = fb.depthStencil();
  uint64_t live = w.coverage & ~discarded;
  const bool lateTests = !ctx.earlyTests && (st.alphaTest || st.depthTest || st.stencilTest);
  if (lateTests && !st.alphaTest && !st.stencilTest) {
    if (ctx.shader->writesDepth)
      for (int l = 0; l < n; ++l) {
        float d = w.depth[l];
        w.zq[l] = Framebuffer::quantizeDepth(std::isnan(d) ? 0.0 : double(d));
      }
    live = lateDepth(st, w, live);
  } else if (lateTests) {
    const bool clampAlpha = fb.format() == ColorFormat::RGBA8 || st.clampFloatColor;
    uint32_t* ds = fb.depthStencil();
    for (uint64_t m = live; m; m &= m - 1) {
      int l = std::countr_zero(m);
      bool pass = true;
      if (st.alphaTest) {
        float a = w.color[3 * kMaxLanes + l];
        pass = alphaTest(st, clampAlpha ? clamp01(a) : a, fb.format() == ColorFormat::RGBA8);
      }
      if (pass && (st.depthTest || st.stencilTest)) {
        uint32_t z = w.zq[l];
        if (ctx.shader->writesDepth) {
          float d = w.depth[l];
          z = Framebuffer::quantizeDepth(std::isnan(d) ? 0.0 : double(d));
        }
        pass = depthStencilTest(st, ds[w.pixel[l]], z, (w.front >> l) & 1);
      }
      if (!pass) live &= ~(uint64_t(1) << l);
    }
  }
  if (!live) return 0;
  const int attachments = fb.colorCount();
  for (int a = 0; a < attachments; ++a) {
    int o = ctx.shader->broadcastOutput0 ? 0 : a;
    if (o >= ctx.shader->outputs) break;
    const float* src = w.color + o * 4 * kMaxLanes;
    if (fb.format() == ColorFormat::RGBA8) {
      writeRgba8(ctx, w, a, src, live, n);
    } else {
      float* base = fb.color32f(a);
      float s[4];
      for (uint64_t m = live; m; m &= m - 1) {
        int l = std::countr_zero(m);
        for (int c = 0; c < 4; ++c) s[c] = src[c * kMaxLanes + l];
        writeColor32f(st, a, base + size_t(w.pixel[l]) * 4, s);
      }
    }
  }
  return std::popcount(live);
}

}  // namespace vgpu::raster::detail
