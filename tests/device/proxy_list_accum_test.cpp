// Proxy textures (what gluBuild2DMipmaps probes), glTexImage compiled into display lists, and
// the accumulation buffer.
#include "device_test_util.h"

namespace vgpu::testing {
namespace {

GLint proxyWidth(ctx::Context& c, GLenum target, GLint level = 0) {
  GLint w = -1;
  c.GetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
  return w;
}

TEST(ProxyTexture, ReportsWhatARealImageWouldBe) {
  auto c = makeContext();
  c->TexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 256, 128, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(c->GetError(), 0u);
  EXPECT_EQ(proxyWidth(*c, GL_PROXY_TEXTURE_2D), 256);
  GLint v = 0;
  c->GetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &v);
  EXPECT_EQ(v, 128);
  c->GetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &v);
  EXPECT_EQ(v, 8);
  c->GetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
  EXPECT_EQ(v, GL_RGBA);
  // Too large (above GL_MAX_TEXTURE_SIZE, or too many texels to allocate): all zero, no error.
  c->TexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 32768, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(c->GetError(), 0u);
  EXPECT_EQ(proxyWidth(*c, GL_PROXY_TEXTURE_2D), 0);
  c->TexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 16384, 16384, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(proxyWidth(*c, GL_PROXY_TEXTURE_2D), 0);
  // Level 3 of a 16384-wide chain may be at most 2048 wide.
  c->TexImage(GL_PROXY_TEXTURE_2D, 3, GL_RGB, 4096, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(proxyWidth(*c, GL_PROXY_TEXTURE_2D, 3), 0);
  c->TexImage(GL_PROXY_TEXTURE_1D, 0, GL_LUMINANCE, 66, 1, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(proxyWidth(*c, GL_PROXY_TEXTURE_1D), 64);  // the border is not counted
  c->TexImage(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 64, 32, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(proxyWidth(*c, GL_PROXY_TEXTURE_CUBE_MAP), 0);  // cube faces are square
  // Errors a real image would have are errors for a proxy too.
  c->TexImage(GL_PROXY_TEXTURE_2D, 0, 12345, 4, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->TexImage(GL_PROXY_TEXTURE_2D, -1, GL_RGBA, 4, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->TexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, -4, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
}

TEST(ProxyTexture, HugeRealImagesAreErrorsNotCrashes) {
  auto c = makeContext();
  c->TexImage(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 30, 1 << 30, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  GLenum e = c->GetError();
  EXPECT_TRUE(e == GL_INVALID_VALUE || e == GL_OUT_OF_MEMORY) << e;
}

TEST(TextureInList, ImageIsReadWhenCompiledAndMadeWhenCalled) {
  auto c = makeContext(4, 4);
  c->PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLubyte texel[3] = {0, 255, 0};
  c->NewList(1, GL_COMPILE);
  c->TexImage(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, texel);
  c->EndList();
  texel[1] = 0;  // the list keeps the compiled bytes
  EXPECT_EQ(proxyWidth(*c, GL_TEXTURE_2D), 0);  // not made yet
  c->CallList(1);
  EXPECT_EQ(proxyWidth(*c, GL_TEXTURE_2D), 1);
  c->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  c->Enable(GL_TEXTURE_2D);
  pixelSpace(*c, 4, 4);
  c->Rectf(0, 0, 4, 4);
  auto p = pixels(*c, 4, 4);
  EXPECT_EQ(pixelAt(p, 4, 1, 1), (std::array<int, 4>{0, 255, 0, 255}));
  EXPECT_EQ(c->GetError(), 0u);
}

}  // namespace
}  // namespace vgpu::testing

namespace vgpu::testing {
namespace {

template <class G>
void accumScene(G& g) {
  g.ClearColor(0.5f, 0.25f, 0, 1);
  g.Clear(GL_COLOR_BUFFER_BIT);
  g.ClearAccum(0, 0, 0, 0);
  g.Clear(GL_ACCUM_BUFFER_BIT);
  g.Accum(GL_LOAD, 0.5f);   // (0.25, 0.125, 0, 0.5)
  g.ClearColor(0, 0, 1, 1);
  g.Clear(GL_COLOR_BUFFER_BIT);
  g.Accum(GL_ACCUM, 0.5f);  // + (0, 0, 0.5, 0.5)
  g.Accum(GL_MULT, 2);      // (0.5, 0.25, 1, 1): the buffer holds [-1, 1]
  g.Accum(GL_ADD, -0.25f);  // (0.25, 0, 0.75, 0.75)
  g.Scissor(0, 0, 2, 2);
  g.Enable(GL_SCISSOR_TEST);
  g.Accum(GL_RETURN, 1);    // only inside the scissor box
  g.Disable(GL_SCISSOR_TEST);
  g.Finish();
}

TEST(Accum, OperationsByHand) {
  auto c = makeContext(4, 4);
  accumScene(*c);
  EXPECT_EQ(c->GetError(), 0u);
  auto p = pixels(*c, 4, 4);
  EXPECT_EQ(pixelAt(p, 4, 1, 1), (std::array<int, 4>{64, 0, 191, 191}));
  EXPECT_EQ(pixelAt(p, 4, 3, 3), (std::array<int, 4>{0, 0, 255, 255}));  // outside the scissor box
  c->Accum(GL_TEXTURE_2D, 1);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->Begin(GL_POINTS);
  c->Accum(GL_LOAD, 1);
  c->End();
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
}

// Mesa 22.3's OSMesa (llvmpipe) leaves the colour buffer untouched on glAccum(GL_RETURN), so
// Mesa is no reference here: the expectations above are worked out from GL 2.1 section 4.2.4.

}  // namespace
}  // namespace vgpu::testing
