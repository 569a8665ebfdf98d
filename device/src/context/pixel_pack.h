// Client pixel memory <-> RGBA floats for glReadPixels, glDrawPixels, glBitmap and the
// texture read-backs (GL 2.1 sections 3.6 and 4.3): pixel-store addressing (row length,
// skips, alignment, swap bytes, LSB first), every format and type of GL 2.1 including the
// packed and reversed ones, and pixel-transfer scale and bias.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "context.h"

namespace vgpu::ctx {

// Number of components of a client format (0: not a GL 2.1 pixel format).
int pixelComponents(GLenum format);
// Bytes of one pixel of format/type (packed types: their size); 0 for invalid pairs.
// GL_BITMAP returns 0 (bitmaps are addressed in bits).
int pixelBytes(GLenum format, GLenum type);
// GL_INVALID_ENUM / GL_INVALID_OPERATION for a format/type pair glReadPixels/glDrawPixels
// reject (GL 2.1 table 3.5, 3.8 and the packed-type rules); 0 when valid.
GLenum checkFormatType(GLenum format, GLenum type);

// Byte offset of pixel (0,0,0) after the skips, and the row and image strides (eq. 3.13).
struct PixelAddress {
  size_t start = 0, rowBytes = 0, imageBytes = 0, pixelBytes = 0;
};
PixelAddress addressOf(const PixelStoreState& store, GLenum format, GLenum type, int width, int height);
// The unpack parameters builtins' pixel conversion takes (the skips move the pointer: addressOf).
builtins::PixelUnpack unpackOf(const PixelStoreState& store);
// Bytes a w x h x d image occupies from the client pointer (with the skips), for copies.
size_t imageSpan(const PixelStoreState& store, GLenum format, GLenum type, int width, int height, int depth);

// Reads one image of client pixels into RGBA (rgba: w*h*4 floats; L -> RGB, missing G,B -> 0,
// A -> 1) or, for DEPTH_COMPONENT / STENCIL_INDEX / COLOR_INDEX, into the first value per pixel.
void unpackImage(const PixelStoreState& store, GLenum format, GLenum type, int width, int height,
                 const void* pixels, float* values);
// Writes RGBA (or depth / index values in rgba[4*i]) into client memory.
void packImage(const PixelStoreState& store, GLenum format, GLenum type, int width, int height,
               const float* values, void* pixels);
// Colour scale and bias (then clamped to [0,1]) and, with GL_MAP_COLOR, the R_TO_R ... A_TO_A
// lookups (section 3.6.5), in place; or depth scale and bias.
void transferColor(const PixelTransferState& t, const PixelMaps& maps, float* rgba, size_t pixels);
// True when transferColor changes nothing (scale 1, bias 0, no GL_MAP_COLOR).
bool identityColorTransfer(const PixelTransferState& t);
// A colour or stencil index after GL_INDEX_SHIFT (negative: to the right) and GL_INDEX_OFFSET.
int64_t shiftIndex(const PixelTransferState& t, int64_t index);
// A colour or stencil index of an unpacked pixel (a float) as an integer, saturated.
int64_t indexValue(float v);
// A stencil index after the shift, the offset and, with GL_MAP_STENCIL, the S_TO_S lookup.
int64_t transferStencil(const PixelTransferState& t, const PixelMaps& maps, int64_t index);
// A colour index (after shift and offset) as RGBA through the I_TO_R ... I_TO_A maps, which an
// RGBA context applies whatever GL_MAP_COLOR is (section 3.6.5).
void indexToRgba(const PixelMaps& maps, int64_t index, float rgba[4]);
void transferDepth(const PixelTransferState& t, float* depth, size_t pixels, size_t stride);

}  // namespace vgpu::ctx
