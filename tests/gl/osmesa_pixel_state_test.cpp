// Pixel state through the C API of libOSMesa.so.8: GL_READ_BUFFER belongs to the pixel
// attribute group (GL 2.1 table 6.29), so glPopAttrib(GL_PIXEL_MODE_BIT) restores it; and a
// glTexImage or glDrawPixels compiled into a display list keeps the pixels unpacked with the
// pixel-store state of compile time, while the pixel transfer (section 3.6.5, state that display
// lists compile: glPixelTransfer is not among the commands of section 5.4 executed at once) is
// the one in effect when the list runs, as for any command the list holds.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "osmesa_current.h"

namespace {

GLenum readBuffer() {
  GLint v = 0;
  glGetIntegerv(GL_READ_BUFFER, &v);
  return GLenum(v);
}

TEST(OSMesaPixelState, PopAttribRestoresTheReadBuffer) {
  TightCurrent cur(8);
  glReadBuffer(GL_BACK);
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glPushAttrib(GL_PIXEL_MODE_BIT);
  glReadBuffer(GL_FRONT);
  EXPECT_EQ(readBuffer(), GLenum(GL_FRONT));
  glPopAttrib();
  EXPECT_EQ(readBuffer(), GLenum(GL_BACK));
  // Another group leaves it.
  glPushAttrib(GL_COLOR_BUFFER_BIT);
  glReadBuffer(GL_FRONT);
  glPopAttrib();
  EXPECT_EQ(readBuffer(), GLenum(GL_FRONT));

  // A framebuffer object's read buffer, with the object still bound.
  GLuint fbo, rb[2];
  glGenFramebuffers(1, &fbo);
  glGenRenderbuffers(2, rb);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  for (int i = 0; i < 2; ++i) {
    glBindRenderbuffer(GL_RENDERBUFFER, rb[i]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 4, 4);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GLenum(GL_COLOR_ATTACHMENT0 + i), GL_RENDERBUFFER, rb[i]);
  }
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glPushAttrib(GL_PIXEL_MODE_BIT);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPopAttrib();
  EXPECT_EQ(readBuffer(), GLenum(GL_COLOR_ATTACHMENT1));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  EXPECT_EQ(readBuffer(), GLenum(GL_FRONT));
  glDeleteFramebuffers(1, &fbo);
  glDeleteRenderbuffers(2, rb);
}

TEST(OSMesaPixelState, AListUnpacksWhenCompiledAndTransfersWhenRun) {
  TightCurrent cur(8);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  // Two texels with GL_UNPACK_SKIP_PIXELS 1 at compile time: the image is the second and third.
  const uint8_t px[12] = {1, 2, 3, 4, 200, 100, 50, 255, 20, 40, 60, 80};
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  glPixelTransferf(GL_RED_SCALE, 0.25f);  // in effect at compile time, not when the list runs
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glWindowPos2i(0, 0);
  glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glEndList();
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glCallList(list);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  // Red scaled by 0.5 (the scale when the list ran): 200 * 0.5 = 100, 20 * 0.5 = 10.
  std::vector<uint8_t> texels(8, 0), pixels(8, 0);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  EXPECT_EQ(texels, (std::vector<uint8_t>{100, 100, 50, 255, 10, 40, 60, 80}));
  glReadPixels(0, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  EXPECT_EQ(pixels, (std::vector<uint8_t>{100, 100, 50, 255, 10, 40, 60, 80}));
  glDeleteLists(list, 1);
  glDeleteTextures(1, &tex);
}

}  // namespace
