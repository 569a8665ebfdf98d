// sRGB textures (GL 2.1 section 3.8.15, from EXT_texture_sRGB) through the C API of
// libOSMesa.so.8: every sRGB internal format is accepted and reported, glGetTexImage returns the
// stored encodings, and a texel sampled by the fixed function and by a GLSL sampler is its linear
// value by equation 3.29 (worked out apart, in double precision: 128 -> 0.21586050 -> 55.04 in
// the 8-bit framebuffer, so 55; 200 -> 0.57758044 -> 147.28 -> 147; 10 -> 0.00303527 -> 0.77 -> 1).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "osmesa_current.h"

namespace {

constexpr int kSize = 8;

struct Current : TightCurrent {
  Current() : TightCurrent(kSize) {}
};

GLint levelParameter(GLenum pname) {
  GLint v = -1;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, pname, &v);
  return v;
}

// Draws a quad over the window with texture coordinate (0.5, 0.5) everywhere and returns the
// centre pixel.
std::vector<uint8_t> drawTexel() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_QUADS);
  glTexCoord2f(0.5f, 0.5f);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(1, 1);
  glVertex2f(-1, 1);
  glEnd();
  std::vector<uint8_t> px(4, 0);
  glReadPixels(kSize / 2, kSize / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  return px;
}

TEST(OSMesaSrgb, FormatsAreAcceptedAndReported) {
  Current cur;
  const std::string extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  EXPECT_NE(extensions.find("GL_EXT_texture_sRGB"), std::string::npos);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  const uint8_t texel[4] = {128, 200, 10, 77};
  struct Case {
    GLenum internal, reported;
    GLint red, alpha, luminance;
  };
  // GL_TEXTURE_INTERNAL_FORMAT is the format given (as on Mesa); a generic compressed one,
  // stored uncompressed, reports the sized format it is stored as.
  const Case cases[] = {
      {GL_SRGB, GL_SRGB, 8, 0, 0},
      {GL_SRGB8, GL_SRGB8, 8, 0, 0},
      {GL_SRGB_ALPHA, GL_SRGB_ALPHA, 8, 8, 0},
      {GL_SRGB8_ALPHA8, GL_SRGB8_ALPHA8, 8, 8, 0},
      {GL_SLUMINANCE, GL_SLUMINANCE, 0, 0, 8},
      {GL_SLUMINANCE8, GL_SLUMINANCE8, 0, 0, 8},
      {GL_SLUMINANCE_ALPHA, GL_SLUMINANCE_ALPHA, 0, 8, 8},
      {GL_SLUMINANCE8_ALPHA8, GL_SLUMINANCE8_ALPHA8, 0, 8, 8},
      {GL_COMPRESSED_SRGB, GL_SRGB8, 8, 0, 0},
      {GL_COMPRESSED_SRGB_ALPHA, GL_SRGB8_ALPHA8, 8, 8, 0},
      {GL_COMPRESSED_SLUMINANCE, GL_SLUMINANCE8, 0, 0, 8},
      {GL_COMPRESSED_SLUMINANCE_ALPHA, GL_SLUMINANCE8_ALPHA8, 0, 8, 8},
  };
  for (const Case& c : cases) {
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(c.internal), 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << c.internal;
    EXPECT_EQ(GLenum(levelParameter(GL_TEXTURE_INTERNAL_FORMAT)), c.reported) << c.internal;
    EXPECT_EQ(levelParameter(GL_TEXTURE_RED_SIZE), c.red) << c.internal;
    EXPECT_EQ(levelParameter(GL_TEXTURE_ALPHA_SIZE), c.alpha) << c.internal;
    EXPECT_EQ(levelParameter(GL_TEXTURE_LUMINANCE_SIZE), c.luminance) << c.internal;
    EXPECT_EQ(levelParameter(GL_TEXTURE_COMPRESSED), 0) << c.internal;
    // glGetTexImage returns what is stored: the encodings (a luminance as red, table 6.1).
    uint8_t back[4] = {0, 0, 0, 0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    const bool luminance = c.luminance != 0;
    EXPECT_EQ(back[0], 128) << c.internal;
    EXPECT_EQ(back[1], luminance ? 0 : 200) << c.internal;
    EXPECT_EQ(back[2], luminance ? 0 : 10) << c.internal;
    EXPECT_EQ(back[3], c.alpha ? 77 : 255) << c.internal;
  }
  // No S3TC, so no S3TC sRGB format either.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glDeleteTextures(1, &tex);
}

TEST(OSMesaSrgb, SampledTexelsAreLinearInTheFixedFunctionAndInGlsl) {
  Current cur;
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  const uint8_t texel[4] = {128, 200, 10, 77};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  EXPECT_EQ(drawTexel(), (std::vector<uint8_t>{55, 147, 1, 77}));
  // A luminance: the one value, linear, in red, green and blue.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SLUMINANCE8, 1, 1, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, texel);
  EXPECT_EQ(drawTexel(), (std::vector<uint8_t>{55, 55, 55, 255}));
  // The same through a GLSL sampler.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  const char* vs = "void main() { gl_TexCoord[0] = gl_MultiTexCoord0; gl_Position = gl_Vertex; }";
  const char* fs = "uniform sampler2D t; void main() { gl_FragColor = texture2D(t, gl_TexCoord[0].st); }";
  GLuint v = glCreateShader(GL_VERTEX_SHADER), f = glCreateShader(GL_FRAGMENT_SHADER), p = glCreateProgram();
  glShaderSource(v, 1, &vs, nullptr);
  glShaderSource(f, 1, &fs, nullptr);
  glCompileShader(v);
  glCompileShader(f);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  GLint linked = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &linked);
  ASSERT_TRUE(linked);
  glUseProgram(p);
  glUniform1i(glGetUniformLocation(p, "t"), 0);
  EXPECT_EQ(drawTexel(), (std::vector<uint8_t>{55, 147, 1, 77}));
  glUseProgram(0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glDeleteProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  glDeleteTextures(1, &tex);
}

// Rendering into an sRGB texture stores the fragment's bytes as they are (GL 2.1 has no sRGB
// conversion of framebuffer writes); sampling it then converts them.
TEST(OSMesaSrgb, AFramebufferAttachmentStoresEncodings) {
  Current cur;
  GLuint tex, fbo;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  glViewport(0, 0, 4, 4);
  glClearColor(128 / 255.0f, 200 / 255.0f, 10 / 255.0f, 77 / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  std::vector<uint8_t> px(4, 0);
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  EXPECT_EQ(px, (std::vector<uint8_t>{128, 200, 10, 77}));
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, kSize, kSize);
  std::vector<uint8_t> back(64, 0);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(std::vector<uint8_t>(back.begin(), back.begin() + 4), (std::vector<uint8_t>{128, 200, 10, 77}));
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  EXPECT_EQ(drawTexel(), (std::vector<uint8_t>{55, 147, 1, 77}));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glDeleteFramebuffers(1, &fbo);
  glDeleteTextures(1, &tex);
}

}  // namespace
