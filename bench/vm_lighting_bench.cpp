// The per-pixel lighting shader of the VM issue on 1,048,576 lanes, in the VM
// and as the same math in native C++, with nanoseconds per lane and their ratio.
//   build-vm/bench/vm_bench            (prints both and "ratio vm/native")
#include <benchmark/benchmark.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "lighting_shader.h"
#include "vgpu/frontend.h"
#include "vgpu/vm.h"

namespace {

using vgpu::vm::kLanes;
constexpr int kTotalLanes = 1 << 20;
constexpr int kBatches = kTotalLanes / kLanes;

const std::string kShader = lightingShader();

const float kLpos[9] = {2, 3, 4, -3, 1, 2, 0, -2, 5};
const float kLcol[9] = {1, 0.8f, 0.6f, 0.2f, 0.4f, 1, 0.5f, 0.5f, 0.5f};

// Inputs SoA per batch: n[3][kLanes], v[3][kLanes].
struct Data {
  std::vector<float> n, v, out;
  Data() : n(size_t(kTotalLanes) * 3), v(size_t(kTotalLanes) * 3), out(size_t(kTotalLanes) * 4) {
    for (int b = 0; b < kBatches; b++)
      for (int l = 0; l < kLanes; l++) {
        int i = b * kLanes + l;
        float x = float(i % 1024) / 512.0f - 1.0f, y = float(i / 1024) / 512.0f - 1.0f;
        size_t base = size_t(b) * 3 * kLanes + l;
        n[base] = x; n[base + kLanes] = y; n[base + 2 * kLanes] = 1.0f;
        v[base] = x * 2; v[base + kLanes] = y * 2; v[base + 2 * kLanes] = -3.0f;
      }
  }
};

Data& data() {
  static Data d;
  return d;
}

void BM_VmLighting(benchmark::State& state) {
  auto c = vgpu::frontend::compile(vgpu::frontend::Stage::Fragment, {{"lighting.frag", kShader}});
  if (!c.ok()) {
    state.SkipWithError(c.log().c_str());
    return;
  }
  auto r = vgpu::vm::Program::load(c.shader->spirv);
  if (!r.ok()) {
    state.SkipWithError(r.error.c_str());
    return;
  }
  const auto& p = *r.program;
  vgpu::vm::Executor ex(r.program);
  int vn = p.findVariable("n", vgpu::vm::Storage::Input), vv = p.findVariable("v", vgpu::vm::Storage::Input);
  int out = p.findVariable("gl_FragColor", vgpu::vm::Storage::Output);
  ex.bindUniform(p.findVariable("lpos", vgpu::vm::Storage::Uniform), kLpos, 9);
  ex.bindUniform(p.findVariable("lcol", vgpu::vm::Storage::Uniform), kLcol, 9);
  Data& d = data();
  for (auto _ : state) {
    ex.resetBudget();
    for (int b = 0; b < kBatches; b++) {
      ex.bindInput(vn, d.n.data() + size_t(b) * 3 * kLanes);
      ex.bindInput(vv, d.v.data() + size_t(b) * 3 * kLanes);
      ex.bindOutput(out, d.out.data() + size_t(b) * 4 * kLanes);
      auto res = ex.run(vgpu::vm::kAllLanes);
      if (!res.ok) {
        state.SkipWithError(res.error.c_str());
        return;
      }
    }
    benchmark::DoNotOptimize(d.out.data());
  }
}

// The shader's math in C++, one lane at a time over the same SoA data.
void nativeBatch(const float* n, const float* v, float* out) {
  for (int l = 0; l < kLanes; l++) {
    float nx = n[l], ny = n[kLanes + l], nz = n[2 * kLanes + l];
    float vx = v[l], vy = v[kLanes + l], vz = v[2 * kLanes + l];
    float inv = 1.0f / std::sqrt(nx * nx + ny * ny + nz * nz);
    nx *= inv; ny *= inv; nz *= inv;
    float ex = -vx, ey = -vy, ez = -vz;
    inv = 1.0f / std::sqrt(ex * ex + ey * ey + ez * ez);
    ex *= inv; ey *= inv; ez *= inv;
    float cr = 0.05f, cg = 0.05f, cb = 0.05f;
    for (int i = 0; i < 3; i++) {
      float lx = kLpos[3 * i] - vx, ly = kLpos[3 * i + 1] - vy, lz = kLpos[3 * i + 2] - vz;
      float d = std::sqrt(lx * lx + ly * ly + lz * lz);
      lx /= d; ly /= d; lz /= d;
      float att = 1.0f / (1.0f + 0.1f * d + 0.01f * d * d);
      float diff = std::max(nx * lx + ny * ly + nz * lz, 0.0f);
      float dn = nx * -lx + ny * -ly + nz * -lz;  // reflect(-L, N) = -L - 2 dot(N, -L) N
      float rx = -lx - 2.0f * dn * nx, ry = -ly - 2.0f * dn * ny, rz = -lz - 2.0f * dn * nz;
      float spec = std::pow(std::max(rx * ex + ry * ey + rz * ez, 0.0f), 32.0f);
      float k = diff + spec;
      cr += att * kLcol[3 * i] * k;
      cg += att * kLcol[3 * i + 1] * k;
      cb += att * kLcol[3 * i + 2] * k;
    }
    out[l] = cr; out[kLanes + l] = cg; out[2 * kLanes + l] = cb; out[3 * kLanes + l] = 1.0f;
  }
}

void BM_NativeLighting(benchmark::State& state) {
  Data& d = data();
  for (auto _ : state) {
    for (int b = 0; b < kBatches; b++)
      nativeBatch(d.n.data() + size_t(b) * 3 * kLanes, d.v.data() + size_t(b) * 3 * kLanes,
                  d.out.data() + size_t(b) * 4 * kLanes);
    benchmark::DoNotOptimize(d.out.data());
  }
}

// Repetitions: the ratio uses each side's fastest repetition (the machine is shared).
BENCHMARK(BM_VmLighting)->Unit(benchmark::kMillisecond)->Repetitions(3);
BENCHMARK(BM_NativeLighting)->Unit(benchmark::kMillisecond)->Repetitions(3);

// Prints the usual table, then the two ns/lane figures and their ratio.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> nsPerLane;
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs)
      if (!r.error_occurred && r.run_type == Run::RT_Iteration) {
        // CPU time: the machine is shared, wall time includes other processes' slices.
        double ns = r.GetAdjustedCPUTime() * 1e6 / kTotalLanes;  // ms -> ns
        std::string name = r.run_name.function_name;
        auto it = nsPerLane.find(name);
        if (it == nsPerLane.end() || ns < it->second) nsPerLane[name] = ns;
      }
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  double vm = rep.nsPerLane["BM_VmLighting"], native = rep.nsPerLane["BM_NativeLighting"];
  if (vm > 0 && native > 0)
    std::printf("lighting (CPU time, best of the repetitions): vm %.2f ns/lane, native %.2f ns/lane, ratio vm/native %.2f\n",
                vm, native, vm / native);
  benchmark::Shutdown();
  return 0;
}
