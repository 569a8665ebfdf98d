// Texture objects: images, parameters, completeness and mipmap generation.
#include <algorithm>
#include <cmath>

#include "gl_enums.h"
#include "texture_internal.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {

namespace {

bool isMipmapFilter(GLenum f) {
  return f == GL_NEAREST_MIPMAP_NEAREST || f == GL_LINEAR_MIPMAP_NEAREST || f == GL_NEAREST_MIPMAP_LINEAR ||
         f == GL_LINEAR_MIPMAP_LINEAR;
}

bool isWrap(GLenum w) {
  return w == GL_REPEAT || w == GL_CLAMP || w == GL_CLAMP_TO_EDGE || w == GL_CLAMP_TO_BORDER ||
         w == GL_MIRRORED_REPEAT;
}

bool isCompareFunc(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }

int dims(GLenum target) {
  switch (target) {
    case GL_TEXTURE_1D: return 1;
    case GL_TEXTURE_3D: return 3;
    default: return 2;
  }
}

// Bilinear (trilinear for 3D) sample at the centre of a destination texel with
// clamp-to-edge: what Gallium's blit-based mipmap generation computes. For a
// power-of-two halving it is the 2x2(x2) box average.
void downsample(const TextureLevel& src, TextureLevel* dst) {
  dst->texels.assign(size_t(dst->width) * dst->height * dst->depth * 4, 0.0f);
  auto axis = [](int x, int srcN, int dstN, int* i0, int* i1, float* w) {
    float u = (float(x) + 0.5f) * float(srcN) / float(dstN) - 0.5f;
    u = std::min(std::max(u, 0.0f), float(srcN - 1));
    *i0 = int(std::floor(u));
    *i1 = std::min(*i0 + 1, srcN - 1);
    *w = u - float(*i0);
  };
  for (int z = 0; z < dst->depth; ++z) {
    int z0, z1;
    float wz;
    axis(z, src.depth, dst->depth, &z0, &z1, &wz);
    for (int y = 0; y < dst->height; ++y) {
      int y0, y1;
      float wy;
      axis(y, src.height, dst->height, &y0, &y1, &wy);
      for (int x = 0; x < dst->width; ++x) {
        int x0, x1;
        float wx;
        axis(x, src.width, dst->width, &x0, &x1, &wx);
        float stored[4];
        for (int c = 0; c < 4; ++c) {
          auto lerp = [](float a, float b, float w) { return a + w * (b - a); };
          auto plane = [&](int zz) {
            float top = lerp(src.texel(x0, y0, zz)[c], src.texel(x1, y0, zz)[c], wx);
            float bottom = lerp(src.texel(x0, y1, zz)[c], src.texel(x1, y1, zz)[c], wx);
            return lerp(top, bottom, wy);
          };
          stored[c] = detail::quantizeLinear(lerp(plane(z0), plane(z1), wz), src.format, c);
        }
        float* out = &dst->texels[((size_t(z) * dst->height + y) * dst->width + x) * 4];
        std::copy(stored, stored + 4, out);
      }
    }
  }
}

}  // namespace

Texture::Texture(GLenum target) : target_(target) {}

int Texture::maxLevels() const { return target_ == GL_TEXTURE_3D ? kMax3DTextureLevels : kMaxTextureLevels; }

namespace {

// The face of a cube map target (0 for other targets), or -1 when `imageTarget` does not name
// an image of a texture of `target`.
int faceOf(GLenum target, GLenum imageTarget) {
  if (target == GL_TEXTURE_CUBE_MAP) {
    if (imageTarget < GL_TEXTURE_CUBE_MAP_POSITIVE_X || imageTarget > GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) return -1;
    return int(imageTarget - GL_TEXTURE_CUBE_MAP_POSITIVE_X);
  }
  return imageTarget == target ? 0 : -1;
}

}  // namespace

const TextureLevel* Texture::levelOf(GLenum imageTarget, GLint level) const {
  const int face = faceOf(target_, imageTarget);
  if (face < 0 || level < 0 || level >= maxLevels()) return nullptr;
  return &faces_[face][level];
}

GLenum Texture::subImage(GLenum imageTarget, GLint level, GLint xoffset, GLint yoffset, GLint zoffset,
                         GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type,
                         const void* pixels, const PixelUnpack& unpack) {
  const int face = faceOf(target_, imageTarget);
  if (face < 0) return GL_INVALID_ENUM;
  if (level < 0 || level >= maxLevels()) return GL_INVALID_VALUE;
  const int d = dims(target_);
  if (d < 2) yoffset = 0, height = 1;
  if (d < 3) zoffset = 0, depth = 1;
  if (width < 0 || height < 0 || depth < 0) return GL_INVALID_VALUE;
  TextureLevel& lv = faces_[face][level];
  if (!lv.defined()) return GL_INVALID_OPERATION;
  if (xoffset < 0 || yoffset < 0 || zoffset < 0 || int64_t(xoffset) + width > lv.width ||
      int64_t(yoffset) + height > lv.height || int64_t(zoffset) + depth > lv.depth)
    return GL_INVALID_VALUE;
  if (width == 0 || height == 0 || depth == 0) return GL_NO_ERROR;
  std::vector<float> region;
  GLenum err = convertPixels(lv.format, width, height, depth, format, type, pixels, unpack, &region);
  if (err != GL_NO_ERROR) return err;
  for (int z = 0; z < depth; ++z)
    for (int y = 0; y < height; ++y)
      std::copy_n(&region[((size_t(z) * size_t(height) + size_t(y)) * size_t(width)) * 4], size_t(width) * 4,
                  &lv.texels[((size_t(z + zoffset) * size_t(lv.height) + size_t(y + yoffset)) * size_t(lv.width) +
                              size_t(xoffset)) * 4]);
  ++generation_;
  regenerateIfAuto(face, level);
  return GL_NO_ERROR;
}

GLenum Texture::image(GLenum imageTarget, GLint level, GLint internalFormat, GLsizei width, GLsizei height,
                      GLsizei depth, GLint border, GLenum format, GLenum type, const void* pixels,
                      const PixelUnpack& unpack) {
  int face = 0;
  if (target_ == GL_TEXTURE_CUBE_MAP) {
    if (imageTarget < GL_TEXTURE_CUBE_MAP_POSITIVE_X || imageTarget > GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
      return GL_INVALID_ENUM;
    face = int(imageTarget - GL_TEXTURE_CUBE_MAP_POSITIVE_X);
  } else if (imageTarget != target_) {
    return GL_INVALID_ENUM;
  }
  int d = dims(target_);
  if (d < 2) height = 1;
  if (d < 3) depth = 1;
  if (level < 0 || level >= maxLevels()) return GL_INVALID_VALUE;
  if (border != 0 && border != 1) return GL_INVALID_VALUE;
  if (width < 2 * border || (d >= 2 && height < 2 * border) || (d >= 3 && depth < 2 * border))
    return GL_INVALID_VALUE;
  int w = width - 2 * border, h = d >= 2 ? height - 2 * border : 1, z = d >= 3 ? depth - 2 * border : 1;
  int maxSize = 1 << (maxLevels() - 1);
  if (w > maxSize || h > maxSize || z > maxSize) return GL_INVALID_VALUE;
  if (target_ == GL_TEXTURE_CUBE_MAP && w != h) return GL_INVALID_VALUE;
  InternalFormat fmt;
  if (!lookupInternalFormat(internalFormat, &fmt)) return GL_INVALID_VALUE;
  if (fmt.base == GL_DEPTH_COMPONENT && target_ == GL_TEXTURE_3D) return GL_INVALID_OPERATION;

  std::vector<float> all;
  GLenum err = convertPixels(fmt, width, height, depth, format, type, pixels, unpack, &all);
  if (err != GL_NO_ERROR) return err;

  TextureLevel& lv = faces_[face][level];
  lv.width = w;
  lv.height = h;
  lv.depth = z;
  lv.format = fmt;
  lv.reportedFormat = reportedInternalFormat(internalFormat, fmt);
  if (border == 0) {
    lv.texels = std::move(all);
  } else {
    // Mesa strips border texels: keep the inner image.
    lv.texels.assign(size_t(w) * h * z * 4, 0.0f);
    int bz = d >= 3 ? 1 : 0, by = d >= 2 ? 1 : 0;
    for (int k = 0; k < z; ++k)
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
          std::copy_n(&all[((size_t(k + bz) * height + (j + by)) * width + (i + 1)) * 4], 4,
                      &lv.texels[((size_t(k) * h + j) * w + i) * 4]);
  }
  ++generation_;
  regenerateIfAuto(face, level);
  return GL_NO_ERROR;
}

void Texture::regenerateIfAuto(int face, int level) {
  if (!sampler_.generateMipmap || level != sampler_.baseLevel) return;
  (void)face;
  generateMipmap();
}

GLenum Texture::parameteri(GLenum pname, GLint param) {
  if (pname == GL_TEXTURE_BORDER_COLOR) return GL_INVALID_ENUM;  // needs four values
  float v = float(param);
  switch (pname) {
    // Integer parameters must not round-trip through float.
    case GL_TEXTURE_BASE_LEVEL:
    case GL_TEXTURE_MAX_LEVEL:
      if (param < 0) return GL_INVALID_VALUE;
      (pname == GL_TEXTURE_BASE_LEVEL ? sampler_.baseLevel : sampler_.maxLevel) = param;
      ++generation_;
      return GL_NO_ERROR;
    default: {
      GLenum e = GLenum(param);
      float f[4] = {v, 0, 0, 0};
      switch (pname) {
        case GL_TEXTURE_MIN_FILTER: case GL_TEXTURE_MAG_FILTER: case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T:
        case GL_TEXTURE_WRAP_R: case GL_TEXTURE_COMPARE_MODE: case GL_TEXTURE_COMPARE_FUNC:
        case GL_DEPTH_TEXTURE_MODE:
          f[0] = float(e);
          break;
      }
      return parameterfv(pname, f);
    }
  }
}

GLenum Texture::parameterfv(GLenum pname, const GLfloat* p) {
  GLenum e = enumFromFloat(p[0]);
  SamplerState& s = sampler_;
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      if (e != GL_NEAREST && e != GL_LINEAR && !isMipmapFilter(e)) return GL_INVALID_ENUM;
      s.minFilter = e;
      break;
    case GL_TEXTURE_MAG_FILTER:
      if (e != GL_NEAREST && e != GL_LINEAR) return GL_INVALID_ENUM;
      s.magFilter = e;
      break;
    case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T: case GL_TEXTURE_WRAP_R:
      if (!isWrap(e)) return GL_INVALID_ENUM;
      (pname == GL_TEXTURE_WRAP_S ? s.wrapS : pname == GL_TEXTURE_WRAP_T ? s.wrapT : s.wrapR) = e;
      break;
    case GL_TEXTURE_BORDER_COLOR:
      // GL 2.1 clamps the border colour to [0, 1].
      for (int k = 0; k < 4; ++k) s.borderColor[k] = std::min(1.0f, std::max(0.0f, p[k]));
      break;
    case GL_TEXTURE_MIN_LOD: s.minLod = p[0]; break;
    case GL_TEXTURE_MAX_LOD: s.maxLod = p[0]; break;
    case GL_TEXTURE_LOD_BIAS: s.lodBias = p[0]; break;
    case GL_TEXTURE_BASE_LEVEL:
    case GL_TEXTURE_MAX_LEVEL:
      return parameteri(pname, intFromFloat(p[0]));
    case GL_TEXTURE_COMPARE_MODE:
      if (e != GL_NONE && e != GL_COMPARE_R_TO_TEXTURE) return GL_INVALID_ENUM;
      s.compareMode = e;
      break;
    case GL_TEXTURE_COMPARE_FUNC:
      if (!isCompareFunc(e)) return GL_INVALID_ENUM;
      s.compareFunc = e;
      break;
    case GL_DEPTH_TEXTURE_MODE:
      if (e != GL_LUMINANCE && e != GL_INTENSITY && e != GL_ALPHA && e != GL_RED) return GL_INVALID_ENUM;
      s.depthMode = e;
      break;
    case GL_GENERATE_MIPMAP: s.generateMipmap = p[0] != 0; break;
    case GL_TEXTURE_PRIORITY: break;  // residency hints have no effect here
    case GL_TEXTURE_MAX_ANISOTROPY_EXT:
      if (p[0] < 1) return GL_INVALID_VALUE;
      break;  // anisotropic filtering is not implemented: isotropic filtering is a valid result
    default: return GL_INVALID_ENUM;
  }
  ++generation_;
  return GL_NO_ERROR;
}

int Texture::lastLevel() const {
  const TextureLevel& b = faces_[0][std::min(sampler_.baseLevel, kMaxTextureLevels - 1)];
  int size = std::max({b.width, b.height, b.depth});
  int p = sampler_.baseLevel;
  while (size > 1) {
    size >>= 1;
    ++p;
  }
  return std::min({p, sampler_.maxLevel, maxLevels() - 1});
}

bool Texture::complete() const {
  if (completeGeneration_ == generation_) return complete_;
  completeGeneration_ = generation_;
  complete_ = false;
  int base = sampler_.baseLevel;
  if (base >= maxLevels() || base > sampler_.maxLevel) return false;
  const TextureLevel& b0 = faces_[0][base];
  if (!b0.defined()) return false;
  for (int f = 1; f < faces(); ++f) {
    const TextureLevel& bf = faces_[f][base];
    if (!bf.defined() || bf.width != b0.width || bf.height != b0.height || bf.format.sized != b0.format.sized)
      return false;
  }
  if (isMipmapFilter(sampler_.minFilter)) {
    int q = lastLevel();
    for (int f = 0; f < faces(); ++f) {
      for (int l = base + 1; l <= q; ++l) {
        const TextureLevel& lv = faces_[f][l];
        int k = l - base;
        if (!lv.defined() || lv.format.sized != b0.format.sized || lv.width != std::max(1, b0.width >> k) ||
            lv.height != std::max(1, b0.height >> k) || lv.depth != std::max(1, b0.depth >> k))
          return false;
      }
    }
  }
  complete_ = true;
  return true;
}

GLenum Texture::generateMipmap() {
  int base = sampler_.baseLevel;
  if (base >= maxLevels()) return GL_INVALID_OPERATION;
  for (int f = 0; f < faces(); ++f) {
    const TextureLevel& b = faces_[f][base];
    if (!b.defined()) return GL_INVALID_OPERATION;
    if (b.width != faces_[0][base].width || b.format.sized != faces_[0][base].format.sized)
      return GL_INVALID_OPERATION;  // cube maps must be cube complete
  }
  int q = lastLevel();
  for (int f = 0; f < faces(); ++f) {
    for (int l = base + 1; l <= q; ++l) {
      const TextureLevel& src = faces_[f][l - 1];
      TextureLevel& dst = faces_[f][l];
      dst.width = std::max(1, src.width / 2);
      dst.height = std::max(1, src.height / 2);
      dst.depth = std::max(1, src.depth / 2);
      dst.format = src.format;
      dst.reportedFormat = src.reportedFormat;
      downsample(src, &dst);
    }
  }
  ++generation_;
  return GL_NO_ERROR;
}

bool Texture::isDepth() const {
  int base = std::min(sampler_.baseLevel, kMaxTextureLevels - 1);
  return faces_[0][base].format.base == GL_DEPTH_COMPONENT;
}

GLenum Texture::baseFormat() const {
  int base = std::min(sampler_.baseLevel, kMaxTextureLevels - 1);
  const TextureLevel& b = faces_[0][base];
  if (!b.defined()) return 0;
  if (b.format.base == GL_DEPTH_COMPONENT) return sampler_.depthMode == GL_RED ? GL_RGB : sampler_.depthMode;
  if (b.format.base == GL_RED || b.format.base == GL_RG) return GL_RGB;
  return b.format.base;
}

void Texture::size(int lod, int* width, int* height, int* depth) const {
  int l = sampler_.baseLevel + lod;
  *width = *height = *depth = 0;
  if (lod < 0 || l >= maxLevels()) return;
  const TextureLevel& lv = faces_[0][l];
  if (!lv.defined()) return;
  *width = lv.width;
  *height = lv.height;
  *depth = lv.depth;
}

}  // namespace vgpu::builtins
