// Client pixel memory <-> RGBA floats (GL 2.1 sections 3.6.4-3.6.5 unpacking, 4.3.2 packing).
#include "pixel_pack.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace vgpu::ctx {

namespace {

struct PackedType {
  GLenum type;
  int bytes, components;
  int bits[4];    // field widths, first component first
  bool reversed;  // _REV: the first component in the lowest bits
};

const PackedType kPackedTypes[] = {
    {GL_UNSIGNED_BYTE_3_3_2, 1, 3, {3, 3, 2, 0}, false},
    {GL_UNSIGNED_BYTE_2_3_3_REV, 1, 3, {3, 3, 2, 0}, true},
    {GL_UNSIGNED_SHORT_5_6_5, 2, 3, {5, 6, 5, 0}, false},
    {GL_UNSIGNED_SHORT_5_6_5_REV, 2, 3, {5, 6, 5, 0}, true},
    {GL_UNSIGNED_SHORT_4_4_4_4, 2, 4, {4, 4, 4, 4}, false},
    {GL_UNSIGNED_SHORT_4_4_4_4_REV, 2, 4, {4, 4, 4, 4}, true},
    {GL_UNSIGNED_SHORT_5_5_5_1, 2, 4, {5, 5, 5, 1}, false},
    {GL_UNSIGNED_SHORT_1_5_5_5_REV, 2, 4, {5, 5, 5, 1}, true},
    {GL_UNSIGNED_INT_8_8_8_8, 4, 4, {8, 8, 8, 8}, false},
    {GL_UNSIGNED_INT_8_8_8_8_REV, 4, 4, {8, 8, 8, 8}, true},
    {GL_UNSIGNED_INT_10_10_10_2, 4, 4, {10, 10, 10, 2}, false},
    {GL_UNSIGNED_INT_2_10_10_10_REV, 4, 4, {10, 10, 10, 2}, true},
};

const PackedType* packedType(GLenum type) {
  for (const PackedType& p : kPackedTypes)
    if (p.type == type) return &p;
  return nullptr;
}

int scalarSize(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    default: return 0;
  }
}

bool isIndexFormat(GLenum format) { return format == GL_STENCIL_INDEX || format == GL_COLOR_INDEX; }

// GL_DEPTH_STENCIL's types: depth in the top 24 bits and stencil in the low 8 of a word, or a
// float depth and a word whose low 8 bits are the stencil.
bool isDepthStencilType(GLenum type) { return type == GL_UNSIGNED_INT_24_8 || type == GL_FLOAT_32_UNSIGNED_INT_24_8_REV; }
int depthStencilBytes(GLenum type) { return type == GL_UNSIGNED_INT_24_8 ? 4 : 8; }

uint32_t loadBytes(const uint8_t* p, int n, bool swap) {
  uint8_t b[4] = {};
  for (int i = 0; i < n; ++i) b[i] = p[swap ? n - 1 - i : i];
  uint32_t v = 0;
  if (n == 1) v = b[0];
  else if (n == 2) { uint16_t s; std::memcpy(&s, b, 2); v = s; }
  else std::memcpy(&v, b, 4);
  return v;
}

void storeBytes(uint8_t* p, int n, uint32_t v, bool swap) {
  uint8_t b[4];
  if (n == 1) b[0] = uint8_t(v);
  else if (n == 2) { uint16_t s = uint16_t(v); std::memcpy(b, &s, 2); }
  else std::memcpy(b, &v, 4);
  for (int i = 0; i < n; ++i) p[swap ? n - 1 - i : i] = b[i];
}

// One component as table 2.9 converts it to float (index formats: the integer itself).
float toFloat(uint32_t raw, GLenum type, bool normalize) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return normalize ? float(raw) / 255.0f : float(raw);
    case GL_BYTE: return normalize ? (2.0f * float(int8_t(raw)) + 1) / 255.0f : float(int8_t(raw));
    case GL_UNSIGNED_SHORT: return normalize ? float(raw) / 65535.0f : float(raw);
    case GL_SHORT: return normalize ? (2.0f * float(int16_t(raw)) + 1) / 65535.0f : float(int16_t(raw));
    case GL_UNSIGNED_INT: return normalize ? float(double(raw) / 4294967295.0) : float(raw);
    case GL_INT: return normalize ? float((2.0 * double(int32_t(raw)) + 1) / 4294967295.0) : float(int32_t(raw));
    case GL_FLOAT: { float f; std::memcpy(&f, &raw, 4); return f; }
    default: return 0;
  }
}

// Table 4.7: float -> the type's integer (colours clamped to [0,1] before, as read-back is).
uint32_t fromFloat(float v, GLenum type, bool normalize) {
  if (type == GL_FLOAT) { uint32_t r; std::memcpy(&r, &v, 4); return r; }
  if (!normalize) {  // index values: the integer, masked to the type's width
    int64_t i = int64_t(std::floor(v + 0.5f));
    return uint32_t(i);
  }
  double c = std::clamp(double(v), type == GL_BYTE || type == GL_SHORT || type == GL_INT ? -1.0 : 0.0, 1.0);
  // An 8-bit framebuffer value k/255 arrives as the nearest float; 32-bit results need the
  // exact fraction (Mesa's k * 0x01010101), not the float's error times 2^32.
  const double k = std::nearbyint(c * 255.0);
  if (std::fabs(c * 255.0 - k) < 1e-4) c = k / 255.0;
  switch (type) {
    case GL_UNSIGNED_BYTE: return uint32_t(std::lround(c * 255.0));
    case GL_BYTE: return uint32_t(uint8_t(int8_t(std::lround(c * 127.0))));
    case GL_UNSIGNED_SHORT: return uint32_t(std::lround(c * 65535.0));
    case GL_SHORT: return uint32_t(uint16_t(int16_t(std::lround(c * 32767.0))));
    case GL_UNSIGNED_INT: return uint32_t(std::llround(c * 4294967295.0));
    case GL_INT: return uint32_t(int32_t(std::llround(c * 2147483647.0)));
    default: return 0;
  }
}

// Positions of a format's components in RGBA (L reads R; packing computes L separately).
int componentSlots(GLenum format, int slots[4]) {
  switch (format) {
    case GL_RED: case GL_LUMINANCE: case GL_DEPTH_COMPONENT: case GL_STENCIL_INDEX: case GL_COLOR_INDEX:
      slots[0] = 0;
      return 1;
    case GL_GREEN: slots[0] = 1; return 1;
    case GL_BLUE: slots[0] = 2; return 1;
    case GL_ALPHA: slots[0] = 3; return 1;
    case GL_LUMINANCE_ALPHA: slots[0] = 0, slots[1] = 3; return 2;
    case GL_RGB: slots[0] = 0, slots[1] = 1, slots[2] = 2; return 3;
    case GL_BGR: slots[0] = 2, slots[1] = 1, slots[2] = 0; return 3;
    case GL_RGBA: slots[0] = 0, slots[1] = 1, slots[2] = 2, slots[3] = 3; return 4;
    case GL_BGRA: slots[0] = 2, slots[1] = 1, slots[2] = 0, slots[3] = 3; return 4;
    default: return 0;
  }
}

}  // namespace

int pixelComponents(GLenum format) {
  int slots[4];
  return componentSlots(format, slots);
}

GLenum checkFormatType(GLenum format, GLenum type) {
  if (format == GL_DEPTH_STENCIL || isDepthStencilType(type)) {
    if (format != GL_DEPTH_STENCIL) return GL_INVALID_OPERATION;
    return isDepthStencilType(type) ? 0 : GL_INVALID_ENUM;
  }
  const int n = pixelComponents(format);
  if (n == 0) return GL_INVALID_ENUM;
  if (type == GL_BITMAP) return isIndexFormat(format) ? 0 : GL_INVALID_ENUM;
  if (const PackedType* p = packedType(type)) {
    if (p->components != n || !(format == GL_RGB || format == GL_RGBA || format == GL_BGRA)) return GL_INVALID_OPERATION;
    return 0;
  }
  if (scalarSize(type) == 0) return GL_INVALID_ENUM;
  return 0;
}

int pixelBytes(GLenum format, GLenum type) {
  if (format == GL_DEPTH_STENCIL) return isDepthStencilType(type) ? depthStencilBytes(type) : 0;
  if (const PackedType* p = packedType(type)) return p->bytes;
  return pixelComponents(format) * scalarSize(type);
}

PixelAddress addressOf(const PixelStoreState& s, GLenum format, GLenum type, int width, int height) {
  PixelAddress a;
  const size_t rowLength = size_t(s.rowLength > 0 ? s.rowLength : width);
  const size_t align = size_t(s.alignment);
  if (type == GL_BITMAP) {
    // Rows of bits padded to the alignment (GL 2.1 section 3.6.4 for bitmaps).
    a.rowBytes = (rowLength + 8 * align - 1) / (8 * align) * align;
    a.pixelBytes = 0;
    a.imageBytes = a.rowBytes * size_t(s.imageHeight > 0 ? s.imageHeight : height);
    a.start = size_t(s.skipImages) * a.imageBytes + size_t(s.skipRows) * a.rowBytes;  // + skipPixels bits
    return a;
  }
  const size_t elem = packedType(type)              ? size_t(packedType(type)->bytes)
                      : format == GL_DEPTH_STENCIL ? size_t(pixelBytes(format, type))
                                                   : size_t(scalarSize(type));
  a.pixelBytes = size_t(pixelBytes(format, type));
  a.rowBytes = a.pixelBytes * rowLength;
  if (elem < align) a.rowBytes = (a.rowBytes + align - 1) / align * align;
  a.imageBytes = a.rowBytes * size_t(s.imageHeight > 0 ? s.imageHeight : height);
  a.start = size_t(s.skipImages) * a.imageBytes + size_t(s.skipRows) * a.rowBytes + size_t(s.skipPixels) * a.pixelBytes;
  return a;
}

size_t imageSpan(const PixelStoreState& s, GLenum format, GLenum type, int width, int height, int depth) {
  if (width <= 0 || height <= 0 || depth <= 0) return 0;
  // In 128 bits: row lengths, heights and skips of up to 2^31 each multiply past 64 (a span
  // that wrapped to a few bytes would pass a buffer's bounds check); saturated to SIZE_MAX.
  using Wide = unsigned __int128;
  const PixelAddress a = addressOf(s, format, type, width, height);
  const Wide rowBytes = a.rowBytes;  // at most 16 * 2^31 (or 2^31 / 8 bits), exact in 64 bits
  const Wide imageBytes = rowBytes * Wide(size_t(s.imageHeight > 0 ? s.imageHeight : height));
  Wide last;
  if (type == GL_BITMAP) last = (Wide(size_t(s.skipPixels)) + Wide(size_t(width)) + 7) / 8;
  else last = Wide(a.pixelBytes) * (Wide(size_t(width)) + Wide(size_t(s.skipPixels)));
  const Wide span = Wide(uint64_t(s.skipImages) + uint64_t(depth) - 1) * imageBytes +
                    Wide(uint64_t(s.skipRows) + uint64_t(height) - 1) * rowBytes + last;
  return span > Wide(SIZE_MAX) ? SIZE_MAX : size_t(span);
}

void unpackImage(const PixelStoreState& s, GLenum format, GLenum type, int width, int height, const void* pixels,
                 float* values) {
  const PixelAddress a = addressOf(s, format, type, width, height);
  const uint8_t* base = static_cast<const uint8_t*>(pixels) + a.start;
  const bool normalize = !isIndexFormat(format);
  int slots[4];
  const int n = componentSlots(format, slots);
  const PackedType* packed = packedType(type);
  const int elem = scalarSize(type);
  for (int y = 0; y < height; ++y) {
    const uint8_t* row = base + size_t(y) * a.rowBytes;
    for (int x = 0; x < width; ++x) {
      float* out = values + (size_t(y) * size_t(width) + size_t(x)) * 4;
      out[0] = 0, out[1] = 0, out[2] = 0, out[3] = 1;
      float c[4] = {0, 0, 0, 0};
      if (format == GL_DEPTH_STENCIL) {
        // Depth into slot 0, the stencil index into slot 1.
        const uint8_t* p = row + size_t(x) * a.pixelBytes;
        const uint32_t v = loadBytes(p, 4, s.swapBytes);
        if (type == GL_UNSIGNED_INT_24_8) {
          out[0] = float(double(v >> 8) / 16777215.0);
          out[1] = float(v & 0xff);
        } else {
          std::memcpy(&out[0], &v, 4);
          out[1] = float(loadBytes(p + 4, 4, s.swapBytes) & 0xff);
        }
        continue;
      }
      if (type == GL_BITMAP) {
        const size_t bit = size_t(s.skipPixels) + size_t(x);
        const uint8_t byte = row[bit / 8];
        c[0] = float((s.lsbFirst ? byte >> (bit % 8) : byte >> (7 - bit % 8)) & 1);
      } else if (packed) {
        const uint32_t v = loadBytes(row + size_t(x) * a.pixelBytes, packed->bytes, s.swapBytes);
        int shift = packed->reversed ? 0 : packed->bytes * 8;
        for (int k = 0; k < packed->components; ++k) {
          const int bits = packed->bits[k];
          if (!packed->reversed) shift -= bits;
          c[k] = float((v >> shift) & ((1u << bits) - 1)) / float((1u << bits) - 1);
          if (packed->reversed) shift += bits;
        }
      } else {
        for (int k = 0; k < n; ++k) {
          const uint32_t raw = loadBytes(row + size_t(x) * a.pixelBytes + size_t(k * elem), elem, s.swapBytes);
          c[k] = toFloat(raw, type, normalize);
        }
      }
      for (int k = 0; k < n; ++k) out[slots[k]] = c[k];
      if (format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA) out[1] = out[2] = out[0];
    }
  }
}

void packImage(const PixelStoreState& s, GLenum format, GLenum type, int width, int height, const float* values,
               void* pixels) {
  const PixelAddress a = addressOf(s, format, type, width, height);
  uint8_t* base = static_cast<uint8_t*>(pixels) + a.start;
  const bool normalize = !isIndexFormat(format);
  int slots[4];
  const int n = componentSlots(format, slots);
  const PackedType* packed = packedType(type);
  const int elem = scalarSize(type);
  for (int y = 0; y < height; ++y) {
    uint8_t* row = base + size_t(y) * a.rowBytes;
    for (int x = 0; x < width; ++x) {
      const float* in = values + (size_t(y) * size_t(width) + size_t(x)) * 4;
      if (format == GL_DEPTH_STENCIL) {
        // Depth from slot 0, the stencil index from slot 1.
        uint8_t* p = row + size_t(x) * a.pixelBytes;
        const uint32_t stencil = uint32_t(std::clamp(in[1], 0.0f, 255.0f)) & 0xff;
        if (type == GL_UNSIGNED_INT_24_8) {
          const uint32_t d = uint32_t(std::lround(std::clamp(double(in[0]), 0.0, 1.0) * 16777215.0));
          storeBytes(p, 4, (d << 8) | stencil, s.swapBytes);
        } else {
          uint32_t d;
          std::memcpy(&d, &in[0], 4);
          storeBytes(p, 4, d, s.swapBytes);
          storeBytes(p + 4, 4, stencil, s.swapBytes);
        }
        continue;
      }
      float c[4];
      for (int k = 0; k < n; ++k) c[k] = in[slots[k]];
      // GL 2.1 section 4.3.2: luminance is the clamped sum of R, G and B.
      if (format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA) c[0] = std::min(1.0f, in[0] + in[1] + in[2]);
      if (type == GL_BITMAP) {
        const size_t bit = size_t(s.skipPixels) + size_t(x);
        uint8_t& byte = row[bit / 8];
        const int shift = s.lsbFirst ? int(bit % 8) : 7 - int(bit % 8);
        const bool on = (int64_t(std::floor(c[0] + 0.5f)) & 1) != 0;
        byte = uint8_t(on ? byte | (1u << shift) : byte & ~(1u << shift));
      } else if (packed) {
        uint32_t v = 0;
        int shift = packed->reversed ? 0 : packed->bytes * 8;
        for (int k = 0; k < packed->components; ++k) {
          const int bits = packed->bits[k];
          if (!packed->reversed) shift -= bits;
          const uint32_t maxv = (1u << bits) - 1;
          v |= uint32_t(std::lround(std::clamp(c[k], 0.0f, 1.0f) * float(maxv))) << shift;
          if (packed->reversed) shift += bits;
        }
        storeBytes(row + size_t(x) * a.pixelBytes, packed->bytes, v, s.swapBytes);
      } else {
        for (int k = 0; k < n; ++k)
          storeBytes(row + size_t(x) * a.pixelBytes + size_t(k * elem), elem, fromFloat(c[k], type, normalize),
                     s.swapBytes);
      }
    }
  }
}

void transferColor(const PixelTransferState& t, const PixelMaps& maps, float* rgba, size_t pixels) {
  for (size_t i = 0; i < pixels; ++i)
    for (int c = 0; c < 4; ++c) rgba[i * 4 + size_t(c)] = std::clamp(rgba[i * 4 + size_t(c)] * t.scale[size_t(c)] + t.bias[size_t(c)], 0.0f, 1.0f);
  if (!t.mapColor) return;
  // Component c becomes entry round(c * (size - 1)) of its map (ties to even, as Mesa rounds).
  for (int c = 0; c < 4; ++c) {
    const std::vector<float>& m = maps.of(GLenum(GL_PIXEL_MAP_R_TO_R + c));
    const float last = float(m.size() - 1);
    for (size_t i = 0; i < pixels; ++i) {
      float& v = rgba[i * 4 + size_t(c)];
      v = m[size_t(std::nearbyint(v * last))];
    }
  }
}

bool identityColorTransfer(const PixelTransferState& t) {
  return !t.mapColor && t.scale == std::array<float, 4>{1, 1, 1, 1} && t.bias == std::array<float, 4>{0, 0, 0, 0};
}

int64_t shiftIndex(const PixelTransferState& t, int64_t index) {
  // In unsigned arithmetic: an index shifted past 64 bits or offset past them wraps (only its
  // low bits address a map or a stencil buffer) instead of overflowing.
  const int shift = std::clamp(t.indexShift, -63, 63);
  const uint64_t shifted = shift >= 0 ? uint64_t(index) << shift : uint64_t(index >> -shift);
  return int64_t(shifted + uint64_t(int64_t(t.indexOffset)));
}

int64_t indexValue(float v) {
  // Indices of GL_FLOAT pixels may be any float: NaN is 0, the rest saturate.
  if (!(v == v)) return 0;
  return int64_t(std::clamp(v, -9.0e18f, 9.0e18f));
}

int64_t transferStencil(const PixelTransferState& t, const PixelMaps& maps, int64_t index) {
  index = shiftIndex(t, index);
  if (!t.mapStencil) return index;
  const std::vector<float>& m = maps.of(GL_PIXEL_MAP_S_TO_S);
  return int64_t(m[size_t(uint64_t(index) & (m.size() - 1))]);
}

void indexToRgba(const PixelMaps& maps, int64_t index, float rgba[4]) {
  for (int c = 0; c < 4; ++c) {
    const std::vector<float>& m = maps.of(GLenum(GL_PIXEL_MAP_I_TO_R + c));
    rgba[c] = m[size_t(uint64_t(index) & (m.size() - 1))];
  }
}

void transferDepth(const PixelTransferState& t, float* depth, size_t pixels, size_t stride) {
  for (size_t i = 0; i < pixels; ++i) depth[i * stride] = std::clamp(depth[i * stride] * t.depthScale + t.depthBias, 0.0f, 1.0f);
}

builtins::PixelUnpack unpackOf(const PixelStoreState& store) {
  builtins::PixelUnpack u;
  u.alignment = store.alignment;
  u.rowLength = store.rowLength;
  u.imageHeight = store.imageHeight;
  u.swapBytes = store.swapBytes;
  return u;
}

}  // namespace vgpu::ctx
