// Pixel rectangles (GL 2.1 sections 2.13, 3.6-3.7, 4.3): the raster position (glRasterPos
// transformed and clipped like a vertex, glWindowPos directly), glBitmap, glDrawPixels,
// glCopyPixels and glReadPixels. Fragments of bitmaps and pixel rectangles are drawn as one
// window-aligned quad through raster's per-fragment operations (scissor, alpha, stencil,
// depth, blending, logic op, masks), with each fragment's colour and depth from the image.
// Fragments take the raster colour and texture coordinates as they are: the fixed-function
// texturing and fog of the current state are not applied to them.
#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/glm.hpp>

#include "context.h"
#include "pixel_pack.h"

namespace vgpu::ctx {

namespace {

// A window coordinate a pixel rectangle can be drawn at: finite and within +-2^30 (any
// framebuffer lies far inside; a rectangle beyond lies outside every one).
bool drawableCoordinate(double v) { return std::isfinite(v) && std::fabs(v) < double(1 << 30); }

}  // namespace

// --- the raster position --------------------------------------------------------------

void Context::RasterPos4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  VGPU_COMPILED(RasterPos4f(x, y, z, w));
  const glm::vec4 object(x, y, z, w);
  const glm::vec4 eye = ff_.modelView() * object;
  const glm::vec4 clip = ff_.projection() * eye;
  RasterPosState& r = rasterPos_;
  // Clipped like a point: outside the view volume or a user clip plane, the position is invalid.
  bool inside = std::fabs(clip.x) <= clip.w && std::fabs(clip.y) <= clip.w &&
                (draw_.depthClamp || std::fabs(clip.z) <= clip.w) && clip.w > 0;
  for (int i = 0; i < builtins::kMaxClipPlanes && inside; ++i)
    if (ff_.clipPlane(i).enabled && glm::dot(ff_.clipPlane(i).eyePlane, eye) < 0) inside = false;
  r.valid = inside;
  if (!inside) return;
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  const raster::Rect& vp = draw_.viewport;
  const double n = draw_.depthNear, f = draw_.depthFar;
  r.window = {float(vp.x + (ndc.x + 1) * 0.5 * vp.width), float(vp.y + (ndc.y + 1) * 0.5 * vp.height),
              float(n + (double(ndc.z) + 1) * 0.5 * (f - n)), clip.w};
  r.distance = ff_.fog().coordSource == GL_FOG_COORD ? ff_.currentFogCoord() : glm::length(glm::vec3(eye));
  const glm::vec4& c = ff_.currentColor();
  r.color = {c.r, c.g, c.b, c.a};
  const glm::vec4& s = ff_.currentSecondaryColor();
  r.secondaryColor = {s.r, s.g, s.b, s.a};
  for (int u = 0; u < builtins::kMaxTextureUnits; ++u) {
    const glm::vec4 t = ff_.textureMatrix(u) * ff_.unit(u).currentTexCoord;
    r.texCoord[size_t(u)] = {t.x, t.y, t.z, t.w};
  }
  if (renderMode_ == GL_SELECT) selectHit(r.window[2]);  // a valid raster position is a hit
}

void Context::WindowPos3f(GLfloat x, GLfloat y, GLfloat z) {
  VGPU_COMPILED(WindowPos3f(x, y, z));
  RasterPosState& r = rasterPos_;
  const double n = draw_.depthNear, f = draw_.depthFar;
  const double zc = std::clamp(double(z), 0.0, 1.0);
  r.window = {x, y, float(n + zc * (f - n)), 1};
  r.valid = true;
  r.distance = ff_.fog().coordSource == GL_FOG_COORD ? ff_.currentFogCoord() : 0.0f;
  const glm::vec4& c = ff_.currentColor();
  r.color = {c.r, c.g, c.b, c.a};
  const glm::vec4& s = ff_.currentSecondaryColor();
  r.secondaryColor = {s.r, s.g, s.b, s.a};
  for (int u = 0; u < builtins::kMaxTextureUnits; ++u) {
    const glm::vec4& t = ff_.unit(u).currentTexCoord;
    r.texCoord[size_t(u)] = {t.x, t.y, t.z, t.w};
  }
  if (renderMode_ == GL_SELECT) selectHit(r.window[2]);
}

// --- fragments of a window rectangle ------------------------------------------------------

void Context::drawWindowRect(float x0, float y0, float x1, float y1, const PixelFragment& fragment) {
  if (x0 > x1) std::swap(x0, x1);
  if (y0 > y1) std::swap(y0, y1);
  raster::Framebuffer* target = drawTarget();
  if (!target) return record(GL_INVALID_FRAMEBUFFER_OPERATION);
  const float W = float(target->width()), H = float(target->height());
  // Only the part on the window matters; clipping here keeps clip coordinates small.
  x0 = std::max(x0, 0.0f), y0 = std::max(y0, 0.0f), x1 = std::min(x1, W), y1 = std::min(y1, H);
  if (!(x0 < x1) || !(y0 < y1)) return;
  raster::DrawState st = draw_;
  st.viewport = {0, 0, target->width(), target->height()};
  adjustForTarget(&st);
  st.depthNear = 0, st.depthFar = 1, st.depthClamp = false;
  st.cullEnable = false;
  st.polygonModeFront = st.polygonModeBack = raster::PolygonMode::Fill;
  st.offsetFill = st.offsetLine = st.offsetPoint = false;
  st.clipDistanceMask = 0;
  st.lineSmooth = st.pointSmooth = false;
  st.lineStipple = st.polygonStipple = false;  // stipple is for primitives, not pixel rectangles
  st.alphaTest = ff_.alphaTest();
  st.alphaFunc = raster::CompareFunc(ff_.alphaFunc());
  st.alphaRef = ff_.alphaRef();
  const float cx[2] = {2 * x0 / W - 1, 2 * x1 / W - 1}, cy[2] = {2 * y0 / H - 1, 2 * y1 / H - 1};
  const float pos[16] = {cx[0], cy[0], 0, 1, cx[1], cy[0], 0, 1, cx[1], cy[1], 0, 1, cx[0], cy[1], 0, 1};
  raster::Vertices v;
  v.count = 4;
  v.position = {pos, 4, 4, 1, 0};
  const uint32_t idx[6] = {0, 1, 2, 0, 2, 3};
  raster::DrawShader shader = raster::lambdaShader([&fragment](const raster::FragmentBatch& b, raster::FragmentOutput& o) {
    for (int i = 0; i < b.lanes; ++i) {
      if (!((b.coverage >> i) & 1)) continue;
      float rgba[4] = {0, 0, 0, 1}, depth = b.z[i];
      if (!fragment(int(std::floor(b.x[i])), int(std::floor(b.y[i])), rgba, &depth)) {
        o.discarded |= 1ull << i;
        continue;
      }
      for (int c = 0; c < 4; ++c) o.color[c * raster::kMaxLanes + i] = rgba[c];
      o.depth[i] = depth;
    }
  });
  shader.writesDepth = true;
  shader.mayDiscard = true;
  try {
    countSamples(pipeline_->draw(*target, st, raster::PrimitiveMode::Triangles, v, idx, 6, shader));
  } catch (const std::exception& e) {
    messages_.push_back(std::string("internal error: a pixel rectangle did not draw: ") + e.what());
  }
}

// --- glBitmap -------------------------------------------------------------------------

void Context::Bitmap(GLsizei w, GLsizei h, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove,
                     const GLubyte* bitmap) {
  if (recordingList()) {
    // The bitmap is unpacked when the list is compiled: keep its bytes and the unpack state.
    std::vector<GLubyte> bytes;
    const size_t span = w > 0 && h > 0 ? imageSpan(unpack_, GL_COLOR_INDEX, GL_BITMAP, w, h, 1) : 0;
    bool failed = false;
    if (span) bitmap = pixelBufferRange(GL_PIXEL_UNPACK_BUFFER, bitmap, span, &failed);
    if (span && bitmap) bytes.assign(bitmap, bitmap + span);
    const PixelStoreState store = unpack_;
    const bool none = !bitmap;
    listSave([=, bytes = std::move(bytes)](Context& c) {
      c.bitmapWith(store, w, h, xorig, yorig, xmove, ymove, none ? nullptr : bytes.data());
    });
    return;
  }
  VGPU_NOT_IN_BEGIN();
  if (w > 0 && h > 0) {
    bool failed = false;
    bitmap = pixelBufferRange(GL_PIXEL_UNPACK_BUFFER, bitmap, imageSpan(unpack_, GL_COLOR_INDEX, GL_BITMAP, w, h, 1),
                              &failed);
    if (failed) return;
  }
  bitmapWith(unpack_, w, h, xorig, yorig, xmove, ymove, bitmap);
}

void Context::bitmapWith(const PixelStoreState& store, GLsizei w, GLsizei h, GLfloat xorig, GLfloat yorig,
                         GLfloat xmove, GLfloat ymove, const GLubyte* bitmap) {
  if (inBegin_) return record(GL_INVALID_OPERATION);
  if (w < 0 || h < 0) return record(GL_INVALID_VALUE);
  RasterPosState& r = rasterPos_;
  if (!r.valid) return;
  if (!rasterPositionOnly(GL_BITMAP_TOKEN) && w > 0 && h > 0 && bitmap && drawableCoordinate(double(r.window[0]) - xorig) &&
      drawableCoordinate(double(r.window[1]) - yorig)) {
    std::vector<float> bits(size_t(w) * size_t(h) * 4);
    unpackImage(store, GL_COLOR_INDEX, GL_BITMAP, w, h, bitmap, bits.data());
    // GL 2.1 section 3.7: the fragment of bit (i, j) is at (floor(xr - xo) + i, floor(yr - yo) + j).
    const int x0 = int(std::floor(r.window[0] - xorig)), y0 = int(std::floor(r.window[1] - yorig));
    const std::array<float, 4> color = r.color;
    const float z = r.window[2];
    drawWindowRect(float(x0), float(y0), float(x0 + w), float(y0 + h),
                   [&](int x, int y, float rgba[4], float* depth) {
                     const int i = x - x0, j = y - y0;
                     if (i < 0 || j < 0 || i >= w || j >= h || bits[(size_t(j) * size_t(w) + size_t(i)) * 4] == 0)
                       return false;
                     std::copy(color.begin(), color.end(), rgba);
                     *depth = z;
                     return true;
                   });
  }
  r.window[0] += xmove;
  r.window[1] += ymove;
}

// --- glDrawPixels / glCopyPixels ---------------------------------------------------------

void Context::DrawPixels(GLsizei w, GLsizei h, GLenum format, GLenum type, const void* pixels) {
  if (recordingList()) {
    std::vector<uint8_t> bytes;
    const bool valid = w >= 0 && h >= 0 && checkFormatType(format, type) == 0;
    const size_t span = valid ? imageSpan(unpack_, format, type, w, h, 1) : 0;
    bool failed = false;
    if (span) pixels = pixelBufferRange(GL_PIXEL_UNPACK_BUFFER, pixels, span, &failed);
    if (span && pixels) {
      const uint8_t* p = static_cast<const uint8_t*>(pixels);
      bytes.assign(p, p + span);
    }
    const PixelStoreState store = unpack_;
    const bool none = !pixels;
    listSave([=, bytes = std::move(bytes)](Context& c) {
      c.drawPixelsWith(store, w, h, format, type, none ? nullptr : bytes.data());
    });
    return;
  }
  if (!inBegin_ && w > 0 && h > 0 && checkFormatType(format, type) == 0) {
    bool failed = false;
    pixels = pixelBufferRange(GL_PIXEL_UNPACK_BUFFER, pixels, imageSpan(unpack_, format, type, w, h, 1), &failed);
    if (failed) return;
  }
  drawPixelsWith(unpack_, w, h, format, type, pixels);
}

void Context::drawPixelsWith(const PixelStoreState& store, GLsizei w, GLsizei h, GLenum format, GLenum type,
                             const void* pixels) {
  if (inBegin_) return record(GL_INVALID_OPERATION);
  if (w < 0 || h < 0) return record(GL_INVALID_VALUE);
  if (GLenum e = checkFormatType(format, type)) return record(e);
  if (!rasterPos_.valid || rasterPositionOnly(GL_DRAW_PIXEL_TOKEN) || w == 0 || h == 0 || !pixels) return;
  std::vector<float> values(size_t(w) * size_t(h) * 4);
  unpackImage(store, format, type, w, h, pixels, values.data());
  if (format == GL_DEPTH_STENCIL) {
    // The depths as GL_DEPTH_COMPONENT draws them, then the indices as GL_STENCIL_INDEX writes them.
    return drawDepthStencil(w, h, std::move(values));
  }
  if (format == GL_DEPTH_COMPONENT) transferDepth(transfer_, values.data(), values.size() / 4, 4);
  else if (format != GL_STENCIL_INDEX && format != GL_COLOR_INDEX)
    transferColor(transfer_, pixelMaps_, values.data(), values.size() / 4);
  drawPixelValues(w, h, format, std::move(values));
}

void Context::drawPixelValues(GLsizei w, GLsizei h, GLenum format, std::vector<float> values) {
  const RasterPosState& r = rasterPos_;
  const float zx = transfer_.zoomX, zy = transfer_.zoomY;
  const float xr = r.window[0], yr = r.window[1];
  if (!drawableCoordinate(xr) || !drawableCoordinate(yr) || !drawableCoordinate(double(xr) + double(zx) * w) ||
      !drawableCoordinate(double(yr) + double(zy) * h))
    return;
  if (format == GL_STENCIL_INDEX) {
    // Stencil indices are written, under the scissor and the stencil write mask, without the
    // stencil and depth tests (GL 2.1 section 4.3.1).
    raster::Framebuffer* target = drawTarget();
    if (!target) return record(GL_INVALID_FRAMEBUFFER_OPERATION);
    uint32_t* ds = target->depthStencil();
    const uint8_t mask = draw_.stencilFront.writeMask;
    const int x0 = int(std::ceil(std::min(xr, xr + zx * float(w)) - 0.5f));
    const int x1 = int(std::ceil(std::max(xr, xr + zx * float(w)) - 0.5f));
    const int y0 = int(std::ceil(std::min(yr, yr + zy * float(h)) - 0.5f));
    const int y1 = int(std::ceil(std::max(yr, yr + zy * float(h)) - 0.5f));
    for (int y = std::max(y0, 0); y < std::min(y1, target->height()); ++y)
      for (int x = std::max(x0, 0); x < std::min(x1, target->width()); ++x) {
        if (draw_.scissorEnable && (x < draw_.scissor.x || y < draw_.scissor.y ||
                                    x >= draw_.scissor.x + draw_.scissor.width || y >= draw_.scissor.y + draw_.scissor.height))
          continue;
        const int i = int(std::floor((float(x) + 0.5f - xr) / zx)), j = int(std::floor((float(y) + 0.5f - yr) / zy));
        if (i < 0 || j < 0 || i >= w || j >= h) continue;
        const int64_t s = transferStencil(transfer_, pixelMaps_, indexValue(values[(size_t(j) * size_t(w) + size_t(i)) * 4]));
        for (int k = 0; k < target->samples(); ++k) {
          uint32_t& px = ds[size_t(k) * target->planeSize() + size_t(y) * size_t(target->width()) + size_t(x)];
          const uint32_t old = px >> 24;
          const uint32_t v = (old & ~uint32_t(mask)) | (uint32_t(s) & mask);
          px = (px & 0x00ffffffu) | ((v & 0xff) << 24);
        }
      }
    return;
  }
  const bool depth = format == GL_DEPTH_COMPONENT;
  const bool index = format == GL_COLOR_INDEX;
  const std::array<float, 4> color = r.color;
  const float z = r.window[2];
  drawWindowRect(xr, yr, xr + zx * float(w), yr + zy * float(h), [&](int x, int y, float rgba[4], float* d) {
    const int i = int(std::floor((float(x) + 0.5f - xr) / zx)), j = int(std::floor((float(y) + 0.5f - yr) / zy));
    if (i < 0 || j < 0 || i >= w || j >= h) return false;
    const float* v = &values[(size_t(j) * size_t(w) + size_t(i)) * 4];
    if (depth) {
      std::copy(color.begin(), color.end(), rgba);
      *d = v[0];
    } else if (index) {
      // Colour indices are shifted and offset, then become RGBA through the GL_PIXEL_MAP_I_TO_* maps.
      indexToRgba(pixelMaps_, shiftIndex(transfer_, indexValue(v[0])), rgba);
      *d = z;
    } else {
      std::copy(v, v + 4, rgba);
      *d = z;
    }
    return true;
  });
}

void Context::CopyPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum type) {
  VGPU_COMPILED(CopyPixels(x, y, w, h, type));
  if (w < 0 || h < 0) return record(GL_INVALID_VALUE);
  // GL_DEPTH_STENCIL (GL_EXT_packed_depth_stencil) copies both, as glDrawPixels draws them.
  if (type != GL_COLOR && type != GL_DEPTH && type != GL_STENCIL && type != GL_DEPTH_STENCIL)
    return record(GL_INVALID_ENUM);
  if (GLenum e = checkReadFramebuffer(type == GL_COLOR)) return record(e);
  if (drawFbo_ && framebufferStatus(drawFbo_) != GL_FRAMEBUFFER_COMPLETE) return record(GL_INVALID_FRAMEBUFFER_OPERATION);
  if (!rasterPos_.valid || rasterPositionOnly(GL_COPY_PIXEL_TOKEN) || w == 0 || h == 0) return;
  const GLenum format = type == GL_COLOR         ? GL_RGBA
                        : type == GL_DEPTH         ? GL_DEPTH_COMPONENT
                        : type == GL_DEPTH_STENCIL ? GL_DEPTH_STENCIL
                                                   : GL_STENCIL_INDEX;
  if (format == GL_DEPTH_STENCIL) {
    raster::Framebuffer* target = drawTarget();
    int index = 0;
    raster::Framebuffer* source = readTarget(&index, false);
    if (!target || !source || !target->depthStencil() || !source->depthStencil()) return record(GL_INVALID_OPERATION);
  }
  std::vector<float> values = readValues(x, y, w, h, format);
  if (format == GL_DEPTH_STENCIL) return drawDepthStencil(w, h, std::move(values));
  if (format == GL_DEPTH_COMPONENT) transferDepth(transfer_, values.data(), values.size() / 4, 4);
  else if (format == GL_RGBA) transferColor(transfer_, pixelMaps_, values.data(), values.size() / 4);
  drawPixelValues(w, h, format, std::move(values));
}

void Context::PixelTransferf(GLenum pname, GLfloat value) {
  VGPU_COMPILED(PixelTransferf(pname, value));
  PixelTransferState& t = transfer_;
  switch (pname) {
    case GL_RED_SCALE: t.scale[0] = value; return;
    case GL_GREEN_SCALE: t.scale[1] = value; return;
    case GL_BLUE_SCALE: t.scale[2] = value; return;
    case GL_ALPHA_SCALE: t.scale[3] = value; return;
    case GL_RED_BIAS: t.bias[0] = value; return;
    case GL_GREEN_BIAS: t.bias[1] = value; return;
    case GL_BLUE_BIAS: t.bias[2] = value; return;
    case GL_ALPHA_BIAS: t.bias[3] = value; return;
    case GL_DEPTH_SCALE: t.depthScale = value; return;
    case GL_DEPTH_BIAS: t.depthBias = value; return;
    case GL_INDEX_SHIFT: t.indexShift = intFromFloat(value); return;
    case GL_INDEX_OFFSET: t.indexOffset = intFromFloat(value); return;
    case GL_MAP_COLOR: t.mapColor = value != 0; return;
    case GL_MAP_STENCIL: t.mapStencil = value != 0; return;
    default: return record(GL_INVALID_ENUM);
  }
}

void Context::PixelZoom(GLfloat xfactor, GLfloat yfactor) {
  VGPU_COMPILED(PixelZoom(xfactor, yfactor));
  transfer_.zoomX = xfactor;
  transfer_.zoomY = yfactor;
}

void Context::drawDepthStencil(GLsizei w, GLsizei h, std::vector<float> values) {
  // The depths as GL_DEPTH_COMPONENT draws them, then the indices as GL_STENCIL_INDEX writes them.
  std::vector<float> stencil(values.size(), 0.0f);
  for (size_t i = 0; i < values.size() / 4; ++i) stencil[i * 4] = values[i * 4 + 1];
  transferDepth(transfer_, values.data(), values.size() / 4, 4);
  drawPixelValues(w, h, GL_DEPTH_COMPONENT, std::move(values));
  drawPixelValues(w, h, GL_STENCIL_INDEX, std::move(stencil));
}

// --- glPixelMap ----------------------------------------------------------------------------

void Context::PixelMapfv(GLenum map, GLsizei size, const GLfloat* values) {
  // The entries come from the unpack buffer when one is bound (a size out of range is
  // GL_INVALID_VALUE first).
  if (size >= 1 && size <= PixelMaps::kMaxSize) {
    bool failed = false;
    values = reinterpret_cast<const GLfloat*>(
        pixelBufferRange(GL_PIXEL_UNPACK_BUFFER, values, size_t(size) * sizeof(GLfloat), &failed));
    if (failed) return;
  }
  PixelMapValues(map, size, values);
}

void Context::PixelMapValues(GLenum map, GLsizei size, const GLfloat* values) {
  std::vector<float> copy;
  if (values && size > 0 && size <= PixelMaps::kMaxSize) copy.assign(values, values + size);
  const bool none = !values;
  VGPU_COMPILED(PixelMapValues(map, size, none ? nullptr : copy.data()));
  if (size < 1 || size > PixelMaps::kMaxSize) return record(GL_INVALID_VALUE);
  if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A) return record(GL_INVALID_ENUM);
  // The maps indexed by colour or stencil indices are looked up by the index's low bits: their
  // size is a power of two (section 3.6.3).
  if (map <= GL_PIXEL_MAP_I_TO_A && (size & (size - 1)) != 0) return record(GL_INVALID_VALUE);
  if (none) return record(GL_INVALID_VALUE);  // no entries (and no unpack buffer bound)
  std::vector<float>& m = pixelMaps_.maps[size_t(map - GL_PIXEL_MAP_I_TO_I)];
  m = copy;
  // The colour maps hold components, clamped to [0, 1]; the index maps indices as given.
  if (map >= GL_PIXEL_MAP_I_TO_R)
    for (float& v : m) v = std::clamp(v, 0.0f, 1.0f);
}

const std::vector<float>* Context::pixelMap(GLenum map) {
  VGPU_NOT_IN_BEGIN(nullptr);
  if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A) {
    record(GL_INVALID_ENUM);
    return nullptr;
  }
  return &pixelMaps_.of(map);
}

// --- glReadPixels --------------------------------------------------------------------------

std::vector<float> Context::readValues(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format) {
  std::vector<float> values(size_t(w) * size_t(h) * 4, 0.0f);
  const bool color = format != GL_DEPTH_COMPONENT && format != GL_STENCIL_INDEX && format != GL_DEPTH_STENCIL;
  int index = 0;
  raster::Framebuffer* source = readTarget(&index, color);
  if (!source) return values;  // the caller checked the read framebuffer
  const int x0 = std::max(x, 0), y0 = std::max(y, 0);
  const int x1 = int(std::min<int64_t>(int64_t(x) + w, source->width()));
  const int y1 = int(std::min<int64_t>(int64_t(y) + h, source->height()));
  if (x0 >= x1 || y0 >= y1) return values;
  const int cw = x1 - x0, ch = y1 - y0;
  std::vector<float> rect(size_t(cw) * size_t(ch) * 4);
  if (format == GL_DEPTH_STENCIL) {
    std::vector<float> d(size_t(cw) * size_t(ch));
    std::vector<uint8_t> s(size_t(cw) * size_t(ch));
    source->readDepth(x0, y0, cw, ch, d.data());
    source->readStencil(x0, y0, cw, ch, s.data());
    for (size_t i = 0; i < d.size(); ++i) rect[i * 4] = d[i], rect[i * 4 + 1] = float(s[i]);
  } else if (format == GL_DEPTH_COMPONENT) {
    std::vector<float> d(size_t(cw) * size_t(ch));
    source->readDepth(x0, y0, cw, ch, d.data());
    for (size_t i = 0; i < d.size(); ++i) rect[i * 4] = d[i];
  } else if (format == GL_STENCIL_INDEX) {
    std::vector<uint8_t> s(size_t(cw) * size_t(ch));
    source->readStencil(x0, y0, cw, ch, s.data());
    for (size_t i = 0; i < s.size(); ++i) rect[i * 4] = float(s[i]);
  } else {
    source->readColor(index, x0, y0, cw, ch, rect.data());
    if (readBufferLacksAlpha())
      for (size_t i = 3; i < rect.size(); i += 4) rect[i] = 1.0f;
  }
  for (int j = 0; j < ch; ++j)
    std::copy(&rect[size_t(j) * size_t(cw) * 4], &rect[(size_t(j) + 1) * size_t(cw) * 4],
              &values[((size_t(y0 - y + j)) * size_t(w) + size_t(x0 - x)) * 4]);
  return values;
}

void Context::ReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, void* data) {
  VGPU_NOT_IN_BEGIN();
  if (w < 0 || h < 0) return record(GL_INVALID_VALUE);
  if (GLenum e = checkFormatType(format, type)) return record(e);
  if (format == GL_COLOR_INDEX) return record(GL_INVALID_OPERATION);  // an RGBA framebuffer has no indices
  if (type == GL_BITMAP && format != GL_STENCIL_INDEX) return record(GL_INVALID_ENUM);
  const bool color = format != GL_DEPTH_COMPONENT && format != GL_STENCIL_INDEX && format != GL_DEPTH_STENCIL;
  if (GLenum e = checkReadFramebuffer(color)) return record(e);
  if (w == 0 || h == 0) return;
  bool failed = false;
  data = pixelBufferRange(GL_PIXEL_PACK_BUFFER, data, imageSpan(pack_, format, type, w, h, 1), &failed);
  if (!data) return;
  // Pixels outside the framebuffer are undefined in GL; here they keep what the client had.
  int index = 0;
  raster::Framebuffer* source = readTarget(&index, color);
  if (!source) return record(GL_INVALID_FRAMEBUFFER_OPERATION);
  const int x0 = std::max(x, 0), y0 = std::max(y, 0);
  const int x1 = int(std::min<int64_t>(int64_t(x) + w, source->width()));
  const int y1 = int(std::min<int64_t>(int64_t(y) + h, source->height()));
  if (x0 >= x1 || y0 >= y1) return;
  std::vector<float> values = readValues(x0, y0, x1 - x0, y1 - y0, format);
  const size_t n = values.size() / 4;
  if (format == GL_DEPTH_STENCIL) {
    // The depth and stencil transfer of GL_DEPTH_COMPONENT and GL_STENCIL_INDEX, each in its slot.
    transferDepth(transfer_, values.data(), n, 4);
    for (size_t i = 0; i < n; ++i)
      values[i * 4 + 1] = float(transferStencil(transfer_, pixelMaps_, indexValue(values[i * 4 + 1])));
  } else if (format == GL_DEPTH_COMPONENT) {
    transferDepth(transfer_, values.data(), n, 4);
  } else if (format == GL_STENCIL_INDEX) {
    for (size_t i = 0; i < n; ++i) values[i * 4] = float(transferStencil(transfer_, pixelMaps_, indexValue(values[i * 4])));
  } else {
    // Float colour buffers are read unclamped unless a transfer changes them (fixed-point
    // buffers are in [0,1] already).
    if (!identityColorTransfer(transfer_) || type != GL_FLOAT) transferColor(transfer_, pixelMaps_, values.data(), n);
  }
  PixelStoreState store = pack_;
  if (store.rowLength == 0) store.rowLength = w;
  store.skipPixels += x0 - x;
  store.skipRows += y0 - y;
  packImage(store, format, type, x1 - x0, y1 - y0, values.data(), data);
}

}  // namespace vgpu::ctx
