// GL state that is not programs or drawing: enables, rasterization and
// fragment-operation state, buffers, vertex arrays, textures, queries, clear
// and read-back.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "context.h"
#include "pixel_pack.h"

namespace vgpu::ctx {

namespace {

bool isCompareFunc(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }

bool isStencilOp(GLenum op) {
  switch (op) {
    case GL_ZERO: case GL_KEEP: case GL_REPLACE: case GL_INCR: case GL_DECR: case GL_INVERT:
    case GL_INCR_WRAP: case GL_DECR_WRAP: return true;
    default: return false;
  }
}

bool isBlendFactor(GLenum f) {
  switch (f) {
    case GL_ZERO: case GL_ONE: case GL_SRC_COLOR: case GL_ONE_MINUS_SRC_COLOR: case GL_SRC_ALPHA:
    case GL_ONE_MINUS_SRC_ALPHA: case GL_DST_ALPHA: case GL_ONE_MINUS_DST_ALPHA: case GL_DST_COLOR:
    case GL_ONE_MINUS_DST_COLOR: case GL_SRC_ALPHA_SATURATE: case GL_CONSTANT_COLOR:
    case GL_ONE_MINUS_CONSTANT_COLOR: case GL_CONSTANT_ALPHA: case GL_ONE_MINUS_CONSTANT_ALPHA: return true;
    default: return false;
  }
}

bool isBlendEquation(GLenum e) {
  return e == GL_FUNC_ADD || e == GL_FUNC_SUBTRACT || e == GL_FUNC_REVERSE_SUBTRACT || e == GL_MIN || e == GL_MAX;
}

float clamp01(float v) { return v < 0 ? 0 : v > 1 ? 1 : v; }

}  // namespace

namespace {

// The share group of a new context: `options.shareObjectsWith`'s, or a new one.
std::shared_ptr<SharedObjects> shareGroupFor(const ContextOptions& options) {
  if (!options.shareObjectsWith) return std::make_shared<SharedObjects>();
  auto* other = dynamic_cast<Context*>(options.shareObjectsWith);
  if (!other) throw std::invalid_argument("vgpu: objects are shared only with another vgpu context");
  return other->shareGroup();
}

}  // namespace

Context::Context(const ContextOptions& options) : shared_(shareGroupFor(options)), options_(options) {
  shared_->members.push_back(this);
  pipeline_ = std::make_unique<raster::Pipeline>(options.threads);
  for (auto& g : genericCurrent_) g = {0, 0, 0, 1};
  initEvaluators();
  if (!options.glPixelStoreDefaults) pack_.alignment = unpack_.alignment = 1;
  createFramebuffer(250, 250, false);  // piglit's default window size
}

Context::~Context() {
  // The group's objects stay for its other contexts; a program that was current only here and
  // is flagged for deletion goes now.
  auto& members = shared_->members;
  members.erase(std::remove(members.begin(), members.end(), this), members.end());
  if (!shared_->hiddenTextures.empty()) releaseHiddenTextures();
  releaseHiddenObjects();
  if (ProgramObject* p = program(current_); p && p->deletePending && !programCurrentElsewhere(current_)) {
    const GLuint id = current_;
    current_ = 0;
    DeleteProgram(id);
  }
}

bool Context::holdObjectMemory(uint64_t held, uint64_t growth, const std::string& what) {
  if (shared_->memory.resize(held)) return true;
  record(GL_OUT_OF_MEMORY);
  messages_.push_back("error: " + memoryLimitMessage(what, growth));
  return false;
}

bool Context::holdMemory(uint64_t held, uint64_t growth, const std::string& what) {
  if (memory_.resize(held)) return true;
  record(GL_OUT_OF_MEMORY);
  messages_.push_back("error: " + memoryLimitMessage(what, growth));
  return false;
}

bool Context::reserveTransient(MemoryReservation* r, uint64_t bytes, const std::string& what) {
  if (r->resize(bytes)) return true;
  record(GL_OUT_OF_MEMORY);
  messages_.push_back("error: " + memoryLimitMessage(what, bytes));
  return false;
}

namespace {

constexpr int kMaxFramebufferSize = 16384;  // raster::Framebuffer's limit

// What a texture's levels hold (texels are expanded to RGBA floats).
uint64_t textureBytes(const builtins::Texture& t) {
  uint64_t n = 0;
  for (int f = 0; f < t.faces(); ++f)
    for (int l = 0; l < builtins::kMaxTextureLevels; ++l) n += t.level(f, l).texels.size() * sizeof(float);
  return n;
}

}  // namespace

void Context::createFramebuffer(int width, int height, bool floatColor) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width < 1 || height < 1 || width > kMaxFramebufferSize || height > kMaxFramebufferSize) {
    record(GL_INVALID_VALUE);
    messages_.push_back("error: a " + size + " framebuffer is outside 1.." +
                        std::to_string(kMaxFramebufferSize) + " in each direction");
    return;
  }
  // Colour (RGBA8 or RGBA32F) and packed depth/stencil, 4 bytes.
  const uint64_t bytes = uint64_t(width) * uint64_t(height) * ((floatColor ? 16 : 4) + 4);
  if (!holdMemory(memory_.bytes() - framebufferBytes_ + bytes, bytes, "a " + size + " framebuffer")) return;
  fb_.reset();
  fb_ = std::make_unique<raster::Framebuffer>(width, height,
                                              floatColor ? raster::ColorFormat::RGBA32F : raster::ColorFormat::RGBA8,
                                              1);
  framebufferBytes_ = bytes;
  draw_.viewport = {0, 0, width, height};
  draw_.scissor = {0, 0, width, height};
}

std::vector<std::string> Context::takeDeviceMessages() {
  std::vector<std::string> out;
  out.swap(messages_);
  return out;
}

GLenum Context::GetError() {
  VGPU_NOT_IN_BEGIN(0);
  GLenum e = error_;
  error_ = 0;
  return e;
}

void Context::setEnabled(GLenum cap, bool on) {
  switch (cap) {
    case GL_DEPTH_TEST: draw_.depthTest = on; return;
    case GL_BLEND: draw_.blend.enable = on; return;
    case GL_CULL_FACE: draw_.cullEnable = on; return;
    case GL_SCISSOR_TEST: draw_.scissorEnable = on; return;
    case GL_STENCIL_TEST: draw_.stencilTest = on; return;
    case GL_POLYGON_OFFSET_FILL: draw_.offsetFill = on; return;
    case GL_POLYGON_OFFSET_LINE: draw_.offsetLine = on; return;
    case GL_POLYGON_OFFSET_POINT: draw_.offsetPoint = on; return;
    case GL_DEPTH_CLAMP: draw_.depthClamp = on; return;
    case GL_COLOR_LOGIC_OP: draw_.logicOpEnable = on; return;
    case GL_VERTEX_PROGRAM_TWO_SIDE: vertexProgramTwoSide_ = on; return;
    case GL_LINE_SMOOTH: lineSmooth_ = on; return;
    case GL_LINE_STIPPLE: draw_.lineStipple = on; return;
    case GL_POLYGON_STIPPLE: draw_.polygonStipple = on; return;
    case GL_POLYGON_SMOOTH: polygonSmooth_ = on; return;
    case GL_DITHER: dither_ = on; return;
    case GL_MULTISAMPLE: draw_.multisample = on; return;
    case GL_SAMPLE_ALPHA_TO_COVERAGE: draw_.alphaToCoverage = on; return;
    case GL_SAMPLE_ALPHA_TO_ONE: draw_.alphaToOne = on; return;
    case GL_SAMPLE_COVERAGE: draw_.sampleCoverage = on; return;
    case GL_POINT_SPRITE:
      draw_.pointSprite = on;
      record(ff_.setEnabled(cap, on));
      return;
    default: break;
  }
  if (builtins::GLState::isCapability(cap)) return record(ff_.setEnabled(cap, on));
  if (isStoredCapability(cap)) {
    storedCaps_[cap] = on;
    return;
  }
  record(GL_INVALID_ENUM);
}


void Context::Viewport(GLint x, GLint y, GLsizei w, GLsizei h) {
  VGPU_COMPILED(Viewport(x, y, w, h));
  if (w < 0 || h < 0) return record(GL_INVALID_VALUE);
  draw_.viewport = {x, y, std::min(w, 16384), std::min(h, 16384)};
}

void Context::Scissor(GLint x, GLint y, GLsizei w, GLsizei h) {
  VGPU_COMPILED(Scissor(x, y, w, h));
  if (w < 0 || h < 0) return record(GL_INVALID_VALUE);
  draw_.scissor = {x, y, w, h};
}

void Context::DepthRange(GLdouble n, GLdouble f) {
  VGPU_COMPILED(DepthRange(n, f));
  draw_.depthNear = std::clamp(n, 0.0, 1.0);
  draw_.depthFar = std::clamp(f, 0.0, 1.0);
  record(ff_.DepthRange(n, f));
}

void Context::DepthFunc(GLenum func) {
  VGPU_COMPILED(DepthFunc(func));
  if (!isCompareFunc(func)) return record(GL_INVALID_ENUM);
  draw_.depthFunc = raster::CompareFunc(func);
}

void Context::ColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  VGPU_COMPILED(ColorMask(r, g, b, a));
  for (auto& m : draw_.colorMask) m = {r != 0, g != 0, b != 0, a != 0};
}

namespace {

// The faces glStencil*Separate's `face` names (none for a bad enum).
std::vector<raster::StencilFace*> stencilFaces(GLenum face, raster::DrawState& d) {
  switch (face) {
    case GL_FRONT: return {&d.stencilFront};
    case GL_BACK: return {&d.stencilBack};
    case GL_FRONT_AND_BACK: return {&d.stencilFront, &d.stencilBack};
    default: return {};
  }
}

}  // namespace

void Context::StencilFunc(GLenum func, GLint ref, GLuint mask) { StencilFuncSeparate(GL_FRONT_AND_BACK, func, ref, mask); }

void Context::StencilFuncSeparate(GLenum face, GLenum func, GLint ref, GLuint mask) {
  VGPU_COMPILED(StencilFuncSeparate(face, func, ref, mask));
  const auto faces = stencilFaces(face, draw_);
  if (faces.empty() || !isCompareFunc(func)) return record(GL_INVALID_ENUM);
  for (raster::StencilFace* f : faces) {
    f->func = raster::CompareFunc(func);
    f->ref = uint8_t(std::clamp(ref, 0, 255));
    f->valueMask = uint8_t(mask);
  }
}

void Context::StencilOp(GLenum sfail, GLenum dpfail, GLenum dppass) {
  StencilOpSeparate(GL_FRONT_AND_BACK, sfail, dpfail, dppass);
}

void Context::StencilOpSeparate(GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass) {
  VGPU_COMPILED(StencilOpSeparate(face, sfail, dpfail, dppass));
  const auto faces = stencilFaces(face, draw_);
  if (faces.empty() || !isStencilOp(sfail) || !isStencilOp(dpfail) || !isStencilOp(dppass))
    return record(GL_INVALID_ENUM);
  for (raster::StencilFace* f : faces) {
    f->sfail = raster::StencilOp(sfail);
    f->dpfail = raster::StencilOp(dpfail);
    f->dppass = raster::StencilOp(dppass);
  }
}

void Context::StencilMask(GLuint mask) { StencilMaskSeparate(GL_FRONT_AND_BACK, mask); }

void Context::StencilMaskSeparate(GLenum face, GLuint mask) {
  VGPU_COMPILED(StencilMaskSeparate(face, mask));
  const auto faces = stencilFaces(face, draw_);
  if (faces.empty()) return record(GL_INVALID_ENUM);
  for (raster::StencilFace* f : faces) f->writeMask = uint8_t(mask);
}

void Context::Clear(GLbitfield mask) {
  VGPU_COMPILED(Clear(mask));
  if (mask & ~GLbitfield(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT))
    return record(GL_INVALID_VALUE);
  raster::Framebuffer* target = drawTarget();
  if (!target) return record(GL_INVALID_FRAMEBUFFER_OPERATION);
  if (renderMode_ != GL_RENDER) return;  // selection and feedback write no pixels (as Mesa)
  const raster::Rect* scissor = draw_.scissorEnable ? &draw_.scissor : nullptr;
  if ((mask & GL_COLOR_BUFFER_BIT) && draw_.colorWrites) {
    bool m[4] = {draw_.colorMask[0][0], draw_.colorMask[0][1], draw_.colorMask[0][2], draw_.colorMask[0][3]};
    for (int i = 0; i < target->colorCount(); ++i) target->clearColor(i, clearColor_.data(), m, scissor);
  }
  if ((mask & GL_DEPTH_BUFFER_BIT) && draw_.depthWrite) target->clearDepth(clearDepth_, scissor);
  if (mask & GL_STENCIL_BUFFER_BIT)
    target->clearStencil(uint8_t(clearStencil_), draw_.stencilFront.writeMask, scissor);
  // A framebuffer object has no accumulation buffer.
  if ((mask & GL_ACCUM_BUFFER_BIT) && drawFbo_ == 0) clearAccumBuffer();
}

void Context::BlendFuncSeparate(GLenum srcRGB, GLenum dstRGB, GLenum srcAlpha, GLenum dstAlpha) {
  VGPU_COMPILED(BlendFuncSeparate(srcRGB, dstRGB, srcAlpha, dstAlpha));
  if (!isBlendFactor(srcRGB) || !isBlendFactor(dstRGB) || !isBlendFactor(srcAlpha) || !isBlendFactor(dstAlpha))
    return record(GL_INVALID_ENUM);
  draw_.blend.srcRGB = raster::BlendFactor(srcRGB);
  draw_.blend.dstRGB = raster::BlendFactor(dstRGB);
  draw_.blend.srcAlpha = raster::BlendFactor(srcAlpha);
  draw_.blend.dstAlpha = raster::BlendFactor(dstAlpha);
}

void Context::BlendEquationSeparate(GLenum modeRGB, GLenum modeAlpha) {
  VGPU_COMPILED(BlendEquationSeparate(modeRGB, modeAlpha));
  if (!isBlendEquation(modeRGB) || !isBlendEquation(modeAlpha)) return record(GL_INVALID_ENUM);
  draw_.blend.eqRGB = raster::BlendEquation(modeRGB);
  draw_.blend.eqAlpha = raster::BlendEquation(modeAlpha);
}

void Context::BlendColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  VGPU_COMPILED(BlendColor(r, g, b, a));
  draw_.blendColor = {clamp01(r), clamp01(g), clamp01(b), clamp01(a)};
}

void Context::LogicOp(GLenum op) {
  VGPU_COMPILED(LogicOp(op));
  if (op < GL_CLEAR || op > GL_SET) return record(GL_INVALID_ENUM);
  draw_.logicOp = raster::LogicOp(op);
}

void Context::CullFace(GLenum mode) {
  VGPU_COMPILED(CullFace(mode));
  if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK) return record(GL_INVALID_ENUM);
  draw_.cullFace = raster::Face(mode);
}

void Context::FrontFace(GLenum mode) {
  VGPU_COMPILED(FrontFace(mode));
  if (mode != GL_CW && mode != GL_CCW) return record(GL_INVALID_ENUM);
  draw_.frontFace = raster::FrontFace(mode);
}

void Context::PolygonMode(GLenum face, GLenum mode) {
  VGPU_COMPILED(PolygonMode(face, mode));
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return record(GL_INVALID_ENUM);
  if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) return record(GL_INVALID_ENUM);
  if (face != GL_BACK) draw_.polygonModeFront = raster::PolygonMode(mode);
  if (face != GL_FRONT) draw_.polygonModeBack = raster::PolygonMode(mode);
}

namespace {

// GL_INVALID_ENUM for a name that is no buffer, GL_INVALID_OPERATION for one the context lacks
// (right and auxiliary buffers), 0 for one it has (GL_NONE included).
GLenum checkColorBuffer(GLenum buffer) {
  switch (buffer) {
    case GL_NONE: case GL_FRONT: case GL_BACK: case GL_LEFT: case GL_FRONT_LEFT: case GL_BACK_LEFT:
    case GL_FRONT_AND_BACK:
      return 0;
    case GL_RIGHT: case GL_FRONT_RIGHT: case GL_BACK_RIGHT: case GL_AUX0: case GL_AUX1: case GL_AUX2: case GL_AUX3:
      return GL_INVALID_OPERATION;
    default: return GL_INVALID_ENUM;
  }
}

}  // namespace

void Context::DrawBuffer(GLenum buffer) {
  VGPU_COMPILED(DrawBuffer(buffer));
  if (drawFbo_ != 0) {
    // A framebuffer object's colour attachments (GL_ARB_framebuffer_object section 4.2.1).
    const int i = int(buffer) - GL_COLOR_ATTACHMENT0;
    if (buffer != GL_NONE && (i < 0 || i >= raster::kMaxColorAttachments))
      return record(checkColorBuffer(buffer) == GL_INVALID_ENUM ? GL_INVALID_ENUM : GL_INVALID_OPERATION);
    return DrawBuffers(1, &buffer);
  }
  if (GLenum e = checkColorBuffer(buffer)) {
    const int i = int(buffer) - GL_COLOR_ATTACHMENT0;
    return record(i >= 0 && i < raster::kMaxColorAttachments ? GL_INVALID_OPERATION : e);
  }
  drawBuffer_ = buffer;
  updateColorWrites();
}

void Context::ReadBuffer(GLenum buffer) {
  VGPU_NOT_IN_BEGIN();
  if (readFbo_ != 0) {
    const int i = int(buffer) - GL_COLOR_ATTACHMENT0;
    if (buffer != GL_NONE && (i < 0 || i >= raster::kMaxColorAttachments))
      return record(checkColorBuffer(buffer) == GL_INVALID_ENUM ? GL_INVALID_ENUM : GL_INVALID_OPERATION);
    if (readFbo_ == drawFbo_) releaseSurface();
    framebuffers_[readFbo_].readBuffer = buffer;
    return;
  }
  if (GLenum e = checkColorBuffer(buffer)) {
    const int i = int(buffer) - GL_COLOR_ATTACHMENT0;
    return record(i >= 0 && i < raster::kMaxColorAttachments ? GL_INVALID_OPERATION : e);
  }
  if (buffer == GL_NONE || buffer == GL_FRONT_AND_BACK) return record(GL_INVALID_OPERATION);
  readBuffer_ = buffer;
}

void Context::PolygonOffset(GLfloat factor, GLfloat units) {
  VGPU_COMPILED(PolygonOffset(factor, units));
  draw_.offsetFactor = factor;
  draw_.offsetUnits = units;
}

void Context::SampleCoverage(GLfloat value, GLboolean invert) {
  VGPU_COMPILED(SampleCoverage(value, invert));
  draw_.sampleCoverageValue = std::isnan(value) ? 0.0f : std::clamp(value, 0.0f, 1.0f);
  draw_.sampleCoverageInvert = invert != GL_FALSE;
}

void Context::PointSize(GLfloat size) {
  VGPU_COMPILED(PointSize(size));
  if (!(size > 0)) return record(GL_INVALID_VALUE);
  draw_.pointSize = size;
  record(ff_.PointSize(size));
}

void Context::LineWidth(GLfloat width) {
  VGPU_COMPILED(LineWidth(width));
  if (!(width > 0)) return record(GL_INVALID_VALUE);
  draw_.lineWidth = width;
}

void Context::ProvokingVertex(GLenum mode) {
  VGPU_COMPILED(ProvokingVertex(mode));
  if (mode != GL_FIRST_VERTEX_CONVENTION && mode != GL_LAST_VERTEX_CONVENTION) return record(GL_INVALID_ENUM);
  draw_.provoking = raster::ProvokingVertex(mode);
}

void Context::Hint(GLenum target, GLenum mode) {
  VGPU_COMPILED(Hint(target, mode));
  if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE) return record(GL_INVALID_ENUM);
  switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: hints_[0] = mode; break;
    case GL_POINT_SMOOTH_HINT: hints_[1] = mode; break;
    case GL_LINE_SMOOTH_HINT: hints_[2] = mode; break;
    case GL_POLYGON_SMOOTH_HINT: hints_[3] = mode; break;
    case GL_FOG_HINT: hints_[4] = mode; break;
    case GL_GENERATE_MIPMAP_HINT: hints_[5] = mode; break;
    case GL_FRAGMENT_SHADER_DERIVATIVE_HINT: hints_[6] = mode; break;
    case GL_TEXTURE_COMPRESSION_HINT: hints_[7] = mode; break;
    default: record(GL_INVALID_ENUM);
  }
}

void Context::PointParameterfv(GLenum pname, const GLfloat* params) {
  if (!params) return record(GL_INVALID_VALUE);
  std::array<GLfloat, 3> p{params[0], 0, 0};
  if (pname == GL_POINT_DISTANCE_ATTENUATION) p = {params[0], params[1], params[2]};
  VGPU_COMPILED(PointParameterfv(pname, p.data()));
  record(ff_.PointParameterfv(pname, p.data()));
  if (pname == GL_POINT_SPRITE_COORD_ORIGIN && (enumFromFloat(p[0]) == GL_LOWER_LEFT || enumFromFloat(p[0]) == GL_UPPER_LEFT))
    draw_.pointSpriteOrigin = raster::PointSpriteOrigin(enumFromFloat(p[0]));
}

// --- buffers and vertex arrays ----------------------------------------------

GLuint Context::GenBuffer() {
  VGPU_NOT_IN_BEGIN(0);
  GLuint id = nextName_++;
  buffers_[id];
  return id;
}

GLuint* Context::bufferBinding(GLenum target) {
  switch (target) {
    case GL_ARRAY_BUFFER: return &arrayBuffer_;
    case GL_ELEMENT_ARRAY_BUFFER: return &elementBuffer_;
    case GL_PIXEL_PACK_BUFFER: return &pixelPackBuffer_;
    case GL_PIXEL_UNPACK_BUFFER: return &pixelUnpackBuffer_;
    default: return nullptr;
  }
}

GLuint Context::boundBufferName(GLenum target) const {
  GLuint* b = const_cast<Context*>(this)->bufferBinding(target);
  return b ? *b : 0;
}

std::vector<uint8_t>* Context::boundBuffer(GLenum target) {
  GLuint id = boundBufferName(target);
  if (!id) return nullptr;
  auto it = buffers_.find(id);
  return it == buffers_.end() ? nullptr : &it->second;
}

void Context::BindBuffer(GLenum target, GLuint buffer) {
  VGPU_NOT_IN_BEGIN();
  GLuint* binding = bufferBinding(target);
  if (!binding) return record(GL_INVALID_ENUM);
  if (buffer) buffers_[buffer];  // glBindBuffer creates the object
  *binding = buffer;
  releaseHiddenObjects();  // the binding replaced may have been a deleted buffer's last use
}

void Context::BufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
  VGPU_NOT_IN_BEGIN();
  if (!bufferBinding(target)) return record(GL_INVALID_ENUM);
  if (size < 0) return record(GL_INVALID_VALUE);
  std::vector<uint8_t>* b = boundBuffer(target);
  if (!b) return record(GL_INVALID_OPERATION);
  // Respecifying a mapped buffer unmaps it (GL 2.1 section 2.9).
  BufferState& state = bufferState_[boundBufferName(target)];
  state.mapAccess = 0;
  state.usage = usage;
  const uint64_t held = objectMemory().bytes() - b->size();
  if (!holdObjectMemory(held + uint64_t(size), uint64_t(size), "a buffer of " + std::to_string(size) + " bytes")) return;
  std::vector<uint8_t>().swap(*b);
  b->assign(size_t(size), 0);
  if (data && size) std::memcpy(b->data(), data, size_t(size));
}

std::vector<uint8_t>* Context::bufferRange(GLenum target, GLintptr offset, GLsizeiptr size) {
  if (!bufferBinding(target)) {
    record(GL_INVALID_ENUM);
    return nullptr;
  }
  std::vector<uint8_t>* b = boundBuffer(target);
  if (!b) {
    record(GL_INVALID_OPERATION);
    return nullptr;
  }
  if (offset < 0 || size < 0 || size_t(size) > b->size() || size_t(offset) > b->size() - size_t(size)) {
    record(GL_INVALID_VALUE);
    return nullptr;
  }
  return bufferMapped(target) ? nullptr : b;
}

void Context::BufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) {
  VGPU_NOT_IN_BEGIN();
  std::vector<uint8_t>* b = bufferRange(target, offset, size);
  if (b && size && data) std::memcpy(b->data() + offset, data, size_t(size));
}

void Context::DeleteBuffer(GLuint buffer) {
  VGPU_NOT_IN_BEGIN();
  if (arrayBuffer_ == buffer) arrayBuffer_ = 0;
  if (elementBuffer_ == buffer) elementBuffer_ = 0;
  if (pixelPackBuffer_ == buffer) pixelPackBuffer_ = 0;
  if (pixelUnpackBuffer_ == buffer) pixelUnpackBuffer_ = 0;
  auto it = buffers_.find(buffer);
  if (it == buffers_.end()) return;
  // Bound or named by an array in another context of the group: it stays there (share_group.cpp).
  if (!hideBufferIfUsedElsewhere(buffer)) {
    objectMemory().resize(objectMemory().bytes() - it->second.size());
    buffers_.erase(it);
    bufferState_.erase(buffer);
  }
  releaseHiddenObjects();
}

namespace {

bool isAttribType(GLenum t) {
  switch (t) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_INT:
    case GL_UNSIGNED_INT: case GL_FLOAT: case GL_DOUBLE: return true;
    default: return false;
  }
}

}  // namespace

void Context::VertexAttribPointer(GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride,
                                  const void* pointer) {
  VGPU_NOT_IN_BEGIN();
  if (index >= generic_.size() || size < 1 || size > 4 || stride < 0) return record(GL_INVALID_VALUE);
  if (!isAttribType(type)) return record(GL_INVALID_ENUM);
  AttribArray& a = generic_[index];
  a.size = size;
  a.type = type;
  a.normalized = normalized != 0;
  a.stride = stride;
  a.pointer = pointer;
  a.buffer = arrayBuffer_;
  releaseHiddenObjects();
}

void Context::EnableVertexAttribArray(GLuint index) {
  VGPU_NOT_IN_BEGIN();
  if (index >= generic_.size()) return record(GL_INVALID_VALUE);
  generic_[index].enabled = true;
}

void Context::DisableVertexAttribArray(GLuint index) {
  VGPU_NOT_IN_BEGIN();
  if (index >= generic_.size()) return record(GL_INVALID_VALUE);
  generic_[index].enabled = false;
}

void Context::VertexAttrib4fv(GLuint index, const GLfloat* values) {
  if (!values) return record(GL_INVALID_VALUE);
  const std::array<GLfloat, 4> v{values[0], values[1], values[2], values[3]};
  VGPU_COMPILED_IN_BEGIN(VertexAttrib4fv(index, v.data()));
  // Generic attribute 0 is the vertex position: between Begin and End it emits a vertex.
  if (index == 0 && inBegin_) return Vertex4f(v[0], v[1], v[2], v[3]);
  if (index >= generic_.size()) return record(GL_INVALID_VALUE);
  genericCurrent_[index] = v;
}

void Context::LegacyArrayPointer(GLenum array, GLint size, GLenum type, GLsizei stride, const void* pointer) {
  VGPU_NOT_IN_BEGIN();
  AttribArray* a = nullptr;
  bool normalized = false;
  switch (array) {
    case GL_VERTEX_ARRAY: a = &vertexArray_; break;
    case GL_NORMAL_ARRAY: a = &normalArray_; size = 3; normalized = true; break;
    case GL_COLOR_ARRAY: a = &colorArray_; normalized = true; break;
    case GL_SECONDARY_COLOR_ARRAY: a = &secondaryColorArray_; normalized = true; break;
    case GL_FOG_COORD_ARRAY: a = &fogCoordArray_; size = 1; break;
    case GL_TEXTURE_COORD_ARRAY: a = &texCoordArrays_[size_t(clientActiveTexture_)]; break;
    case GL_EDGE_FLAG_ARRAY: a = &edgeFlagArray_; size = 1; break;
    case GL_INDEX_ARRAY: a = &indexArray_; size = 1; break;
    default: return record(GL_INVALID_ENUM);
  }
  if (size < 1 || size > 4 || stride < 0) return record(GL_INVALID_VALUE);
  if (!isAttribType(type)) return record(GL_INVALID_ENUM);
  a->size = size;
  a->type = type;
  a->normalized = normalized && type != GL_FLOAT && type != GL_DOUBLE;
  a->stride = stride;
  a->pointer = pointer;
  a->buffer = arrayBuffer_;
  releaseHiddenObjects();
}

void Context::EnableClientState(GLenum array) {
  VGPU_NOT_IN_BEGIN();
  switch (array) {
    case GL_VERTEX_ARRAY: vertexArray_.enabled = true; return;
    case GL_NORMAL_ARRAY: normalArray_.enabled = true; return;
    case GL_COLOR_ARRAY: colorArray_.enabled = true; return;
    case GL_SECONDARY_COLOR_ARRAY: secondaryColorArray_.enabled = true; return;
    case GL_FOG_COORD_ARRAY: fogCoordArray_.enabled = true; return;
    case GL_TEXTURE_COORD_ARRAY: texCoordArrays_[size_t(clientActiveTexture_)].enabled = true; return;
    case GL_EDGE_FLAG_ARRAY: edgeFlagArray_.enabled = true; return;
    case GL_INDEX_ARRAY: indexArray_.enabled = true; return;
    default: record(GL_INVALID_ENUM);
  }
}

void Context::DisableClientState(GLenum array) {
  VGPU_NOT_IN_BEGIN();
  switch (array) {
    case GL_VERTEX_ARRAY: vertexArray_.enabled = false; return;
    case GL_NORMAL_ARRAY: normalArray_.enabled = false; return;
    case GL_COLOR_ARRAY: colorArray_.enabled = false; return;
    case GL_SECONDARY_COLOR_ARRAY: secondaryColorArray_.enabled = false; return;
    case GL_FOG_COORD_ARRAY: fogCoordArray_.enabled = false; return;
    case GL_TEXTURE_COORD_ARRAY: texCoordArrays_[size_t(clientActiveTexture_)].enabled = false; return;
    case GL_EDGE_FLAG_ARRAY: edgeFlagArray_.enabled = false; return;
    case GL_INDEX_ARRAY: indexArray_.enabled = false; return;
    default: record(GL_INVALID_ENUM);
  }
}

void Context::ClientActiveTexture(GLenum texture) {
  VGPU_NOT_IN_BEGIN();
  int unit = int(texture) - GL_TEXTURE0;
  if (unit < 0 || unit >= builtins::kMaxTextureUnits) return record(GL_INVALID_ENUM);
  clientActiveTexture_ = unit;
}

// --- textures -----------------------------------------------------------------

GLuint Context::GenTexture() {
  VGPU_NOT_IN_BEGIN(0);
  return nextName_++;
}

void Context::DeleteTexture(GLuint texture) {
  VGPU_NOT_IN_BEGIN();
  if (!texture) return;
  for (auto& u : units_)
    for (GLuint* b : {&u.tex1D, &u.tex2D, &u.tex3D, &u.texCube})
      if (*b == texture) *b = 0;
  auto it = textures_.find(texture);
  if (it == textures_.end()) return;
  detachFromBoundFramebuffers(GL_TEXTURE, texture);
  // Bound or attached in another context of the group: the object stays there (GL 2.1 appendix
  // D) under a hidden name, and `texture` is free.
  bool usedElsewhere = false;
  for (const Context* c : shared_->members) usedElsewhere = usedElsewhere || (c != this && c->textureUsedBy(texture));
  if (usedElsewhere) {
    const GLuint hidden = shared_->nextHiddenName++;
    shared_->hiddenTextures[hidden] = texture;
    for (Context* c : shared_->members) c->renameTexture(texture, hidden);
    textures_[hidden] = std::move(it->second);
    textures_.erase(texture);
    return;
  }
  objectMemory().resize(objectMemory().bytes() - textureBytes(*it->second));
  textures_.erase(it);
  releaseHiddenTextures();
}

bool Context::textureUsedBy(GLuint name) const {
  for (const TextureUnitBinding& u : units_)
    if (u.tex1D == name || u.tex2D == name || u.tex3D == name || u.texCube == name) return true;
  for (const auto& [id, f] : framebuffers_) {
    for (const FramebufferAttachment& a : f.color)
      if (a.type == GL_TEXTURE && a.name == name) return true;
    if ((f.depth.type == GL_TEXTURE && f.depth.name == name) || (f.stencil.type == GL_TEXTURE && f.stencil.name == name))
      return true;
  }
  return attribStackNames(name);
}

void Context::renameTexture(GLuint from, GLuint to) {
  for (TextureUnitBinding& u : units_)
    for (GLuint* b : {&u.tex1D, &u.tex2D, &u.tex3D, &u.texCube})
      if (*b == from) *b = to;
  for (auto& [id, f] : framebuffers_) {
    for (FramebufferAttachment& a : f.color)
      if (a.type == GL_TEXTURE && a.name == from) a.name = to;
    for (FramebufferAttachment* a : {&f.depth, &f.stencil})
      if (a->type == GL_TEXTURE && a->name == from) a->name = to;
  }
  renameInAttribStack(from, to);
}

void Context::releaseHiddenTextures() {
  auto& hidden = shared_->hiddenTextures;
  for (auto h = hidden.begin(); h != hidden.end();) {
    bool used = false;
    for (const Context* c : shared_->members) used = used || c->textureUsedBy(h->first);
    auto it = textures_.find(h->first);
    if (used && it != textures_.end()) {
      ++h;
      continue;
    }
    if (it != textures_.end()) {
      objectMemory().resize(objectMemory().bytes() - textureBytes(*it->second));
      textures_.erase(it);
    }
    h = hidden.erase(h);
  }
}

GLuint Context::publicTextureName(GLuint name) const {
  auto it = shared_->hiddenTextures.find(name);
  return it == shared_->hiddenTextures.end() ? name : it->second;
}

void Context::ActiveTexture(GLenum unit) {
  VGPU_COMPILED(ActiveTexture(unit));
  int i = int(unit) - GL_TEXTURE0;
  if (i < 0 || i >= int(units_.size())) return record(GL_INVALID_ENUM);
  activeUnit_ = i;
  // Fixed-function state exists for the first kMaxTextureUnits units only.
  if (i < builtins::kMaxTextureUnits) record(ff_.ActiveTexture(unit));
}

GLuint* Context::bindingFor(GLenum target) {
  TextureUnitBinding& u = units_[size_t(activeUnit_)];
  switch (target) {
    case GL_TEXTURE_1D: return &u.tex1D;
    case GL_TEXTURE_2D: return &u.tex2D;
    case GL_TEXTURE_3D: return &u.tex3D;
    case GL_TEXTURE_CUBE_MAP: return &u.texCube;
    default: return nullptr;
  }
}

void Context::BindTexture(GLenum target, GLuint texture) {
  VGPU_COMPILED(BindTexture(target, texture));
  GLuint* binding = bindingFor(target);
  if (!binding) return record(GL_INVALID_ENUM);
  if (texture) {
    auto it = textures_.find(texture);
    if (it == textures_.end()) {
      textures_[texture] = std::make_unique<builtins::Texture>(target);
    } else if (it->second->target() != target) {
      return record(GL_INVALID_OPERATION);
    }
  }
  const GLuint old = *binding;
  *binding = texture;
  if (old >= SharedObjects::kHiddenNames) releaseHiddenTextures();
}

builtins::Texture* Context::textureFor(GLenum target, bool* isCubeFace) {
  GLenum base = target;
  if (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) base = GL_TEXTURE_CUBE_MAP;
  if (isCubeFace) *isCubeFace = base != target;
  GLuint* binding = bindingFor(base);
  if (!binding) return nullptr;
  if (*binding == 0) {
    auto& def = defaultTextures_[base];
    if (!def) def = std::make_unique<builtins::Texture>(base);
    return def.get();
  }
  auto it = textures_.find(*binding);
  return it == textures_.end() ? nullptr : it->second.get();
}

GLuint Context::textureName(int unit, GLenum target) const {
  if (unit < 0 || size_t(unit) >= units_.size()) return 0;
  const TextureUnitBinding& u = units_[size_t(unit)];
  switch (target) {
    case GL_TEXTURE_1D: return u.tex1D;
    case GL_TEXTURE_2D: return u.tex2D;
    case GL_TEXTURE_3D: return u.tex3D;
    case GL_TEXTURE_CUBE_MAP: return u.texCube;
    default: return 0;
  }
}

const builtins::Texture* Context::boundTexture(int unit, GLenum target) const {
  if (unit < 0 || unit >= int(units_.size())) return nullptr;
  const GLuint id = textureName(unit, target);
  if (id == 0) {
    auto it = defaultTextures_.find(target);
    return it == defaultTextures_.end() ? nullptr : it->second.get();
  }
  auto it = textures_.find(id);
  return it == textures_.end() ? nullptr : it->second.get();
}

bool Context::isProxyTarget(GLenum target) {
  return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_3D ||
         target == GL_PROXY_TEXTURE_CUBE_MAP;
}

void Context::proxyImage(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height,
                         GLsizei depth, GLint border) {
  // GL 2.1 section 3.8.1: a proxy image checks what a real one would and, when it could not be
  // created, sets its level state to zero instead of generating an error.
  builtins::InternalFormat f;
  const bool threeD = target == GL_PROXY_TEXTURE_3D;
  const int maxLevels = threeD ? builtins::kMax3DTextureLevels : builtins::kMaxTextureLevels;
  if (level < 0 || level >= maxLevels) return record(GL_INVALID_VALUE);
  if (!builtins::lookupInternalFormat(internalFormat, &f)) return record(GL_INVALID_VALUE);
  if (width < 0 || height < 0 || depth < 0 || (border != 0 && border != 1)) return record(GL_INVALID_VALUE);
  ProxyLevel& p = proxies_[target][size_t(level)];
  const int64_t maxSize = int64_t(threeD ? 2048 : 16384) >> level;
  const bool oneD = target == GL_PROXY_TEXTURE_1D;
  const int64_t w = width - 2 * border, h = oneD ? 1 : height - 2 * border, d = threeD ? depth - 2 * border : 1;
  // Each texel is stored as four floats: refuse images over 4 GiB as too large to allocate.
  const bool fits = w >= 0 && h >= 0 && d >= 0 && w <= maxSize && h <= maxSize && d <= maxSize &&
                    (target != GL_PROXY_TEXTURE_CUBE_MAP || w == h) && w * h * std::max<int64_t>(d, 1) * 16 < (int64_t(1) << 32);
  if (!fits) {
    p = ProxyLevel{};
    return;
  }
  p.width = GLint(w), p.height = GLint(h), p.depth = GLint(d);
  p.internalFormat = GLenum(builtins::reportedInternalFormat(internalFormat, f));
  p.format = f;
}

void Context::TexImage(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height,
                       GLsizei depth, GLint border, GLenum format, GLenum type, const void* pixels) {
  if (recordingList() && !isProxyTarget(target)) {
    // The image is unpacked when the list is compiled: keep its bytes and the unpack state.
    std::vector<uint8_t> bytes;
    if (width > 0 && height > 0 && depth > 0 && checkFormatType(format, type) == 0) {
      const size_t span = imageSpan(unpack_, format, type, width, height, depth);
      bool failed = false;
      pixels = pixelBufferRange(GL_PIXEL_UNPACK_BUFFER, pixels, span, &failed);
      if (pixels) bytes.assign(static_cast<const uint8_t*>(pixels), static_cast<const uint8_t*>(pixels) + span);
    }
    const PixelStoreState store = unpack_;
    const bool none = !pixels;
    listSave([=, bytes = std::move(bytes)](Context& c) {
      c.texImageWith(store, target, level, internalFormat, width, height, depth, border, format, type,
                     none ? nullptr : bytes.data());
    });
    return;
  }
  if (!inBegin_ && !isProxyTarget(target) && width > 0 && height > 0 && depth > 0 &&
      checkFormatType(format, type) == 0) {
    bool failed = false;
    pixels = pixelBufferRange(GL_PIXEL_UNPACK_BUFFER, pixels, imageSpan(unpack_, format, type, width, height, depth),
                              &failed);
    if (failed) return;
  }
  texImageWith(unpack_, target, level, internalFormat, width, height, depth, border, format, type, pixels);
}

void Context::texImageWith(const PixelStoreState& store, GLenum target, GLint level, GLint internalFormat,
                           GLsizei width, GLsizei height, GLsizei depth, GLint border, GLenum format, GLenum type,
                           const void* pixels) {
  if (inBegin_) return record(GL_INVALID_OPERATION);
  if (isProxyTarget(target)) return proxyImage(target, level, internalFormat, width, height, depth, border);
  releaseSurface();  // the image may be attached to the framebuffer drawn to
  bool face = false;
  builtins::Texture* t = textureFor(target, &face);
  if (!t) return record(GL_INVALID_ENUM);
  // With a pixel transfer (scale, bias, GL_MAP_COLOR) the image is unpacked and transferred here
  // first, into tight floats.
  std::vector<float> transferred;
  PixelStoreState tight;
  tight.alignment = 1;
  const bool hasTransfer = transferTexImage(store, &format, &type, width, height, depth, pixels, &transferred);
  if (hasTransfer) pixels = transferred.data();
  const PixelStoreState& layout = hasTransfer ? tight : store;
  const builtins::PixelUnpack unpack = unpackOf(layout);
  // The skips move the start of the image (GL 2.1 section 3.6.4).
  if (pixels && width > 0 && height > 0 && checkFormatType(format, type) == 0)
    pixels = static_cast<const uint8_t*>(pixels) + addressOf(layout, format, type, width, height).start;
  // The image is converted to RGBA floats (16 bytes a texel; a border one is copied once more)
  // that become the level. Sizes past GL_MAX_TEXTURE_SIZE are refused by the texture
  // (GL_INVALID_VALUE) before anything is allocated.
  const uint64_t before = textureBytes(*t);
  MemoryReservation conversion;
  if (width > 0 && height > 0 && depth > 0 && width <= 16386 && height <= 16386 && depth <= 16386) {
    const uint64_t image = uint64_t(width) * uint64_t(height) * uint64_t(depth) * 16 * (border ? 2 : 1);
    if (!reserveTransient(&conversion, image, "a " + std::to_string(width) + "x" + std::to_string(height) + "x" +
                                                   std::to_string(depth) + " texture image"))
      return;
    record(t->image(target, level, internalFormat, width, height, depth, border, format, type, pixels, unpack));
  } else {
    record(t->image(target, level, internalFormat, width, height, depth, border, format, type, pixels, unpack));
  }
  conversion.resize(0);  // the converted image became the level
  objectMemory().resize(objectMemory().bytes() - before + textureBytes(*t));
}

void Context::TexParameteri(GLenum target, GLenum pname, GLint param) {
  VGPU_COMPILED(TexParameteri(target, pname, param));
  builtins::Texture* t = textureFor(target);
  if (!t || target != t->target()) return record(GL_INVALID_ENUM);
  record(t->parameteri(pname, param));
}

void Context::TexParameterfv(GLenum target, GLenum pname, const GLfloat* values) {
  if (!values) return record(GL_INVALID_VALUE);
  std::array<GLfloat, 4> params{values[0], 0, 0, 0};
  if (pname == GL_TEXTURE_BORDER_COLOR) params = {values[0], values[1], values[2], values[3]};
  VGPU_COMPILED(TexParameterfv(target, pname, params.data()));
  builtins::Texture* t = textureFor(target);
  if (!t || target != t->target()) return record(GL_INVALID_ENUM);
  record(t->parameterfv(pname, params.data()));
}

void Context::GenerateMipmap(GLenum target) {
  VGPU_COMPILED(GenerateMipmap(target));
  builtins::Texture* t = textureFor(target);
  if (!t || target != t->target()) return record(GL_INVALID_ENUM);
  releaseSurface();  // the base level may be drawn to
  // The levels below the base one take at most what the base level does (a third for 2D).
  const uint64_t before = textureBytes(*t);
  MemoryReservation levels;
  if (!reserveTransient(&levels, before, "the mipmaps of a texture of " + std::to_string(before >> 20) + " MiB")) return;
  record(t->generateMipmap());
  levels.resize(0);
  objectMemory().resize(objectMemory().bytes() - before + textureBytes(*t));
}

// --- queries ------------------------------------------------------------------

std::string Context::GetString(GLenum name) {
  VGPU_NOT_IN_BEGIN("");
  switch (name) {
    case GL_VENDOR: return "vgpu";
    case GL_RENDERER: return "vgpu (software SPIR-V interpreter)";
    case GL_VERSION: return "2.1 vgpu";
    case GL_SHADING_LANGUAGE_VERSION: return "1.20";
    case GL_EXTENSIONS:
      return "GL_ARB_texture_non_power_of_two GL_ARB_draw_buffers GL_ARB_texture_mirrored_repeat "
             "GL_ARB_texture_border_clamp GL_ARB_depth_texture GL_ARB_shadow GL_ARB_point_sprite "
             "GL_EXT_blend_minmax GL_EXT_blend_subtract GL_EXT_blend_color GL_EXT_blend_func_separate "
             "GL_EXT_blend_equation_separate GL_EXT_stencil_wrap GL_EXT_secondary_color GL_EXT_fog_coord "
             "GL_ARB_depth_clamp GL_EXT_provoking_vertex GL_ARB_texture_float GL_ARB_framebuffer_object "
             "GL_EXT_framebuffer_object GL_EXT_framebuffer_blit GL_EXT_framebuffer_multisample GL_ARB_multisample "
             "GL_ARB_vertex_buffer_object GL_ARB_occlusion_query GL_EXT_texture_object GL_ARB_pixel_buffer_object "
             "GL_EXT_pixel_buffer_object GL_EXT_texture_sRGB";
    default: record(GL_INVALID_ENUM); return "";
  }
}

}  // namespace vgpu::ctx
