// TexImage conversions: client format/type -> internal format texels.
#include <cstring>
#include <limits>

#include "test_util.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {
namespace {

std::vector<float> texelsOf(GLint internal, int w, GLenum format, GLenum type, const void* data,
                            const PixelUnpack& unpack = {}, int h = 1) {
  InternalFormat f;
  EXPECT_TRUE(lookupInternalFormat(internal, &f));
  std::vector<float> t;
  EXPECT_EQ(convertPixels(f, w, h, 1, format, type, data, unpack, &t), GLenum(GL_NO_ERROR));
  return t;
}

void expectTexel(const std::vector<float>& t, int i, float r, float g, float b, float a, float eps = 1e-6f) {
  EXPECT_NEAR(t[i * 4 + 0], r, eps) << "texel " << i;
  EXPECT_NEAR(t[i * 4 + 1], g, eps) << "texel " << i;
  EXPECT_NEAR(t[i * 4 + 2], b, eps) << "texel " << i;
  EXPECT_NEAR(t[i * 4 + 3], a, eps) << "texel " << i;
}

TEST(TexFormat, UnsignedByteRgba) {
  const uint8_t px[8] = {255, 0, 128, 64, 1, 2, 3, 4};
  auto t = texelsOf(GL_RGBA8, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
  expectTexel(t, 0, 1, 0, 128 / 255.0f, 64 / 255.0f);
  expectTexel(t, 1, 1 / 255.0f, 2 / 255.0f, 3 / 255.0f, 4 / 255.0f);
}

TEST(TexFormat, FloatIntoRgba8IsClampedAndRounded) {
  const float px[4] = {0.5f, -1, 2, 0.1f};
  auto t = texelsOf(GL_RGBA, 1, GL_RGBA, GL_FLOAT, px);
  // 0.5 * 255 = 127.5 rounds to 128; 0.1 * 255 = 25.5 rounds to 26.
  expectTexel(t, 0, 128 / 255.0f, 0, 1, 26 / 255.0f);
}

TEST(TexFormat, FloatFormatsKeepRange) {
  const float px[4] = {0.5f, -1, 2, 0.1f};
  auto t = texelsOf(GL_RGBA32F, 1, GL_RGBA, GL_FLOAT, px);
  expectTexel(t, 0, 0.5f, -1, 2, 0.1f);
  auto h = texelsOf(GL_RGBA16F, 1, GL_RGBA, GL_FLOAT, px);
  expectTexel(h, 0, 0.5f, -1, 2, 0.0999755859375f);  // nearest half to 0.1
}

TEST(TexFormat, LuminanceAlphaIntensityExpansion) {
  const uint8_t px[2] = {51, 204};
  auto l = texelsOf(GL_LUMINANCE, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, px);
  expectTexel(l, 0, 0.2f, 0.2f, 0.2f, 1);
  auto la = texelsOf(GL_LUMINANCE_ALPHA, 1, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, px);
  expectTexel(la, 0, 0.2f, 0.2f, 0.2f, 0.8f);
  auto a = texelsOf(GL_ALPHA, 1, GL_ALPHA, GL_UNSIGNED_BYTE, px);
  expectTexel(a, 0, 0, 0, 0, 0.2f);
  auto i = texelsOf(GL_INTENSITY, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, px);
  expectTexel(i, 0, 0.2f, 0.2f, 0.2f, 0.2f);
  // RGB source into a luminance texture: L takes R (table 3.15).
  const uint8_t rgb[3] = {255, 0, 0};
  auto lr = texelsOf(GL_LUMINANCE, 1, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  expectTexel(lr, 0, 1, 1, 1, 1);
  // Luminance source into RGBA: R = G = B = L, A = 1.
  auto rl = texelsOf(GL_RGBA, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, px);
  expectTexel(rl, 0, 0.2f, 0.2f, 0.2f, 1);
  // Alpha source into RGB: colour 0, alpha dropped.
  auto ra = texelsOf(GL_RGB, 1, GL_ALPHA, GL_UNSIGNED_BYTE, px);
  expectTexel(ra, 0, 0, 0, 0, 1);
}

TEST(TexFormat, RedRgAndBgra) {
  const uint8_t px[4] = {10, 20, 30, 40};
  auto r = texelsOf(GL_R8, 1, GL_RED, GL_UNSIGNED_BYTE, px);
  expectTexel(r, 0, 10 / 255.0f, 0, 0, 1);
  auto rg = texelsOf(GL_RG, 1, GL_RG, GL_UNSIGNED_BYTE, px);
  expectTexel(rg, 0, 10 / 255.0f, 20 / 255.0f, 0, 1);
  auto bgra = texelsOf(GL_RGBA, 1, GL_BGRA, GL_UNSIGNED_BYTE, px);
  expectTexel(bgra, 0, 30 / 255.0f, 20 / 255.0f, 10 / 255.0f, 40 / 255.0f);
}

TEST(TexFormat, PackedTypes) {
  const uint16_t p565 = uint16_t((31 << 11) | (0 << 5) | 15);
  auto t = texelsOf(GL_RGB, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &p565);
  expectTexel(t, 0, 1, 0, 15 / 31.0f, 1, 1e-2f);  // stored at 8 bits
  const uint32_t rev = 0xff0000ffu;  // 8_8_8_8_REV: R in the low byte
  auto r = texelsOf(GL_RGBA, 1, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, &rev);
  expectTexel(r, 0, 1, 0, 0, 1);
  const uint32_t fwd = 0x00ff00ffu;  // 8_8_8_8: R in the high byte
  auto f = texelsOf(GL_RGBA, 1, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, &fwd);
  expectTexel(f, 0, 0, 1, 0, 1);
  InternalFormat rgb;
  lookupInternalFormat(GL_RGB, &rgb);
  std::vector<float> out;
  EXPECT_EQ(convertPixels(rgb, 1, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, &p565, {}, &out),
            GLenum(GL_INVALID_OPERATION));
}

TEST(TexFormat, SignedAndWideTypes) {
  const int8_t sb[2] = {127, -128};
  auto t = texelsOf(GL_RGBA32F, 1, GL_RG, GL_BYTE, sb);
  expectTexel(t, 0, 1, -1, 0, 1);
  const uint16_t us[1] = {65535};
  auto u = texelsOf(GL_LUMINANCE16, 1, GL_LUMINANCE, GL_UNSIGNED_SHORT, us);
  expectTexel(u, 0, 1, 1, 1, 1);
}

TEST(TexFormat, UnpackAlignmentPadsRows) {
  // 1x2 RGB image with the default alignment of 4: each row is 4 bytes.
  const uint8_t px[8] = {255, 0, 0, 99, 0, 255, 0, 99};
  auto t = texelsOf(GL_RGB, 1, GL_RGB, GL_UNSIGNED_BYTE, px, {}, 2);
  expectTexel(t, 0, 1, 0, 0, 1);
  expectTexel(t, 1, 0, 1, 0, 1);
  PixelUnpack tight;
  tight.alignment = 1;
  const uint8_t px1[6] = {255, 0, 0, 0, 255, 0};
  auto t1 = texelsOf(GL_RGB, 1, GL_RGB, GL_UNSIGNED_BYTE, px1, tight, 2);
  expectTexel(t1, 1, 0, 1, 0, 1);
}

TEST(TexFormat, DepthComponent) {
  const float d[2] = {0.25f, 1.5f};
  auto t = texelsOf(GL_DEPTH_COMPONENT24, 2, GL_DEPTH_COMPONENT, GL_FLOAT, d);
  expectTexel(t, 0, 0.25f, 0, 0, 1, 1e-6f);
  expectTexel(t, 1, 1, 0, 0, 1);  // clamped for fixed-point depth
  const uint16_t d16 = 32768;
  auto t16 = texelsOf(GL_DEPTH_COMPONENT16, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, &d16);
  expectTexel(t16, 0, 32768 / 65535.0f, 0, 0, 1);
  InternalFormat depth;
  lookupInternalFormat(GL_DEPTH_COMPONENT, &depth);
  std::vector<float> out;
  EXPECT_EQ(convertPixels(depth, 1, 1, 1, GL_RGBA, GL_FLOAT, d, {}, &out), GLenum(GL_INVALID_OPERATION));
}

TEST(TexFormat, NullPixelsAreZeroTexels) {
  InternalFormat rgb;
  lookupInternalFormat(GL_RGB, &rgb);
  std::vector<float> t;
  ASSERT_EQ(convertPixels(rgb, 2, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, nullptr, {}, &t), GLenum(GL_NO_ERROR));
  expectTexel(t, 1, 0, 0, 0, 1);
  InternalFormat a;
  lookupInternalFormat(GL_ALPHA, &a);
  ASSERT_EQ(convertPixels(a, 1, 1, 1, GL_ALPHA, GL_UNSIGNED_BYTE, nullptr, {}, &t), GLenum(GL_NO_ERROR));
  expectTexel(t, 0, 0, 0, 0, 0);
}

TEST(TexFormat, InvalidEnums) {
  InternalFormat f;
  EXPECT_FALSE(lookupInternalFormat(GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, &f));  // no specific compressed format
  // A generic compressed format is its base format, uncompressed.
  ASSERT_TRUE(lookupInternalFormat(GL_COMPRESSED_LUMINANCE_ALPHA, &f));
  EXPECT_EQ(f.base, GLenum(GL_LUMINANCE_ALPHA));
  EXPECT_EQ(f.sized, GLenum(GL_LUMINANCE8_ALPHA8));
  EXPECT_FALSE(lookupInternalFormat(12345, &f));
  lookupInternalFormat(GL_RGBA, &f);
  std::vector<float> out;
  uint8_t px[4] = {};
  EXPECT_EQ(convertPixels(f, 1, 1, 1, GL_RGBA, GL_DOUBLE, px, {}, &out), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(convertPixels(f, 1, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, px, {}, &out), GLenum(GL_INVALID_ENUM));
}

TEST(TexImage, ErrorsAndBorderStripping) {
  Texture t(GL_TEXTURE_2D);
  uint8_t px[4 * 4 * 4] = {};
  EXPECT_EQ(t.image(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(t.image(GL_TEXTURE_2D, -1, GL_RGBA, 2, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(t.image(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, px), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(t.image(GL_TEXTURE_2D, 0, 99, 2, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px), GLenum(GL_INVALID_VALUE));
  // 4x4 with a one-texel border: the inner 2x2 stays; mark the inner texel (1,1).
  px[(1 * 4 + 1) * 4 + 0] = 255;
  ASSERT_EQ(t.image(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px), GLenum(GL_NO_ERROR));
  EXPECT_EQ(t.level(0, 0).width, 2);
  EXPECT_EQ(t.level(0, 0).height, 2);
  EXPECT_EQ(t.level(0, 0).texel(0, 0, 0)[0], 1.0f);
  Texture cube(GL_TEXTURE_CUBE_MAP);
  EXPECT_EQ(cube.image(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 2, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px),
            GLenum(GL_INVALID_VALUE));
  Texture t3(GL_TEXTURE_3D);
  EXPECT_EQ(t3.image(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT, 1, 1, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, px),
            GLenum(GL_INVALID_OPERATION));
}

TEST(TexFormat, RgbaBytesGiveTheTexelsOfTheirFloats) {
  // Every byte value in every channel (RGBA bytes go through a table of their values): the same
  // texels, bit for bit, as the bytes' floats b / 255 through the general conversion.
  std::vector<uint8_t> bytes(256 * 4);
  std::vector<float> floats(256 * 4);
  for (int i = 0; i < 256; ++i)
    for (int c = 0; c < 4; ++c) {
      bytes[size_t(i) * 4 + size_t(c)] = uint8_t((i + 64 * c) & 0xff);
      floats[size_t(i) * 4 + size_t(c)] = float(bytes[size_t(i) * 4 + size_t(c)]) / 255.0f;
    }
  for (GLint internal : {GL_RGBA8, GL_RGB8, GL_RGB5, GL_RGBA4, GL_RGB10_A2, GL_RGBA16, GL_LUMINANCE8, GL_ALPHA8,
                         GL_INTENSITY8, GL_LUMINANCE8_ALPHA8, GL_R8, GL_RG8, GL_RGBA8_SNORM, GL_RGBA16F, GL_RGBA32F, GL_R3_G3_B2,
                         GL_SRGB8_ALPHA8, GL_SRGB8, GL_SLUMINANCE8, GL_SLUMINANCE8_ALPHA8}) {
    const std::vector<float> a = texelsOf(internal, 256, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
    const std::vector<float> b = texelsOf(internal, 256, GL_RGBA, GL_FLOAT, floats.data());
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0) << "internal format 0x" << std::hex << internal;
  }
}

// sRGB (GL 2.1 section 3.8.15): the texels are the linear values of the 8-bit encodings, by
// equation 3.29: c / 12.92 up to 0.04045, else ((c + 0.055) / 1.055)^2.4, worked out apart
// (in double precision) for these bytes: 10 -> 0.0030352698, 11 -> 0.0033465358 (the last byte of
// the linear segment and the first past it), 128 -> 0.2158605001, 200 -> 0.5775804404.
TEST(TexFormat, SrgbTexelsAreTheLinearValuesOfTheirEncodings) {
  const uint8_t px[8] = {10, 11, 128, 128, 200, 0, 255, 10};
  auto t = texelsOf(GL_SRGB8_ALPHA8, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
  // Alpha is linear: 128 / 255 and 10 / 255.
  expectTexel(t, 0, 0.0030352698f, 0.0033465358f, 0.2158605001f, 128 / 255.0f);
  expectTexel(t, 1, 0.5775804404f, 0, 1, 10 / 255.0f);
  t = texelsOf(GL_SRGB, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
  expectTexel(t, 0, 0.0030352698f, 0.0033465358f, 0.2158605001f, 1);
  t = texelsOf(GL_SLUMINANCE8, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
  expectTexel(t, 0, 0.0030352698f, 0.0030352698f, 0.0030352698f, 1);
  t = texelsOf(GL_SLUMINANCE_ALPHA, 2, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, px);
  expectTexel(t, 0, 0.0030352698f, 0.0030352698f, 0.0030352698f, 11 / 255.0f);
  expectTexel(t, 1, 0.2158605001f, 0.2158605001f, 0.2158605001f, 128 / 255.0f);
  // A float is an encoding rounded to 8 bits first: 0.5 * 255 = 127.5 -> 128.
  const float f[3] = {0.5f, 2.0f, -1.0f};
  t = texelsOf(GL_SRGB8, 1, GL_RGB, GL_FLOAT, f);
  expectTexel(t, 0, 0.2158605001f, 1, 0, 1);
  // Every generic and sized sRGB format is one of the four, 8 bits a component.
  const GLint formats[][2] = {{GL_SRGB, GL_SRGB8},
                              {GL_SRGB_ALPHA, GL_SRGB8_ALPHA8},
                              {GL_SLUMINANCE, GL_SLUMINANCE8},
                              {GL_SLUMINANCE_ALPHA, GL_SLUMINANCE8_ALPHA8},
                              {GL_COMPRESSED_SRGB, GL_SRGB8},
                              {GL_COMPRESSED_SRGB_ALPHA, GL_SRGB8_ALPHA8},
                              {GL_COMPRESSED_SLUMINANCE, GL_SLUMINANCE8},
                              {GL_COMPRESSED_SLUMINANCE_ALPHA, GL_SLUMINANCE8_ALPHA8}};
  for (const auto& f2 : formats) {
    InternalFormat out;
    ASSERT_TRUE(lookupInternalFormat(f2[0], &out)) << f2[0];
    EXPECT_EQ(GLint(out.sized), f2[1]);
    EXPECT_TRUE(isSrgb(out));
    EXPECT_EQ(out.bits, 8);
  }
  // No S3TC: its sRGB formats are not internal formats here.
  InternalFormat out;
  EXPECT_FALSE(lookupInternalFormat(GL_COMPRESSED_SRGB_S3TC_DXT1_EXT, &out));
  EXPECT_FALSE(lookupInternalFormat(GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT, &out));
}

TEST(TexFormat, SrgbEncodingInvertsTheDecoding) {
  for (int i = 0; i < 256; ++i) EXPECT_EQ(int(linearToSrgb(srgbToLinear(uint8_t(i)))), i);
  // The inverse of equation 3.29 rounded: 0.5 -> 1.055 * 0.5^(1/2.4) - 0.055 = 0.73535 -> 187.5160 -> 188;
  // 0.002 is in the linear segment: 0.002 * 12.92 * 255 = 6.589 -> 7; out of range clamps.
  EXPECT_EQ(linearToSrgb(0.5f), 188);
  EXPECT_EQ(linearToSrgb(0.002f), 7);
  EXPECT_EQ(linearToSrgb(-3.0f), 0);
  EXPECT_EQ(linearToSrgb(7.0f), 255);
  EXPECT_EQ(linearToSrgb(std::numeric_limits<float>::quiet_NaN()), 0);
}

}  // namespace
}  // namespace vgpu::builtins
