// glTexSubImage, glCopyTexImage, glCopyTexSubImage and glGetTexImage: the texels each writes,
// worked out by hand, read back through glGetTexImage and through sampling; their errors.
#include "device_test_util.h"

namespace vgpu::testing {
namespace {

// A 4x4 RGBA8 texture on unit 0, nearest filtering, every texel `fill`.
void makeTexture(ctx::Context& c, std::array<GLubyte, 4> fill) {
  c.BindTexture(GL_TEXTURE_2D, c.GenTexture());
  std::vector<GLubyte> texels(16 * 4);
  for (size_t i = 0; i < texels.size(); ++i) texels[i] = fill[i % 4];
  c.TexImage(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  c.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  c.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

std::vector<GLubyte> texImage(ctx::Context& c, GLenum format = GL_RGBA) {
  std::vector<GLubyte> out(16 * 4, 7);
  c.GetTexImage(GL_TEXTURE_2D, 0, format, GL_UNSIGNED_BYTE, out.data());
  return out;
}

std::array<int, 4> texel(const std::vector<GLubyte>& t, int x, int y) {
  return {t[(y * 4 + x) * 4], t[(y * 4 + x) * 4 + 1], t[(y * 4 + x) * 4 + 2], t[(y * 4 + x) * 4 + 3]};
}

TEST(TexSubImage, ReplacesTheRegionOnly) {
  auto c = makeContext(4, 4);
  makeTexture(*c, {10, 20, 30, 255});
  // A 2x1 region at (1, 2) from RGB bytes, rows packed to 1 byte (no padding).
  c->PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLubyte region[6] = {255, 0, 0, 0, 255, 0};
  c->TexSubImage(GL_TEXTURE_2D, 0, 1, 2, 0, 2, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, region);
  EXPECT_EQ(c->GetError(), 0u);
  const auto t = texImage(*c);
  EXPECT_EQ(texel(t, 1, 2), (std::array<int, 4>{255, 0, 0, 255}));  // RGB: alpha 1
  EXPECT_EQ(texel(t, 2, 2), (std::array<int, 4>{0, 255, 0, 255}));
  EXPECT_EQ(texel(t, 0, 2), (std::array<int, 4>{10, 20, 30, 255}));
  EXPECT_EQ(texel(t, 3, 2), (std::array<int, 4>{10, 20, 30, 255}));
  EXPECT_EQ(texel(t, 1, 1), (std::array<int, 4>{10, 20, 30, 255}));
  // Sampled: a textured window-sized quad shows the new texels where they are.
  pixelSpace(*c, 4, 4);
  c->Enable(GL_TEXTURE_2D);
  c->TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, std::array<GLfloat, 1>{GLfloat(GL_REPLACE)}.data());
  c->Begin(GL_QUADS);
  c->MultiTexCoord4f(GL_TEXTURE0, 0, 0, 0, 1), c->Vertex4f(0, 0, 0, 1);
  c->MultiTexCoord4f(GL_TEXTURE0, 1, 0, 0, 1), c->Vertex4f(4, 0, 0, 1);
  c->MultiTexCoord4f(GL_TEXTURE0, 1, 1, 0, 1), c->Vertex4f(4, 4, 0, 1);
  c->MultiTexCoord4f(GL_TEXTURE0, 0, 1, 0, 1), c->Vertex4f(0, 4, 0, 1);
  c->End();
  const auto p = pixels(*c, 4, 4);
  EXPECT_EQ(pixelAt(p, 4, 1, 2), (std::array<int, 4>{255, 0, 0, 255}));
  EXPECT_EQ(pixelAt(p, 4, 2, 2), (std::array<int, 4>{0, 255, 0, 255}));
  EXPECT_EQ(pixelAt(p, 4, 3, 3), (std::array<int, 4>{10, 20, 30, 255}));
}

TEST(TexSubImage, RegionsOutsideTheLevelAndUndefinedLevelsAreErrors) {
  auto c = makeContext(4, 4);
  makeTexture(*c, {0, 0, 0, 255});
  const GLubyte px[16 * 4] = {};
  c->TexSubImage(GL_TEXTURE_2D, 0, 3, 0, 0, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->TexSubImage(GL_TEXTURE_2D, 0, -1, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->TexSubImage(GL_TEXTURE_2D, 1, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);  // level 1 undefined
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->TexSubImage(GL_TEXTURE_2D, 0, 0, 0, 0, 1, 1, 1, 0x1234, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->TexSubImage(GL_TEXTURE_2D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(texel(texImage(*c), 3, 0), (std::array<int, 4>{0, 0, 0, 255}));  // nothing written
}

TEST(TexSubImage, InAListItIsReadWhenCompiled) {
  auto c = makeContext(4, 4);
  makeTexture(*c, {0, 0, 0, 255});
  GLubyte px[4] = {200, 100, 50, 255};
  c->NewList(1, GL_COMPILE);
  c->TexSubImage(GL_TEXTURE_2D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  c->EndList();
  px[0] = 0;  // changed after compiling: the list keeps what it read
  EXPECT_EQ(texel(texImage(*c), 0, 0), (std::array<int, 4>{0, 0, 0, 255}));
  c->CallList(1);
  EXPECT_EQ(texel(texImage(*c), 0, 0), (std::array<int, 4>{200, 100, 50, 255}));
}

TEST(CopyTexImage, TakesTheFramebufferRegion) {
  auto c = makeContext(8, 8);
  pixelSpace(*c, 8, 8);
  c->ClearColor(0, 0, 1, 1);
  c->Clear(GL_COLOR_BUFFER_BIT);
  c->Color4f(1, 0, 0, 1);
  c->Rectf(2, 2, 4, 4);  // red pixels (2..3, 2..3)
  c->BindTexture(GL_TEXTURE_2D, c->GenTexture());
  c->CopyTexImage(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 4, 4, 0);  // window (1..4, 1..4)
  EXPECT_EQ(c->GetError(), 0u);
  auto t = texImage(*c);
  EXPECT_EQ(texel(t, 0, 0), (std::array<int, 4>{0, 0, 255, 255}));
  EXPECT_EQ(texel(t, 1, 1), (std::array<int, 4>{255, 0, 0, 255}));
  EXPECT_EQ(texel(t, 2, 2), (std::array<int, 4>{255, 0, 0, 255}));
  EXPECT_EQ(texel(t, 3, 3), (std::array<int, 4>{0, 0, 255, 255}));
  GLint w = 0;
  c->GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  EXPECT_EQ(w, 4);
  // A sub-region copy: the red square's corner into texel (0, 3).
  c->CopyTexSubImage(GL_TEXTURE_2D, 0, 0, 3, 0, 3, 3, 1, 1);
  EXPECT_EQ(c->GetError(), 0u);
  t = texImage(*c);
  EXPECT_EQ(texel(t, 0, 3), (std::array<int, 4>{255, 0, 0, 255}));
  EXPECT_EQ(texel(t, 1, 3), (std::array<int, 4>{0, 0, 255, 255}));
  c->CopyTexSubImage(GL_TEXTURE_2D, 0, 3, 3, 0, 0, 0, 2, 1);  // past the level's edge
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
}

TEST(CopyTexImage, DepthIntoADepthTexture) {
  auto c = makeContext(4, 4);
  c->ClearDepth(0.25);
  c->Clear(GL_DEPTH_BUFFER_BIT);
  c->BindTexture(GL_TEXTURE_2D, c->GenTexture());
  c->CopyTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 0, 0, 4, 4, 0);
  EXPECT_EQ(c->GetError(), 0u);
  std::vector<GLfloat> d(16, -1);
  c->GetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
  EXPECT_EQ(c->GetError(), 0u);
  EXPECT_NEAR(d[0], 0.25, 1e-6);
  EXPECT_NEAR(d[15], 0.25, 1e-6);
  std::vector<GLubyte> rgba(64);
  c->GetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());  // colour from depth
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
}

TEST(GetTexImage, LuminanceIsTheRedComponentAndThePackStateApplies) {
  auto c = makeContext(4, 4);
  makeTexture(*c, {60, 90, 120, 255});
  const auto l = texImage(*c, GL_LUMINANCE);
  EXPECT_EQ(l[0], 60);  // not R + G + B as glReadPixels would give
  EXPECT_EQ(l[15], 60);
  EXPECT_EQ(l[16], 7);  // 16 bytes written, the rest untouched
  // Rows padded to 8 bytes, starting one row in: GL_PACK_ALIGNMENT 8, GL_PACK_SKIP_ROWS 1.
  c->PixelStorei(GL_PACK_ALIGNMENT, 8);
  c->PixelStorei(GL_PACK_SKIP_ROWS, 1);
  std::vector<GLubyte> out(8 * 5, 7);
  c->GetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(out[0], 7);
  EXPECT_EQ(out[8], 60);
  EXPECT_EQ(out[11], 60);
  EXPECT_EQ(out[12], 7);  // the padding of the row
  EXPECT_EQ(out[16], 60);
}

}  // namespace
}  // namespace vgpu::testing
