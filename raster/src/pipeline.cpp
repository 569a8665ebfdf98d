// Pipeline: validates a draw, runs the front end on the calling thread, then
// shades tiles on the worker threads. Each tile belongs to one worker for the
// whole draw and is processed in primitive order, so the image does not depend
// on the thread count.
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "internal.h"

namespace vgpu::raster {

using namespace detail;

namespace {

// Primitives from which a draw's set-up is shared among the threads.
constexpr int kParallelSetup = 1024;

struct LambdaFragmentShader final : FragmentShader {
  std::shared_ptr<std::function<void(const FragmentBatch&, FragmentOutput&)>> fn;
  void shade(const FragmentBatch& b, FragmentOutput& o) override { (*fn)(b, o); }
};

void check(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("raster: " + message);
}

void checkArray(const VertexArray& a, int minComponents, const char* name) {
  if (!a.data) return;
  check(a.components >= minComponents, std::string(name) + " has " + std::to_string(a.components) +
                                           " components, needs at least " + std::to_string(minComponents));
  check(a.vertexStride >= 0 && a.componentStride >= 0 && a.block >= 0, std::string(name) + " has a negative stride");
}

}  // namespace

DrawShader lambdaShader(std::function<void(const FragmentBatch&, FragmentOutput&)> fn, int outputs) {
  auto shared = std::make_shared<std::function<void(const FragmentBatch&, FragmentOutput&)>>(std::move(fn));
  DrawShader s;
  s.outputs = outputs;
  s.create = [shared](int) {
    auto sh = std::make_unique<LambdaFragmentShader>();
    sh->fn = shared;
    return std::unique_ptr<FragmentShader>(std::move(sh));
  };
  return s;
}

struct Worker {
  WorkerState* state = nullptr;
  std::unique_ptr<FragmentShader> shader;
  DrawStats stats;
  ~Worker() { destroyWorkerState(state); }
};

struct Pipeline::Impl {
  int threads = 1;
  std::vector<std::unique_ptr<Worker>> workers;
  std::vector<std::thread> pool;

  // The current job, published under `mutex` with a new generation. Items are claimed from
  // `claim` (the generation's low 32 bits, then the next item), so that a thread that wakes
  // late claims nothing of a job that has ended, and the caller waits for the items to be
  // done, not for every thread to wake.
  std::mutex mutex;
  std::condition_variable wake, done;
  uint64_t generation = 0;
  bool quit = false;
  // The job the workers run: the tiles of `ctx`, or parallelFor's items (`job`).
  const DrawContext* ctx = nullptr;
  const std::function<void(int worker, int item)>* job = nullptr;
  int items = 0;
  std::atomic<uint64_t> claim{0};
  std::atomic<int> finished{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;

  // Kept across draws so their storage is reused (no page faults per draw).
  DrawContext reuse;
  std::vector<std::unique_ptr<DrawContext>> shards;  // the parallel front end's

  // What a thread read of the job when it woke.
  struct Job {
    uint64_t generation;
    const DrawContext* ctx;
    const std::function<void(int, int)>* job;
    int items;
  };

  // Tile `tile` of the draw on `worker`.
  void runTile(const DrawContext& c, int worker, int tile) {
    Worker& w = *workers[worker];
    bool empty = true;
    for (const DrawContext* part : c.parts) empty = empty && part->bins[tile].empty();
    if (empty) return;
    if (!w.shader) {
      w.shader = c.shader->create(worker);
      if (!w.shader) throw std::runtime_error("raster: the fragment shader factory returned no shader");
    }
    rasterizeTile(c, tile, *w.state, *w.shader, w.stats);
  }

  // Claims and runs items of job `j` until none is left or another job has begun. Each claimed
  // item counts as finished, run or (after a failure) not.
  void work(int worker, const Job& j) {
    const uint64_t tag = j.generation & 0xffffffffu;
    for (;;) {
      uint64_t c = claim.load(std::memory_order_acquire);
      do {
        if ((c >> 32) != tag || int(uint32_t(c)) >= j.items) return;
      } while (!claim.compare_exchange_weak(c, c + 1, std::memory_order_acq_rel, std::memory_order_acquire));
      const int item = int(uint32_t(c));
      if (!failed.load(std::memory_order_relaxed)) {
        try {
          if (j.job) (*j.job)(worker, item);
          else runTile(*j.ctx, worker, item);
        } catch (...) {
          std::lock_guard<std::mutex> lock(mutex);
          if (!error) error = std::current_exception();
          failed = true;
        }
      }
      if (finished.fetch_add(1, std::memory_order_acq_rel) + 1 == j.items) {
        std::lock_guard<std::mutex> lock(mutex);
        done.notify_all();
      }
    }
  }

  void threadMain(int worker) {
    uint64_t seen = 0;
    for (;;) {
      Job j;
      {
        std::unique_lock<std::mutex> lock(mutex);
        wake.wait(lock, [&] { return quit || generation != seen; });
        if (quit) return;
        seen = generation;
        j = {generation, ctx, job, items};
      }
      work(worker, j);
    }
  }

  // Publishes the tiles of `c` or the items of `f` (n of them), runs them on every thread, the
  // caller's as worker 0, and waits until every item is done.
  void runAll(const DrawContext* c, const std::function<void(int, int)>* f, int n) {
    Job j;
    {
      std::lock_guard<std::mutex> lock(mutex);
      ++generation;
      ctx = c;
      job = f;
      items = n;
      finished = 0;
      failed = false;
      error = nullptr;
      claim.store((generation & 0xffffffffu) << 32, std::memory_order_release);
      j = {generation, ctx, job, items};
    }
    if (threads > 1) wake.notify_all();
    work(0, j);
    std::unique_lock<std::mutex> lock(mutex);
    done.wait(lock, [&] { return finished.load(std::memory_order_acquire) == n; });
  }

  void run(const DrawContext& c) {
    for (auto& w : workers) {
      w->shader.reset();
      w->stats = DrawStats{};
    }
    runAll(&c, nullptr, int(c.bins.size()));
    for (auto& w : workers) w->shader.reset();
    if (error) std::rethrow_exception(error);
  }

  void runJob(int items, const std::function<void(int, int)>& f) {
    runAll(nullptr, &f, items);
    if (error) std::rethrow_exception(error);
  }
};

Pipeline::Pipeline(int threads) : impl_(std::make_unique<Impl>()) {
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, 256);
  impl_->threads = threads;
  for (int i = 0; i < threads; ++i) {
    impl_->workers.push_back(std::make_unique<Worker>());
    impl_->workers.back()->state = createWorkerState();
  }
  for (int i = 1; i < threads; ++i) impl_->pool.emplace_back([this, i] { impl_->threadMain(i); });
}

Pipeline::~Pipeline() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->quit = true;
  }
  impl_->wake.notify_all();
  for (auto& t : impl_->pool) t.join();
}

int Pipeline::threads() const { return impl_->threads; }

void Pipeline::parallelFor(int count, const std::function<void(int worker, int item)>& job) {
  if (count <= 0) return;
  if (impl_->threads == 1 || count == 1) {
    for (int i = 0; i < count; ++i) job(0, i);
    return;
  }
  impl_->runJob(count, job);
}
void Pipeline::setReference(bool reference) { impl_->reuse.reference = reference; }

namespace {

// The checks draw() and feedback() share: the vertices, the state and the indices.
void checkDraw(const DrawState& state, const Vertices& v, const uint32_t* indices, int indexCount) {
  check(v.position.data != nullptr, "vertices have no position");
  checkArray(v.position, 4, "position");
  checkArray(v.varyings, 0, "varyings");
  checkArray(v.pointSize, 1, "point size");
  checkArray(v.clipDistances, 0, "clip distances");
  const int numVaryings = v.varyings.data ? v.varyings.components : 0;
  check(numVaryings <= Pipeline::kMaxVaryings,
        std::to_string(numVaryings) + " varying components, at most " + std::to_string(Pipeline::kMaxVaryings));
  check(!v.clipDistances.data || v.clipDistances.components <= kMaxClipDistances, "more than 8 clip distances");
  check(state.viewport.width > 0 && state.viewport.height > 0, "viewport size must be positive");
  check(state.viewport.width <= 16384 && state.viewport.height <= 16384, "viewport larger than 16384");
  for (const Vertices::SidePair& p : v.twoSided)
    check(p.components >= 0 && p.front >= 0 && p.back >= 0 && p.front + p.components <= numVaryings &&
              p.back + p.components <= numVaryings,
          "two-sided varying pair outside the varyings");
  if (indices) {
    for (int i = 0; i < indexCount; ++i)
      check(indices[i] < uint32_t(v.count), "index " + std::to_string(indices[i]) + " at " + std::to_string(i) +
                                                " is out of range (" + std::to_string(v.count) + " vertices)");
  } else {
    check(indexCount <= v.count, "draw of " + std::to_string(indexCount) + " vertices but only " +
                                     std::to_string(v.count) + " given");
  }
}

// Interpolation kinds of the varyings, by kind.
void sortVaryings(DrawContext& ctx, const Vertices& v, int numVaryings) {
  ctx.smoothVaryings.clear();
  ctx.noPerspVaryings.clear();
  ctx.flatVaryings.clear();
  for (int i = 0; i < numVaryings; ++i) {
    Interpolation in = i < int(v.interpolation.size()) ? v.interpolation[i] : Interpolation::Smooth;
    if (in == Interpolation::Flat)
      ctx.flatVaryings.push_back(uint16_t(i));
    else if (in == Interpolation::NoPerspective)
      ctx.noPerspVaryings.push_back(uint16_t(i));
    else
      ctx.smoothVaryings.push_back(uint16_t(i));
  }
}

}  // namespace

DrawStats Pipeline::feedback(const DrawState& state, PrimitiveMode mode, const Vertices& v, const uint32_t* indices,
                             int indexCount, PrimitiveSink& sink) {
  DrawStats stats;
  check(indexCount >= 0, "negative index count " + std::to_string(indexCount));
  check(v.count >= 0, "negative vertex count");
  if (indexCount == 0) return stats;
  checkDraw(state, v, indices, indexCount);
  DrawContext& ctx = impl_->reuse;
  ctx.prims.clear();
  ctx.attrs.clear();
  ctx.state = &state;
  ctx.shader = nullptr;
  ctx.fb = nullptr;
  ctx.samples = 1;
  ctx.perSample = false;
  ctx.numVaryings = v.varyings.data ? v.varyings.components : 0;
  sortVaryings(ctx, v, ctx.numVaryings);
  ctx.sink = &sink;
  try {
    buildPrimitives(ctx, mode, v, indices, indexCount, stats);
  } catch (...) {
    ctx.sink = nullptr;
    throw;
  }
  ctx.sink = nullptr;
  return stats;
}

DrawStats Pipeline::draw(Framebuffer& fb, const DrawState& state, PrimitiveMode mode, const Vertices& v,
                         const uint32_t* indices, int indexCount, const DrawShader& shader) {
  DrawStats stats;
  check(indexCount >= 0, "negative index count " + std::to_string(indexCount));
  check(v.count >= 0, "negative vertex count");
  if (indexCount == 0) return stats;
  checkDraw(state, v, indices, indexCount);
  check(bool(shader.create), "no fragment shader factory");
  check(shader.outputs >= 0 && shader.outputs <= kMaxColorAttachments, "fragment outputs outside 0..8");
  const int numVaryings = v.varyings.data ? v.varyings.components : 0;

  DrawContext& ctx = impl_->reuse;
  ctx.prims.clear();
  ctx.attrs.clear();
  ctx.anyPoints = false;
  ctx.anySmooth = false;
  ctx.zMin = 0.0;
  ctx.zMax = 1.0;
  ctx.state = &state;
  ctx.shader = &shader;
  ctx.fb = &fb;
  ctx.samples = fb.samples();
  ctx.perSample = fb.samples() > 1 && state.multisample;
  ctx.numVaryings = numVaryings;
  sortVaryings(ctx, v, numVaryings);
  ctx.clipMinX = 0;
  ctx.clipMinY = 0;
  ctx.clipMaxX = fb.width() - 1;
  ctx.clipMaxY = fb.height() - 1;
  if (state.scissorEnable) {
    const Rect& s = state.scissor;
    ctx.clipMinX = std::max(ctx.clipMinX, s.x);
    ctx.clipMinY = std::max(ctx.clipMinY, s.y);
    ctx.clipMaxX = int(std::min<int64_t>(ctx.clipMaxX, int64_t(s.x) + s.width - 1));
    ctx.clipMaxY = int(std::min<int64_t>(ctx.clipMaxY, int64_t(s.y) + s.height - 1));
    if (ctx.clipMinX > ctx.clipMaxX || ctx.clipMinY > ctx.clipMaxY) return stats;
  }
  if (state.depthClamp) {
    double n = std::clamp(state.depthNear, 0.0, 1.0), f = std::clamp(state.depthFar, 0.0, 1.0);
    ctx.zMin = std::min(n, f);
    ctx.zMax = std::max(n, f);
  }
  // Smooth points drop the fragments outside their circle, after shading.
  // The multisample operations change coverage after shading, before the depth test.
  ctx.earlyTests = !shader.writesDepth && !shader.mayDiscard && !state.alphaTest &&
                   !(state.pointSmooth && !ctx.perSample) &&
                   !(ctx.perSample && (state.alphaToCoverage || state.sampleCoverage));
  ctx.earlyDepthStencil = ctx.earlyTests && (state.depthTest || state.stencilTest);
  ctx.pointSprite = state.pointSprite;
  ctx.upperLeftOrigin = state.pointSpriteOrigin == PointSpriteOrigin::UpperLeft;
  ctx.tilesX = (fb.width() + kTileSize - 1) / kTileSize;
  ctx.tilesY = (fb.height() + kTileSize - 1) / kTileSize;
  ctx.bins.resize(size_t(ctx.tilesX) * ctx.tilesY);
  for (auto& bin : ctx.bins) bin.clear();
  ctx.prims.reserve(size_t(indexCount));

  // Large draws of independent primitives are set up on every thread (not for the reference).
  const int primitives = mode == PrimitiveMode::Triangles ? indexCount / 3
                         : mode == PrimitiveMode::Lines   ? indexCount / 2
                                                          : indexCount;
  const int threads = impl_->threads;
  ctx.parts.assign(1, &ctx);
  bool parallel = false;
  if (!ctx.reference && threads > 1 && primitives >= kParallelSetup) {
    impl_->shards.resize(size_t(std::min(4 * threads, primitives / (kParallelSetup / 4))));
    parallel = buildPrimitivesParallel(ctx, impl_->shards, mode, v, indices, indexCount, stats,
                                       [this](int items, const std::function<void(int, int)>& job) {
                                         impl_->runJob(items, job);
                                       });
  }
  if (parallel) {
    ctx.parts.clear();
    for (const auto& s : impl_->shards) ctx.parts.push_back(s.get());
  } else {
    buildPrimitives(ctx, mode, v, indices, indexCount, stats);
    linkAttributes(ctx);
  }
  size_t prims = 0;
  for (const DrawContext* part : ctx.parts) prims += part->prims.size();
  if (prims == 0) return stats;
  // Smooth primitives scale the colours' alpha, multisampling may set it to one: in place.
  ctx.uniformOutputs = shader.uniformOutputs && !ctx.reference && ctx.samples == 1 && !ctx.anySmooth &&
                       !shader.writesDepth && !shader.mayDiscard;
  ++ctx.drawSerial;
  impl_->run(ctx);
  for (auto& w : impl_->workers) {
    stats.quads += w->stats.quads;
    stats.fragments += w->stats.fragments;
    stats.batches += w->stats.batches;
    stats.samplesPassed += w->stats.samplesPassed;
  }
  return stats;
}

}  // namespace vgpu::raster
