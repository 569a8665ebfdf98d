// Rasterizer overhead: everything draw() does except the fragment shader's own work.
// The shader here only stores a colour derived from one varying, so the time is setup,
// binning, quad generation, interpolation, batching and the fragment operations.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "vgpu/raster.h"

using namespace vgpu::raster;

namespace {

DrawShader cheapShader() {
  return lambdaShader([](const FragmentBatch& in, FragmentOutput& out) {
    const float* v = in.varyings;
    for (int l = 0; l < in.lanes; ++l) {
      out.color[l] = v[l];
      out.color[kMaxLanes + l] = v[kMaxLanes + l];
      out.color[2 * kMaxLanes + l] = v[2 * kMaxLanes + l];
      out.color[3 * kMaxLanes + l] = 1.0f;
    }
  });
}

struct Scene {
  std::vector<float> pos, vary;
  int varyings;
  Vertices vertices() const {
    Vertices v;
    v.count = int(pos.size() / 4);
    v.position = {pos.data(), 4, 4, 1};
    v.varyings = {vary.data(), varyings, varyings, 1};
    return v;
  }
};

// A full-window rectangle with `varyings` smooth varyings (the lighting shader passes about 10).
Scene rectangle(int varyings) {
  Scene s;
  s.varyings = varyings;
  float corners[6][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, -1}, {1, 1}, {-1, 1}};
  for (auto& c : corners) {
    s.pos.insert(s.pos.end(), {c[0], c[1], 0.0f, 1.0f});
    for (int i = 0; i < varyings; ++i) s.vary.push_back(0.5f * (c[0] + 1.0f) + 0.01f * float(i));
  }
  return s;
}

void runRect(benchmark::State& state, bool depth, bool blend) {
  const int threads = int(state.range(0));
  const int varyings = int(state.range(1));
  Framebuffer fb(1024, 1024);
  Pipeline pipeline(threads);
  DrawState st;
  st.viewport = {0, 0, 1024, 1024};
  st.depthTest = depth;
  st.depthFunc = CompareFunc::LEqual;
  if (blend) {
    st.blend.enable = true;
    st.blend.srcRGB = st.blend.srcAlpha = BlendFactor::SrcAlpha;
    st.blend.dstRGB = st.blend.dstAlpha = BlendFactor::OneMinusSrcAlpha;
  }
  Scene s = rectangle(varyings);
  Vertices v = s.vertices();
  DrawShader sh = cheapShader();
  sh.mayDiscard = true;  // as the benchmark shader: no early depth test
  for (auto _ : state) {
    DrawStats stats = pipeline.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 6, sh);
    benchmark::DoNotOptimize(stats.fragments);
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * 1024 * 1024);
}

void BM_RectPlain(benchmark::State& state) { runRect(state, false, false); }
void BM_RectDepth(benchmark::State& state) { runRect(state, true, false); }
void BM_RectBlend(benchmark::State& state) { runRect(state, false, true); }

void BM_SmallTriangles(benchmark::State& state) {
  const int threads = int(state.range(0));
  Framebuffer fb(1024, 1024);
  Pipeline pipeline(threads);
  DrawState st;
  st.viewport = {0, 0, 1024, 1024};
  st.depthTest = true;
  Scene s;
  s.varyings = 4;
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> p(-1.0f, 1.0f), d(-0.02f, 0.02f);
  const int n = 20000;
  for (int t = 0; t < n; ++t) {
    float x = p(rng), y = p(rng), z = p(rng);
    for (int k = 0; k < 3; ++k) {
      s.pos.insert(s.pos.end(), {x + d(rng), y + d(rng), z, 1.0f});
      for (int i = 0; i < 4; ++i) s.vary.push_back(0.5f);
    }
  }
  Vertices v = s.vertices();
  DrawShader sh = cheapShader();
  for (auto _ : state) {
    DrawStats stats = pipeline.draw(fb, st, PrimitiveMode::Triangles, v, nullptr, 3 * n, sh);
    benchmark::DoNotOptimize(stats.fragments);
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * n);
}

}  // namespace

BENCHMARK(BM_RectPlain)->Args({1, 0})->Args({1, 12})->Args({2, 12})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RectDepth)->Args({1, 12})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RectBlend)->Args({1, 12})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmallTriangles)->Args({1})->Args({2})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
