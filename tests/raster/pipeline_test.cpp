// Pipeline-level behaviour: vertex layouts, thread-count independence across modes, reuse.
#include <gtest/gtest.h>

#include <atomic>
#include <random>
#include <vector>

#include "helpers.h"

using namespace rt;

TEST(Pipeline, VertexLayoutsGiveTheSameImage) {
  // The same 70 triangles as AoS, plain SoA and blocked SoA (batches of 64 lanes).
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), c(0.0f, 1.0f);
  const int n = 210, comps = 4 + 3;
  std::vector<float> aos(n * comps);
  for (float& f : aos) f = u(rng);
  for (int v = 0; v < n; ++v) {
    aos[v * comps + 2] = 0.0f;
    aos[v * comps + 3] = 1.0f;
    for (int k = 4; k < comps; ++k) aos[v * comps + k] = c(rng);
  }
  std::vector<float> soa(n * comps), blocked(((n + 63) / 64) * 64 * comps);
  for (int v = 0; v < n; ++v)
    for (int k = 0; k < comps; ++k) {
      soa[k * n + v] = aos[v * comps + k];
      blocked[(v / 64) * 64 * comps + k * 64 + v % 64] = aos[v * comps + k];
    }
  std::vector<uint8_t> images[3];
  for (int layout = 0; layout < 3; ++layout) {
    Framebuffer fb(64, 64);
    Pipeline p(1);
    Vertices vx;
    vx.count = n;
    if (layout == 0) {
      vx.position = {aos.data(), 4, comps, 1};
      vx.varyings = {aos.data() + 4, 3, comps, 1};
    } else if (layout == 1) {
      vx.position = {soa.data(), 4, 1, n};
      vx.varyings = {soa.data() + 4 * n, 3, 1, n};
    } else {
      // Position and varyings as two blocked arrays, as two VS outputs would be.
      static std::vector<float> pos, var;
      pos.assign(((n + 63) / 64) * 64 * 4, 0.0f);
      var.assign(((n + 63) / 64) * 64 * 3, 0.0f);
      for (int v = 0; v < n; ++v) {
        for (int k = 0; k < 4; ++k) pos[(v / 64) * 64 * 4 + k * 64 + v % 64] = aos[v * comps + k];
        for (int k = 0; k < 3; ++k) var[(v / 64) * 64 * 3 + k * 64 + v % 64] = aos[v * comps + 4 + k];
      }
      vx.position = {pos.data(), 4, 0, 0, 64};
      vx.varyings = {var.data(), 3, 0, 0, 64};
    }
    p.draw(fb, stateFor(fb), PrimitiveMode::Triangles, vx, nullptr, n, varyingColor());
    images[layout].resize(64 * 64 * 4);
    fb.readColor(0, 0, 0, 64, 64, images[layout].data());
  }
  EXPECT_TRUE(images[0] == images[1]);
  EXPECT_TRUE(images[0] == images[2]);
  int lit = 0;
  for (size_t i = 0; i < images[0].size(); i += 4) lit += images[0][i + 3] != 0;
  EXPECT_GT(lit, 1000);
}

TEST(Pipeline, EveryModeIsIndependentOfThreadCount) {
  const int W = 160, H = 130;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.2f, 1.2f), c(0.0f, 1.0f);
  Mesh m(4);
  for (int i = 0; i < 240; ++i) m.add(u(rng), u(rng), u(rng) * 0.9f, 1.0f, {c(rng), c(rng), c(rng), 0.6f});
  m.psize.resize(240);
  for (float& s : m.psize) s = 1.0f + 9.0f * c(rng);
  std::vector<std::vector<uint8_t>> images;
  for (int threads : {1, 2, 5}) {
    Framebuffer fb(W, H);
    Pipeline p(threads);
    DrawState st = stateFor(fb);
    st.depthTest = true;
    st.stencilTest = true;
    st.stencilFront.dppass = st.stencilBack.dppass = StencilOp::IncrWrap;
    st.blend.enable = true;
    st.blend.srcRGB = BlendFactor::SrcAlpha;
    st.blend.dstRGB = BlendFactor::OneMinusSrcAlpha;
    st.lineWidth = 3;
    st.polygonModeBack = PolygonMode::Line;
    Vertices v = m.vertices();
    for (int mode = 0; mode <= 9; ++mode) {
      st.depthFunc = mode % 2 ? CompareFunc::LEqual : CompareFunc::Always;
      p.draw(fb, st, PrimitiveMode(mode), v, nullptr, m.count(), varyingColor());
    }
    std::vector<uint8_t> img(W * H * 4), sten(W * H);
    fb.readColor(0, 0, 0, W, H, img.data());
    fb.readStencil(0, 0, W, H, sten.data());
    img.insert(img.end(), sten.begin(), sten.end());
    images.push_back(img);
  }
  EXPECT_TRUE(images[1] == images[0]);
  EXPECT_TRUE(images[2] == images[0]);
}

TEST(Pipeline, ReusedAcrossFramebuffersAndStats) {
  Pipeline p(2);
  Mesh m;
  m.add(-1, -1).add(1, -1).add(1, 1).add(-1, 1);
  Vertices v = m.vertices();
  for (int size : {300, 17, 130}) {
    Framebuffer fb(size, size + 3);
    DrawStats s = p.draw(fb, stateFor(fb), PrimitiveMode::Quads, v, nullptr, 4, solid(1, 1, 1));
    EXPECT_EQ(s.primitives, 2u);
    EXPECT_EQ(s.fragments, uint64_t(size) * uint64_t(size + 3));
    EXPECT_GE(s.quads * 4, s.fragments);
    EXPECT_GE(s.batches * 16, s.quads);
  }
}

TEST(Pipeline, TooManyVaryingsIsAnError) {
  Framebuffer fb(4, 4);
  Pipeline p(1);
  std::vector<float> data(3 * 300, 0.0f), pos = {-1, -1, 0, 1, 3, -1, 0, 1, -1, 3, 0, 1};
  Vertices v;
  v.count = 3;
  v.position = {pos.data(), 4, 4, 1};
  v.varyings = {data.data(), 300, 300, 1};
  EXPECT_THROW(p.draw(fb, stateFor(fb), PrimitiveMode::Triangles, v, nullptr, 3, solid(1, 1, 1)),
               std::invalid_argument);
}

// More threads than cores, and jobs short enough that threads wake after the job they were
// woken for has ended: each item of each job runs once, on that job, whichever thread takes
// it, and draws between the jobs shade every fragment once.
TEST(Pipeline, ThreadsWakingLateTakeNoItemOfAnEndedJob) {
  Pipeline p(8);
  Framebuffer fb(130, 70);
  Mesh m;
  m.add(-1, -1).add(1, -1).add(-1, 1).add(1, -1).add(1, 1).add(-1, 1);
  for (int round = 0; round < 300; ++round) {
    const int count = 2 + round % 7;
    std::vector<std::atomic<int>> runs(size_t(count) + 1);
    p.parallelFor(count, [&](int worker, int item) {
      ASSERT_GE(worker, 0);
      ASSERT_LT(worker, 8);
      ASSERT_GE(item, 0);
      ASSERT_LT(item, count);
      ++runs[size_t(item)];
    });
    for (int i = 0; i < count; ++i) ASSERT_EQ(runs[size_t(i)].load(), 1) << "round " << round << " item " << i;
    ASSERT_EQ(runs[size_t(count)].load(), 0);
    if (round % 3 == 0) {
      const DrawStats s = p.draw(fb, stateFor(fb), PrimitiveMode::Triangles, m.vertices(), nullptr, m.count(),
                                 solid(float(round % 2), 0.5f, 0.25f));
      ASSERT_EQ(s.fragments, uint64_t(130 * 70)) << "round " << round;
      ASSERT_EQ(pixel8(fb, 129, 69)[0], round % 2 ? 255 : 0);
    }
  }
}
