// Compressed textures through the C API of libOSMesa.so.8: vgpu offers no specific compressed
// format, so glCompressedTex(Sub)Image* refuse every format as GL 2.1 section 3.8.3 says, no image
// is compressed for glGetCompressedTexImage, and the generic compressed internal formats of
// glTexImage are stored uncompressed.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace {

struct Current {
  OSMesaContext ctx;
  std::vector<uint8_t> buffer;
  Current() : ctx(OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr)), buffer(16 * 16 * 4, 0) {
    EXPECT_NE(ctx, nullptr);
    EXPECT_TRUE(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 16, 16));
  }
  ~Current() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
};

GLint levelParameter(GLenum pname) {
  GLint v = -1;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, pname, &v);
  return v;
}

TEST(OSMesaCompressed, NoFormatsAreOffered) {
  Current cur;
  GLint n = -1;
  glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &n);
  EXPECT_EQ(n, 0);
  const std::string extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  EXPECT_EQ(extensions.find("texture_compression_s3tc"), std::string::npos);
}

TEST(OSMesaCompressed, GenericCompressedFormatsAreStoredUncompressed) {
  Current cur;
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  const GLubyte texel[4] = {10, 20, 30, 40};
  struct Case {
    GLenum internal;
    GLenum redSize, alphaSize, luminanceSize, intensitySize;  // the bits of the base format's components
  };
  const Case cases[] = {
      {GL_COMPRESSED_RGB, 8, 0, 0, 0},       {GL_COMPRESSED_RGBA, 8, 8, 0, 0},
      {GL_COMPRESSED_ALPHA, 0, 8, 0, 0},     {GL_COMPRESSED_LUMINANCE, 0, 0, 8, 0},
      {GL_COMPRESSED_LUMINANCE_ALPHA, 0, 8, 8, 0}, {GL_COMPRESSED_INTENSITY, 0, 0, 0, 8},
  };
  for (const Case& c : cases) {
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(c.internal), 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << c.internal;
    EXPECT_EQ(levelParameter(GL_TEXTURE_COMPRESSED), 0) << c.internal;
    EXPECT_EQ(levelParameter(GL_TEXTURE_RED_SIZE), GLint(c.redSize)) << c.internal;
    EXPECT_EQ(levelParameter(GL_TEXTURE_ALPHA_SIZE), GLint(c.alphaSize)) << c.internal;
    EXPECT_EQ(levelParameter(GL_TEXTURE_LUMINANCE_SIZE), GLint(c.luminanceSize)) << c.internal;
    EXPECT_EQ(levelParameter(GL_TEXTURE_INTENSITY_SIZE), GLint(c.intensitySize)) << c.internal;
    // Its texels are exact: the alpha of GL_COMPRESSED_RGBA is 40, GL_COMPRESSED_ALPHA's too.
    GLubyte back[4] = {};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    if (c.alphaSize) {
      EXPECT_EQ(back[3], 40) << c.internal;
    }
    if (c.redSize) {
      EXPECT_EQ(back[0], 10) << c.internal;
    }
    // The size query is for compressed images only.
    levelParameter(GL_TEXTURE_COMPRESSED_IMAGE_SIZE);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION)) << c.internal;
  }
  // A proxy of a generic compressed format is accepted as its base format.
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  GLint width = 0;
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
  EXPECT_EQ(width, 64);
  // So is glCopyTexImage2D's; a renderbuffer takes no compressed format.
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 0, 0, 4, 4, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(levelParameter(GL_TEXTURE_WIDTH), 4);
  GLuint rb;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_COMPRESSED_RGBA, 4, 4);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glDeleteRenderbuffers(1, &rb);
  glDeleteTextures(1, &tex);
}

TEST(OSMesaCompressed, GetTexImageReturnsLuminanceAndIntensityAsRed) {
  // GL 2.1 table 6.1: a luminance or intensity texel comes back as (v, 0, 0, 1), a
  // luminance-alpha one as (l, 0, 0, a), whatever internal format (generic compressed or not).
  Current cur;
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  const GLubyte texel[4] = {100, 150, 200, 50};
  struct Case {
    GLenum internal;
    GLubyte expected[4];
  };
  const Case cases[] = {{GL_COMPRESSED_LUMINANCE, {100, 0, 0, 255}},
                        {GL_LUMINANCE_ALPHA, {100, 0, 0, 50}},
                        {GL_COMPRESSED_INTENSITY, {100, 0, 0, 255}},
                        {GL_ALPHA, {0, 0, 0, 50}},
                        {GL_COMPRESSED_RGB, {100, 150, 200, 255}}};
  for (const Case& c : cases) {
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(c.internal), 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    GLubyte back[4] = {};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(back[k], c.expected[k]) << c.internal << " component " << k;
    GLubyte luminance = 0;
    glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, &luminance);  // L = R
    EXPECT_EQ(luminance, c.expected[0]) << c.internal;
  }
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glDeleteTextures(1, &tex);
}

TEST(OSMesaBadInput, CompressedTexImageRefusesEveryFormat) {
  Current cur;
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  const GLubyte data[64] = {};
  // Uncompressed, generic, and specific formats vgpu does not offer: GL_INVALID_ENUM.
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 64, data);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 4, 4, 0, 16, data);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glCompressedTexImage2DARB(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 4, 4, 0, 8, data);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glCompressedTexImage1D(GL_TEXTURE_1D, 0, GL_COMPRESSED_RGB, 4, 0, 8, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glCompressedTexImage3DARB(GL_TEXTURE_3D, -1, GL_RGBA, 4, 4, 4, 3, -1, data);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glCompressedTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 4, 4, 0, 16, data);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, 64, data);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glCompressedTexSubImage1DARB(GL_TEXTURE_1D, 0, 0, 4, GL_COMPRESSED_RGB, 8, data);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glCompressedTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, 4, GL_COMPRESSED_RGBA, 16, data);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  // The texture is unchanged.
  EXPECT_EQ(levelParameter(GL_TEXTURE_WIDTH), 4);
  EXPECT_EQ(levelParameter(GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA);  // as given, as on Mesa
  // Between glBegin and glEnd: GL_INVALID_OPERATION.
  glBegin(GL_POINTS);
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 4, 4, 0, 16, data);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  // Compiled into a display list, the error comes when it runs.
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, 64, data);
  glEndList();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glCallList(list);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glDeleteLists(list, 1);

  // glGetCompressedTexImage: a defined image is not compressed (GL_INVALID_OPERATION), a level
  // without one or out of range is GL_INVALID_VALUE, a target it does not take GL_INVALID_ENUM.
  GLubyte out[64] = {0x5a};
  glGetCompressedTexImage(GL_TEXTURE_2D, 0, out);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(out[0], 0x5a);
  glGetCompressedTexImageARB(GL_TEXTURE_2D, 3, out);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glGetCompressedTexImage(GL_TEXTURE_2D, -1, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glGetCompressedTexImage(GL_TEXTURE_2D, 1000, out);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glGetCompressedTexImage(GL_PROXY_TEXTURE_2D, 0, out);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glGetCompressedTexImage(GL_TEXTURE_CUBE_MAP, 0, out);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glDeleteTextures(1, &tex);
}

// GL_TEXTURE_INTERNAL_FORMAT is the internalformat as given (Mesa 22 reports the same), for
// images, their generated mipmaps and proxies; a generic compressed format, stored uncompressed,
// reports the sized format it is stored as.
TEST(OSMesaCompressed, InternalFormatIsReportedAsGiven) {
  Current cur;
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  const GLubyte texels[16] = {};
  const GLint cases[][2] = {{GL_RGBA, GL_RGBA}, {4, 4}, {3, 3}, {GL_RGB5, GL_RGB5}, {GL_LUMINANCE, GL_LUMINANCE},
                            {GL_RGBA16F, GL_RGBA16F}, {GL_COMPRESSED_RGB, GL_RGB8},
                            {GL_COMPRESSED_LUMINANCE_ALPHA, GL_LUMINANCE8_ALPHA8}};
  for (const auto& c : cases) {
    glTexImage2D(GL_TEXTURE_2D, 0, c[0], 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glGenerateMipmap(GL_TEXTURE_2D);
    GLint level0 = 0, level1 = 0, proxy = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &level0);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_INTERNAL_FORMAT, &level1);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, c[0], 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &proxy);
    EXPECT_EQ(level0, c[1]) << c[0];
    EXPECT_EQ(level1, c[1]) << c[0];
    EXPECT_EQ(proxy, c[1]) << c[0];
  }
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glDeleteTextures(1, &tex);
}

}  // namespace
