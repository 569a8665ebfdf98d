// One draw on the VM and the rasterizer: the vertex stage in batches of
// vm::kLanes vertices, varyings routed from vertex outputs to fragment inputs,
// then the fragment stage inside raster's worker threads.
#include <glm/glm.hpp>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <stdexcept>
#include <unordered_map>

#include "draw_internal.h"
#include "texture_environment.h"

namespace vgpu::ctx {

namespace {

constexpr int W = vm::kLanes;
static_assert(vm::kLanes == raster::kMaxLanes, "VM batches and raster batches must have the same width");

// Where a vertex output lives in the per-vertex record.
struct OutputSlot {
  int var = -1;
  uint32_t offset = 0, scalars = 0;
};

// The vertex stage's output named `name`, or null.
const OutputSlot* findOutput(const std::vector<OutputSlot>& outs, const vm::Program& p, const std::string& name) {
  for (const OutputSlot& o : outs)
    if (p.variables()[size_t(o.var)].name == name) return &o;
  return nullptr;
}

const OutputSlot* findOutput(const std::vector<OutputSlot>& outs, const vm::Program& p, vm::BuiltIn b) {
  for (const OutputSlot& o : outs)
    if (p.variables()[size_t(o.var)].builtIn == b) return &o;
  return nullptr;
}

// The vertex output that feeds a fragment input (GL 2.1's built-in varying pairs).
std::string sourceOf(const std::string& fsInput, bool back) {
  if (fsInput == "gl_Color") return back ? "gl_BackColor" : "gl_FrontColor";
  if (fsInput == "gl_SecondaryColor") return back ? "gl_BackSecondaryColor" : "gl_FrontSecondaryColor";
  return fsInput;
}

// How a fragment input is fed.
struct FragmentInput {
  int var = -1;
  enum class Kind { Varying, FragCoord, FrontFacing, PointCoord, Helper, Zero } kind = Kind::Varying;
  int slot = 0;  // first varying component (Varying)
};

struct FragmentOutputSlot {
  int var = -1;
  int firstOutput = 0;
  bool depth = false;
};

void bindUniforms(vm::Executor& ex, StageInstance& s) {
  for (StageInstance::UniformVar& u : s.uniforms) ex.bindUniform(u.var, u.words.data(), uint32_t(u.words.size()));
}

class FragmentRunner final : public raster::FragmentShader {
 public:
  FragmentRunner(const Context& context, StageInstance& fs, const std::vector<FragmentInput>& inputs,
                 const std::vector<FragmentOutputSlot>& outputs, uint64_t budget, DebugProbe* probe)
      : env_(context), ex_(fs.program), inputs_(inputs), outputs_(outputs), probe_(probe) {
    zeros_.assign(size_t(W) * 64, 0.0f);
    for (const FragmentInput& in : inputs_) {
      const vm::Variable& v = fs.program->variables()[size_t(in.var)];
      if (in.kind == FragmentInput::Kind::Zero && zeros_.size() < size_t(v.scalars) * W)
        zeros_.assign(size_t(v.scalars) * W, 0.0f);
    }
    prepare(ex_, fs, budget);
    // The batch with the debugged pixel runs the program without load forwarding (runDraw
    // loaded it), bound the same way.
    if (probe_ && probe_->hook && probe_->target.kind == DebugTarget::Kind::Pixel && fs.debugProgram) {
      debugEx_ = std::make_unique<vm::Executor>(fs.debugProgram);
      prepare(*debugEx_, fs, budget);
    }
  }

  void shade(const raster::FragmentBatch& b, raster::FragmentOutput& out) override {
    const vm::LaneMask active = b.lanes >= 64 ? vm::kAllLanes : ((vm::LaneMask(1) << b.lanes) - 1);
    int target = -1;
    if (probe_ && probe_->target.kind == DebugTarget::Kind::Pixel) {
      const float tx = float(probe_->target.x) + 0.5f, ty = float(probe_->target.y) + 0.5f;
      for (int l = 0; l < b.lanes; ++l)
        if ((b.coverage >> l & 1) && b.x[l] == tx && b.y[l] == ty) target = l;
    }
    vm::Executor& ex = target >= 0 && probe_->hook && debugEx_ ? *debugEx_ : ex_;
    for (const FragmentInput& in : inputs_) {
      switch (in.kind) {
        case FragmentInput::Kind::Varying: ex.bindInput(in.var, b.varyings + size_t(in.slot) * W); break;
        case FragmentInput::Kind::FragCoord:
          std::memcpy(fragCoord_, b.x, sizeof(float) * W);
          std::memcpy(fragCoord_ + W, b.y, sizeof(float) * W);
          std::memcpy(fragCoord_ + 2 * W, b.z, sizeof(float) * W);
          std::memcpy(fragCoord_ + 3 * W, b.w, sizeof(float) * W);
          ex.bindInput(in.var, fragCoord_);
          break;
        case FragmentInput::Kind::FrontFacing:
          for (int l = 0; l < W; ++l) facing_[l] = uint32_t(b.frontFacing >> l & 1);
          ex.bindInput(in.var, facing_);
          break;
        case FragmentInput::Kind::PointCoord:
          if (b.pointCoord) ex.bindInput(in.var, b.pointCoord);
          else ex.bindInput(in.var, zeros_.data());
          break;
        case FragmentInput::Kind::Helper:
          for (int l = 0; l < W; ++l) helper_[l] = uint32_t(!(b.coverage >> l & 1));
          ex.bindInput(in.var, helper_);
          break;
        case FragmentInput::Kind::Zero: break;
      }
    }
    for (const FragmentOutputSlot& o : outputs_) {
      if (o.depth) ex.bindOutput(o.var, out.depth);
      else ex.bindOutput(o.var, out.color + size_t(o.firstOutput) * 4 * W);
    }
    const uint64_t used = ex.budgetUsed();
    vm::RunResult r = ex.run(active, active & ~b.coverage, target >= 0 ? probe_->hook : nullptr);
    if (!r.ok) throw std::runtime_error(r.error);
    lastCost_ = ex.budgetUsed() - used;
    out.discarded = r.killed;
    if (target >= 0) {
      std::lock_guard<std::mutex> lock(probe_->mutex);
      DebugOutcome& o = probe_->outcome;
      o.covered = true;
      o.discarded = r.killed >> target & 1;
      for (int c = 0; c < 4; ++c) o.fragmentColor[c] = out.color[size_t(c) * W + size_t(target)];
      o.fragmentDepth = writesDepth_ && out.depth ? out.depth[target] : b.z[target];
      o.fragCoord[0] = b.x[target];
      o.fragCoord[1] = b.y[target];
      o.fragCoord[2] = b.z[target];
      o.fragCoord[3] = b.w[target];
      o.frontFacing = b.frontFacing >> target & 1;
      if (b.pointCoord) o.pointCoord[0] = b.pointCoord[target], o.pointCoord[1] = b.pointCoord[W + target];
      o.quadCovered = unsigned(b.coverage >> (target & ~3) & 0xF);
      if (b.primitive) probe_->primitive = *b.primitive[target / 4];
    }
  }
  // A lane-invariant program (DrawShader::uniformOutputs) run again computes what it did:
  // it costs the budget as much.
  bool repeat() override { return ex_.charge(lastCost_); }
  bool writesDepth_ = false;

 private:
  void prepare(vm::Executor& ex, StageInstance& fs, uint64_t budget) {
    ex.setEnvironment(&env_);
    ex.setBudget(budget);
    bindUniforms(ex, fs);
    for (const FragmentInput& in : inputs_)
      if (in.kind == FragmentInput::Kind::Zero) ex.bindInput(in.var, zeros_.data());
  }
  uint64_t lastCost_ = 0;
  TextureEnvironment env_;
  vm::Executor ex_;
  std::unique_ptr<vm::Executor> debugEx_;
  const std::vector<FragmentInput>& inputs_;
  const std::vector<FragmentOutputSlot>& outputs_;
  DebugProbe* probe_;
  std::vector<float> zeros_;
  alignas(64) float fragCoord_[4 * W];
  alignas(64) uint32_t facing_[W];
  alignas(64) uint32_t helper_[W];
};

// The vertex stage's state on one thread: its executor, and a batch's inputs and outputs.
struct VertexWorker {
  VertexWorker(const Context& c, std::shared_ptr<const vm::Program> program) : env(c), ex(std::move(program)) {}
  TextureEnvironment env;
  vm::Executor ex;
  std::vector<std::vector<uint32_t>> inputs;
  std::vector<std::vector<float>> outputs;
};

// The lanes' values of an input fed by one float array (the common case), as the general
// loop of shadeVertices reads them through AttributeSource::fetch; false for other inputs.
bool fetchFloats(const VertexInput& input, const vm::Variable& v, const uint32_t* vertices, int lanes, uint32_t* data) {
  if (input.columns.size() != 1) return false;
  const AttributeSource& src = input.columns[0];
  const AttribArray* array = src.array;
  if (!array || array->type != GL_FLOAT || array->size < 1 || array->size > 4) return false;
  const uint32_t scalars = std::min<uint32_t>(v.scalars, 4);
  for (uint32_t s = 0; s < scalars; ++s)
    if (!v.kinds.empty() && v.kinds[s] != vm::ScalarKind::Float) return false;
  const size_t size = size_t(array->size), stride = array->stride ? size_t(array->stride) : 4 * size;
  for (int l = 0; l < lanes; ++l) {
    float value[4] = {0, 0, 0, 1};
    const size_t offset = size_t(vertices[l]) * stride;
    if (src.bufferSize == SIZE_MAX || offset + 4 * size <= src.bufferSize) {  // else outside the buffer
      const uint8_t* from = src.base + offset;
      switch (size) {  // fixed sizes, copied inline
        case 4: std::memcpy(value, from, 16); break;
        case 3: std::memcpy(value, from, 12); break;
        case 2: std::memcpy(value, from, 8); break;
        default: std::memcpy(value, from, 4); break;
      }
    }
    if (scalars == 4) {
      std::memcpy(&data[uint32_t(l)], &value[0], 4);
      std::memcpy(&data[W + uint32_t(l)], &value[1], 4);
      std::memcpy(&data[2 * W + uint32_t(l)], &value[2], 4);
      std::memcpy(&data[3 * W + uint32_t(l)], &value[3], 4);
      continue;
    }
    for (uint32_t s = 0; s < scalars; ++s) std::memcpy(&data[s * W + uint32_t(l)], &value[s], 4);
  }
  return true;
}

}  // namespace

bool runDraw(Context& c, const DrawInputs& in, StageInstance& vs, StageInstance& fs, const raster::DrawState& state,
             std::string* error, DebugProbe* probe) {
  const vm::Program& vp = *vs.program;
  const vm::Program& fp = *fs.program;
  Context::DrawScratch& scratch = c.drawScratch_;

  // Vertices to shade, each once, and the indices raster draws with.
  std::vector<uint32_t>& shade = scratch.shade;
  std::vector<uint32_t>& drawIndices = scratch.drawIndices;
  shade.clear();
  drawIndices.clear();
  if (!in.indices) {
    shade.resize(size_t(in.count));
    for (size_t i = 0; i < shade.size(); ++i) shade[i] = in.first + uint32_t(i);
  } else {
    std::unordered_map<uint32_t, uint32_t> remap;
    drawIndices.resize(size_t(in.count));
    for (size_t i = 0; i < drawIndices.size(); ++i) {
      auto [it, added] = remap.emplace(in.indices[i], uint32_t(shade.size()));
      if (added) shade.push_back(in.indices[i]);
      drawIndices[i] = it->second;
    }
  }
  const size_t nv = shade.size();
  int hookedBatch = -1;
  if (probe) {
    probe->outcome.vertexCount = int(nv);
    if (probe->target.kind == DebugTarget::Kind::Vertex && probe->target.vertex >= 0 &&
        probe->target.vertex < in.count) {
      probe->vertexSlot = in.indices ? int(drawIndices[size_t(probe->target.vertex)]) : probe->target.vertex;
      if (probe->hook) hookedBatch = probe->vertexSlot / W;
      // The batch's lanes: slot s holds shade[s], first fetched at the position that added it.
      const size_t base = size_t(probe->vertexSlot) / W * W, lanes = std::min<size_t>(W, nv - base);
      probe->outcome.vertexLane = probe->vertexSlot % int(W);
      probe->outcome.batch.assign(lanes, {});
      for (size_t l = 0; l < lanes; ++l) {
        probe->outcome.batch[l].vertex = in.indices ? -1 : int(base + l);
        probe->outcome.batch[l].index = shade[base + l];
        probe->outcome.batch[l].lane = int(l);
      }
      if (in.indices)
        for (size_t i = 0; i < drawIndices.size(); ++i)
          if (drawIndices[i] >= base && drawIndices[i] < base + lanes && probe->outcome.batch[drawIndices[i] - base].vertex < 0)
            probe->outcome.batch[drawIndices[i] - base].vertex = int(i);
    }
  }

  // The vertex stage's outputs, packed into one record per vertex.
  std::vector<OutputSlot> outs;
  uint32_t record = 0;
  for (size_t i = 0; i < vp.variables().size(); ++i) {
    const vm::Variable& v = vp.variables()[i];
    if (v.storage != vm::Storage::Output) continue;
    outs.push_back({int(i), record, v.scalars});
    record += v.scalars;
  }
  std::vector<float>& vout = scratch.vout;
  vout.resize(nv * record);  // every record is written by its batch

  // Fragment inputs: special built-ins, or a range of varying components fed by a vertex output.
  // GL 2.1 clamps the vertex colours to [0, 1] before interpolation (GL_CLAMP_VERTEX_COLOR,
  // TRUE unless ARB_color_buffer_float changes it; vgpu does not offer that extension), for
  // shaders and for the fixed-function stage alike; a NaN becomes 0. Too many varyings are
  // reported after the vertex stage (whose errors come first).
  struct Copy {
    uint32_t from, to, count;
    bool clampColor = false;
  };
  std::vector<Copy> copies;
  std::vector<raster::Interpolation> interpolation;
  std::vector<raster::Vertices::SidePair> twoSided;
  std::vector<FragmentInput> fragInputs;
  int varyings = 0;
  std::string varyingError;
  for (size_t i = 0; i < fp.variables().size() && varyingError.empty(); ++i) {
    const vm::Variable& v = fp.variables()[i];
    if (v.storage != vm::Storage::Input) continue;
    FragmentInput fi;
    fi.var = int(i);
    switch (v.builtIn) {
      case vm::BuiltIn::FragCoord: fi.kind = FragmentInput::Kind::FragCoord; break;
      case vm::BuiltIn::FrontFacing: fi.kind = FragmentInput::Kind::FrontFacing; break;
      case vm::BuiltIn::PointCoord: fi.kind = FragmentInput::Kind::PointCoord; break;
      case vm::BuiltIn::HelperInvocation: fi.kind = FragmentInput::Kind::Helper; break;
      default: break;
    }
    if (fi.kind != FragmentInput::Kind::Varying) {
      fragInputs.push_back(fi);
      continue;
    }
    const bool color = v.name == "gl_Color" || v.name == "gl_SecondaryColor";
    const raster::Interpolation mode = (v.flat || (color && in.flatColors)) ? raster::Interpolation::Flat
                                       : v.noPerspective ? raster::Interpolation::NoPerspective
                                                         : raster::Interpolation::Smooth;
    fi.slot = varyings;
    varyings += int(v.scalars);
    if (varyings > raster::Pipeline::kMaxVaryings) {
      varyingError = "error: the fragment shader reads more than " + std::to_string(raster::Pipeline::kMaxVaryings) +
                     " varying components";
      break;
    }
    interpolation.insert(interpolation.end(), v.scalars, mode);
    if (const OutputSlot* src = findOutput(outs, vp, sourceOf(v.name, false)))
      copies.push_back({src->offset, uint32_t(fi.slot), std::min(src->scalars, v.scalars), color});
    if (color && in.twoSide) {
      const int back = varyings;
      varyings += int(v.scalars);
      interpolation.insert(interpolation.end(), v.scalars, mode);
      if (const OutputSlot* src = findOutput(outs, vp, sourceOf(v.name, true)))
        copies.push_back({src->offset, uint32_t(back), std::min(src->scalars, v.scalars), true});
      twoSided.push_back({fi.slot, back, int(v.scalars)});
    }
    fragInputs.push_back(fi);
  }
  if (!varyingError.empty()) copies.clear();

  // Per-vertex arrays for raster, filled batch by batch from the records.
  std::vector<float>& position = scratch.position;
  std::vector<float>& varying = scratch.varying;
  const OutputSlot* pos = findOutput(outs, vp, vm::BuiltIn::Position);
  if (pos) position.resize(nv * 4);  // written below
  else position.assign(nv * 4, 0.0f);
  varying.resize(nv * size_t(std::max(varyings, 1)));  // every vertex's components are written below
  // Components no copy writes stay zero.
  std::vector<uint8_t> written(size_t(std::max(varyings, 1)), 0);
  for (const Copy& cp : copies) std::fill_n(written.begin() + cp.to, cp.count, 1);
  const bool allWritten = std::all_of(written.begin(), written.begin() + varyings, [](uint8_t w) { return w; });
  auto storeVertices = [&](size_t first, size_t count) {
    if (!allWritten)
      std::fill(varying.begin() + first * size_t(varyings), varying.begin() + (first + count) * size_t(varyings), 0.0f);
    for (size_t v = first; v < first + count; ++v) {
      const float* rec = &vout[v * record];
      if (pos) std::copy(rec + pos->offset, rec + pos->offset + 4, &position[v * 4]);
      for (const Copy& cp : copies) {
        float* dst = &varying[v * size_t(varyings) + cp.to];
        std::copy(rec + cp.from, rec + cp.from + cp.count, dst);
        if (cp.clampColor)
          for (uint32_t k = 0; k < cp.count; ++k) dst[k] = dst[k] > 0.0f ? (dst[k] < 1.0f ? dst[k] : 1.0f) : 0.0f;
      }
    }
  };

  // The vertex stage, a batch of vm::kLanes shaded vertices at a time; `keep` stores the outputs
  // (a debugger's second run of a batch, under its hook, does not). A batch without a hook
  // starts its outputs at zero, so that one the shader leaves unwritten does not depend on the
  // batch before (nor on the thread that ran it); a hooked batch sees what the one before left,
  // as the debugger always showed it.
  // A debugger's batches run the stages' programs without load forwarding (see StageInstance).
  if (probe && probe->hook) {
    vs.debuggable();
    fs.debuggable();
  }
  const uint64_t budget = c.options_.instructionBudget;
  auto prepare = [&](VertexWorker& w, vm::Executor& e) {
    e.setEnvironment(&w.env);
    e.setBudget(budget);
    bindUniforms(e, vs);
    for (size_t k = 0; k < in.vertexInputs.size(); ++k) e.bindInput(in.vertexInputs[k].var, w.inputs[k].data());
    for (size_t k = 0; k < outs.size(); ++k) e.bindOutput(outs[k].var, w.outputs[k].data());
  };
  auto newWorker = [&]() {
    auto w = std::make_unique<VertexWorker>(c, vs.program);
    w->inputs.resize(in.vertexInputs.size());
    for (size_t k = 0; k < in.vertexInputs.size(); ++k)
      w->inputs[k].assign(size_t(vp.variables()[size_t(in.vertexInputs[k].var)].scalars) * W, 0);
    w->outputs.resize(outs.size());
    for (size_t k = 0; k < outs.size(); ++k) w->outputs[k].assign(size_t(outs[k].scalars) * W, 0.0f);
    prepare(*w, w->ex);
    return w;
  };
  std::unique_ptr<VertexWorker> serial = newWorker();
  std::unique_ptr<vm::Executor> debugVertexEx;
  auto shadeVertices = [&](VertexWorker& w, size_t base, vm::DebugHook* hook, bool keep, std::string* why) {
    if (hook && vs.debugProgram && !debugVertexEx) {
      debugVertexEx = std::make_unique<vm::Executor>(vs.debugProgram);
      prepare(w, *debugVertexEx);
    }
    vm::Executor& ex = hook && debugVertexEx ? *debugVertexEx : w.ex;
    const int lanes = int(std::min<size_t>(W, nv - base));
    for (size_t k = 0; k < in.vertexInputs.size(); ++k) {
      const VertexInput& input = in.vertexInputs[k];
      const vm::Variable& v = vp.variables()[size_t(input.var)];
      uint32_t* data = w.inputs[k].data();
      if (!input.vertexId && fetchFloats(input, v, shade.data() + base, lanes, data)) continue;
      for (int l = 0; l < lanes; ++l) {
        const uint32_t vertex = shade[base + size_t(l)];
        if (input.vertexId) {
          data[l] = vertex;
          continue;
        }
        if (input.columns.empty()) continue;
        const uint32_t perColumn = v.scalars / uint32_t(input.columns.size());
        for (size_t col = 0; col < input.columns.size(); ++col) {
          float value[4];
          input.columns[col].fetch(vertex, value);
          for (uint32_t s = 0; s < perColumn && s < 4; ++s) {
            const uint32_t scalar = uint32_t(col) * perColumn + s;
            const vm::ScalarKind kind = v.kinds.empty() ? vm::ScalarKind::Float : v.kinds[scalar];
            if (kind == vm::ScalarKind::Float) std::memcpy(&data[scalar * W + uint32_t(l)], &value[s], 4);
            else data[scalar * W + uint32_t(l)] = uint32_t(int32_t(value[s]));
          }
        }
      }
    }
    if (!hook)
      for (std::vector<float>& o : w.outputs) std::fill(o.begin(), o.end(), 0.0f);
    const vm::LaneMask active = lanes >= 64 ? vm::kAllLanes : ((vm::LaneMask(1) << lanes) - 1);
    vm::RunResult r = ex.run(active, 0, hook);
    if (!r.ok) {
      *why = r.error;
      return false;
    }
    if (!keep) return true;
    for (size_t k = 0; k < outs.size(); ++k) {
      const float* src = w.outputs[k].data();
      float* dst = &vout[base * record + outs[k].offset];
      if (outs[k].scalars == 4) {  // a vec4 (gl_Position, a colour): unrolled
        for (int l = 0; l < lanes; ++l, dst += record) {
          dst[0] = src[l];
          dst[1] = src[W + l];
          dst[2] = src[2 * W + l];
          dst[3] = src[3 * W + l];
        }
        continue;
      }
      for (int l = 0; l < lanes; ++l, dst += record)
        for (uint32_t s = 0; s < outs[k].scalars; ++s) dst[s] = src[s * W + uint32_t(l)];
    }
    storeVertices(base, size_t(lanes));
    return true;
  };
  // Large draws without a debugger's hook shade their batches on the pipeline's threads, one
  // executor each, with the draw's whole budget. The serial run's outcome is the reference:
  // when a batch fails, or the executors together used more than the budget (where the serial
  // run would have stopped), the draw is shaded again serially, which reports the same error
  // at the same instruction.
  const size_t batches = (nv + W - 1) / W;
  const int threads = c.pipeline_->threads();
  bool shaded = false;
  if (threads > 1 && batches >= 8 && !(probe && probe->hook)) {
    constexpr size_t kChunk = 4;  // batches a worker takes at a time
    std::vector<std::unique_ptr<VertexWorker>> workers(static_cast<size_t>(threads));
    workers[0] = std::move(serial);
    std::atomic<bool> failed{false};
    c.pipeline_->parallelFor(int((batches + kChunk - 1) / kChunk), [&](int worker, int item) {
      if (failed.load(std::memory_order_relaxed)) return;
      std::unique_ptr<VertexWorker>& w = workers[size_t(worker)];
      if (!w) w = newWorker();
      std::string why;
      for (size_t b = size_t(item) * kChunk; b < std::min(batches, size_t(item + 1) * kChunk); ++b)
        if (!shadeVertices(*w, b * W, nullptr, true, &why)) {
          failed = true;
          return;
        }
    });
    uint64_t used = 0;
    for (const auto& w : workers)
      if (w) used += w->ex.budgetUsed();
    shaded = !failed && used <= budget;
    if (!shaded) serial = newWorker();  // fresh, as the serial path starts
  }
  if (!shaded)
    for (size_t base = 0; base < nv; base += W)
      if (!shadeVertices(*serial, base, int(base / W) == hookedBatch ? probe->hook : nullptr, true, error))
        return false;
  if (!varyingError.empty()) {
    *error = varyingError;
    return false;
  }
  if (probe && probe->vertexSlot >= 0 && pos) {
    const float* rec = &vout[size_t(probe->vertexSlot) * record + pos->offset];
    probe->outcome.vertexPosition.assign(rec, rec + 4);
    const size_t base = size_t(probe->vertexSlot) / W * W;
    for (size_t l = 0; l < probe->outcome.batch.size(); ++l)
      std::copy_n(&vout[(base + l) * record + pos->offset], 4, probe->outcome.batch[l].position);
  }
  // Edge flags of the shaded vertices, when some edge is hidden.
  std::vector<uint8_t> edgeFlags;
  if (in.edgeFlag.array || in.edgeFlag.constant[0] == 0.0f) {  // (a constant flag of 1 hides none)
    float flag[4];
    for (size_t v = 0; v < nv && edgeFlags.empty(); ++v) {
      in.edgeFlag.fetch(shade[v], flag);
      if (flag[0] == 0.0f) edgeFlags.assign(nv, 1);
    }
    for (size_t v = 0; v < edgeFlags.size(); ++v) {
      in.edgeFlag.fetch(shade[v], flag);
      edgeFlags[v] = flag[0] != 0.0f;
    }
  }
  raster::Vertices vertices;
  vertices.edgeFlags = edgeFlags.empty() ? nullptr : edgeFlags.data();
  vertices.count = int(nv);
  vertices.position = {position.data(), 4, 4, 1};
  vertices.varyings = {varying.data(), varyings, varyings, 1};
  vertices.interpolation = interpolation;
  vertices.twoSided = twoSided;

  std::vector<float> pointSize;
  const OutputSlot* ps = findOutput(outs, vp, vm::BuiltIn::PointSize);
  if (ps && in.programPointSize) {
    pointSize.resize(nv);
    for (size_t v = 0; v < nv; ++v) pointSize[v] = vout[v * record + ps->offset];
    vertices.pointSize = {pointSize.data(), 1, 1, 1};
  }

  // Clip distances: gl_ClipDistance, else the planes against gl_ClipVertex (eye space),
  // else against the eye-space position recovered from gl_Position.
  std::vector<float> clip;
  if (state.clipDistanceMask) {
    clip.assign(nv * raster::kMaxClipDistances, 0.0f);
    const OutputSlot* cd = findOutput(outs, vp, vm::BuiltIn::ClipDistance);
    const OutputSlot* cv = findOutput(outs, vp, "gl_ClipVertex");
    const glm::mat4 projInv = glm::inverse(c.ff_.projection());
    for (size_t v = 0; v < nv; ++v) {
      const float* rec = &vout[v * record];
      glm::vec4 eye(0.0f, 0.0f, 0.0f, 1.0f);  // no position written: the origin
      if (cv) eye = glm::vec4(rec[cv->offset], rec[cv->offset + 1], rec[cv->offset + 2], rec[cv->offset + 3]);
      else if (pos) eye = projInv * glm::vec4(rec[pos->offset], rec[pos->offset + 1], rec[pos->offset + 2], rec[pos->offset + 3]);
      for (int i = 0; i < raster::kMaxClipDistances; ++i) {
        if (!(state.clipDistanceMask >> i & 1)) continue;
        float d;
        if (cd && uint32_t(i) < cd->scalars) d = rec[cd->offset + uint32_t(i)];
        else d = glm::dot(c.ff_.clipPlane(i).eyePlane, eye);
        clip[v * raster::kMaxClipDistances + size_t(i)] = d;
      }
    }
    vertices.clipDistances = {clip.data(), raster::kMaxClipDistances, raster::kMaxClipDistances, 1};
  }

  // Selection and feedback: the primitives with their colours (clamped, the back ones for
  // two-sided colour) and texture coordinate 0, or the current values the vertex stage left.
  if (c.renderMode_ != GL_RENDER) {
    const int F = Context::kFeedbackVaryings;
    std::vector<float> fed(nv * size_t(F), 0.0f);
    const OutputSlot* front = findOutput(outs, vp, "gl_FrontColor");
    const OutputSlot* back = findOutput(outs, vp, "gl_BackColor");
    const OutputSlot* tex = findOutput(outs, vp, "gl_TexCoord");
    const glm::vec4 color = c.ff_.currentColor(), texCoord = c.ff_.unit(0).currentTexCoord;
    for (size_t v = 0; v < nv; ++v) {
      const float* rec = &vout[v * record];
      float* dst = &fed[v * size_t(F)];
      for (int k = 0; k < 4; ++k) {
        dst[k] = front && front->scalars >= 4 ? rec[front->offset + uint32_t(k)] : color[k];
        dst[4 + k] = back && back->scalars >= 4 ? rec[back->offset + uint32_t(k)] : dst[k];
        dst[Context::kFeedbackTexCoord + k] = tex && tex->scalars >= 4 ? rec[tex->offset + uint32_t(k)] : texCoord[k];
      }
      for (int k = 0; k < 8; ++k) dst[k] = dst[k] > 0.0f ? (dst[k] < 1.0f ? dst[k] : 1.0f) : 0.0f;
    }
    vertices.varyings = {fed.data(), F, F, 1};
    vertices.interpolation.assign(size_t(F), raster::Interpolation::Smooth);
    if (in.flatColors) std::fill(vertices.interpolation.begin(), vertices.interpolation.begin() + 8, raster::Interpolation::Flat);
    vertices.twoSided.clear();
    if (in.twoSide) vertices.twoSided.push_back({0, 4, 4});
    try {
      c.feedbackDraw(state, in.mode, vertices, drawIndices.empty() ? nullptr : drawIndices.data(), in.count);
    } catch (const std::exception& e) {
      *error = e.what();
      return false;
    }
    return true;
  }

  // Fragment outputs: gl_FragColor (broadcast), gl_FragData[], or user outputs by location.
  std::vector<FragmentOutputSlot> fragOutputs;
  raster::DrawShader shader;
  shader.outputs = 1;
  for (size_t i = 0; i < fp.variables().size(); ++i) {
    const vm::Variable& v = fp.variables()[i];
    if (v.storage != vm::Storage::Output) continue;
    FragmentOutputSlot o;
    o.var = int(i);
    if (v.builtIn == vm::BuiltIn::FragDepth) {
      o.depth = true;
    } else if (v.name == "gl_FragColor") {
      shader.broadcastOutput0 = true;
    } else if (v.name == "gl_FragData") {
      shader.outputs = std::max(shader.outputs, int(v.scalars / 4));
    } else {
      o.firstOutput = std::max(0, v.location);
      shader.outputs = std::max(shader.outputs, o.firstOutput + int(std::max(1u, v.scalars / 4)));
    }
    fragOutputs.push_back(o);
  }
  shader.outputs = std::min(shader.outputs, raster::kMaxColorAttachments);
  shader.writesDepth = fp.writesDepth();
  // Observed at a pixel (a debugger's or a pixel history's probe), the draw tests depth and
  // stencil after shading, so that a fragment they reject is still seen: the same pixels either way.
  const bool observedPixel = probe && probe->target.kind == DebugTarget::Kind::Pixel;
  shader.mayDiscard = fp.usesDiscard() || observedPixel;
  // Shaded once per worker, not per batch; a probe sees every batch shaded.
  shader.uniformOutputs = fp.laneInvariant() && !fp.usesDiscard() && !shader.writesDepth && !probe;
  const bool writesDepth = shader.writesDepth;
  shader.create = [&c, &fs, &fragInputs, &fragOutputs, budget, probe,
                   writesDepth](int) -> std::unique_ptr<raster::FragmentShader> {
    auto runner = std::make_unique<FragmentRunner>(c, fs, fragInputs, fragOutputs, budget, probe);
    runner->writesDepth_ = writesDepth;
    return runner;
  };

  if (observedPixel) probe->primitive = {};
  try {
    c.countSamples(c.pipeline_->draw(*c.drawTarget(), state, raster::PrimitiveMode(in.mode), vertices,
                                     drawIndices.empty() ? nullptr : drawIndices.data(), in.count, shader));
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
  if (observedPixel && probe->primitive.count > 0) {
    // The vertices of the fragment's primitive, and (for a debugger) their invocations again.
    std::vector<DebugOutcome::PrimitiveVertex>& prim = probe->outcome.primitive;
    prim.clear();
    std::vector<size_t> slots;
    for (int k = 0; k < probe->primitive.count; ++k) {
      const int seq = probe->primitive.vertices[k];
      const size_t slot = in.indices ? drawIndices[size_t(seq)] : size_t(seq);
      DebugOutcome::PrimitiveVertex pv;
      pv.vertex = seq;
      pv.index = shade[slot];
      pv.lane = int(slot % W);
      if (pos) std::copy_n(&vout[slot * record + pos->offset], 4, pv.position);
      prim.push_back(pv);
      slots.push_back(slot);
    }
    if (probe->hook && probe->observer)
      for (size_t k = 0; k < prim.size(); ++k)
        if (vm::DebugHook* hook = probe->observer->beginPrimitiveVertex(int(k), prim[k]))
          if (!shadeVertices(serial ? *serial : *(serial = newWorker()), slots[k] / W * W, hook, false, error))
            return false;
  }
  return true;
}

}  // namespace vgpu::ctx
