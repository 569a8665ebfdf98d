// A current OSMesa RGBA context (24-bit depth, 8-bit stencil) over a size x size buffer of the
// test's, with GL_PACK_ALIGNMENT and GL_UNPACK_ALIGNMENT 1, released at the end of the scope.
#pragma once

#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

struct TightCurrent {
  OSMesaContext ctx;
  std::vector<uint8_t> buffer;
  explicit TightCurrent(int size)
      : ctx(OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr)), buffer(size_t(size) * size_t(size) * 4, 0) {
    EXPECT_NE(ctx, nullptr);
    EXPECT_TRUE(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, size, size));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  }
  ~TightCurrent() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
};
