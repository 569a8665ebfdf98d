// Pixel rectangles on vgpu's device: glBitmap, glDrawPixels, glCopyPixels and glReadPixels with
// the raster position, pixel store (row length, skips, alignment, swap bytes, LSB first) and
// transfer (scale, bias, zoom), every format and packed type; hand-derived pixels, and the same
// calls read back byte for byte against Mesa's libOSMesa.
#include "device_test_util.h"

namespace vgpu::testing {
namespace {

constexpr int W = 16, H = 16;
using Px = std::array<int, 4>;

TEST(Pixels, BitmapDrawsItsSetBitsInTheRasterColour) {
  auto c = makeContext(W, H);
  c->PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  c->Color4f(1, 0, 0, 1);
  c->WindowPos3f(2, 3, 0);
  c->Color4f(0, 1, 0, 1);  // the raster colour was taken at WindowPos
  const GLubyte bits[] = {0xF0, 0x0F};  // row 0: bits 0-3, row 1: bits 4-7 (MSB first)
  c->Bitmap(8, 2, 0, 0, 10, 1, bits);
  auto p = pixels(*c, W, H);
  for (int x = 0; x < W; ++x) {
    EXPECT_EQ(pixelAt(p, W, x, 3), (x >= 2 && x < 6 ? Px{255, 0, 0, 255} : Px{0, 0, 0, 0})) << x;
    EXPECT_EQ(pixelAt(p, W, x, 4), (x >= 6 && x < 10 ? Px{255, 0, 0, 255} : Px{0, 0, 0, 0})) << x;
  }
  GLfloat pos[4];
  c->GetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  EXPECT_EQ(pos[0], 12.0f);
  EXPECT_EQ(pos[1], 4.0f);
  // LSB first and the origin offset: bit 0 of each byte is the leftmost pixel.
  c->Clear(GL_COLOR_BUFFER_BIT);
  c->PixelStorei(GL_UNPACK_LSB_FIRST, 1);
  c->WindowPos3f(4, 0, 0);
  const GLubyte one = 0x01;
  c->Bitmap(8, 1, 2, -1, 0, 0, &one);  // at (floor(4 - 2), floor(0 + 1))
  p = pixels(*c, W, H);
  EXPECT_EQ(pixelAt(p, W, 2, 1), (Px{0, 255, 0, 255}));
  EXPECT_EQ(countNot(p, {0, 0, 0, 0}), 1);
  EXPECT_EQ(c->GetError(), 0u);
}

TEST(Pixels, InvalidRasterPositionDrawsNothing) {
  auto c = makeContext(W, H);
  c->RasterPos4f(2, 0, 0, 1);  // outside [-1, 1]
  GLboolean valid = 1;
  c->GetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  EXPECT_EQ(valid, 0);
  const GLubyte bits[4] = {0xff, 0xff, 0xff, 0xff};
  c->Bitmap(8, 4, 0, 0, 5, 5, bits);
  const GLubyte rgba[4] = {255, 255, 255, 255};
  c->DrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  auto p = pixels(*c, W, H);
  EXPECT_EQ(countNot(p, {0, 0, 0, 0}), 0);
  GLfloat pos[4];
  c->GetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  EXPECT_EQ(pos[0], 0.0f);  // an invalid position does not move
  c->Bitmap(-1, 1, 0, 0, 0, 0, bits);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
}

TEST(Pixels, RasterPosIsTransformedToTheWindow) {
  auto c = makeContext(W, H);
  c->MatrixMode(GL_PROJECTION);
  c->Ortho(0, 8, 0, 8, -1, 1);  // 16 pixels for 8 units
  c->MatrixMode(GL_MODELVIEW);
  c->Translatef(1, 0, 0);
  c->RasterPos4f(2, 3, 0.5f, 1);
  GLfloat pos[4];
  c->GetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  EXPECT_FLOAT_EQ(pos[0], 6.0f);   // (2 + 1) * 2
  EXPECT_FLOAT_EQ(pos[1], 6.0f);   // 3 * 2
  EXPECT_FLOAT_EQ(pos[2], 0.25f);  // z = -0.5 in NDC (Ortho flips z) -> 0.25
  GLfloat d = 0;
  c->GetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
  EXPECT_FLOAT_EQ(d, std::sqrt(9.0f + 9.0f + 0.25f));
}

TEST(Pixels, DrawPixelsUnpacksRowLengthSkipsAndFormats) {
  auto c = makeContext(W, H);
  c->WindowPos3f(1, 1, 0);
  // A 2x2 window into a 4-pixel-wide RGB image, skipping one row and one pixel, rows padded to 4.
  GLubyte img[3][12] = {};
  img[1][3] = 10, img[1][4] = 20, img[1][5] = 30, img[1][6] = 40, img[1][7] = 50, img[1][8] = 60;
  img[2][3] = 70, img[2][4] = 80, img[2][5] = 90, img[2][6] = 100, img[2][7] = 110, img[2][8] = 120;
  c->PixelStorei(GL_UNPACK_ROW_LENGTH, 4);
  c->PixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  c->PixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  c->DrawPixels(2, 2, GL_RGB, GL_UNSIGNED_BYTE, img);
  auto p = pixels(*c, W, H);
  EXPECT_EQ(pixelAt(p, W, 1, 1), (Px{10, 20, 30, 255}));
  EXPECT_EQ(pixelAt(p, W, 2, 1), (Px{40, 50, 60, 255}));
  EXPECT_EQ(pixelAt(p, W, 1, 2), (Px{70, 80, 90, 255}));
  EXPECT_EQ(pixelAt(p, W, 2, 2), (Px{100, 110, 120, 255}));
  EXPECT_EQ(countNot(p, {0, 0, 0, 0}), 4);
  c->PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  c->PixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  c->PixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  // BGRA bytes, luminance-alpha, and a packed 5_6_5 pixel (31, 63, 0 -> 255, 255, 0).
  const GLubyte bgra[4] = {1, 2, 3, 4};
  c->WindowPos3f(8, 8, 0);
  c->DrawPixels(1, 1, GL_BGRA, GL_UNSIGNED_BYTE, bgra);
  const GLubyte la[2] = {200, 100};
  c->WindowPos3f(9, 8, 0);
  c->DrawPixels(1, 1, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la);
  const GLushort rgb565 = GLushort(31 << 11 | 63 << 5);
  c->WindowPos3f(10, 8, 0);
  c->DrawPixels(1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &rgb565);
  const GLushort swapped = GLushort((rgb565 >> 8) | (rgb565 << 8));
  c->PixelStorei(GL_UNPACK_SWAP_BYTES, 1);
  c->WindowPos3f(11, 8, 0);
  c->DrawPixels(1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &swapped);
  EXPECT_EQ(c->GetError(), 0u);
  p = pixels(*c, W, H);
  EXPECT_EQ(pixelAt(p, W, 8, 8), (Px{3, 2, 1, 4}));
  EXPECT_EQ(pixelAt(p, W, 9, 8), (Px{200, 200, 200, 100}));
  EXPECT_EQ(pixelAt(p, W, 10, 8), (Px{255, 255, 0, 255}));
  EXPECT_EQ(pixelAt(p, W, 11, 8), (Px{255, 255, 0, 255}));
}

TEST(Pixels, TransferAndZoom) {
  auto c = makeContext(W, H);
  c->PixelTransferf(GL_RED_SCALE, 0.5f);
  c->PixelTransferf(GL_BLUE_BIAS, 0.25f);
  c->PixelZoom(2, 3);
  c->WindowPos3f(4, 4, 0);
  const GLubyte px[4] = {200, 50, 0, 255};
  c->DrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  // glReadPixels applies the transfer too: read back with the identity.
  c->PixelTransferf(GL_RED_SCALE, 1);
  c->PixelTransferf(GL_BLUE_BIAS, 0);
  auto p = pixels(*c, W, H);
  const Px expect{100, 50, 64, 255};  // 200/255*0.5 -> 100; 0 + 0.25 -> 63.75 -> 64
  for (int y = 4; y < 7; ++y)
    for (int x = 4; x < 6; ++x) EXPECT_EQ(pixelAt(p, W, x, y), expect) << x << "," << y;
  EXPECT_EQ(countNot(p, {0, 0, 0, 0}), 6);
  c->PixelTransferf(GL_TEXTURE_2D, 1);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
}

TEST(Pixels, DepthAndStencilRectanglesAndCopyPixels) {
  auto c = makeContext(W, H);
  c->WindowPos3f(0, 0, 0);
  c->Enable(GL_DEPTH_TEST);  // depth is written only with the depth test on
  c->DepthFunc(GL_ALWAYS);
  c->Color4f(1, 0, 0, 1);  // depth rectangles take the raster colour
  c->WindowPos3f(0, 0, 0);
  const GLfloat depth[2] = {0.25f, 0.75f};
  c->DrawPixels(2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
  const GLubyte stencil[2] = {5, 9};
  c->StencilMask(0x0d);
  c->DrawPixels(2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
  GLfloat d[2];
  c->ReadPixels(0, 0, 2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d);
  EXPECT_NEAR(d[0], 0.25f, 1e-6);
  EXPECT_NEAR(d[1], 0.75f, 1e-6);
  GLubyte s[2];
  c->ReadPixels(0, 0, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
  EXPECT_EQ(s[0], 5 & 0x0d);
  EXPECT_EQ(s[1], 9 & 0x0d);
  // CopyPixels of colour to the raster position, with the depth test against the copied depth.
  c->ClearColor(0, 0, 1, 1);
  c->Scissor(0, 0, 1, 1);
  c->Enable(GL_SCISSOR_TEST);
  c->Clear(GL_COLOR_BUFFER_BIT);
  c->Disable(GL_SCISSOR_TEST);
  c->WindowPos3f(5, 6, 0);
  c->CopyPixels(0, 0, 2, 1, GL_COLOR);
  auto p = pixels(*c, W, H);
  EXPECT_EQ(pixelAt(p, W, 5, 6), (Px{0, 0, 255, 255}));
  EXPECT_EQ(pixelAt(p, W, 6, 6), (Px{255, 0, 0, 255}));
  EXPECT_EQ(pixelAt(p, W, 7, 6), (Px{0, 0, 0, 0}));
  c->CopyPixels(0, 0, 1, 1, GL_RGBA);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
}

TEST(Pixels, TenBitFieldsRoundToNearest) {
  // GL 2.1 table 4.7 rounds c * (2^10 - 1); Mesa replicates the 8-bit value's bits instead
  // (204 for red 51/255 where the nearest is 205), so this one is checked by hand.
  auto c = makeContext(W, H);
  c->ClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  c->Clear(GL_COLOR_BUFFER_BIT);
  GLuint v = 0;
  c->ReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, &v);
  EXPECT_EQ(v, (205u << 22) | (409u << 12) | (614u << 2) | 2u);
  c->PixelStorei(GL_PACK_SWAP_BYTES, 1);
  c->ReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, &v);
  EXPECT_EQ(v, __builtin_bswap32((205u << 22) | (409u << 12) | (614u << 2) | 2u));
}

TEST(Pixels, FormatAndTypeErrors) {
  auto c = makeContext(W, H);
  GLubyte buf[64] = {};
  c->DrawPixels(1, 1, GL_TEXTURE_2D, GL_UNSIGNED_BYTE, buf);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->DrawPixels(1, 1, GL_RGBA, GL_DOUBLE, buf);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->DrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, buf);  // 5_6_5 is RGB only
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->DrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->ReadPixels(0, 0, 1, 1, GL_RGBA, GL_BITMAP, buf);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->ReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, buf);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->ReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);  // no memory: nothing written
  c->DrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(c->GetError(), 0u);
  // Reads past the window leave the client's bytes outside it alone.
  std::fill(std::begin(buf), std::end(buf), 0xAB);
  c->ReadPixels(W - 1, H - 1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, buf);
  EXPECT_EQ(buf[0], 0);     // the one pixel inside
  EXPECT_EQ(buf[4], 0xAB);  // outside
  EXPECT_EQ(buf[8], 0xAB);
}

// A coloured scene with text-like bitmaps and pixel rectangles, then read back in many
// format/type/pack combinations; every byte compared with Mesa.
template <class G>
std::vector<uint8_t> pixelScene(G& g) {
  g.ClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  g.Clear(GL_COLOR_BUFFER_BIT);
  g.MatrixMode(GL_PROJECTION);
  g.LoadIdentity();
  g.Ortho(0, 24, 0, 24, -1, 1);
  g.MatrixMode(GL_MODELVIEW);
  g.LoadIdentity();
  // Flat quads of distinct colours (interpolation is not what this test is about).
  g.Begin(GL_QUADS);
  for (int i = 0; i < 6; ++i) {
    g.Color4f(float(i) / 5, 1 - float(i) / 7, float(i % 3) / 2, 0.2f + float(i) / 8);
    const float x = float(i % 3) * 8, y = float(i / 3) * 12;
    g.Vertex4f(x, y, 0, 1);
    g.Vertex4f(x + 8, y, 0, 1);
    g.Vertex4f(x + 8, y + 12, 0, 1);
    g.Vertex4f(x, y + 12, 0, 1);
  }
  g.End();
  g.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLubyte glyph[9] = {0x18, 0x24, 0x42, 0x7e, 0x42, 0x42, 0x42, 0x00, 0x81};
  GLuint base = g.GenLists(2);
  g.NewList(base, GL_COMPILE);
  g.Bitmap(8, 8, 0, 0, 9, 0, glyph);
  g.EndList();
  g.NewList(base + 1, GL_COMPILE);
  g.Bitmap(8, 8, 1, 2, 7, 1, glyph + 1);
  g.EndList();
  g.Color4f(1, 1, 0, 1);
  g.RasterPos4f(2, 14, 0, 1);
  const GLubyte text[] = {0, 1, 0, 1};
  g.ListBase(base);
  g.CallLists(4, GL_UNSIGNED_BYTE, text);
  GLubyte img[5 * 3 * 4];
  for (int i = 0; i < 60; ++i) img[i] = GLubyte(i * 37 + 11);
  g.PixelZoom(2, -1);
  g.WindowPos3f(12, 10, 0);
  g.DrawPixels(5, 3, GL_RGBA, GL_UNSIGNED_BYTE, img);
  g.PixelZoom(1, 1);
  g.WindowPos3f(1, 20, 0);
  g.CopyPixels(0, 0, 6, 3, GL_COLOR);
  std::vector<uint8_t> out;
  struct Read {
    GLenum format, type;
    int alignment, rowLength, skipPixels, skipRows;
    bool swap;
  };
  const Read reads[] = {
      {GL_RGBA, GL_UNSIGNED_BYTE, 4, 0, 0, 0, false}, {GL_BGRA, GL_UNSIGNED_BYTE, 1, 0, 0, 0, false},
      {GL_RGB, GL_UNSIGNED_BYTE, 4, 0, 0, 0, false}, {GL_RGB, GL_UNSIGNED_BYTE, 8, 29, 3, 2, false},
      {GL_LUMINANCE, GL_UNSIGNED_BYTE, 1, 0, 0, 0, false}, {GL_LUMINANCE_ALPHA, GL_UNSIGNED_SHORT, 2, 0, 0, 0, true},
      {GL_ALPHA, GL_FLOAT, 4, 0, 0, 0, false}, {GL_RED, GL_SHORT, 2, 0, 0, 0, false},
      {GL_GREEN, GL_INT, 4, 0, 0, 0, false}, {GL_BLUE, GL_UNSIGNED_INT, 4, 0, 0, 0, false},
      {GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 2, 0, 0, 0, false}, {GL_RGB, GL_UNSIGNED_BYTE_3_3_2, 1, 0, 0, 0, false},
      {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, 2, 0, 0, 0, false},
      {GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, 4, 0, 0, 0, false},
{GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, 2, 0, 0, 0, false},
      {GL_RGBA, GL_BYTE, 1, 0, 0, 0, false}, {GL_BGR, GL_FLOAT, 4, 0, 0, 0, false},
  };
  for (const Read& r : reads) {
    g.PixelStorei(GL_PACK_ALIGNMENT, r.alignment);
    g.PixelStorei(GL_PACK_ROW_LENGTH, r.rowLength);
    g.PixelStorei(GL_PACK_SKIP_PIXELS, r.skipPixels);
    g.PixelStorei(GL_PACK_SKIP_ROWS, r.skipRows);
    g.PixelStorei(GL_PACK_SWAP_BYTES, r.swap);
    std::vector<uint8_t> buf(24 * 40 * 16, 0x5A);
    g.ReadPixels(0, 0, 23, 21, r.format, r.type, buf.data());
    out.insert(out.end(), buf.begin(), buf.end());
  }
  return out;
}

TEST(Pixels, ReadBackFormatsMatchMesa) {
  OSMesaReference ref(24, 24);
  if (!ref.available()) VGPU_MISSING_DEPENDENCY("Mesa's libOSMesa (Debian libosmesa6)");
  MesaGL m(ref);
  auto theirs = pixelScene(m);
  ASSERT_EQ(m.GetError(), 0u);
  auto c = makeContext(24, 24);
  auto ours = pixelScene(*c);
  ASSERT_EQ(c->GetError(), 0u);
  ASSERT_EQ(ours.size(), theirs.size());
  const size_t block = 24 * 40 * 16;
  for (size_t b = 0; b < ours.size() / block; ++b) {
    if (b == 6 || b == 16) {
      // Float reads: Mesa's k * (1.0f / 255) and vgpu's k / 255.0f may differ in the last bit.
      for (size_t i = b * block; i + 4 <= (b + 1) * block; i += 4) {
        float x, y;
        std::memcpy(&x, &ours[i], 4);
        std::memcpy(&y, &theirs[i], 4);
        ASSERT_NEAR(x, y, 1e-6) << "read " << b << " float " << (i - b * block) / 4;
      }
      continue;
    }
    int differ = 0;
    size_t first = 0;
    for (size_t i = b * block; i < (b + 1) * block; ++i)
      if (ours[i] != theirs[i] && differ++ == 0) first = i - b * block;
    EXPECT_EQ(differ, 0) << "read " << b << ": first difference at byte " << first << " (vgpu "
                         << int(ours[b * block + first]) << ", Mesa " << int(theirs[b * block + first]) << ")";
  }
}

}  // namespace
}  // namespace vgpu::testing
