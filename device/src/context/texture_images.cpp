// Texture images beyond glTexImage: regions from client memory (glTexSubImage*), images and
// regions from the framebuffer (glCopyTexImage*, glCopyTexSubImage*), and a level back into
// client memory (glGetTexImage) as the pack state lays it out.
#include <algorithm>

#include "context.h"
#include "pixel_pack.h"

namespace vgpu::ctx {

namespace {

// A depth (or depth-stencil) internal format: glCopyTexImage then copies depth, not colour.
bool isDepthFormat(GLenum internalFormat) {
  builtins::InternalFormat f;
  return builtins::lookupInternalFormat(GLint(internalFormat), &f) && f.base == GL_DEPTH_COMPONENT;
}

}  // namespace

bool Context::transferTexImage(const PixelStoreState& store, GLenum* format, GLenum* type, GLsizei w, GLsizei h,
                               GLsizei d, const void* pixels, std::vector<float>* out) {
  if (!pixels || w <= 0 || h <= 0 || d <= 0 || checkFormatType(*format, *type) != 0) return false;
  const bool depth = *format == GL_DEPTH_COMPONENT;
  if (*format == GL_STENCIL_INDEX || *format == GL_DEPTH_STENCIL || *format == GL_COLOR_INDEX) return false;
  if (depth ? transfer_.depthScale == 1 && transfer_.depthBias == 0 : identityColorTransfer(transfer_)) return false;
  const size_t slice = size_t(w) * size_t(h);
  std::vector<float> values(slice * 4);
  out->assign(slice * size_t(d) * (depth ? 1 : 4), 0.0f);
  const size_t imageBytes = addressOf(store, *format, *type, w, h).imageBytes;
  for (GLsizei z = 0; z < d; ++z) {
    unpackImage(store, *format, *type, w, h, static_cast<const uint8_t*>(pixels) + size_t(z) * imageBytes,
                values.data());
    if (depth) {
      transferDepth(transfer_, values.data(), slice, 4);
      for (size_t i = 0; i < slice; ++i) (*out)[size_t(z) * slice + i] = values[i * 4];
    } else {
      transferColor(transfer_, pixelMaps_, values.data(), slice);
      std::copy(values.begin(), values.end(), out->begin() + std::ptrdiff_t(size_t(z) * slice * 4));
    }
  }
  *type = GL_FLOAT;
  if (!depth) *format = GL_RGBA;
  return true;
}

void Context::TexSubImage(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width,
                          GLsizei height, GLsizei depth, GLenum format, GLenum type, const void* pixels) {
  if (recordingList()) {
    // The region is unpacked when the list is compiled, as for glTexImage.
    std::vector<uint8_t> bytes;
    if (width > 0 && height > 0 && depth > 0 && checkFormatType(format, type) == 0) {
      const size_t span = imageSpan(unpack_, format, type, width, height, depth);
      bool failed = false;
      pixels = pixelBufferRange(GL_PIXEL_UNPACK_BUFFER, pixels, span, &failed);
      if (pixels) bytes.assign(static_cast<const uint8_t*>(pixels), static_cast<const uint8_t*>(pixels) + span);
    }
    const PixelStoreState store = unpack_;
    listSave([=, bytes = std::move(bytes)](Context& c) {
      const PixelStoreState saved = c.unpack_;
      c.unpack_ = store;
      c.TexSubImage(target, level, xoffset, yoffset, zoffset, width, height, depth, format, type,
                    bytes.empty() ? nullptr : bytes.data());
      c.unpack_ = saved;
    });
    return;
  }
  VGPU_NOT_IN_BEGIN();
  builtins::Texture* t = textureFor(target);
  if (!t || isProxyTarget(target)) return record(GL_INVALID_ENUM);
  if (GLenum e = checkFormatType(format, type)) return record(e);
  if (width > 0 && height > 0 && depth > 0) {
    if (!pixels && !pixelBufferBound(GL_PIXEL_UNPACK_BUFFER)) return record(GL_INVALID_VALUE);
    bool failed = false;
    pixels = pixelBufferRange(GL_PIXEL_UNPACK_BUFFER, pixels, imageSpan(unpack_, format, type, width, height, depth),
                              &failed);
    if (failed) return;
  }
  // With a pixel transfer the region is unpacked and transferred here first (tight floats).
  std::vector<float> transferred;
  PixelStoreState store = unpack_;
  if (transferTexImage(unpack_, &format, &type, width, height, depth, pixels, &transferred)) {
    pixels = transferred.data();
    store = PixelStoreState();
    store.alignment = 1;
  }
  if (pixels && width > 0 && height > 0 && depth > 0)
    pixels = static_cast<const uint8_t*>(pixels) + addressOf(store, format, type, width, height).start;
  releaseSurface();  // the image may be attached to the framebuffer drawn to
  record(t->subImage(target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels,
                     unpackOf(store)));
}

void Context::CompressedTexImage() {
  VGPU_COMPILED(CompressedTexImage());
  // A wrong target is GL_INVALID_ENUM too (Mesa checks it first): one error for every call.
  record(GL_INVALID_ENUM);
}

void Context::CompressedTexSubImage() {
  VGPU_COMPILED(CompressedTexSubImage());
  record(GL_INVALID_ENUM);
}

void Context::GetCompressedTexImage(GLenum target, GLint level, void* img) {
  VGPU_NOT_IN_BEGIN();
  (void)img;  // nothing is ever written
  switch (target) {
    case GL_TEXTURE_1D: case GL_TEXTURE_2D: case GL_TEXTURE_3D:
    case GL_TEXTURE_CUBE_MAP_POSITIVE_X: case GL_TEXTURE_CUBE_MAP_NEGATIVE_X:
    case GL_TEXTURE_CUBE_MAP_POSITIVE_Y: case GL_TEXTURE_CUBE_MAP_NEGATIVE_Y:
    case GL_TEXTURE_CUBE_MAP_POSITIVE_Z: case GL_TEXTURE_CUBE_MAP_NEGATIVE_Z: break;
    default: return record(GL_INVALID_ENUM);
  }
  const builtins::Texture* t = textureFor(target);
  if (!t) return record(GL_INVALID_ENUM);
  // A level out of range or without an image is GL_INVALID_VALUE (as Mesa has it); a defined
  // image is not compressed: GL_INVALID_OPERATION.
  const builtins::TextureLevel* lv = t->levelOf(target, level);
  if (!lv || !lv->defined()) return record(GL_INVALID_VALUE);
  record(GL_INVALID_OPERATION);
}

std::vector<float> Context::copySource(GLint x, GLint y, GLsizei w, GLsizei h, bool depth) {
  std::vector<float> values = readValues(x, y, w, h, depth ? GL_DEPTH_COMPONENT : GL_RGBA);
  if (depth) {
    for (size_t i = 0; i < values.size() / 4; ++i) values[i] = values[i * 4];  // one depth value a pixel
    values.resize(values.size() / 4);
  }
  return values;
}

void Context::CopyTexImage(GLenum target, GLint level, GLenum internalFormat, GLint x, GLint y, GLsizei width,
                           GLsizei height, GLint border) {
  VGPU_COMPILED(CopyTexImage(target, level, internalFormat, x, y, width, height, border));
  if (width < 0 || height < 0) return record(GL_INVALID_VALUE);
  const bool depth = isDepthFormat(internalFormat);
  if (GLenum e = checkReadFramebuffer(!depth)) return record(e);
  const std::vector<float> values = copySource(x, y, width, height, depth);
  PixelStoreState tight;
  tight.alignment = 1;
  texImageWith(tight, target, level, GLint(internalFormat), width, target == GL_TEXTURE_1D ? 1 : height, 1, border,
               depth ? GL_DEPTH_COMPONENT : GL_RGBA, GL_FLOAT, values.data());
}

void Context::CopyTexSubImage(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLint x,
                              GLint y, GLsizei width, GLsizei height) {
  VGPU_COMPILED(CopyTexSubImage(target, level, xoffset, yoffset, zoffset, x, y, width, height));
  VGPU_NOT_IN_BEGIN();
  builtins::Texture* t = textureFor(target);
  if (!t || isProxyTarget(target)) return record(GL_INVALID_ENUM);
  if (width < 0 || height < 0) return record(GL_INVALID_VALUE);
  const builtins::TextureLevel* lv = t->levelOf(target, level);
  if (!lv) return record(GL_INVALID_VALUE);
  if (!lv->defined()) return record(GL_INVALID_OPERATION);
  const bool depth = lv->format.base == GL_DEPTH_COMPONENT;
  if (GLenum e = checkReadFramebuffer(!depth)) return record(e);
  std::vector<float> values = copySource(x, y, width, height, depth);
  GLenum format = depth ? GL_DEPTH_COMPONENT : GL_RGBA, type = GL_FLOAT;
  PixelStoreState store;
  store.alignment = 1;
  std::vector<float> transferred;
  if (transferTexImage(store, &format, &type, width, height, 1, values.data(), &transferred)) values.swap(transferred);
  releaseSurface();  // the texture may be attached to the framebuffer drawn to
  builtins::PixelUnpack tight;
  tight.alignment = 1;
  record(t->subImage(target, level, xoffset, yoffset, zoffset, width, target == GL_TEXTURE_1D ? 1 : height, 1,
                     format, type, values.data(), tight));
}

void Context::GetTexImage(GLenum target, GLint level, GLenum format, GLenum type, void* pixels) {
  VGPU_NOT_IN_BEGIN();
  const builtins::Texture* t = textureFor(target);
  if (!t || isProxyTarget(target)) return record(GL_INVALID_ENUM);
  if (format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX || format == GL_DEPTH_STENCIL)
    return record(GL_INVALID_ENUM);
  if (GLenum e = checkFormatType(format, type)) return record(e);
  const builtins::TextureLevel* lv = t->levelOf(target, level);
  if (!lv) return record(GL_INVALID_VALUE);
  if ((format == GL_DEPTH_COMPONENT) != (lv->format.base == GL_DEPTH_COMPONENT)) return record(GL_INVALID_OPERATION);
  if (!lv->defined()) return;
  bool failed = false;
  pixels = pixelBufferRange(GL_PIXEL_PACK_BUFFER, pixels, imageSpan(pack_, format, type, lv->width, lv->height, lv->depth),
                            &failed);
  if (!pixels) return;
  flushSurface();  // what was drawn into the level
  // The level's texels are RGBA as sampling sees them; GL 2.1 table 6.1 returns a luminance or
  // intensity as red alone (green and blue 0, alpha 1 unless the format has alpha), and
  // luminance reads the red component, where packing a framebuffer's pixels would sum red,
  // green and blue.
  std::vector<float> values = lv->texels;
  // An sRGB image returns its stored encodings (GL 2.1 section 3.8.15 converts only sampled texels).
  if (builtins::isSrgb(lv->format))
    for (size_t i = 0; i < values.size(); ++i)
      if (i % 4 != 3) values[i] = float(builtins::linearToSrgb(values[i])) / 255.0f;
  const GLenum base = lv->format.base;
  const bool redOnly = base == GL_LUMINANCE || base == GL_LUMINANCE_ALPHA || base == GL_INTENSITY;
  if (redOnly || format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA)
    for (size_t i = 0; i < values.size(); i += 4) values[i + 1] = values[i + 2] = 0.0f;
  if (base == GL_LUMINANCE || base == GL_INTENSITY)
    for (size_t i = 3; i < values.size(); i += 4) values[i] = 1.0f;
  const size_t slice = size_t(lv->width) * size_t(lv->height) * 4;
  const PixelAddress a = addressOf(pack_, format, type, lv->width, lv->height);
  for (int z = 0; z < lv->depth; ++z)
    packImage(pack_, format, type, lv->width, lv->height, values.data() + size_t(z) * slice,
              static_cast<uint8_t*>(pixels) + size_t(z) * a.imageBytes);
}

}  // namespace vgpu::ctx
