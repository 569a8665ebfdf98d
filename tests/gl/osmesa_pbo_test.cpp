// Pixel buffer objects (GL 2.1 sections 3.6 and 4.3.5, from ARB_pixel_buffer_object) through the
// C API of libOSMesa.so.8: with a buffer bound to GL_PIXEL_PACK_BUFFER the commands that return
// pixels write into it at the offset their pointer holds, with one bound to
// GL_PIXEL_UNPACK_BUFFER the commands that take pixels read from it; an access past the buffer's
// end or into a mapped buffer is GL_INVALID_OPERATION and touches nothing. Expected bytes are the
// test's own patterns, and the spans of the out-of-range cases are worked out by hand from the
// pixel-store rules (GL 2.1 section 3.6.4, equation 3.13).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "osmesa_current.h"

namespace {

constexpr int kSize = 16;

struct Current : TightCurrent {
  Current() : TightCurrent(kSize) {}
};

const void* offset(uintptr_t n) { return reinterpret_cast<const void*>(n); }
void* mutableOffset(uintptr_t n) { return reinterpret_cast<void*>(n); }

// A buffer bound to `target` holding `bytes` (filled with `fill` when bytes is empty).
GLuint makeBuffer(GLenum target, const std::vector<uint8_t>& bytes) {
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(target, b);
  glBufferData(target, GLsizeiptr(bytes.size()), bytes.data(), GL_STREAM_COPY);
  return b;
}

std::vector<uint8_t> contents(GLenum target, size_t size) {
  std::vector<uint8_t> out(size);
  glGetBufferSubData(target, 0, GLsizeiptr(size), out.data());
  return out;
}

// A 4 x 4 RGBA8 pattern whose every byte differs from its neighbours'.
std::vector<uint8_t> pattern(int w = 4, int h = 4) {
  std::vector<uint8_t> p(size_t(w) * size_t(h) * 4);
  for (size_t i = 0; i < p.size(); ++i) p[i] = uint8_t(17 + 7 * i);
  for (size_t i = 3; i < p.size(); i += 4) p[i] = 255;  // the window has alpha: keep it opaque
  return p;
}

// Draws the pattern from client memory at window (x, y).
void drawPattern(const std::vector<uint8_t>& p, int w, int h, int x = 0, int y = 0) {
  glWindowPos2i(x, y);
  glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
}

std::vector<uint8_t> readClient(int x, int y, int w, int h) {
  std::vector<uint8_t> out(size_t(w) * size_t(h) * 4, 0);
  glReadPixels(x, y, w, h, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  return out;
}

TEST(OSMesaPixelBuffers, BindingsAreStateAndListed) {
  Current cur;
  const std::string extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  EXPECT_NE(extensions.find("GL_ARB_pixel_buffer_object"), std::string::npos);
  EXPECT_NE(extensions.find("GL_EXT_pixel_buffer_object"), std::string::npos);
  GLint v = -1;
  glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &v);
  EXPECT_EQ(v, 0);
  GLuint b[2];
  glGenBuffers(2, b);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, b[0]);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, b[1]);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &v);
  EXPECT_EQ(GLuint(v), b[0]);
  glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &v);
  EXPECT_EQ(GLuint(v), b[1]);
  // The buffer commands take the pixel targets.
  glBufferData(GL_PIXEL_PACK_BUFFER, 40, nullptr, GL_STREAM_READ);
  glGetBufferParameteriv(GL_PIXEL_PACK_BUFFER, GL_BUFFER_SIZE, &v);
  EXPECT_EQ(v, 40);
  glGetBufferParameteriv(GL_PIXEL_PACK_BUFFER, GL_BUFFER_USAGE, &v);
  EXPECT_EQ(GLenum(v), GLenum(GL_STREAM_READ));
  void* m = glMapBuffer(GL_PIXEL_PACK_BUFFER, GL_READ_ONLY);
  EXPECT_NE(m, nullptr);
  EXPECT_TRUE(glUnmapBuffer(GL_PIXEL_PACK_BUFFER));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));

  // glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT) keeps the bindings with the pixel store.
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, b[0]);
  glPopClientAttrib();
  glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &v);
  EXPECT_EQ(GLuint(v), b[0]);
  glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &v);
  EXPECT_EQ(GLuint(v), b[1]);
  // ... and the vertex-array bit does not.
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glPopClientAttrib();
  glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &v);
  EXPECT_EQ(v, 0);

  // Deleting a bound buffer unbinds it.
  glDeleteBuffers(1, &b[1]);
  glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &v);
  EXPECT_EQ(v, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glDeleteBuffers(1, &b[0]);
}

TEST(OSMesaPixelBuffers, ReadPixelsWritesAtTheOffset) {
  Current cur;
  const std::vector<uint8_t> p = pattern();
  drawPattern(p, 4, 4, 2, 3);
  std::vector<uint8_t> init(100, 0xee);
  GLuint b = makeBuffer(GL_PIXEL_PACK_BUFFER, init);
  glReadPixels(2, 3, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, mutableOffset(20));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  std::vector<uint8_t> expected = init;
  std::copy(p.begin(), p.end(), expected.begin() + 20);
  EXPECT_EQ(contents(GL_PIXEL_PACK_BUFFER, 100), expected);
  // A null pointer is offset 0 (not GL_INVALID_VALUE as it is without a buffer).
  glReadPixels(2, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  std::copy(p.begin(), p.begin() + 4, expected.begin());
  EXPECT_EQ(contents(GL_PIXEL_PACK_BUFFER, 100), expected);
  // The mapped pointer sees what was written.
  const uint8_t* m = static_cast<const uint8_t*>(glMapBuffer(GL_PIXEL_PACK_BUFFER, GL_READ_ONLY));
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(std::memcmp(m + 20, p.data(), p.size()), 0);
  glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
  // Unbound, the pointer is client memory again.
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  EXPECT_EQ(readClient(2, 3, 4, 4), p);
  glDeleteBuffers(1, &b);
}

TEST(OSMesaPixelBuffers, AnAccessPastTheEndOrIntoAMappedBufferIsInvalidOperation) {
  Current cur;
  drawPattern(pattern(), 4, 4);
  // 4 x 4 RGBA bytes are 64 bytes.
  std::vector<uint8_t> init(64, 0xee);
  GLuint b = makeBuffer(GL_PIXEL_PACK_BUFFER, init);
  glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, mutableOffset(1));
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, mutableOffset(~uintptr_t(0) - 8));
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, mutableOffset(uintptr_t(1) << 62));
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(contents(GL_PIXEL_PACK_BUFFER, 64), init);
  glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, mutableOffset(0));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  // Mapped: GL_INVALID_OPERATION, nothing written.
  glBufferData(GL_PIXEL_PACK_BUFFER, 64, init.data(), GL_STREAM_READ);
  ASSERT_NE(glMapBuffer(GL_PIXEL_PACK_BUFFER, GL_READ_WRITE), nullptr);
  glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, mutableOffset(0));
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
  EXPECT_EQ(contents(GL_PIXEL_PACK_BUFFER, 64), init);

  // The span is what the pixel store addresses, not width * height * pixel size: 3 x 2 RGB bytes
  // at alignment 4 have rows of 12 bytes (9 padded to 12), and the last row needs only its 9:
  // 12 + 9 = 21 bytes.
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glBufferData(GL_PIXEL_PACK_BUFFER, 20, nullptr, GL_STREAM_READ);
  glReadPixels(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, mutableOffset(0));
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glBufferData(GL_PIXEL_PACK_BUFFER, 21, nullptr, GL_STREAM_READ);
  glReadPixels(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, mutableOffset(0));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  const std::vector<uint8_t> p = pattern();
  const std::vector<uint8_t> got = contents(GL_PIXEL_PACK_BUFFER, 21);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(got[size_t(y) * 12 + size_t(x) * 3 + size_t(c)], p[(size_t(y) * 4 + size_t(x)) * 4 + size_t(c)]);
  // With GL_PACK_SKIP_ROWS 1 and GL_PACK_SKIP_PIXELS 1 the same read starts 12 + 3 bytes on:
  // 15 + 21 = 36 bytes.
  glPixelStorei(GL_PACK_SKIP_ROWS, 1);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
  glBufferData(GL_PIXEL_PACK_BUFFER, 35, nullptr, GL_STREAM_READ);
  glReadPixels(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, mutableOffset(0));
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glBufferData(GL_PIXEL_PACK_BUFFER, 36, nullptr, GL_STREAM_READ);
  glReadPixels(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, mutableOffset(0));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(contents(GL_PIXEL_PACK_BUFFER, 36)[15], p[0]);
  glDeleteBuffers(1, &b);
}

// Spans past 64 bits: GL_PACK_ROW_LENGTH 2^30 of RGBA floats makes rows of 2^34 bytes, and 2^29
// rows skipped plus 2^29 read reach row 2^30: byte 2^64 (+ 16 for the pixel), which wrapped to
// 16 in 64-bit arithmetic would pass the check of a 64-byte buffer and write 2^63 bytes on.
TEST(OSMesaPixelBuffers, ASpanPastSixtyFourBitsIsInvalidOperation) {
  Current cur;
  std::vector<uint8_t> init(64, 0xee);
  GLuint b = makeBuffer(GL_PIXEL_PACK_BUFFER, init);
  glPixelStorei(GL_PACK_ROW_LENGTH, 1 << 30);
  glPixelStorei(GL_PACK_SKIP_ROWS, (1 << 29) + 1);
  glReadPixels(0, 0, 1, 1 << 29, GL_RGBA, GL_FLOAT, mutableOffset(0));
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, mutableOffset(0));  // (no image: nothing to write)
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  EXPECT_EQ(contents(GL_PIXEL_PACK_BUFFER, 64), init);
  // The same from an unpack buffer.
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, b);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 1 << 30);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, (1 << 29) + 1);
  glDrawPixels(1, 1 << 29, GL_RGBA, GL_FLOAT, offset(0));
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1 << 29, GL_RGBA, GL_FLOAT, offset(0));
  EXPECT_NE(glGetError(), GLenum(GL_NO_ERROR));  // no image to replace, or the span
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glDeleteBuffers(1, &b);
}

TEST(OSMesaPixelBuffers, TextureImagesComeFromTheUnpackBufferAndGoToThePackBuffer) {
  Current cur;
  const std::vector<uint8_t> p = pattern();
  std::vector<uint8_t> source(8, 0);
  source.insert(source.end(), p.begin(), p.end());
  GLuint unpack = makeBuffer(GL_PIXEL_UNPACK_BUFFER, source);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, offset(8));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  std::vector<uint8_t> got(64, 0);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got.data());
  EXPECT_EQ(got, p);

  // glTexSubImage2D: a null pointer is offset 0 of the buffer (texel (1, 1) becomes bytes 0..3).
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, unpack);
  const uint8_t texel[4] = {1, 2, 3, 4};
  glBufferSubData(GL_PIXEL_UNPACK_BUFFER, 0, 4, texel);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  // Past the end: a 4 x 4 region at offset 9 needs 73 bytes of the 72.
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, offset(9));
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, offset(9));
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  // A 1D and a 3D image from the buffer too.
  GLuint tex1d, tex3d;
  glGenTextures(1, &tex1d);
  glBindTexture(GL_TEXTURE_1D, tex1d);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, offset(8));
  glGenTextures(1, &tex3d);
  glBindTexture(GL_TEXTURE_3D, tex3d);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 2, 2, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, offset(8));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  std::vector<uint8_t> row(16), volume(64);
  glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, row.data());
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, volume.data());
  EXPECT_EQ(row, std::vector<uint8_t>(p.begin(), p.begin() + 16));
  EXPECT_EQ(volume, p);

  // glGetTexImage into the pack buffer at an offset.
  std::vector<uint8_t> expected = p;
  std::copy(texel, texel + 4, expected.begin() + (1 * 4 + 1) * 4);
  std::vector<uint8_t> init(70, 0xee);
  GLuint pack = makeBuffer(GL_PIXEL_PACK_BUFFER, init);
  glBindTexture(GL_TEXTURE_2D, tex);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, mutableOffset(6));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  std::vector<uint8_t> want = init;
  std::copy(expected.begin(), expected.end(), want.begin() + 6);
  EXPECT_EQ(contents(GL_PIXEL_PACK_BUFFER, 70), want);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, mutableOffset(7));  // 71 bytes of 70
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(contents(GL_PIXEL_PACK_BUFFER, 70), want);
  // Mapped unpack buffer: GL_INVALID_OPERATION and the image stays.
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, unpack);
  ASSERT_NE(glMapBuffer(GL_PIXEL_UNPACK_BUFFER, GL_WRITE_ONLY), nullptr);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, offset(8));
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glUnmapBuffer(GL_PIXEL_UNPACK_BUFFER);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got.data());
  EXPECT_EQ(got, expected);
  // No compressed image exists, so glGetCompressedTexImage into a buffer is refused as ever.
  glBindBuffer(GL_PIXEL_PACK_BUFFER, pack);
  glGetCompressedTexImage(GL_TEXTURE_2D, 0, mutableOffset(0));
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  GLuint all[5] = {unpack, pack, tex, tex1d, tex3d};
  glDeleteBuffers(2, all);
  glDeleteTextures(3, all + 2);
}

TEST(OSMesaPixelBuffers, DrawPixelsAndBitmapReadTheUnpackBuffer) {
  Current cur;
  const std::vector<uint8_t> p = pattern();
  std::vector<uint8_t> source(4, 0);
  source.insert(source.end(), p.begin(), p.end());
  GLuint b = makeBuffer(GL_PIXEL_UNPACK_BUFFER, source);
  glWindowPos2i(5, 6);
  glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, offset(4));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, offset(5));  // 69 bytes of 68
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(readClient(5, 6, 4, 4), p);

  // A bitmap of 8 x 2 bits (rows 0xA5 and 0x0F, most significant bit first) at offset 2.
  const uint8_t bits[4] = {0, 0, 0xa5, 0x0f};
  glBufferData(GL_PIXEL_UNPACK_BUFFER, 4, bits, GL_STATIC_DRAW);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor4f(1, 1, 1, 1);
  glWindowPos2i(0, 0);
  glBitmap(8, 2, 0, 0, 0, 0, reinterpret_cast<const GLubyte*>(offset(2)));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glBitmap(8, 2, 0, 0, 0, 0, reinterpret_cast<const GLubyte*>(offset(3)));  // 5 bytes of 4
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  const std::vector<uint8_t> got = readClient(0, 0, 8, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 8; ++x)
      EXPECT_EQ(got[(size_t(y) * 8 + size_t(x)) * 4], (bits[2 + y] >> (7 - x) & 1) ? 255 : 0) << x << "," << y;
  glDeleteBuffers(1, &b);
}

TEST(OSMesaPixelBuffers, StippleAndPixelMapsGoThroughTheBuffers) {
  Current cur;
  // A stipple of 128 bytes whose row y is the bytes (y, y+1, y+2, y+3), at offset 16.
  std::vector<uint8_t> stipple(16 + 128, 0);
  for (int y = 0; y < 32; ++y)
    for (int k = 0; k < 4; ++k) stipple[16 + size_t(y) * 4 + size_t(k)] = uint8_t(y * 8 + k);
  GLuint unpack = makeBuffer(GL_PIXEL_UNPACK_BUFFER, stipple);
  glPolygonStipple(reinterpret_cast<const GLubyte*>(offset(16)));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glPolygonStipple(reinterpret_cast<const GLubyte*>(offset(17)));  // 145 bytes of 144
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  std::vector<uint8_t> init(132, 0xee);
  GLuint pack = makeBuffer(GL_PIXEL_PACK_BUFFER, init);
  glGetPolygonStipple(reinterpret_cast<GLubyte*>(mutableOffset(4)));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  std::vector<uint8_t> want = init;
  std::copy(stipple.begin() + 16, stipple.end(), want.begin() + 4);
  EXPECT_EQ(contents(GL_PIXEL_PACK_BUFFER, 132), want);
  glGetPolygonStipple(reinterpret_cast<GLubyte*>(mutableOffset(5)));  // 133 bytes of 132
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));

  // glPixelMapfv / uiv / usv from the unpack buffer, glGetPixelMap* into the pack buffer.
  const GLfloat f[4] = {0.25f, 0.5f, 0.75f, 1.0f};
  glBufferData(GL_PIXEL_UNPACK_BUFFER, sizeof f, f, GL_STATIC_DRAW);
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, reinterpret_cast<const GLfloat*>(offset(0)));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, reinterpret_cast<const GLfloat*>(offset(4)));  // 20 bytes of 16
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  const GLushort us[2] = {0, 65535};
  glBufferData(GL_PIXEL_UNPACK_BUFFER, sizeof us, us, GL_STATIC_DRAW);
  glPixelMapusv(GL_PIXEL_MAP_G_TO_G, 2, reinterpret_cast<const GLushort*>(offset(0)));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  const GLuint ui[2] = {7, 9};
  glBufferData(GL_PIXEL_UNPACK_BUFFER, sizeof ui, ui, GL_STATIC_DRAW);
  glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 2, reinterpret_cast<const GLuint*>(offset(0)));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 2, reinterpret_cast<const GLuint*>(offset(1)));
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));

  glBufferData(GL_PIXEL_PACK_BUFFER, 24, nullptr, GL_STREAM_READ);
  glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, reinterpret_cast<GLfloat*>(mutableOffset(8)));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  std::vector<uint8_t> bytes = contents(GL_PIXEL_PACK_BUFFER, 24);
  GLfloat back[4];
  std::memcpy(back, bytes.data() + 8, sizeof back);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(back[i], f[i]);
  glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, reinterpret_cast<GLfloat*>(mutableOffset(12)));  // 28 of 24
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glGetPixelMapusv(GL_PIXEL_MAP_G_TO_G, reinterpret_cast<GLushort*>(mutableOffset(0)));
  glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_I, reinterpret_cast<GLuint*>(mutableOffset(4)));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  bytes = contents(GL_PIXEL_PACK_BUFFER, 24);
  GLushort usBack[2];
  GLuint uiBack[2];
  std::memcpy(usBack, bytes.data(), sizeof usBack);
  std::memcpy(uiBack, bytes.data() + 4, sizeof uiBack);
  EXPECT_EQ(usBack[0], 0);
  EXPECT_EQ(usBack[1], 65535);
  EXPECT_EQ(uiBack[0], 7u);
  EXPECT_EQ(uiBack[1], 9u);
  GLuint all[2] = {unpack, pack};
  glDeleteBuffers(2, all);
}

TEST(OSMesaPixelBuffers, DisplayListsReadTheUnpackBufferWhenCompiled) {
  Current cur;
  const std::vector<uint8_t> p = pattern();
  GLuint b = makeBuffer(GL_PIXEL_UNPACK_BUFFER, p);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glWindowPos2i(8, 8);
  glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, offset(0));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, offset(0));
  glEndList();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  // The buffer changes and is unbound: the list keeps what it held at compile time.
  const std::vector<uint8_t> zero(64, 0);
  glBufferSubData(GL_PIXEL_UNPACK_BUFFER, 0, 64, zero.data());
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  glCallList(list);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(readClient(8, 8, 4, 4), p);
  std::vector<uint8_t> got(64, 0);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got.data());
  EXPECT_EQ(got, p);
  // A buffer bound when the list runs is not read either: the list's copy is client memory.
  glClear(GL_COLOR_BUFFER_BIT);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, b);
  glCallList(list);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  EXPECT_EQ(readClient(8, 8, 4, 4), p);
  // An access past the end while compiling is GL_INVALID_OPERATION then, and the list draws nothing.
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, b);
  const GLuint bad = glGenLists(1);
  glNewList(bad, GL_COMPILE);
  glWindowPos2i(0, 0);
  glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, offset(1));
  glEndList();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glClear(GL_COLOR_BUFFER_BIT);
  glCallList(bad);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(readClient(0, 0, 4, 4), std::vector<uint8_t>(64, 0));
  glDeleteLists(list, 1);
  glDeleteLists(bad, 1);
  glDeleteBuffers(1, &b);
  glDeleteTextures(1, &tex);
}

}  // namespace
