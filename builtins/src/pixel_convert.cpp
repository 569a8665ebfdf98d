// Client pixels (format, type, unpack state) -> quantised RGBA texels, by the
// GL 2.1 unpacking rules (section 3.6) and the texture component selection of
// table 3.15.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "gl_enums.h"
#include "texture_internal.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {

namespace {

using K = InternalFormat::Kind;

struct FormatRow {
  GLint internal;
  GLenum sized, base;
  K kind;
  int bits;
};

const FormatRow kFormats[] = {
    {GL_RGBA, GL_RGBA8, GL_RGBA, K::UNorm, 8}, {4, GL_RGBA8, GL_RGBA, K::UNorm, 8},
    {GL_RGBA8, GL_RGBA8, GL_RGBA, K::UNorm, 8}, {GL_RGBA2, GL_RGBA8, GL_RGBA, K::UNorm, 8},
    {GL_RGBA4, GL_RGBA8, GL_RGBA, K::UNorm, 8}, {GL_RGB5_A1, GL_RGBA8, GL_RGBA, K::UNorm, 8},
    {GL_RGB10_A2, GL_RGBA16, GL_RGBA, K::UNorm, 16}, {GL_RGBA12, GL_RGBA16, GL_RGBA, K::UNorm, 16},
    {GL_RGBA16, GL_RGBA16, GL_RGBA, K::UNorm, 16},
    {GL_RGB, GL_RGB8, GL_RGB, K::UNorm, 8}, {3, GL_RGB8, GL_RGB, K::UNorm, 8},
    {GL_RGB8, GL_RGB8, GL_RGB, K::UNorm, 8}, {GL_R3_G3_B2, GL_RGB8, GL_RGB, K::UNorm, 8},
    {GL_RGB4, GL_RGB8, GL_RGB, K::UNorm, 8}, {GL_RGB5, GL_RGB8, GL_RGB, K::UNorm, 8},
    {GL_RGB10, GL_RGB16, GL_RGB, K::UNorm, 16}, {GL_RGB12, GL_RGB16, GL_RGB, K::UNorm, 16},
    {GL_RGB16, GL_RGB16, GL_RGB, K::UNorm, 16},
    {GL_LUMINANCE, GL_LUMINANCE8, GL_LUMINANCE, K::UNorm, 8}, {1, GL_LUMINANCE8, GL_LUMINANCE, K::UNorm, 8},
    {GL_LUMINANCE4, GL_LUMINANCE8, GL_LUMINANCE, K::UNorm, 8},
    {GL_LUMINANCE8, GL_LUMINANCE8, GL_LUMINANCE, K::UNorm, 8},
    {GL_LUMINANCE12, GL_LUMINANCE16, GL_LUMINANCE, K::UNorm, 16},
    {GL_LUMINANCE16, GL_LUMINANCE16, GL_LUMINANCE, K::UNorm, 16},
    {GL_LUMINANCE_ALPHA, GL_LUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, K::UNorm, 8},
    {2, GL_LUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, K::UNorm, 8},
    {GL_LUMINANCE4_ALPHA4, GL_LUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, K::UNorm, 8},
    {GL_LUMINANCE6_ALPHA2, GL_LUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, K::UNorm, 8},
    {GL_LUMINANCE8_ALPHA8, GL_LUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, K::UNorm, 8},
    {GL_LUMINANCE12_ALPHA4, GL_LUMINANCE16_ALPHA16, GL_LUMINANCE_ALPHA, K::UNorm, 16},
    {GL_LUMINANCE12_ALPHA12, GL_LUMINANCE16_ALPHA16, GL_LUMINANCE_ALPHA, K::UNorm, 16},
    {GL_LUMINANCE16_ALPHA16, GL_LUMINANCE16_ALPHA16, GL_LUMINANCE_ALPHA, K::UNorm, 16},
    {GL_ALPHA, GL_ALPHA8, GL_ALPHA, K::UNorm, 8}, {GL_ALPHA4, GL_ALPHA8, GL_ALPHA, K::UNorm, 8},
    {GL_ALPHA8, GL_ALPHA8, GL_ALPHA, K::UNorm, 8}, {GL_ALPHA12, GL_ALPHA16, GL_ALPHA, K::UNorm, 16},
    {GL_ALPHA16, GL_ALPHA16, GL_ALPHA, K::UNorm, 16},
    {GL_INTENSITY, GL_INTENSITY8, GL_INTENSITY, K::UNorm, 8},
    {GL_INTENSITY4, GL_INTENSITY8, GL_INTENSITY, K::UNorm, 8},
    {GL_INTENSITY8, GL_INTENSITY8, GL_INTENSITY, K::UNorm, 8},
    {GL_INTENSITY12, GL_INTENSITY16, GL_INTENSITY, K::UNorm, 16},
    {GL_INTENSITY16, GL_INTENSITY16, GL_INTENSITY, K::UNorm, 16},
    // The generic compressed formats: with no specific compressed format to choose, each is its
    // base internal format, stored uncompressed (GL 2.1 section 3.8.3).
    {GL_COMPRESSED_RGB, GL_RGB8, GL_RGB, K::UNorm, 8}, {GL_COMPRESSED_RGBA, GL_RGBA8, GL_RGBA, K::UNorm, 8},
    {GL_COMPRESSED_ALPHA, GL_ALPHA8, GL_ALPHA, K::UNorm, 8},
    {GL_COMPRESSED_LUMINANCE, GL_LUMINANCE8, GL_LUMINANCE, K::UNorm, 8},
    {GL_COMPRESSED_LUMINANCE_ALPHA, GL_LUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, K::UNorm, 8},
    {GL_COMPRESSED_INTENSITY, GL_INTENSITY8, GL_INTENSITY, K::UNorm, 8},
    {GL_RED, GL_R8, GL_RED, K::UNorm, 8}, {GL_R8, GL_R8, GL_RED, K::UNorm, 8},
    {GL_R16, GL_R16, GL_RED, K::UNorm, 16}, {GL_RG, GL_RG8, GL_RG, K::UNorm, 8},
    {GL_RG8, GL_RG8, GL_RG, K::UNorm, 8}, {GL_RG16, GL_RG16, GL_RG, K::UNorm, 16},
    {GL_R8_SNORM, GL_R8_SNORM, GL_RED, K::SNorm, 8}, {GL_RG8_SNORM, GL_RG8_SNORM, GL_RG, K::SNorm, 8},
    {GL_RGB8_SNORM, GL_RGB8_SNORM, GL_RGB, K::SNorm, 8}, {GL_RGBA8_SNORM, GL_RGBA8_SNORM, GL_RGBA, K::SNorm, 8},
    {GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, K::UNorm, 24},
    {GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT, K::UNorm, 16},
    {GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, K::UNorm, 24},
    {GL_DEPTH_COMPONENT32, GL_DEPTH_COMPONENT32, GL_DEPTH_COMPONENT, K::Float, 32},
    {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, K::Float, 32},
    {GL_DEPTH_STENCIL, GL_DEPTH24_STENCIL8, GL_DEPTH_COMPONENT, K::UNorm, 24},
    {GL_DEPTH24_STENCIL8, GL_DEPTH24_STENCIL8, GL_DEPTH_COMPONENT, K::UNorm, 24},
    {GL_DEPTH32F_STENCIL8, GL_DEPTH32F_STENCIL8, GL_DEPTH_COMPONENT, K::Float, 32},
    {GL_RGBA32F, GL_RGBA32F, GL_RGBA, K::Float, 32}, {GL_RGB32F, GL_RGB32F, GL_RGB, K::Float, 32},
    {GL_RG32F, GL_RG32F, GL_RG, K::Float, 32}, {GL_R32F, GL_R32F, GL_RED, K::Float, 32},
    {GL_ALPHA32F_ARB, GL_ALPHA32F_ARB, GL_ALPHA, K::Float, 32},
    {GL_INTENSITY32F_ARB, GL_INTENSITY32F_ARB, GL_INTENSITY, K::Float, 32},
    {GL_LUMINANCE32F_ARB, GL_LUMINANCE32F_ARB, GL_LUMINANCE, K::Float, 32},
    {GL_LUMINANCE_ALPHA32F_ARB, GL_LUMINANCE_ALPHA32F_ARB, GL_LUMINANCE_ALPHA, K::Float, 32},
    {GL_RGBA16F, GL_RGBA16F, GL_RGBA, K::Half, 16}, {GL_RGB16F, GL_RGB16F, GL_RGB, K::Half, 16},
    {GL_RG16F, GL_RG16F, GL_RG, K::Half, 16}, {GL_R16F, GL_R16F, GL_RED, K::Half, 16},
    {GL_ALPHA16F_ARB, GL_ALPHA16F_ARB, GL_ALPHA, K::Half, 16},
    {GL_INTENSITY16F_ARB, GL_INTENSITY16F_ARB, GL_INTENSITY, K::Half, 16},
    {GL_LUMINANCE16F_ARB, GL_LUMINANCE16F_ARB, GL_LUMINANCE, K::Half, 16},
    {GL_LUMINANCE_ALPHA16F_ARB, GL_LUMINANCE_ALPHA16F_ARB, GL_LUMINANCE_ALPHA, K::Half, 16},
    // sRGB (GL 2.1 section 3.8.15); the generic compressed ones stored uncompressed, as above.
    {GL_SRGB, GL_SRGB8, GL_RGB, K::SRGB, 8}, {GL_SRGB8, GL_SRGB8, GL_RGB, K::SRGB, 8},
    {GL_SRGB_ALPHA, GL_SRGB8_ALPHA8, GL_RGBA, K::SRGB, 8}, {GL_SRGB8_ALPHA8, GL_SRGB8_ALPHA8, GL_RGBA, K::SRGB, 8},
    {GL_SLUMINANCE, GL_SLUMINANCE8, GL_LUMINANCE, K::SRGB, 8},
    {GL_SLUMINANCE8, GL_SLUMINANCE8, GL_LUMINANCE, K::SRGB, 8},
    {GL_SLUMINANCE_ALPHA, GL_SLUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, K::SRGB, 8},
    {GL_SLUMINANCE8_ALPHA8, GL_SLUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, K::SRGB, 8},
    {GL_COMPRESSED_SRGB, GL_SRGB8, GL_RGB, K::SRGB, 8},
    {GL_COMPRESSED_SRGB_ALPHA, GL_SRGB8_ALPHA8, GL_RGBA, K::SRGB, 8},
    {GL_COMPRESSED_SLUMINANCE, GL_SLUMINANCE8, GL_LUMINANCE, K::SRGB, 8},
    {GL_COMPRESSED_SLUMINANCE_ALPHA, GL_SLUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, K::SRGB, 8},
};

// The linear value of each 8-bit sRGB encoding, by GL 2.1 equation 3.29 in double precision.
const std::array<float, 256>& srgbTable() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) {
      const double c = double(i) / 255.0;
      t[size_t(i)] = float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    return t;
  }();
  return table;
}

float halfToFloat(uint16_t h) {
  uint32_t sign = uint32_t(h >> 15) << 31, exp = (h >> 10) & 0x1f, mant = h & 0x3ff;
  float f;
  if (exp == 0) {
    f = std::ldexp(float(mant), -24);
  } else if (exp == 31) {
    f = mant ? NAN : INFINITY;
  } else {
    f = std::ldexp(float(mant | 0x400), int(exp) - 25);
  }
  uint32_t bits;
  std::memcpy(&bits, &f, 4);
  bits |= sign;
  std::memcpy(&f, &bits, 4);
  return f;
}

// Rounds to the nearest half-precision value (round to nearest even).
float quantizeHalf(float v) {
  if (!std::isfinite(v)) return v;
  float a = std::fabs(v);
  if (a >= 65520.0f) return std::copysign(INFINITY, v);
  int e;
  std::frexp(a, &e);  // a = m * 2^e, m in [0.5, 1)
  int step = std::max(e - 11, -24);  // 11 significant bits; subnormals below 2^-14
  float q = std::ldexp(std::nearbyint(std::ldexp(a, -step)), step);
  return std::copysign(q, v);
}

int componentsOf(GLenum format) {
  switch (format) {
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: case GL_DEPTH_COMPONENT:
      return 1;
    case GL_LUMINANCE_ALPHA: case GL_RG: return 2;
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    default: return 0;
  }
}

struct Packed {
  GLenum type;
  int bytes;
  int components;
  int bits[4];  // from the most significant field down, as GL lists them
  bool reversed;
};

const Packed kPacked[] = {
    {GL_UNSIGNED_BYTE_3_3_2, 1, 3, {3, 3, 2, 0}, false},
    {GL_UNSIGNED_BYTE_2_3_3_REV, 1, 3, {2, 3, 3, 0}, true},
    {GL_UNSIGNED_SHORT_5_6_5, 2, 3, {5, 6, 5, 0}, false},
    {GL_UNSIGNED_SHORT_5_6_5_REV, 2, 3, {5, 6, 5, 0}, true},
    {GL_UNSIGNED_SHORT_4_4_4_4, 2, 4, {4, 4, 4, 4}, false},
    {GL_UNSIGNED_SHORT_4_4_4_4_REV, 2, 4, {4, 4, 4, 4}, true},
    {GL_UNSIGNED_SHORT_5_5_5_1, 2, 4, {5, 5, 5, 1}, false},
    {GL_UNSIGNED_SHORT_1_5_5_5_REV, 2, 4, {1, 5, 5, 5}, true},
    {GL_UNSIGNED_INT_8_8_8_8, 4, 4, {8, 8, 8, 8}, false},
    {GL_UNSIGNED_INT_8_8_8_8_REV, 4, 4, {8, 8, 8, 8}, true},
    {GL_UNSIGNED_INT_10_10_10_2, 4, 4, {10, 10, 10, 2}, false},
    {GL_UNSIGNED_INT_2_10_10_10_REV, 4, 4, {2, 10, 10, 10}, true},
};

int scalarBytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_HALF_FLOAT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    default: return 0;
  }
}

uint32_t load(const uint8_t* p, int bytes, bool swap) {
  uint8_t b[4] = {};
  const int n = std::clamp(bytes, 0, 4);
  for (int i = 0; i < n; ++i) b[i] = p[swap ? n - 1 - i : i];  // GL_UNPACK_SWAP_BYTES
  if (bytes == 1) return b[0];
  if (bytes == 2) {
    uint16_t v;
    std::memcpy(&v, b, 2);
    return v;
  }
  uint32_t v;
  std::memcpy(&v, b, 4);
  return v;
}

// One scalar of a non-packed type, normalised as GL converts to float
// (signed types by the GL 4.2+ rule Mesa uses for textures).
float scalarValue(const uint8_t* p, GLenum type, bool swap) {
  uint32_t v = load(p, scalarBytes(type), swap);
  switch (type) {
    case GL_UNSIGNED_BYTE: return float(v) / 255.0f;
    case GL_BYTE: return std::max(float(int8_t(v)) / 127.0f, -1.0f);
    case GL_UNSIGNED_SHORT: return float(v) / 65535.0f;
    case GL_SHORT: return std::max(float(int16_t(v)) / 32767.0f, -1.0f);
    case GL_UNSIGNED_INT: return float(double(v) / 4294967295.0);
    case GL_INT: return float(std::max(double(int32_t(v)) / 2147483647.0, -1.0));
    case GL_HALF_FLOAT: return halfToFloat(uint16_t(v));
    case GL_FLOAT: {
      float f;
      std::memcpy(&f, &v, 4);
      return f;
    }
  }
  return 0;
}

// A format's quantisation with its constants worked out once (convertPixels quantises every
// component of an image with one).
struct Quantizer {
  K kind;
  int bits;
  double maxD;  // 2^bits - 1 (2^(bits-1) - 1 for SNorm)
  float maxF;
  explicit Quantizer(const InternalFormat& f)
      : kind(f.kind), bits(f.bits),
        maxD(f.kind == K::SNorm ? std::ldexp(1.0, f.bits - 1) - 1.0 : std::ldexp(1.0, f.bits) - 1.0),
        maxF(float(maxD)) {}
  float operator()(float v) const {
    switch (kind) {
      case K::Float: return v;
      case K::Half: return quantizeHalf(v);
      // Colour channels: the product is rounded to float before rounding to the nearest
      // even integer, as Mesa stores texels: 0.3 in RGBA8 is 76 (0.3f * 255 is 76.5f),
      // not 77. Depth (24 bits) keeps the exact product.
      case K::SRGB:  // the alpha channel: 8-bit linear (colour channels: stored())
      case K::UNorm: {
        if (bits > 16) {
          double c = std::min(1.0, std::max(0.0, double(v)));
          return float(std::nearbyint(c * maxD) / maxD);
        }
        const float c = std::min(1.0f, std::max(0.0f, v));
        return float(double(std::nearbyint(c * maxF)) / double(maxF));
      }
      case K::SNorm: {
        const float c = std::min(1.0f, std::max(-1.0f, v));
        return float(double(std::nearbyint(c * maxF)) / double(maxF));
      }
    }
    return v;
  }
  // The stored value of component `channel` (0-3, R G B A) of a client pixel: an sRGB colour
  // channel is an encoding, rounded to 8 bits as UNorm rounds, kept as its linear value.
  float operator()(float v, int channel) const {
    if (kind != K::SRGB || channel >= 3) return (*this)(v);
    return srgbTable()[size_t((*this)(v) * 255.0f + 0.5f)];
  }
};

}  // namespace

namespace detail {

float quantizeLinear(float v, const InternalFormat& f, int channel) {
  if (isSrgb(f) && channel < 3) return srgbTable()[linearToSrgb(v)];
  return Quantizer(f)(v);
}

void expand(GLenum base, const float q[4], float t[4]) {
  switch (base) {
    case GL_RGBA: std::copy(q, q + 4, t); break;
    case GL_RGB: t[0] = q[0]; t[1] = q[1]; t[2] = q[2]; t[3] = 1; break;
    case GL_RG: t[0] = q[0]; t[1] = q[1]; t[2] = 0; t[3] = 1; break;
    case GL_RED: t[0] = q[0]; t[1] = 0; t[2] = 0; t[3] = 1; break;
    case GL_LUMINANCE: t[0] = t[1] = t[2] = q[0]; t[3] = 1; break;
    case GL_LUMINANCE_ALPHA: t[0] = t[1] = t[2] = q[0]; t[3] = q[3]; break;
    case GL_ALPHA: t[0] = t[1] = t[2] = 0; t[3] = q[3]; break;
    case GL_INTENSITY: t[0] = t[1] = t[2] = t[3] = q[0]; break;
    case GL_DEPTH_COMPONENT: t[0] = q[0]; t[1] = 0; t[2] = 0; t[3] = 1; break;
    default: std::copy(q, q + 4, t); break;
  }
}

}  // namespace detail

float srgbToLinear(uint8_t encoded) { return srgbTable()[encoded]; }

GLint reportedInternalFormat(GLint requested, const InternalFormat& f) {
  switch (requested) {
    case GL_COMPRESSED_RGB: case GL_COMPRESSED_RGBA: case GL_COMPRESSED_ALPHA: case GL_COMPRESSED_LUMINANCE:
    case GL_COMPRESSED_LUMINANCE_ALPHA: case GL_COMPRESSED_INTENSITY: case GL_COMPRESSED_SRGB:
    case GL_COMPRESSED_SRGB_ALPHA: case GL_COMPRESSED_SLUMINANCE: case GL_COMPRESSED_SLUMINANCE_ALPHA:
      return GLint(f.sized);
    default: return requested;
  }
}

uint8_t linearToSrgb(float linear) {
  const double l = std::min(1.0, std::max(0.0, double(linear)));  // NaN: 0
  const double c = l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
  return uint8_t(std::nearbyint(std::min(1.0, std::max(0.0, c)) * 255.0));
}

bool lookupInternalFormat(GLint internalFormat, InternalFormat* out) {
  for (const FormatRow& r : kFormats) {
    if (r.internal == internalFormat) {
      *out = InternalFormat{r.sized, r.base, r.kind, r.bits};
      return true;
    }
  }
  return false;
}

// GL_DEPTH_STENCIL pixels (GL_ARB_framebuffer_object, GL_ARB_depth_buffer_float) into a depth-stencil
// format: their depth, as GL_DEPTH_COMPONENT floats would give it (textures keep no stencil).
GLenum convertDepthStencil(const InternalFormat& internal, int width, int height, int depth, GLenum format,
                           GLenum type, const void* pixels, const PixelUnpack& unpack, std::vector<float>* texels) {
  if (format != GL_DEPTH_STENCIL) return GL_INVALID_OPERATION;
  if (type != GL_UNSIGNED_INT_24_8 && type != GL_FLOAT_32_UNSIGNED_INT_24_8_REV) return GL_INVALID_ENUM;
  if (internal.sized != GL_DEPTH24_STENCIL8 && internal.sized != GL_DEPTH32F_STENCIL8) return GL_INVALID_OPERATION;
  if (unpack.alignment != 1 && unpack.alignment != 2 && unpack.alignment != 4 && unpack.alignment != 8)
    return GL_INVALID_VALUE;
  std::vector<float> values;
  if (pixels && width > 0 && height > 0 && depth > 0) {
    const size_t bytes = type == GL_UNSIGNED_INT_24_8 ? 4 : 8;
    const size_t rowLen = size_t(unpack.rowLength > 0 ? unpack.rowLength : width);
    const size_t a = size_t(unpack.alignment);
    const size_t rowBytes = (rowLen * bytes + a - 1) / a * a;
    const size_t imageBytes = rowBytes * size_t(unpack.imageHeight > 0 ? unpack.imageHeight : height);
    const uint8_t* src = static_cast<const uint8_t*>(pixels);
    values.resize(size_t(width) * size_t(height) * size_t(depth));
    for (int z = 0; z < depth; ++z)
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
          const uint8_t* p = src + size_t(z) * imageBytes + size_t(y) * rowBytes + size_t(x) * bytes;
          const uint32_t v = load(p, 4, unpack.swapBytes);
          float d;
          if (type == GL_UNSIGNED_INT_24_8) d = float(double(v >> 8) / 16777215.0);  // depth in the top 24 bits
          else std::memcpy(&d, &v, 4);                                               // a float, then the stencil word
          values[(size_t(z) * size_t(height) + size_t(y)) * size_t(width) + size_t(x)] = d;
        }
  }
  PixelUnpack tight;
  tight.alignment = 1;
  return convertPixels(internal, width, height, depth, GL_DEPTH_COMPONENT, GL_FLOAT, values.empty() ? nullptr : values.data(),
                       tight, texels);
}

GLenum convertPixels(const InternalFormat& internal, int width, int height, int depth, GLenum format, GLenum type,
                     const void* pixels, const PixelUnpack& unpack, std::vector<float>* texels) {
  if (format == GL_DEPTH_STENCIL || type == GL_UNSIGNED_INT_24_8 || type == GL_FLOAT_32_UNSIGNED_INT_24_8_REV)
    return convertDepthStencil(internal, width, height, depth, format, type, pixels, unpack, texels);
  int n = componentsOf(format);
  if (n == 0) return GL_INVALID_ENUM;
  const Packed* packed = nullptr;
  for (const Packed& p : kPacked)
    if (p.type == type) packed = &p;
  int elemBytes = packed ? packed->bytes : scalarBytes(type);
  if (elemBytes == 0) return GL_INVALID_ENUM;
  if (packed) {
    bool bgrOk = packed->components == 4 ? (format == GL_RGBA || format == GL_BGRA)
                                         : format == GL_RGB;
    if (!bgrOk) return GL_INVALID_OPERATION;
  }
  bool depthSrc = format == GL_DEPTH_COMPONENT;
  bool depthDst = internal.base == GL_DEPTH_COMPONENT;
  if (depthSrc != depthDst) return GL_INVALID_OPERATION;
  if (unpack.alignment != 1 && unpack.alignment != 2 && unpack.alignment != 4 && unpack.alignment != 8)
    return GL_INVALID_VALUE;

  size_t count = size_t(width) * height * depth;
  texels->assign(count * 4, 0.0f);
  if (!pixels || count == 0) {
    // Undefined contents: zero components, expanded like any texel (RGB gets alpha 1).
    const float zero[4] = {0, 0, 0, 0};
    for (size_t i = 0; i < count; ++i) detail::expand(internal.base, zero, &(*texels)[i * 4]);
    return GL_NO_ERROR;
  }

  // GL 2.1 eq. 3.13: row stride in elements, padded to the unpack alignment.
  int rowLen = unpack.rowLength > 0 ? unpack.rowLength : width;
  int perPixel = packed ? 1 : n;
  size_t rowBytes = size_t(perPixel) * elemBytes * rowLen;
  size_t a = size_t(unpack.alignment);
  if (size_t(elemBytes) < a) rowBytes = (rowBytes + a - 1) / a * a;
  size_t imageBytes = rowBytes * size_t(unpack.imageHeight > 0 ? unpack.imageHeight : height);
  const uint8_t* src = static_cast<const uint8_t*>(pixels);
  const Quantizer quantizer(internal);
  const bool plainFloats = type == GL_FLOAT && !unpack.swapBytes;  // what scalarValue gives, by a copy
  // (Equal for every channel: an sRGB encoding of 0 or 1 is that linear value.)
  const float stored0 = quantizer(0.0f), stored1 = quantizer(1.0f);

  // RGBA bytes into a colour format: each component's stored value is a function of its byte
  // alone (scalarValue, then the quantizer), so it is looked up in a table of those values.
  if (format == GL_RGBA && type == GL_UNSIGNED_BYTE && !depthDst) {
    float table[256], alpha[256];
    for (int b = 0; b < 256; ++b) table[b] = quantizer(float(b) / 255.0f, 0), alpha[b] = quantizer(float(b) / 255.0f, 3);
    for (int z = 0; z < depth; ++z)
      for (int y = 0; y < height; ++y) {
        const uint8_t* row = src + z * imageBytes + y * rowBytes;
        float* out = &(*texels)[(size_t(z) * height + y) * width * 4];
        for (int x = 0; x < width; ++x) {
          const float q[4] = {table[row[4 * x]], table[row[4 * x + 1]], table[row[4 * x + 2]], alpha[row[4 * x + 3]]};
          detail::expand(internal.base, q, out + size_t(x) * 4);
        }
      }
    return GL_NO_ERROR;
  }

  for (int z = 0; z < depth; ++z) {
    for (int y = 0; y < height; ++y) {
      const uint8_t* row = src + z * imageBytes + y * rowBytes;
      for (int x = 0; x < width; ++x) {
        float c[4] = {0, 0, 0, 0};
        if (packed) {
          uint32_t v = load(row + size_t(x) * elemBytes, elemBytes, unpack.swapBytes);
          int shift = elemBytes * 8;
          int comps = packed->components;
          for (int k = 0; k < comps; ++k) {
            // Non-reversed types list fields from the top bit; _REV types from the bottom.
            int bits = packed->bits[k];
            if (!packed->reversed) {
              shift -= bits;
              c[k] = float((v >> shift) & ((1u << bits) - 1)) / float((1u << bits) - 1);
            } else {
              int bitsLow = packed->bits[comps - 1 - k];
              int lowShift = 0;
              for (int j = comps - 1; j > comps - 1 - k; --j) lowShift += packed->bits[j];
              c[k] = float((v >> lowShift) & ((1u << bitsLow) - 1)) / float((1u << bitsLow) - 1);
            }
          }
        } else if (plainFloats) {
          std::memcpy(c, row + size_t(x) * size_t(n) * 4, size_t(n) * 4);
        } else {
          for (int k = 0; k < n; ++k)
            c[k] = scalarValue(row + (size_t(x) * n + k) * elemBytes, type, unpack.swapBytes);
        }
        // Components of the client format -> R, G, B, A (with the L -> RGB copy of GL 2.1 3.6.4).
        float rgba[4] = {0, 0, 0, 1};
        switch (format) {
          case GL_RED: case GL_DEPTH_COMPONENT: rgba[0] = c[0]; break;
          case GL_GREEN: rgba[1] = c[0]; break;
          case GL_BLUE: rgba[2] = c[0]; break;
          case GL_ALPHA: rgba[3] = c[0]; break;
          case GL_LUMINANCE: rgba[0] = rgba[1] = rgba[2] = c[0]; break;
          case GL_LUMINANCE_ALPHA: rgba[0] = rgba[1] = rgba[2] = c[0]; rgba[3] = c[1]; break;
          case GL_RG: rgba[0] = c[0]; rgba[1] = c[1]; break;
          case GL_RGB: rgba[0] = c[0]; rgba[1] = c[1]; rgba[2] = c[2]; break;
          case GL_BGR: rgba[0] = c[2]; rgba[1] = c[1]; rgba[2] = c[0]; break;
          case GL_RGBA: std::copy(c, c + 4, rgba); break;
          case GL_BGRA: rgba[0] = c[2]; rgba[1] = c[1]; rgba[2] = c[0]; rgba[3] = c[3]; break;
        }
        // Fixed-point depth keeps [0, 1] (GL 2.1 3.6.5), even when stored as floats.
        if (depthDst && !isFloatDepth(internal.sized)) rgba[0] = std::min(1.0f, std::max(0.0f, rgba[0]));
        // The components a format lacks are +0 and 1 in every texel: their stored values once.
        float q[4];
        for (int k = 0; k < 4; ++k) {
          uint32_t bits;
          std::memcpy(&bits, &rgba[k], 4);
          q[k] = bits == 0u ? stored0 : bits == 0x3f800000u ? stored1 : quantizer(rgba[k], k);
        }
        // Table 3.15 component selection, then expansion to what sampling returns.
        detail::expand(internal.base, q, &(*texels)[((size_t(z) * height + y) * width + x) * 4]);
      }
    }
  }
  return GL_NO_ERROR;
}

}  // namespace vgpu::builtins
