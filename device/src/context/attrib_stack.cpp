// glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib (GL 2.1 section 6.1.14):
// a push saves the context's state whole; a pop puts back the groups its mask named, per
// the "attribute" column of the state tables (6.5-6.36). glPixelStore lives here too, as
// the client pixel-store group.
#include <algorithm>

#include "context.h"

namespace vgpu::ctx {

struct TextureSnapshot {
  GLuint id = 0;
  builtins::SamplerState sampler;
};

struct AttribSnapshot {
  GLbitfield mask = 0;
  builtins::GLState ff;
  raster::DrawState draw;
  std::array<float, 4> clearColor{};
  GLenum drawBuffer = GL_FRONT;
  // GL_READ_BUFFER (the pixel group, GL 2.1 table 6.29): the window's, and the bound read
  // framebuffer object's when one was bound.
  GLenum readBuffer = GL_FRONT, objectReadBuffer = GL_NONE;
  GLuint readFramebuffer = 0;
  double clearDepth = 1;
  GLint clearStencil = 0;
  bool lineSmooth = false, polygonSmooth = false, dither = true, vertexProgramTwoSide = false;
  std::array<GLenum, 8> hints{};
  std::map<GLenum, bool> storedCaps;
  int activeUnit = 0;
  std::array<std::array<TextureSnapshot, 4>, 32> textures;  // unit x (1D, 2D, 3D, cube)
  GLuint listBase = 0;
  bool edgeFlag = true;
  RasterPosState rasterPos;
  PixelTransferState transfer;
  EvalGrid grid1, grid2;
  std::array<float, 4> accumClear{};
  float currentIndex = 1, clearIndex = 0;
  GLuint indexMask = ~0u;
};

struct ClientAttribSnapshot {
  GLbitfield mask = 0;
  PixelStoreState pack, unpack;
  AttribArray vertex, normal, color, secondaryColor, fogCoord, edgeFlag, index;
  std::array<AttribArray, builtins::kMaxTextureUnits> texCoords;
  std::array<AttribArray, 16> generic;
  int clientActiveTexture = 0;
  GLuint arrayBuffer = 0, elementBuffer = 0;
  GLuint pixelPackBuffer = 0, pixelUnpackBuffer = 0;  // GL_CLIENT_PIXEL_STORE_BIT, as the pixel store
};

namespace {

constexpr GLenum kTargets[4] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};

GLuint* bindingOf(TextureUnitBinding& u, int target) {
  GLuint* b[4] = {&u.tex1D, &u.tex2D, &u.tex3D, &u.texCube};
  return b[target];
}

// Puts a texture object's parameters back (GL_TEXTURE_BIT saves those of the bound objects).
void restoreSampler(builtins::Texture& t, const builtins::SamplerState& s) {
  auto f = [&t](GLenum pname, float v) {
    float p[4] = {v, 0, 0, 0};
    t.parameterfv(pname, p);
  };
  f(GL_TEXTURE_MIN_FILTER, float(s.minFilter));
  f(GL_TEXTURE_MAG_FILTER, float(s.magFilter));
  f(GL_TEXTURE_WRAP_S, float(s.wrapS));
  f(GL_TEXTURE_WRAP_T, float(s.wrapT));
  f(GL_TEXTURE_WRAP_R, float(s.wrapR));
  const float border[4] = {s.borderColor.r, s.borderColor.g, s.borderColor.b, s.borderColor.a};
  t.parameterfv(GL_TEXTURE_BORDER_COLOR, border);
  f(GL_TEXTURE_MIN_LOD, s.minLod);
  f(GL_TEXTURE_MAX_LOD, s.maxLod);
  f(GL_TEXTURE_LOD_BIAS, s.lodBias);
  t.parameteri(GL_TEXTURE_BASE_LEVEL, s.baseLevel);
  t.parameteri(GL_TEXTURE_MAX_LEVEL, s.maxLevel);
  f(GL_TEXTURE_COMPARE_MODE, float(s.compareMode));
  f(GL_TEXTURE_COMPARE_FUNC, float(s.compareFunc));
  f(GL_DEPTH_TEXTURE_MODE, float(s.depthMode));
  f(GL_GENERATE_MIPMAP, s.generateMipmap ? 1.0f : 0.0f);
}

}  // namespace

void Context::PushAttrib(GLbitfield mask) {
  VGPU_COMPILED(PushAttrib(mask));
  if (attribStack_.size() >= size_t(kMaxAttribStackDepth)) return record(GL_STACK_OVERFLOW);
  auto s = std::make_shared<AttribSnapshot>();
  s->mask = mask;
  s->ff = ff_;
  s->draw = draw_;
  s->clearColor = clearColor_;
  s->drawBuffer = drawBuffer_;
  s->readBuffer = readBuffer_;
  s->readFramebuffer = readFbo_;
  if (readFbo_) s->objectReadBuffer = framebuffers_[readFbo_].readBuffer;
  s->clearDepth = clearDepth_;
  s->clearStencil = clearStencil_;
  s->lineSmooth = lineSmooth_, s->polygonSmooth = polygonSmooth_, s->dither = dither_;
  s->vertexProgramTwoSide = vertexProgramTwoSide_;
  s->hints = hints_;
  s->storedCaps = storedCaps_;
  s->activeUnit = activeUnit_;
  if (mask & GL_TEXTURE_BIT) {
    for (size_t u = 0; u < units_.size(); ++u)
      for (int t = 0; t < 4; ++t) {
        TextureSnapshot& snap = s->textures[u][size_t(t)];
        snap.id = *bindingOf(units_[u], t);
        const builtins::Texture* tex = boundTexture(int(u), kTargets[t]);
        if (tex) snap.sampler = tex->sampler();
      }
  }
  s->listBase = listBase_;
  s->edgeFlag = edgeFlag_;
  s->rasterPos = rasterPos_;
  s->transfer = transfer_;
  s->grid1 = grid1_, s->grid2 = grid2_;
  s->accumClear = accumClear_;
  s->currentIndex = currentIndex_, s->clearIndex = clearIndex_, s->indexMask = indexMask_;
  attribStack_.push_back(std::move(s));
}

void Context::PopAttrib() {
  VGPU_COMPILED(PopAttrib());
  if (attribStack_.empty()) return record(GL_STACK_UNDERFLOW);
  std::shared_ptr<AttribSnapshot> s = std::move(attribStack_.back());
  attribStack_.pop_back();
  const GLbitfield m = s->mask;
  const raster::DrawState& d = s->draw;
  ff_.restoreAttribs(s->ff, m);
  if (m & GL_CURRENT_BIT) {
    currentIndex_ = s->currentIndex;
    edgeFlag_ = s->edgeFlag;
    rasterPos_ = s->rasterPos;
  }
  // (The pixel maps belong to no attribute group in the GL 2.1 state tables.)
  if (m & GL_PIXEL_MODE_BIT) {
    transfer_ = s->transfer;
    readBuffer_ = s->readBuffer;
    // A framebuffer object's read buffer comes back when that object is still the one bound.
    auto f = framebuffers_.find(s->readFramebuffer);
    if (s->readFramebuffer && s->readFramebuffer == readFbo_ && f != framebuffers_.end() &&
        f->second.readBuffer != s->objectReadBuffer) {
      if (readFbo_ == drawFbo_) releaseSurface();
      f->second.readBuffer = s->objectReadBuffer;
    }
  }
  if (m & GL_EVAL_BIT) {
    // The map enables, GL_AUTO_NORMAL and the grids (table 6.38's "eval" attributes); the maps
    // themselves are not pushed.
    grid1_ = s->grid1, grid2_ = s->grid2;
    for (GLenum cap = GL_MAP1_COLOR_4; cap <= GL_MAP2_VERTEX_4; ++cap) {
      if (!isStoredCapability(cap)) continue;
      auto it = s->storedCaps.find(cap);
      storedCaps_[cap] = it != s->storedCaps.end() && it->second;
    }
    auto it = s->storedCaps.find(GL_AUTO_NORMAL);
    storedCaps_[GL_AUTO_NORMAL] = it != s->storedCaps.end() && it->second;
  }
  if (m & GL_ACCUM_BUFFER_BIT) accumClear_ = s->accumClear;
  if (m & GL_POINT_BIT) {
    draw_.pointSize = d.pointSize;
    draw_.pointSpriteOrigin = d.pointSpriteOrigin;
  }
  if (m & GL_LINE_BIT) {
    draw_.lineWidth = d.lineWidth;
    lineSmooth_ = s->lineSmooth;
    draw_.lineStipplePattern = d.lineStipplePattern;
    draw_.lineStippleFactor = d.lineStippleFactor;
  }
  if (m & (GL_LINE_BIT | GL_ENABLE_BIT)) draw_.lineStipple = d.lineStipple;
  if (m & (GL_POLYGON_BIT | GL_ENABLE_BIT)) draw_.polygonStipple = d.polygonStipple;
  if (m & GL_POLYGON_STIPPLE_BIT) draw_.polygonStippleRows = d.polygonStippleRows;
  if (m & GL_POLYGON_BIT) {
    draw_.cullFace = d.cullFace;
    draw_.frontFace = d.frontFace;
    draw_.polygonModeFront = d.polygonModeFront;
    draw_.polygonModeBack = d.polygonModeBack;
    draw_.offsetFactor = d.offsetFactor;
    draw_.offsetUnits = d.offsetUnits;
  }
  if (m & (GL_POLYGON_BIT | GL_ENABLE_BIT)) {
    draw_.cullEnable = d.cullEnable;
    draw_.offsetFill = d.offsetFill, draw_.offsetLine = d.offsetLine, draw_.offsetPoint = d.offsetPoint;
    polygonSmooth_ = s->polygonSmooth;
  }
  if (m & (GL_LINE_BIT | GL_ENABLE_BIT)) lineSmooth_ = s->lineSmooth;
  if (m & (GL_POINT_BIT | GL_ENABLE_BIT)) draw_.pointSprite = d.pointSprite;
  if (m & GL_VIEWPORT_BIT) {
    draw_.viewport = d.viewport;
    draw_.depthNear = d.depthNear;
    draw_.depthFar = d.depthFar;
  }
  if (m & GL_TRANSFORM_BIT) draw_.depthClamp = d.depthClamp;
  if (m & GL_SCISSOR_BIT) draw_.scissor = d.scissor;
  if (m & (GL_SCISSOR_BIT | GL_ENABLE_BIT)) draw_.scissorEnable = d.scissorEnable;
  if (m & GL_STENCIL_BUFFER_BIT) {
    draw_.stencilFront = d.stencilFront;
    draw_.stencilBack = d.stencilBack;
    clearStencil_ = s->clearStencil;
  }
  if (m & (GL_STENCIL_BUFFER_BIT | GL_ENABLE_BIT)) draw_.stencilTest = d.stencilTest;
  if (m & GL_DEPTH_BUFFER_BIT) {
    draw_.depthFunc = d.depthFunc;
    draw_.depthWrite = d.depthWrite;
    clearDepth_ = s->clearDepth;
  }
  if (m & (GL_DEPTH_BUFFER_BIT | GL_ENABLE_BIT)) draw_.depthTest = d.depthTest;
  if (m & GL_COLOR_BUFFER_BIT) {
    const bool blendOn = draw_.blend.enable;
    draw_.blend = d.blend;
    draw_.blend.enable = blendOn;
    draw_.blendColor = d.blendColor;
    draw_.logicOp = d.logicOp;
    draw_.colorMask = d.colorMask;
    draw_.colorWrites = d.colorWrites;
    drawBuffer_ = s->drawBuffer;
    updateColorWrites();
    clearColor_ = s->clearColor;
    clearIndex_ = s->clearIndex;
    indexMask_ = s->indexMask;
  }
  if (m & (GL_COLOR_BUFFER_BIT | GL_ENABLE_BIT)) {
    draw_.blend.enable = d.blend.enable;
    draw_.logicOpEnable = d.logicOpEnable;
    dither_ = s->dither;
  }
  if (m & GL_ENABLE_BIT) vertexProgramTwoSide_ = s->vertexProgramTwoSide;
  if (m & (GL_MULTISAMPLE_BIT | GL_ENABLE_BIT)) {
    draw_.multisample = d.multisample;
    draw_.alphaToCoverage = d.alphaToCoverage, draw_.alphaToOne = d.alphaToOne;
    draw_.sampleCoverage = d.sampleCoverage;
  }
  if (m & GL_MULTISAMPLE_BIT) {
    draw_.sampleCoverageValue = d.sampleCoverageValue;
    draw_.sampleCoverageInvert = d.sampleCoverageInvert;
  }
  if (m & GL_HINT_BIT) hints_ = s->hints;
  if (m & GL_ENABLE_BIT) storedCaps_ = s->storedCaps;
  if (m & GL_LIST_BIT) listBase_ = s->listBase;
  if (m & GL_TEXTURE_BIT) {
    activeUnit_ = s->activeUnit;
    for (size_t u = 0; u < units_.size(); ++u)
      for (int t = 0; t < 4; ++t) {
        const TextureSnapshot& snap = s->textures[u][size_t(t)];
        // A texture deleted since the push is not brought back: the binding reverts to 0.
        GLuint id = snap.id && textures_.count(snap.id) ? snap.id : 0;
        *bindingOf(units_[u], t) = id;
        if (id == 0 && snap.id) continue;
        builtins::Texture* tex = id ? textures_[id].get() : nullptr;
        if (!tex) {
          auto it = defaultTextures_.find(kTargets[t]);
          if (it != defaultTextures_.end()) tex = it->second.get();
        }
        if (tex) restoreSampler(*tex, snap.sampler);
      }
    if (!shared_->hiddenTextures.empty()) releaseHiddenTextures();  // one may have been bound only here
  }
}

bool Context::attribStackNames(GLuint texture) const {
  for (const auto& s : attribStack_)
    if (s->mask & GL_TEXTURE_BIT)
      for (const auto& unit : s->textures)
        for (const TextureSnapshot& t : unit)
          if (t.id == texture) return true;
  return false;
}

void Context::renameInAttribStack(GLuint from, GLuint to) {
  for (auto& s : attribStack_)
    for (auto& unit : s->textures)
      for (TextureSnapshot& t : unit)
        if (t.id == from) t.id = to;
}

namespace {

// The buffer names a client attribute snapshot holds, to read or rename.
template <class Snapshot, class F>
void forEachBufferName(Snapshot& s, F f) {
  for (auto* b : {&s.arrayBuffer, &s.elementBuffer, &s.pixelPackBuffer, &s.pixelUnpackBuffer}) f(*b);
  for (auto* a : {&s.vertex, &s.normal, &s.color, &s.secondaryColor, &s.fogCoord, &s.edgeFlag, &s.index}) f(a->buffer);
  for (auto& a : s.texCoords) f(a.buffer);
  for (auto& a : s.generic) f(a.buffer);
}

}  // namespace

bool Context::clientStackNamesBuffer(GLuint name) const {
  bool found = false;
  for (const auto& s : clientAttribStack_)
    forEachBufferName(*s, [&](const GLuint& b) { found = found || b == name; });
  return found;
}

void Context::renameBufferInClientStack(GLuint from, GLuint to) {
  for (auto& s : clientAttribStack_)
    forEachBufferName(*s, [&](GLuint& b) {
      if (b == from) b = to;
    });
}

void Context::PushClientAttrib(GLbitfield mask) {
  VGPU_NOT_IN_BEGIN();
  if (clientAttribStack_.size() >= size_t(kMaxAttribStackDepth)) return record(GL_STACK_OVERFLOW);
  auto s = std::make_shared<ClientAttribSnapshot>();
  s->mask = mask;
  s->pack = pack_, s->unpack = unpack_;
  s->vertex = vertexArray_, s->normal = normalArray_, s->color = colorArray_;
  s->secondaryColor = secondaryColorArray_, s->fogCoord = fogCoordArray_;
  s->edgeFlag = edgeFlagArray_, s->index = indexArray_;
  s->texCoords = texCoordArrays_;
  s->generic = generic_;
  s->clientActiveTexture = clientActiveTexture_;
  s->arrayBuffer = arrayBuffer_, s->elementBuffer = elementBuffer_;
  s->pixelPackBuffer = pixelPackBuffer_, s->pixelUnpackBuffer = pixelUnpackBuffer_;
  clientAttribStack_.push_back(std::move(s));
}

void Context::PopClientAttrib() {
  VGPU_NOT_IN_BEGIN();
  if (clientAttribStack_.empty()) return record(GL_STACK_UNDERFLOW);
  std::shared_ptr<ClientAttribSnapshot> s = std::move(clientAttribStack_.back());
  clientAttribStack_.pop_back();
  if (s->mask & GL_CLIENT_PIXEL_STORE_BIT) {
    pack_ = s->pack, unpack_ = s->unpack;
    pixelPackBuffer_ = buffers_.count(s->pixelPackBuffer) ? s->pixelPackBuffer : 0;
    pixelUnpackBuffer_ = buffers_.count(s->pixelUnpackBuffer) ? s->pixelUnpackBuffer : 0;
  }
  if (s->mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
    vertexArray_ = s->vertex, normalArray_ = s->normal, colorArray_ = s->color;
    secondaryColorArray_ = s->secondaryColor, fogCoordArray_ = s->fogCoord;
    edgeFlagArray_ = s->edgeFlag, indexArray_ = s->index;
    texCoordArrays_ = s->texCoords;
    generic_ = s->generic;
    clientActiveTexture_ = s->clientActiveTexture;
    // Buffers deleted since the push are not brought back.
    arrayBuffer_ = buffers_.count(s->arrayBuffer) ? s->arrayBuffer : 0;
    elementBuffer_ = buffers_.count(s->elementBuffer) ? s->elementBuffer : 0;
  }
  releaseHiddenObjects();  // the snapshot may have been the last to name one
}

void Context::PixelStorei(GLenum pname, GLint param) {
  VGPU_NOT_IN_BEGIN();
  const bool pack = pname >= GL_PACK_SWAP_BYTES && pname <= GL_PACK_ALIGNMENT;
  PixelStoreState& s = pack || pname == GL_PACK_SKIP_IMAGES || pname == GL_PACK_IMAGE_HEIGHT ? pack_ : unpack_;
  switch (pname) {
    case GL_PACK_SWAP_BYTES: case GL_UNPACK_SWAP_BYTES: s.swapBytes = param != 0; return;
    case GL_PACK_LSB_FIRST: case GL_UNPACK_LSB_FIRST: s.lsbFirst = param != 0; return;
    case GL_PACK_ALIGNMENT: case GL_UNPACK_ALIGNMENT:
      if (param != 1 && param != 2 && param != 4 && param != 8) return record(GL_INVALID_VALUE);
      s.alignment = param;
      return;
    default: break;
  }
  if (param < 0) {
    switch (pname) {
      case GL_PACK_ROW_LENGTH: case GL_UNPACK_ROW_LENGTH: case GL_PACK_SKIP_ROWS: case GL_UNPACK_SKIP_ROWS:
      case GL_PACK_SKIP_PIXELS: case GL_UNPACK_SKIP_PIXELS: case GL_PACK_SKIP_IMAGES: case GL_UNPACK_SKIP_IMAGES:
      case GL_PACK_IMAGE_HEIGHT: case GL_UNPACK_IMAGE_HEIGHT:
        return record(GL_INVALID_VALUE);
      default: return record(GL_INVALID_ENUM);
    }
  }
  switch (pname) {
    case GL_PACK_ROW_LENGTH: case GL_UNPACK_ROW_LENGTH: s.rowLength = param; return;
    case GL_PACK_SKIP_ROWS: case GL_UNPACK_SKIP_ROWS: s.skipRows = param; return;
    case GL_PACK_SKIP_PIXELS: case GL_UNPACK_SKIP_PIXELS: s.skipPixels = param; return;
    case GL_PACK_SKIP_IMAGES: case GL_UNPACK_SKIP_IMAGES: s.skipImages = param; return;
    case GL_PACK_IMAGE_HEIGHT: case GL_UNPACK_IMAGE_HEIGHT: s.imageHeight = param; return;
    default: return record(GL_INVALID_ENUM);
  }
}

}  // namespace vgpu::ctx
