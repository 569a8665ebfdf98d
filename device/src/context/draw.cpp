// Drawing: vertex fetch, the vertex stage on the VM in batches, varying
// routing (gl_FrontColor -> gl_Color, two-sided colour, gl_TexCoord),
// clip distances, and the fragment stage on the VM inside raster's workers.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <unordered_map>

#include "context.h"
#include "draw_internal.h"
#include "texture_environment.h"

namespace vgpu::ctx {

void Context::DrawArrays(GLenum mode, GLint first, GLsizei count) {
  const bool valid = mode <= GL_POLYGON && first >= 0 && count >= 0;
  if (recordingList()) {
    if (valid) compileArrayDraw(mode, count, nullptr, uint32_t(first));
    else listSave([=](Context& c) { c.DrawArrays(mode, first, count); });
    return;
  }
  VGPU_NOT_IN_BEGIN();
  if (mode > GL_POLYGON) return record(GL_INVALID_ENUM);
  if (first < 0 || count < 0) return record(GL_INVALID_VALUE);
  if (count == 0) return;
  draw(mode, count, nullptr, uint32_t(count - 1), uint32_t(first));
}

void Context::DrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
  auto fail = [&](GLenum error) {
    if (recordingList()) listSave([error](Context& c) { c.record(error); });
    else record(error);
  };
  if (!recordingList() && inBegin_) return record(GL_INVALID_OPERATION);
  if (mode > GL_POLYGON) return fail(GL_INVALID_ENUM);
  if (count < 0) return fail(GL_INVALID_VALUE);
  if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT)
    return fail(GL_INVALID_ENUM);
  if (count == 0) return;
  const uint8_t* src = static_cast<const uint8_t*>(indices);
  const size_t elem = typeSize(type);
  MemoryReservation indexMemory;
  if (!reserveTransient(&indexMemory, uint64_t(count) * 4, "the indices of a draw of " + std::to_string(count) + " elements"))
    return;
  if (elementBuffer_) {
    std::vector<uint8_t>* b = boundBuffer(GL_ELEMENT_ARRAY_BUFFER);
    size_t offset = reinterpret_cast<uintptr_t>(indices);
    if (!b || offset > b->size() || size_t(count) * elem > b->size() - offset) return fail(GL_INVALID_OPERATION);
    src = b->data() + offset;
  }
  if (!src) return fail(GL_INVALID_VALUE);
  std::vector<uint32_t> idx(static_cast<size_t>(count));
  uint32_t maxIndex = 0;
  for (size_t i = 0; i < idx.size(); ++i) {
    if (type == GL_UNSIGNED_BYTE) idx[i] = src[i];
    else if (type == GL_UNSIGNED_SHORT) { uint16_t v; std::memcpy(&v, src + 2 * i, 2); idx[i] = v; }
    else std::memcpy(&idx[i], src + 4 * i, 4);
    maxIndex = std::max(maxIndex, idx[i]);
  }
  if (recordingList()) return compileArrayDraw(mode, count, idx.data(), 0);
  draw(mode, count, idx.data(), maxIndex, 0);
}

StageInstance* Context::fixedFunctionStage(int stage, bool userVertexShader, uint32_t texCoordsRead) {
  const builtins::FixedFunctionCache::Entry* entry;
  if (stage == 0) {
    entry = &ffCache_.vertex(builtins::makeVertexKey(ff_, texCoordsRead));
  } else {
    auto lookup = [this](int unit, GLenum target) { return boundTexture(unit, target); };
    entry = &ffCache_.fragment(builtins::makeFragmentKey(ff_, lookup, userVertexShader));
  }
  if (!entry->shader) {
    messages_.push_back("internal error: the fixed-function " + std::string(stage ? "fragment" : "vertex") +
                        " shader does not compile:\n" + entry->log);
    return nullptr;
  }
  auto& inst = ffInstances_[entry->shader.get()];
  if (!inst) {
    std::string error;
    inst = makeStageInstance(entry->shader, &error);
    if (!inst) {
      messages_.push_back("internal error: the fixed-function shader does not load: " + error);
      return nullptr;
    }
    inst->generatedSource = entry->source;
    for (int unit = 0; unit < builtins::kMaxTextureUnits; ++unit) {
      for (const frontend::Uniform& u : entry->shader->iface.uniforms) {
        if (u.name != builtins::fixedFunctionSamplerName(unit)) continue;
        if (uint32_t* w = inst->storage(u.variableId)) w[u.scalarOffset] = uint32_t(unit);
      }
    }
  }
  return inst.get();
}

void Context::draw(GLenum mode, GLsizei count, const uint32_t* indices, uint32_t maxIndex, uint32_t first) {
  // An enabled array in a mapped buffer cannot be drawn from (GL 2.1 section 2.9).
  auto mapped = [&](const AttribArray& a) {
    if (!a.enabled || !a.buffer) return false;
    auto it = bufferState_.find(a.buffer);
    return it != bufferState_.end() && it->second.mapAccess != 0;
  };
  bool fromMapped = mapped(vertexArray_) || mapped(normalArray_) || mapped(colorArray_) ||
                    mapped(secondaryColorArray_) || mapped(fogCoordArray_) || mapped(edgeFlagArray_);
  for (const AttribArray& a : generic_) fromMapped = fromMapped || mapped(a);
  for (const AttribArray& a : texCoordArrays_) fromMapped = fromMapped || mapped(a);
  if (fromMapped) return record(GL_INVALID_OPERATION);
  raster::Framebuffer* target = drawTarget();
  if (!target) return record(GL_INVALID_FRAMEBUFFER_OPERATION);
  ProgramObject* p = program(current_);
  StageInstance* vs = p && p->stage[0] ? p->stage[0].get() : nullptr;
  StageInstance* fs = p && p->stage[1] ? p->stage[1].get() : nullptr;
  uint32_t texCoordsRead = 0;
  if (fs) {
    for (const frontend::Variable& v : fs->shader->iface.inputs)
      if (v.name == "gl_TexCoord") texCoordsRead = (1u << std::min(std::max(v.arraySize, 1), 8)) - 1;
  } else {
    texCoordsRead = 0;
  }
  if (renderMode_ == GL_FEEDBACK) texCoordsRead |= 1;  // feedback reports texture coordinate 0
  const bool userVS = vs != nullptr;
  if (!vs) vs = fixedFunctionStage(0, false, texCoordsRead);
  if (!fs) fs = fixedFunctionStage(1, userVS, 0);
  if (!vs || !fs) return;

  DrawInputs in;
  in.mode = mode;
  in.count = count;
  in.indices = indices;
  in.maxIndex = maxIndex;
  in.first = first;
  in.userVertexShader = userVS;
  in.twoSide = userVS ? vertexProgramTwoSide_ : (ff_.lighting() && ff_.lightModel().twoSide);
  in.flatColors = ff_.shadeModel() == GL_FLAT;
  in.programPointSize = userVS ? ff_.point().programPointSize : true;

  // The gl_* uniforms follow the GL state; only leaves whose state changed are written.
  for (StageInstance* s : {vs, fs}) {
    if (s->builtinsFor == ff_.generation()) continue;
    s->builtinTable.update(ff_, [s](uint32_t id) { return s->storage(id); });
    s->builtinsFor = ff_.generation();
  }

  // Attribute sources for the vertex stage's inputs.
  const auto& vars = vs->program->variables();
  auto resolve = [&](const AttribArray* a, const std::array<float, 4>& constant) {
    AttributeSource src;
    src.constant = constant;
    if (!a || !a->enabled) return src;
    src.array = a;
    if (a->buffer) {
      auto it = buffers_.find(a->buffer);
      size_t offset = reinterpret_cast<uintptr_t>(a->pointer);
      if (it == buffers_.end() || offset > it->second.size()) {
        src.array = nullptr;
        return src;
      }
      src.base = it->second.data() + offset;
      src.bufferSize = it->second.size() - offset;
    } else {
      src.base = static_cast<const uint8_t*>(a->pointer);
      if (!src.base) src.array = nullptr;
    }
    return src;
  };
  in.edgeFlag = resolve(&edgeFlagArray_, {edgeFlag_ ? 1.0f : 0.0f, 0, 0, 1});
  auto vec4 = [](const glm::vec4& v) { return std::array<float, 4>{v.x, v.y, v.z, v.w}; };
  for (size_t i = 0; i < vars.size(); ++i) {
    const vm::Variable& v = vars[i];
    if (v.storage != vm::Storage::Input) continue;
    VertexInput input;
    input.var = int(i);
    if (v.builtIn == vm::BuiltIn::VertexId || v.builtIn == vm::BuiltIn::VertexIndex) {
      input.vertexId = true;
    } else if (v.name == "gl_Vertex") {
      const AttribArray* a = vertexArray_.enabled ? &vertexArray_ : &generic_[0];
      input.columns.push_back(resolve(a, {0, 0, 0, 1}));
    } else if (v.name == "gl_Normal") {
      glm::vec3 n = ff_.currentNormal();
      input.columns.push_back(resolve(&normalArray_, {n.x, n.y, n.z, 1}));
    } else if (v.name == "gl_Color") {
      input.columns.push_back(resolve(&colorArray_, vec4(ff_.currentColor())));
    } else if (v.name == "gl_SecondaryColor") {
      input.columns.push_back(resolve(&secondaryColorArray_, vec4(ff_.currentSecondaryColor())));
    } else if (v.name == "gl_FogCoord") {
      input.columns.push_back(resolve(&fogCoordArray_, {ff_.currentFogCoord(), 0, 0, 1}));
    } else if (v.name.rfind("gl_MultiTexCoord", 0) == 0) {
      int unit = std::atoi(v.name.c_str() + 16);
      if (unit >= 0 && unit < builtins::kMaxTextureUnits)
        input.columns.push_back(resolve(&texCoordArrays_[size_t(unit)], vec4(ff_.unit(unit).currentTexCoord)));
    } else if (p) {
      auto loc = p->attribLocation.find(v.name);
      if (loc != p->attribLocation.end()) {
        int columns = std::max<int>(1, int(v.scalars) / 4);
        const vm::TypeInfo& t = vs->program->types()[v.type];
        if (t.kind == vm::TypeInfo::Kind::Matrix) columns = int(t.count);
        for (int c = 0; c < columns && loc->second + c < int(generic_.size()); ++c) {
          size_t slot = size_t(loc->second + c);
          input.columns.push_back(resolve(&generic_[slot], genericCurrent_[slot]));
        }
      }
    }
    in.vertexInputs.push_back(std::move(input));
  }

  raster::DrawState state = draw_;
  if (state.viewport.width == 0 || state.viewport.height == 0) return;
  adjustForTarget(&state);

  // The draw's working memory: per vertex its index, inputs, output record, position, varyings,
  // point size and clip distances, and what raster keeps per vertex and primitive; per executor
  // (one per raster thread and the vertex stage's) the shaders' variables for a batch of lanes.
  auto storage = [](const vm::Program& prog) {
    uint64_t words = 0;
    for (const vm::Variable& v : prog.variables())
      words += uint64_t(std::max(1u, v.scalars)) * (v.storage == vm::Storage::Uniform ? 1 : vm::kLanes);
    return words * 4;
  };
  uint64_t record = 0;
  for (const vm::Variable& v : vars)
    if (v.storage == vm::Storage::Output) record += v.scalars;
  const uint64_t perVertex = 4 * (24 + 2 * record) + 64;
  const uint64_t executors = uint64_t(std::max(1, pipeline_->threads())) + 1;
  MemoryReservation drawMemory;
  if (!reserveTransient(&drawMemory,
                        uint64_t(count) * perVertex + executors * (storage(*vs->program) + storage(*fs->program)),
                        "a draw of " + std::to_string(count) + " vertices"))
    return;
  state.alphaTest = ff_.alphaTest();
  state.lineSmooth = lineSmooth_;
  state.pointSmooth = ff_.IsEnabled(GL_POINT_SMOOTH);
  state.alphaFunc = raster::CompareFunc(ff_.alphaFunc());
  state.alphaRef = ff_.alphaRef();
  state.clipDistanceMask = 0;
  for (int i = 0; i < builtins::kMaxClipPlanes; ++i)
    if (ff_.clipPlane(i).enabled) state.clipDistanceMask |= uint8_t(1u << i);

  ++drawCount_;
  std::string error;
  if (!debugObserver_) {
    if (!runDraw(*this, in, *vs, *fs, state, &error)) messages_.push_back(error);
    return;
  }
  DebugProbe probe;
  probe.target = debugTarget_;
  probe.observer = debugObserver_;
  probe.outcome.draw = drawCount_;
  probe.outcome.state = debugDrawState(mode, count, indices != nullptr, state, *target, p && p->linked ? p : nullptr);
  auto stageOf = [](const StageInstance& s, bool fixed) {
    DebugStage d;
    d.shader = s.shader;
    d.program = s.program;
    d.fixedFunction = fixed;
    d.generatedSource = s.generatedSource;
    return d;
  };
  probe.hook = debugObserver_->beginDraw(drawCount_, stageOf(*vs, !userVS), stageOf(*fs, !(p && p->stage[1])));
  const bool pixel = debugTarget_.kind == DebugTarget::Kind::Pixel;
  const int px = debugTarget_.x, py = debugTarget_.y;
  const bool inside = px >= 0 && py >= 0 && px < target->width() && py < target->height();
  if (pixel && inside) target->readColor(0, px, py, 1, 1, probe.outcome.before);
  float depthBefore = 1.0f;
  uint8_t stencilBefore = 0;
  if (pixel && inside) target->readDepth(px, py, 1, 1, &depthBefore);
  if (pixel && inside) target->readStencil(px, py, 1, 1, &stencilBefore);
  // A pixel outside the scissor rectangle: the draw cannot reach it, so its fragment there is
  // shaded afterwards on its own, with nothing written, and reported as scissored.
  const bool scissoredPixel = pixel && inside && state.scissorEnable &&
                              !(px >= state.scissor.x && px < state.scissor.x + state.scissor.width &&
                                py >= state.scissor.y && py < state.scissor.y + state.scissor.height);
  vm::DebugHook* hook = probe.hook;
  if (scissoredPixel) probe.hook = nullptr;  // (so `state` keeps its scissor for the shading below)
  // The quad around the pixel: what the pixel's derivatives need.
  const raster::Rect pixelQuad{px & ~1, py & ~1, 2, 2};
  if (pixel && probe.hook) {
    // Only that quad is shaded, and nothing else.
    raster::Rect quad = pixelQuad;
    if (state.scissorEnable) {
      int x0 = std::max(quad.x, state.scissor.x), y0 = std::max(quad.y, state.scissor.y);
      int x1 = std::min(quad.x + 2, state.scissor.x + state.scissor.width);
      int y1 = std::min(quad.y + 2, state.scissor.y + state.scissor.height);
      quad = {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
    }
    state.scissorEnable = true;
    state.scissor = quad;
  }
  if (!runDraw(*this, in, *vs, *fs, state, &error, &probe)) messages_.push_back(error);
  if (pixel && inside) target->readColor(0, px, py, 1, 1, probe.outcome.after);
  if (scissoredPixel) {
    raster::DrawState shade = state;
    shade.scissor = pixelQuad;
    shade.colorWrites = false;
    shade.depthWrite = false;
    shade.depthTest = false;
    shade.stencilTest = false;
    shade.alphaTest = false;
    probe.hook = hook;
    std::string ignored;  // the draw itself has run and reported its errors
    const uint64_t counted = samplesPassed_;  // nor is this fragment an occlusion query's
    runDraw(*this, in, *vs, *fs, shade, &ignored, &probe);
    samplesPassed_ = counted;
    probe.outcome.scissored = probe.outcome.covered;
  }
  if (pixel && inside && !probe.outcome.scissored) {
    DebugOutcome& o = probe.outcome;
    // The per-fragment tests in GL's order (section 4.1), worked out again from the state the
    // draw ran with and the pixel's values before it: alpha, stencil, depth.
    auto passes = [](raster::CompareFunc f, auto value, auto reference) {
      switch (GLenum(f)) {
        case GL_NEVER: return false;
        case GL_LESS: return value < reference;
        case GL_EQUAL: return value == reference;
        case GL_LEQUAL: return value <= reference;
        case GL_GREATER: return value > reference;
        case GL_NOTEQUAL: return value != reference;
        case GL_GEQUAL: return value >= reference;
        default: return true;
      }
    };
    if (o.covered && !o.discarded && state.alphaTest)
      o.alphaFailed = !passes(state.alphaFunc, std::clamp(o.fragmentColor[3], 0.0f, 1.0f), std::clamp(state.alphaRef, 0.0f, 1.0f));
    if (o.covered && !o.discarded && !o.alphaFailed && state.stencilTest) {
      const raster::StencilFace& f = o.frontFacing ? state.stencilFront : state.stencilBack;
      o.stencilFailed = !passes(f.func, unsigned(f.ref & f.valueMask), unsigned(stencilBefore & f.valueMask));
    }
    if (o.covered && !o.discarded && !o.alphaFailed && !o.stencilFailed && state.depthTest)
      o.depthFailed = !passes(state.depthFunc, raster::Framebuffer::quantizeDepth(o.fragmentDepth),
                              raster::Framebuffer::quantizeDepth(depthBefore));
  }
  const bool hit = pixel ? probe.outcome.covered : debugTarget_.vertex >= 0 && debugTarget_.vertex < count;
  if (hook && hit) {
    auto snapshot = std::make_shared<TextureSnapshot>();
    for (const DebugDrawState::Texture& t : probe.outcome.state.textures)
      if (const builtins::Texture* tex = boundTexture(t.unit, t.target))
        snapshot->textures.push_back({t.unit, t.target, std::make_shared<const builtins::Texture>(*tex)});
    for (int u = 0; u < builtins::kMaxTextureUnits; ++u) snapshot->lodBias[size_t(u)] = ff_.unit(u).env.lodBias;
    probe.outcome.textures = std::make_shared<TextureEnvironment>(std::move(snapshot));
  }
  debugObserver_->endDraw(probe.outcome);
}

}  // namespace vgpu::ctx
