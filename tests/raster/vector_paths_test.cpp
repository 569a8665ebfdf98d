// The raster's vector paths (whole-block batches, interpolation and colour packing four
// lanes a step, two-pixel stores, uniform outputs shaded once per worker and stored a block
// row at a time, 32-bit coverage of small primitives, a quad's depths computed, tested and
// written at once) against its scalar reference (Pipeline::setReference):
// random scenes drawn both ways must leave the same bits in every colour, depth and
// stencil word.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "helpers.h"

namespace vgpu::raster::detail {
bool avx2Paths();  // raster/src/avx2.h
}

namespace {

using namespace rt;

// The eight-lane paths run where the CPU has AVX2 unless VGPU_ISA=baseline, under which
// ctest runs these tests again (raster_vector_paths_baseline): both against the reference.
TEST(VectorPaths, EightLanesWhereTheCpuHasAvx2) {
  const char* isa = std::getenv("VGPU_ISA");
  if (isa && std::string(isa) == "baseline") {
    EXPECT_FALSE(vgpu::raster::detail::avx2Paths());
    return;
  }
  EXPECT_EQ(vgpu::raster::detail::avx2Paths(), bool(__builtin_cpu_supports("avx2")));
}

// Colour from the varyings, gl_FragCoord and the facing bit; discards where asked.
DrawShader probeShader(bool discard, int outputs) {
  DrawShader s = lambdaShader(
      [discard, outputs](const FragmentBatch& in, FragmentOutput& out) {
        for (int o = 0; o < outputs; ++o)
          for (int l = 0; l < in.lanes; ++l) {
            const float v0 = in.varyingCount > 0 ? in.varyings[l] : 0.25f;
            const float v1 = in.varyingCount > 1 ? in.varyings[kMaxLanes + l] : 0.5f;
            const float v2 = in.varyingCount > 2 ? in.varyings[2 * kMaxLanes + l] : 0.75f;
            float* c = out.color + o * 4 * kMaxLanes;
            c[l] = v0 + 0.001f * in.x[l] * float(o + 1);
            c[kMaxLanes + l] = v1 * in.w[l] + 0.002f * in.y[l];
            c[2 * kMaxLanes + l] = v2 + in.z[l] - (in.frontFacing >> l & 1 ? 0.0f : 0.5f);
            c[3 * kMaxLanes + l] = 0.5f + 0.5f * std::sin(v0 * 7.0f + v1);
            if (discard && std::fmod(std::fabs(v0 * 13.0f + v2 * 3.0f), 1.0f) < 0.2f) out.discarded |= uint64_t(1) << l;
          }
      },
      outputs);
  s.mayDiscard = discard;
  return s;
}

// A shader with DrawShader::uniformOutputs: the same colour in every lane, whatever the batch.
// It counts its shade() and repeat() calls; repeat() agrees `repeats` times per worker, then
// refuses (as the VM's does when a run would pass the instruction budget).
struct UniformCounts {
  std::atomic<int> shades{0}, repeats{0};
};
struct UniformShader final : FragmentShader {
  float colour[4];
  int repeatsLeft;
  int outputs = 1;  // output o: the colour's channels rotated by o
  std::shared_ptr<UniformCounts> counts;
  void shade(const FragmentBatch& in, FragmentOutput& out) override {
    ++counts->shades;
    for (int o = 0; o < outputs; ++o)
      for (int c = 0; c < 4; ++c) std::fill_n(out.color + (o * 4 + c) * kMaxLanes, in.lanes, colour[(c + o) % 4]);
  }
  bool repeat() override {
    if (repeatsLeft == 0) return false;
    --repeatsLeft;
    ++counts->repeats;
    return true;
  }
};
DrawShader uniformShader(const float colour[4], int repeats, std::shared_ptr<UniformCounts> counts, int outputs = 1) {
  DrawShader s;
  s.uniformOutputs = true;
  s.outputs = outputs;
  s.create = [c = std::vector<float>(colour, colour + 4), repeats, counts, outputs](int) {
    auto sh = std::make_unique<UniformShader>();
    std::copy(c.begin(), c.end(), sh->colour);
    sh->repeatsLeft = repeats;
    sh->outputs = outputs;
    sh->counts = counts;
    return std::unique_ptr<FragmentShader>(std::move(sh));
  };
  return s;
}

struct Scene {
  Mesh mesh;
  PrimitiveMode mode = PrimitiveMode::Triangles;
  DrawState state;
  bool discard = false;
  bool uniform = false;  // uniformShader instead of probeShader
  float colour[4] = {};
  int repeats = -1;
};

Scene randomScene(std::mt19937& rng, const Framebuffer& fb) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  Scene sc;
  const int varyings = pick(4);
  sc.mesh = Mesh(varyings);
  for (int v = 0; v < varyings; ++v) sc.mesh.interp.push_back(Interpolation(pick(3)));
  const int kind = pick(8);
  sc.mode = kind == 0 ? PrimitiveMode::Lines : kind == 1 ? PrimitiveMode::Points : PrimitiveMode::Triangles;
  const int prims = 1 + pick(40);
  const int perPrim = sc.mode == PrimitiveMode::Triangles ? 3 : sc.mode == PrimitiveMode::Lines ? 2 : 1;
  const float spread = pick(3) == 0 ? 3.0f : 1.2f;  // large triangles cover whole blocks
  for (int p = 0; p < prims * perPrim; ++p) {
    std::vector<float> vary;
    for (int v = 0; v < varyings; ++v) vary.push_back(u(rng) * 1.5f);
    const float w = pick(2) ? 1.0f : 0.5f + 2.0f * std::fabs(u(rng));
    sc.mesh.add(u(rng) * spread * w, u(rng) * spread * w, u(rng) * w, w, vary);
  }
  DrawState& st = sc.state;
  st = stateFor(fb);
  st.depthTest = pick(2);
  st.depthFunc = CompareFunc(0x0200 + pick(8));
  st.depthWrite = pick(4) != 0;
  st.stencilTest = pick(6) == 0;
  if (st.stencilTest) {
    st.stencilFront.func = st.stencilBack.func = CompareFunc::Always;
    st.stencilFront.dppass = st.stencilBack.dppass = StencilOp::Incr;
  }
  if (pick(3) == 0) {
    st.blend.enable = true;
    st.blend.srcRGB = BlendFactor::SrcAlpha;
    st.blend.dstRGB = BlendFactor::OneMinusSrcAlpha;
  }
  if (pick(6) == 0) st.colorMask[0] = {true, false, true, pick(2) == 0};
  if (pick(5) == 0) {
    st.scissorEnable = true;
    st.scissor = {pick(fb.width()), pick(fb.height()), 1 + pick(fb.width()), 1 + pick(fb.height())};
  }
  st.alphaTest = pick(8) == 0;
  st.alphaFunc = CompareFunc::Greater;
  st.alphaRef = 0.5f;
  st.cullEnable = pick(5) == 0;
  st.depthClamp = pick(6) == 0;
  if (pick(6) == 0) {
    st.depthNear = 0.2;
    st.depthFar = 0.7;
  }
  st.pointSize = float(1 + pick(12));
  st.lineWidth = float(1 + pick(4));
  st.pointSmooth = sc.mode == PrimitiveMode::Points && pick(3) == 0;
  sc.discard = pick(3) == 0;
  sc.uniform = !sc.discard && pick(3) == 0;
  for (float& c : sc.colour) c = 1.4f * std::fabs(u(rng)) - 0.2f;
  sc.repeats = pick(4) == 0 ? pick(3) : -1;  // -1: always
  return sc;
}

std::vector<uint32_t> words(Framebuffer& fb) {
  std::vector<uint32_t> out;
  const size_t pixels = size_t(fb.width()) * size_t(fb.height());
  for (int a = 0; a < fb.colorCount(); ++a) {
    if (fb.format() == ColorFormat::RGBA8) {
      out.insert(out.end(), fb.color8(a), fb.color8(a) + pixels);
    } else {
      const float* f = fb.color32f(a);
      for (size_t i = 0; i < pixels * 4; ++i) {
        uint32_t b;
        std::memcpy(&b, &f[i], 4);
        out.push_back(b);
      }
    }
  }
  out.insert(out.end(), fb.depthStencil(), fb.depthStencil() + pixels);
  return out;
}

TEST(VectorPaths, SameImageAsTheReference) {
  std::mt19937 rng(77);
  const int sizes[][2] = {{128, 128}, {100, 77}, {200, 64}, {9, 13}};
  Pipeline fast(2), reference(2);
  reference.setReference(true);
  int drawn = 0;
  for (int round = 0; round < 160; ++round) {
    const auto& size = sizes[round % 4];
    const ColorFormat format = round % 5 == 4 ? ColorFormat::RGBA32F : ColorFormat::RGBA8;
    const int attachments = round % 7 == 6 ? 2 : 1;
    Framebuffer a(size[0], size[1], format, attachments), b(size[0], size[1], format, attachments);
    const float clear[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    for (Framebuffer* fb : {&a, &b}) {
      for (int i = 0; i < attachments; ++i) fb->clearColor(i, clear);
      fb->clearDepth(0.6);
      fb->clearStencil(3);
    }
    // Several draws into the same buffers: later ones test and blend against earlier ones.
    for (int draw = 0; draw < 3; ++draw) {
      const Scene sc = randomScene(rng, a);
      const DrawShader shader = sc.uniform ? uniformShader(sc.colour, sc.repeats, std::make_shared<UniformCounts>())
                                           : probeShader(sc.discard, attachments);
      const DrawStats sa = fast.draw(a, sc.state, sc.mode, sc.mesh.vertices(), nullptr, sc.mesh.count(), shader);
      const DrawStats sb = reference.draw(b, sc.state, sc.mode, sc.mesh.vertices(), nullptr, sc.mesh.count(), shader);
      EXPECT_EQ(sa.quads, sb.quads);
      EXPECT_EQ(sa.fragments, sb.fragments);
      ++drawn;
    }
    const std::vector<uint32_t> wa = words(a), wb = words(b);
    ASSERT_EQ(wa.size(), wb.size());
    for (size_t i = 0; i < wa.size(); ++i)
      ASSERT_EQ(wa[i], wb[i]) << "round " << round << " (" << size[0] << "x" << size[1] << ", format "
                              << int(format) << ") word " << i << " of " << wa.size();
  }
  EXPECT_EQ(drawn, 480);
}

// A draw of thousands of small primitives: large enough that the fast pipeline sets it up on
// every thread, in shards whose primitives tiles take in order (unindexed lists: each shard
// builds the records of its own vertices).
Scene largeScene(std::mt19937& rng, const Framebuffer& fb, PrimitiveMode mode) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  Scene sc;
  const int varyings = 1 + pick(3);
  sc.mesh = Mesh(varyings);
  for (int v = 0; v < varyings; ++v) sc.mesh.interp.push_back(Interpolation(pick(3)));
  sc.mode = mode;
  const int vertices = 3000 + pick(4000);
  float cx = 0, cy = 0;
  for (int p = 0; p < vertices; ++p) {
    // Neighbourhoods of a few pixels (strips and fans stay local too), some across the edges.
    if (p % 3 == 0) cx = u(rng) * 1.1f, cy = u(rng) * 1.1f;
    std::vector<float> vary;
    for (int v = 0; v < varyings; ++v) vary.push_back(u(rng) * 1.5f);
    const float w = pick(4) ? 1.0f : 0.5f + 2.0f * std::fabs(u(rng));
    const float r = pick(10) ? 0.08f : 0.6f;
    sc.mesh.add((cx + u(rng) * r) * w, (cy + u(rng) * r) * w, u(rng) * 1.2f * w, w, vary);
  }
  DrawState& st = sc.state;
  st = stateFor(fb);
  st.depthTest = pick(3) != 0;
  st.depthFunc = pick(2) ? CompareFunc::Less : CompareFunc::LEqual;
  st.stencilTest = pick(6) == 0;
  if (st.stencilTest) {
    st.stencilFront.func = st.stencilBack.func = CompareFunc::Always;
    st.stencilFront.dppass = st.stencilBack.dppass = StencilOp::Incr;
  }
  if (pick(3) == 0) {
    st.blend.enable = true;
    st.blend.srcRGB = BlendFactor::SrcAlpha;
    st.blend.dstRGB = BlendFactor::OneMinusSrcAlpha;
  }
  if (pick(5) == 0) {
    st.scissorEnable = true;
    st.scissor = {pick(fb.width()), pick(fb.height()), 1 + pick(fb.width()), 1 + pick(fb.height())};
  }
  st.cullEnable = pick(4) == 0;
  const PolygonMode modes[3] = {PolygonMode::Fill, PolygonMode::Line, PolygonMode::Point};
  st.polygonModeFront = pick(3) ? PolygonMode::Fill : modes[pick(3)];
  st.polygonModeBack = pick(3) ? PolygonMode::Fill : modes[pick(3)];
  st.lineStipple = pick(3) == 0;
  st.lineStipplePattern = uint16_t(0x0f0f ^ pick(65536));
  st.lineStippleFactor = 1 + pick(3);
  st.pointSize = float(1 + pick(5));
  st.lineWidth = float(1 + pick(3));
  st.pointSmooth = pick(4) == 0;
  st.lineSmooth = pick(4) == 0;
  sc.discard = pick(4) == 0;
  return sc;
}

TEST(VectorPaths, LargeDrawsSetUpOnEveryThreadAsTheReference) {
  std::mt19937 rng(2024);
  const PrimitiveMode modes[] = {PrimitiveMode::Triangles, PrimitiveMode::TriangleStrip, PrimitiveMode::TriangleFan,
                                 PrimitiveMode::Points,    PrimitiveMode::Lines,         PrimitiveMode::Quads};
  Pipeline two(2), three(3), reference(1);
  reference.setReference(true);
  int draws = 0;
  for (int round = 0; round < 18; ++round) {
    const int w = round % 2 ? 200 : 131, h = round % 3 ? 150 : 64;
    Framebuffer a(w, h), b(w, h), c(w, h);
    for (Framebuffer* fb : {&a, &b, &c}) {
      const float clear[4] = {0.1f, 0.2f, 0.3f, 0.4f};
      fb->clearColor(0, clear);
      fb->clearDepth(0.7);
      fb->clearStencil(1);
    }
    for (int draw = 0; draw < 2; ++draw) {
      const Scene sc = largeScene(rng, a, modes[(round + draw) % 6]);
      const DrawShader shader = probeShader(sc.discard, 1);
      // Every third draw indexed: the vertices in another order, some twice, some never.
      std::vector<uint32_t> indices;
      if (draws % 3 == 2)
        for (int i = 0; i < sc.mesh.count(); ++i) indices.push_back(uint32_t((i * 7 + i / 5) % sc.mesh.count()));
      const uint32_t* index = indices.empty() ? nullptr : indices.data();
      const DrawStats sr = reference.draw(c, sc.state, sc.mode, sc.mesh.vertices(), index, sc.mesh.count(), shader);
      for (auto [pipe, fb] : {std::pair{&two, &a}, std::pair{&three, &b}}) {
        const DrawStats s = pipe->draw(*fb, sc.state, sc.mode, sc.mesh.vertices(), index, sc.mesh.count(), shader);
        EXPECT_EQ(s.primitives, sr.primitives);
        EXPECT_EQ(s.rasterized, sr.rasterized);
        EXPECT_EQ(s.quads, sr.quads);
        EXPECT_EQ(s.fragments, sr.fragments);
      }
      EXPECT_GT(sr.rasterized, 500u);
      ++draws;
    }
    const std::vector<uint32_t> wa = words(a), wb = words(b), wc = words(c);
    for (size_t i = 0; i < wc.size(); ++i) {
      ASSERT_EQ(wa[i], wc[i]) << "round " << round << ", 2 threads, word " << i << " of " << wc.size();
      ASSERT_EQ(wb[i], wc[i]) << "round " << round << ", 3 threads, word " << i << " of " << wc.size();
    }
  }
  EXPECT_EQ(draws, 36);
}

// The one case whose batches the vector path builds itself: full 8x8 blocks, with and
// without a (late) depth test, compared with the reference on a full-window quad.
TEST(VectorPaths, CoveredBlocks) {
  for (bool depth : {false, true})
    for (int size : {64, 72, 130}) {
      Framebuffer a(size, size), b(size, size);
      Pipeline fast(1), reference(1);
      reference.setReference(true);
      Mesh m(3);
      m.add(-1, -1, -0.5f, 1, {0, 0, 1}).add(1, -1, 0.25f, 1, {1, 0, 0}).add(-1, 1, 0.5f, 1, {0, 1, 0});
      m.add(1, -1, 0.25f, 1, {1, 0, 0}).add(1, 1, 0.9f, 1, {1, 1, 1}).add(-1, 1, 0.5f, 1, {0, 1, 0});
      DrawState st = stateFor(a);
      st.depthTest = depth;
      st.depthFunc = CompareFunc::Always;
      const DrawShader shader = probeShader(depth, 1);  // a discard makes the depth test late
      for (Framebuffer* fb : {&a, &b}) fb->clearDepth(1.0);
      const DrawStats sa = fast.draw(a, st, PrimitiveMode::Triangles, m.vertices(), nullptr, m.count(), shader);
      const DrawStats sb = reference.draw(b, st, PrimitiveMode::Triangles, m.vertices(), nullptr, m.count(), shader);
      EXPECT_EQ(sa.fragments, uint64_t(size) * size);
      EXPECT_EQ(sa.fragments, sb.fragments);
      const std::vector<uint32_t> wa = words(a), wb = words(b);
      for (size_t i = 0; i < wa.size(); ++i) ASSERT_EQ(wa[i], wb[i]) << "size " << size << " depth " << depth << " word " << i;
    }
}

// Uniform outputs on the vector paths: one shade() per worker, the other batches repeat its
// colours (and stored a block row at a time, the same words as the reference's per pixel);
// a refused repeat shades the batch. The reference shades every batch.
TEST(VectorPaths, UniformOutputsShadeOncePerWorker) {
  for (int repeats : {-1, 0, 5})
    for (int size : {64, 100}) {
      Framebuffer a(size, size), b(size, size);
      Pipeline fast(1), reference(1);
      reference.setReference(true);
      Mesh m(0);
      m.add(-1, -1, 0, 1, {}).add(1, -1, 0, 1, {}).add(-1, 1, 0, 1, {});
      m.add(1, -1, 0, 1, {}).add(1, 1, 0, 1, {}).add(-1, 1, 0, 1, {});
      m.add(-0.9f, -0.3f, 0, 1, {}).add(0.7f, -0.8f, 0, 1, {}).add(0.2f, 0.95f, 0, 1, {});
      const DrawState st = stateFor(a);
      const float colour[4] = {0.2f, 0.4f, 0.6f, 1.0f}, other[4] = {0.9f, 0.1f, 0.3f, 0.5f};
      auto fastCounts = std::make_shared<UniformCounts>(), refCounts = std::make_shared<UniformCounts>();
      // A first draw of another colour: the second draw must not reuse its colours.
      fast.draw(a, st, PrimitiveMode::Triangles, m.vertices(), nullptr, 3, uniformShader(other, -1, fastCounts));
      reference.draw(b, st, PrimitiveMode::Triangles, m.vertices(), nullptr, 3, uniformShader(other, -1, refCounts));
      fastCounts->shades = 0, fastCounts->repeats = 0, refCounts->shades = 0, refCounts->repeats = 0;
      const DrawStats sa =
          fast.draw(a, st, PrimitiveMode::Triangles, m.vertices(), nullptr, m.count(), uniformShader(colour, repeats, fastCounts));
      const DrawStats sb = reference.draw(b, st, PrimitiveMode::Triangles, m.vertices(), nullptr, m.count(),
                                          uniformShader(colour, repeats, refCounts));
      EXPECT_EQ(sa.batches, sb.batches);
      EXPECT_EQ(uint64_t(refCounts->shades), sb.batches);
      EXPECT_EQ(refCounts->repeats, 0);
      ASSERT_GT(sa.batches, 10u);
      const int expectedRepeats = repeats < 0 ? int(sa.batches) - 1 : repeats;
      EXPECT_EQ(fastCounts->repeats, expectedRepeats) << "size " << size;
      EXPECT_EQ(uint64_t(fastCounts->shades + fastCounts->repeats), sa.batches);
      const std::vector<uint32_t> wa = words(a), wb = words(b);
      EXPECT_EQ(wa[0], 0xff996633u);  // (0.2, 0.4, 0.6, 1.0) as RGBA8 bytes 51, 102, 153, 255
      for (size_t i = 0; i < wa.size(); ++i)
        ASSERT_EQ(wa[i], wb[i]) << "size " << size << " repeats " << repeats << " word " << i;
    }
}

// Uniform outputs whose fully covered blocks are stored without a batch (one sample, RGBA8, no
// test, blend or logic op, each attachment's mask all or nothing) and the states that keep them
// in batches: the same words, statistics and shade()/repeat() counts per batch as the reference,
// on one and two workers, with repeats refused part way.
TEST(VectorPaths, UniformBlocksStoredAsTheReferenceResolvesThem) {
  std::mt19937 rng(19);
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const int sizes[][2] = {{200, 130}, {64, 64}, {77, 100}, {136, 72}};
  Pipeline one(1), two(2), reference(1);
  reference.setReference(true);
  int filled = 0;
  for (int round = 0; round < 120; ++round) {
    const auto& size = sizes[round % 4];
    const int attachments = 1 + pick(3);
    Framebuffer a(size[0], size[1], ColorFormat::RGBA8, attachments);
    Framebuffer b(size[0], size[1], ColorFormat::RGBA8, attachments);
    Framebuffer c(size[0], size[1], ColorFormat::RGBA8, attachments);
    const float clear[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    for (Framebuffer* fb : {&a, &b, &c}) {
      for (int i = 0; i < attachments; ++i) fb->clearColor(i, clear);
      fb->clearDepth(0.5);
    }
    // The window's two triangles, then up to two large ones over part of it.
    Mesh m(0);
    m.add(-1, -1, 0, 1, {}).add(1, -1, 0, 1, {}).add(-1, 1, 0, 1, {});
    m.add(1, -1, 0, 1, {}).add(1, 1, 0, 1, {}).add(-1, 1, 0, 1, {});
    for (int t = pick(3); t > 0; --t)
      for (int v = 0; v < 3; ++v) m.add(u(rng) * 2.5f, u(rng) * 2.5f, u(rng) * 0.9f, 1, {});
    DrawState st = stateFor(a);
    const int variant = pick(10);  // 0..4: states whose blocks are stored whole
    for (int i = 0; i < attachments; ++i) {
      const int mask = pick(4);
      st.colorMask[i] = mask == 0 ? std::array<bool, 4>{false, false, false, false}
                        : mask == 1 && variant >= 5 ? std::array<bool, 4>{true, false, true, true}
                                                    : std::array<bool, 4>{true, true, true, true};
    }
    if (variant == 1) st.colorWrites = false;
    if (variant == 2 || variant == 6) {
      st.scissorEnable = true;
      st.scissor = {pick(size[0]), pick(size[1]), 8 + pick(size[0]), 8 + pick(size[1])};
    }
    if (variant == 3) st.cullEnable = true, st.cullFace = Face::Back;
    if (variant == 7) st.depthTest = true, st.depthFunc = CompareFunc::Less;
    if (variant == 8) {
      st.blend.enable = true;
      st.blend.srcRGB = BlendFactor::SrcAlpha;
      st.blend.dstRGB = BlendFactor::OneMinusSrcAlpha;
    }
    if (variant == 9) st.alphaTest = true, st.alphaFunc = CompareFunc::Greater, st.alphaRef = 0.5f;
    float colour[4];
    for (float& ch : colour) ch = 1.4f * std::fabs(u(rng)) - 0.2f;
    const int outputs = 1 + pick(attachments);
    const int repeats = pick(3) == 0 ? pick(40) : -1;  // -1: always
    const bool broadcast = pick(2) == 0;
    auto shaderFor = [&](std::shared_ptr<UniformCounts> counts) {
      DrawShader s = uniformShader(colour, repeats, std::move(counts), outputs);
      s.broadcastOutput0 = broadcast;
      return s;
    };
    auto countsA = std::make_shared<UniformCounts>(), countsB = std::make_shared<UniformCounts>();
    auto countsC = std::make_shared<UniformCounts>();
    const DrawStats sa = one.draw(a, st, PrimitiveMode::Triangles, m.vertices(), nullptr, m.count(), shaderFor(countsA));
    const DrawStats sb = two.draw(b, st, PrimitiveMode::Triangles, m.vertices(), nullptr, m.count(), shaderFor(countsB));
    const DrawStats sc =
        reference.draw(c, st, PrimitiveMode::Triangles, m.vertices(), nullptr, m.count(), shaderFor(countsC));
    for (const DrawStats* s : {&sa, &sb}) {
      EXPECT_EQ(s->batches, sc.batches) << "round " << round;
      EXPECT_EQ(s->quads, sc.quads) << "round " << round;
      EXPECT_EQ(s->fragments, sc.fragments) << "round " << round;
      EXPECT_EQ(s->samplesPassed, sc.samplesPassed) << "round " << round;
    }
    EXPECT_EQ(uint64_t(countsA->shades + countsA->repeats), sa.batches) << "round " << round;
    EXPECT_EQ(uint64_t(countsB->shades + countsB->repeats), sb.batches) << "round " << round;
    if (repeats < 0) {
      EXPECT_EQ(countsA->shades, sa.batches ? 1 : 0) << "round " << round;
    }
    if (variant <= 4 && repeats < 0 && sa.batches > 8) ++filled;
    const std::vector<uint32_t> wa = words(a), wb = words(b), wc = words(c);
    ASSERT_EQ(wa.size(), wc.size());
    for (size_t i = 0; i < wc.size(); ++i) {
      ASSERT_EQ(wa[i], wc[i]) << "round " << round << " variant " << variant << ", 1 thread, word " << i;
      ASSERT_EQ(wb[i], wc[i]) << "round " << round << " variant " << variant << ", 2 threads, word " << i;
    }
  }
  EXPECT_GT(filled, 20);
}

}  // namespace
