// Line and polygon stipple (GL 2.1 sections 3.4.2 and 3.5.2): the state raster draws with. The
// polygon stipple is a 32 x 32 bitmap unpacked and packed with the pixel-store state.
#include <algorithm>

#include "context.h"
#include "pixel_pack.h"

namespace vgpu::ctx {

namespace {

// The bytes of the 32 x 32 stipple bitmap in memory laid out by `store`.
size_t stippleBytes(const PixelStoreState& store) { return imageSpan(store, GL_COLOR_INDEX, GL_BITMAP, 32, 32, 1); }

}  // namespace

void Context::LineStipple(GLint factor, GLushort pattern) {
  VGPU_COMPILED(LineStipple(factor, pattern));
  draw_.lineStippleFactor = std::clamp(factor, 1, 256);  // GL clamps the repeat count
  draw_.lineStipplePattern = pattern;
}

void Context::PolygonStipple(const GLubyte* mask) {
  if (recordingList()) {
    // Unpacked when the list is compiled (GL 2.1 section 5.4).
    std::array<uint32_t, 32> rows = draw_.polygonStippleRows;
    bool failed = false;
    mask = pixelBufferRange(GL_PIXEL_UNPACK_BUFFER, mask, stippleBytes(unpack_), &failed);
    const bool ok = mask && unpackStipple(unpack_, mask, &rows);
    listSave([ok, rows](Context& c) {
      if (c.inBegin_) return c.record(GL_INVALID_OPERATION);
      if (ok) c.draw_.polygonStippleRows = rows;
    });
    return;
  }
  VGPU_NOT_IN_BEGIN();
  bool failed = false;
  mask = pixelBufferRange(GL_PIXEL_UNPACK_BUFFER, mask, stippleBytes(unpack_), &failed);
  if (mask) unpackStipple(unpack_, mask, &draw_.polygonStippleRows);
}

bool Context::unpackStipple(const PixelStoreState& store, const GLubyte* mask, std::array<uint32_t, 32>* rows) {
  std::vector<float> bits(32 * 32 * 4);
  unpackImage(store, GL_COLOR_INDEX, GL_BITMAP, 32, 32, mask, bits.data());
  for (int y = 0; y < 32; ++y) {
    uint32_t row = 0;
    for (int x = 0; x < 32; ++x)
      if (bits[(size_t(y) * 32 + size_t(x)) * 4] != 0) row |= 1u << x;
    (*rows)[size_t(y)] = row;
  }
  return true;
}

void Context::GetPolygonStipple(GLubyte* mask) {
  VGPU_NOT_IN_BEGIN();
  const bool buffer = pixelBufferBound(GL_PIXEL_PACK_BUFFER);
  bool failed = false;
  mask = pixelBufferRange(GL_PIXEL_PACK_BUFFER, mask, stippleBytes(pack_), &failed);
  if (failed) return;
  if (!mask && !buffer) return record(GL_INVALID_VALUE);
  std::vector<float> bits(32 * 32 * 4, 0.0f);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) bits[(size_t(y) * 32 + size_t(x)) * 4] = float(draw_.polygonStippleRows[size_t(y)] >> x & 1);
  packImage(pack_, GL_COLOR_INDEX, GL_BITMAP, 32, 32, bits.data(), mask);
}

}  // namespace vgpu::ctx
