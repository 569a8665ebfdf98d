// Framebuffer objects on vgpu's device (GL_ARB_framebuffer_object, GL_EXT_framebuffer_blit):
// completeness and its reasons, the errors of bad names, targets and formats, rendering into a
// texture that is then sampled, depth and stencil kept across bindings, glDrawBuffers with
// gl_FragData, glBlitFramebuffer scaled, mirrored, filtered and scissored, glCopyTexImage from a
// window and read through a framebuffer object. Expected pixels are derived by hand from the specs.
#include <vgpu/memory.h>

#include <cstring>

#include "device_test_util.h"

namespace vgpu::testing {
namespace {

using RGBA = std::array<int, 4>;

GLuint genFramebuffer(ctx::Context& c) {
  GLuint f = 0;
  c.GenFramebuffers(1, &f);
  return f;
}

GLuint renderbuffer(ctx::Context& c, GLenum format, int w, int h) {
  GLuint r = 0;
  c.GenRenderbuffers(1, &r);
  c.BindRenderbuffer(GL_RENDERBUFFER, r);
  c.RenderbufferStorageMultisample(GL_RENDERBUFFER, 0, format, w, h);
  return r;
}

// A w x h texture of `format` with `pixels` (RGBA8, may be null), NEAREST filtering, no mipmaps.
GLuint texture2D(ctx::Context& c, GLint format, int w, int h, const uint8_t* pixels = nullptr,
                 GLenum pixelFormat = GL_RGBA, GLenum type = GL_UNSIGNED_BYTE) {
  GLuint t = c.GenTexture();
  c.BindTexture(GL_TEXTURE_2D, t);
  c.TexImage(GL_TEXTURE_2D, 0, format, w, h, 1, 0, pixelFormat, type, pixels);
  c.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  c.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  return t;
}

GLenum status(ctx::Context& c) { return c.CheckFramebufferStatus(GL_FRAMEBUFFER); }

RGBA readPixel(ctx::Context& c, int x, int y) {
  uint8_t p[4] = {0, 0, 0, 0};
  c.ReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  return {p[0], p[1], p[2], p[3]};
}

TEST(FramebufferObject, CompletenessReasons) {
  auto c = makeContext(8, 8);
  EXPECT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_COMPLETE)) << "the window";
  GLuint f = genFramebuffer(*c);
  EXPECT_FALSE(c->IsFramebuffer(f)) << "a name is no object until bound";
  c->BindFramebuffer(GL_FRAMEBUFFER, f);
  EXPECT_TRUE(c->IsFramebuffer(f));
  EXPECT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT));

  GLuint empty = 0;
  c->GenRenderbuffers(1, &empty);
  c->BindRenderbuffer(GL_RENDERBUFFER, empty);  // no storage: 0 x 0
  c->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, empty);
  EXPECT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT));

  GLuint depth = renderbuffer(*c, GL_DEPTH_COMPONENT24, 8, 8);
  c->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, depth);
  EXPECT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT)) << "depth is not colour-renderable";
  c->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, 0);
  GLuint color = renderbuffer(*c, GL_RGBA8, 8, 8);
  c->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, color);
  EXPECT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT)) << "colour is not depth-renderable";
  c->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
  c->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  EXPECT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT)) << "DEPTH_COMPONENT24 has no stencil";
  c->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, 0);

  // Depth only: draw buffer 0 and the read buffer still name the empty COLOR_ATTACHMENT0.
  EXPECT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER));
  c->DrawBuffer(GL_NONE);
  EXPECT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER));
  c->ReadBuffer(GL_NONE);
  EXPECT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_COMPLETE));

  // Fixed-point and float colour attachments together: one surface holds one format.
  c->DrawBuffer(GL_COLOR_ATTACHMENT0);
  c->ReadBuffer(GL_COLOR_ATTACHMENT0);
  c->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  EXPECT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_COMPLETE));
  GLuint floats = renderbuffer(*c, GL_RGBA32F, 8, 8);
  c->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, floats);
  EXPECT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_UNSUPPORTED));

  // A deleted attached texture image leaves an attachment without an image in other framebuffers.
  GLuint g = genFramebuffer(*c);
  c->BindFramebuffer(GL_FRAMEBUFFER, g);
  GLuint t = texture2D(*c, GL_RGBA8, 4, 4);
  c->FramebufferTexture(2, GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0, 0);
  EXPECT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_COMPLETE));
  c->FramebufferTexture(2, GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 1, 0);
  EXPECT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT)) << "level 1 is undefined";
  EXPECT_EQ(c->GetError(), 0u);
}

TEST(FramebufferObject, IncompleteFramebuffersRefuseDrawsAndReads) {
  auto c = makeContext(8, 8);
  c->BindFramebuffer(GL_FRAMEBUFFER, genFramebuffer(*c));
  c->Clear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_FRAMEBUFFER_OPERATION));
  c->Rectf(-1, -1, 1, 1);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_FRAMEBUFFER_OPERATION));
  uint8_t p[4];
  c->ReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_FRAMEBUFFER_OPERATION));
  c->BlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_FRAMEBUFFER_OPERATION));
}

TEST(FramebufferObject, BadNamesTargetsAndFormatsAreErrors) {
  auto c = makeContext(8, 8);
  c->BindFramebuffer(0x1234, 0);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->BindRenderbuffer(GL_FRAMEBUFFER, 0);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, 0);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION)) << "framebuffer 0 has no attachment points";
  EXPECT_EQ(c->CheckFramebufferStatus(GL_TEXTURE_2D), 0u);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));

  c->RenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8, 4, 4);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION)) << "no renderbuffer bound";
  GLuint r = renderbuffer(*c, GL_RGBA8, 4, 4);
  EXPECT_EQ(c->GetError(), 0u);
  c->RenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_LUMINANCE8_ALPHA8 + 0x1000, 4, 4);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->RenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8_SNORM, 4, 4);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM)) << "not colour-renderable";
  c->RenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8, 16385, 4);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  GLint maxSamples = -1;
  c->GetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  EXPECT_EQ(maxSamples, 4);
  c->RenderbufferStorageMultisample(GL_RENDERBUFFER, 5, GL_RGBA8, 4, 4);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE)) << "more samples than GL_MAX_SAMPLES";
  c->RenderbufferStorageMultisample(GL_RENDERBUFFER, -1, GL_RGBA8, 4, 4);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  GLint w = 0;
  c->GetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &w);
  EXPECT_EQ(w, 4) << "refused calls keep the storage";

  GLuint f = genFramebuffer(*c);
  c->BindFramebuffer(GL_DRAW_FRAMEBUFFER, f);
  c->FramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, 999);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION)) << "no such renderbuffer";
  c->FramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + 8, GL_RENDERBUFFER, r);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->FramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, r);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  c->FramebufferRenderbuffer(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, r);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION)) << "the read binding is still 0";
  c->FramebufferTexture(2, GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 4242, 0, 0);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION)) << "no such texture";
  GLuint cube = c->GenTexture();
  c->BindTexture(GL_TEXTURE_CUBE_MAP, cube);
  c->FramebufferTexture(2, GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, cube, 0, 0);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION)) << "a cube map is attached by its faces";
  c->FramebufferTexture(2, GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_3D, cube, 0, 0);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION)) << "glFramebufferTexture2D takes no 3D target";
  c->FramebufferTexture(2, GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_POSITIVE_Y, cube, -1, 0);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->FramebufferTexture(0, GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, 0, cube, 0, 0);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION)) << "layers are of 3D textures";

  c->FramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, r);
  GLint v = 0;
  c->GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                         GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v);
  EXPECT_EQ(v, GL_RENDERBUFFER);
  c->GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                         GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &v);
  EXPECT_EQ(v, GLint(r));
  c->GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                         GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL, &v);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM)) << "a renderbuffer has no level";
  c->GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT1,
                                         GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v);
  EXPECT_EQ(v, GL_NONE);
  c->GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT1,
                                         GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE, &v);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM)) << "nothing attached";

  // Deleting the bound framebuffer binds 0 again.
  GLint binding = -1;
  c->GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &binding);
  EXPECT_EQ(binding, GLint(f));
  c->DeleteFramebuffers(1, &f);
  c->GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &binding);
  EXPECT_EQ(binding, 0);
  EXPECT_FALSE(c->IsFramebuffer(f));
  EXPECT_EQ(c->GetError(), 0u);
}

TEST(FramebufferObject, RenderbufferAndAttachmentSizes) {
  auto c = makeContext(8, 8);
  GLuint f = genFramebuffer(*c);
  c->BindFramebuffer(GL_FRAMEBUFFER, f);
  renderbuffer(*c, GL_DEPTH24_STENCIL8, 6, 5);
  GLint v[6] = {};
  const GLenum names[6] = {GL_RENDERBUFFER_WIDTH, GL_RENDERBUFFER_HEIGHT, GL_RENDERBUFFER_INTERNAL_FORMAT,
                           GL_RENDERBUFFER_DEPTH_SIZE, GL_RENDERBUFFER_STENCIL_SIZE, GL_RENDERBUFFER_RED_SIZE};
  for (int i = 0; i < 6; ++i) c->GetRenderbufferParameteriv(GL_RENDERBUFFER, names[i], &v[i]);
  EXPECT_EQ(v[0], 6);
  EXPECT_EQ(v[1], 5);
  EXPECT_EQ(v[2], GL_DEPTH24_STENCIL8);
  EXPECT_EQ(v[3], 24);
  EXPECT_EQ(v[4], 8);
  EXPECT_EQ(v[5], 0);
  GLuint t = texture2D(*c, GL_RGB8, 4, 4);
  c->FramebufferTexture(2, GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0, 0);
  GLint alpha = -1, red = -1, level = -1;
  c->GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE, &alpha);
  c->GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE, &red);
  c->GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL,
                                         &level);
  EXPECT_EQ(alpha, 0);
  EXPECT_EQ(red, 8);
  EXPECT_EQ(level, 0);
  EXPECT_EQ(c->GetError(), 0u);
}

// Draws a red rectangle over the left half of a 4x4 texture through a framebuffer, then samples
// the texture over the whole 8x8 window: each texel covers 2x2 window pixels.
TEST(FramebufferObject, RenderedTextureIsSampled) {
  auto c = makeContext(8, 8);
  GLuint t = texture2D(*c, GL_RGBA8, 4, 4);
  GLuint f = genFramebuffer(*c);
  c->BindFramebuffer(GL_FRAMEBUFFER, f);
  c->FramebufferTexture(2, GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0, 0);
  ASSERT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_COMPLETE));
  c->Viewport(0, 0, 4, 4);
  c->ClearColor(0, 0, 1, 1);
  c->Clear(GL_COLOR_BUFFER_BIT);
  pixelSpace(*c, 4, 4);
  c->Color4f(1, 0, 0, 1);
  c->Rectf(0, 0, 2, 4);
  EXPECT_EQ(readPixel(*c, 1, 3), (RGBA{255, 0, 0, 255})) << "read from the framebuffer object";
  EXPECT_EQ(readPixel(*c, 2, 0), (RGBA{0, 0, 255, 255}));

  c->BindFramebuffer(GL_FRAMEBUFFER, 0);
  c->Viewport(0, 0, 8, 8);
  c->ClearColor(0, 0, 0, 0);
  c->Clear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(readPixel(*c, 0, 0), (RGBA{0, 0, 0, 0})) << "the window is another buffer";
  pixelSpace(*c, 8, 8);
  c->Color4f(1, 1, 1, 1);
  c->Enable(GL_TEXTURE_2D);
  c->Begin(GL_QUADS);
  c->MultiTexCoord4f(GL_TEXTURE0, 0, 0, 0, 1);
  c->Vertex4f(0, 0, 0, 1);
  c->MultiTexCoord4f(GL_TEXTURE0, 1, 0, 0, 1);
  c->Vertex4f(8, 0, 0, 1);
  c->MultiTexCoord4f(GL_TEXTURE0, 1, 1, 0, 1);
  c->Vertex4f(8, 8, 0, 1);
  c->MultiTexCoord4f(GL_TEXTURE0, 0, 1, 0, 1);
  c->Vertex4f(0, 8, 0, 1);
  c->End();
  auto p = pixels(*c, 8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      EXPECT_EQ(pixelAt(p, 8, x, y), (x < 4 ? RGBA{255, 0, 0, 255} : RGBA{0, 0, 255, 255})) << x << "," << y;
  EXPECT_EQ(c->GetError(), 0u);
}

// Depth written through a framebuffer lands in a depth texture: a quad at z = 0 (window depth
// 0.5) over the bottom half, the cleared 1.0 above; sampled as luminance: 128 and 255.
TEST(FramebufferObject, DepthTextureKeepsRenderedDepth) {
  auto c = makeContext(4, 4);
  GLuint t = texture2D(*c, GL_DEPTH_COMPONENT24, 4, 4, nullptr, GL_DEPTH_COMPONENT, GL_FLOAT);
  GLuint f = genFramebuffer(*c);
  c->BindFramebuffer(GL_FRAMEBUFFER, f);
  c->FramebufferTexture(2, GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, t, 0, 0);
  c->DrawBuffer(GL_NONE);
  c->ReadBuffer(GL_NONE);
  ASSERT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_COMPLETE));
  c->Enable(GL_DEPTH_TEST);
  c->Clear(GL_DEPTH_BUFFER_BIT);
  c->Rectf(-1, -1, 1, 0);
  float d[2] = {-1, -1};
  c->ReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d[0]);
  c->ReadPixels(0, 3, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d[1]);
  EXPECT_NEAR(d[0], 0.5f, 1e-6);
  EXPECT_EQ(d[1], 1.0f);
  uint8_t p[4];
  c->ReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION)) << "colour from read buffer GL_NONE";

  c->BindFramebuffer(GL_FRAMEBUFFER, 0);
  c->Disable(GL_DEPTH_TEST);
  c->TexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
  c->Enable(GL_TEXTURE_2D);
  c->Begin(GL_QUADS);
  c->MultiTexCoord4f(GL_TEXTURE0, 0, 0, 0, 1);
  c->Vertex4f(-1, -1, 0, 1);
  c->MultiTexCoord4f(GL_TEXTURE0, 1, 0, 0, 1);
  c->Vertex4f(1, -1, 0, 1);
  c->MultiTexCoord4f(GL_TEXTURE0, 1, 1, 0, 1);
  c->Vertex4f(1, 1, 0, 1);
  c->MultiTexCoord4f(GL_TEXTURE0, 0, 1, 0, 1);
  c->Vertex4f(-1, 1, 0, 1);
  c->End();
  EXPECT_EQ(readPixel(*c, 2, 1), (RGBA{128, 128, 128, 255}));
  EXPECT_EQ(readPixel(*c, 2, 2), (RGBA{255, 255, 255, 255}));
  EXPECT_EQ(c->GetError(), 0u);
}

TEST(FramebufferObject, StencilAndColourSurviveRebinding) {
  auto c = makeContext(4, 4);
  GLuint f = genFramebuffer(*c);
  c->BindFramebuffer(GL_FRAMEBUFFER, f);
  GLuint color = renderbuffer(*c, GL_RGB8, 4, 4);
  GLuint ds = renderbuffer(*c, GL_DEPTH24_STENCIL8, 4, 4);
  c->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  c->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, ds);
  ASSERT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_COMPLETE));
  c->ClearStencil(5);
  c->ClearColor(0.2f, 0.4f, 0.6f, 0.5f);
  c->Clear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  c->BindFramebuffer(GL_FRAMEBUFFER, 0);
  c->ClearStencil(9);
  c->Clear(GL_STENCIL_BUFFER_BIT);
  c->BindFramebuffer(GL_FRAMEBUFFER, f);
  uint8_t s = 0;
  c->ReadPixels(3, 3, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
  EXPECT_EQ(s, 5);
  // 0.2 * 255 = 51, 0.4 * 255 = 102, 0.6 * 255 = 153; an RGB buffer reads alpha 1.
  EXPECT_EQ(readPixel(*c, 0, 0), (RGBA{51, 102, 153, 255}));
  // Stencil test against the kept value: only where stencil == 5 the quad is drawn.
  c->Enable(GL_STENCIL_TEST);
  c->StencilFunc(GL_EQUAL, 5, 0xff);
  c->Color4f(1, 1, 1, 1);
  c->Rectf(-1, -1, 1, 1);
  EXPECT_EQ(readPixel(*c, 1, 1), (RGBA{255, 255, 255, 255}));
  c->StencilFunc(GL_EQUAL, 9, 0xff);
  c->Color4f(0, 0, 0, 1);
  c->Rectf(-1, -1, 1, 1);
  EXPECT_EQ(readPixel(*c, 1, 1), (RGBA{255, 255, 255, 255})) << "the window's stencil is not the object's";
  EXPECT_EQ(c->GetError(), 0u);
}

TEST(FramebufferObject, DrawBuffersRouteFragData) {
  auto c = makeContext(4, 4);
  GLuint a = texture2D(*c, GL_RGBA8, 4, 4), b = texture2D(*c, GL_RGBA8, 4, 4);
  GLuint f = genFramebuffer(*c);
  c->BindFramebuffer(GL_FRAMEBUFFER, f);
  c->FramebufferTexture(2, GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, a, 0, 0);
  c->FramebufferTexture(2, GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, b, 0, 0);
  const GLenum both[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  c->DrawBuffers(2, both);
  ASSERT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_COMPLETE));
  GLint v = 0;
  c->GetIntegerv(GL_DRAW_BUFFER1, &v);
  EXPECT_EQ(v, GL_COLOR_ATTACHMENT1);
  GLuint vs = c->CreateShader(GL_VERTEX_SHADER);
  c->ShaderSource(vs, {"void main() { gl_Position = gl_Vertex; }"});
  c->CompileShader(vs);
  GLuint fs = c->CreateShader(GL_FRAGMENT_SHADER);
  c->ShaderSource(fs, {"void main() { gl_FragData[0] = vec4(1.0, 0.0, 0.0, 1.0); gl_FragData[1] = vec4(0.0, 1.0, 0.0, 1.0); }"});
  c->CompileShader(fs);
  GLuint p = c->CreateProgram();
  c->AttachShader(p, vs);
  c->AttachShader(p, fs);
  c->LinkProgram(p);
  c->UseProgram(p);
  c->Rectf(-1, -1, 1, 1);
  EXPECT_EQ(readPixel(*c, 2, 2), (RGBA{255, 0, 0, 255}));
  c->ReadBuffer(GL_COLOR_ATTACHMENT1);
  EXPECT_EQ(readPixel(*c, 2, 2), (RGBA{0, 255, 0, 255}));
  // Draw buffer 1 names attachment 0: gl_FragData[1] (green) lands there, gl_FragData[0] nowhere.
  const GLenum second[2] = {GL_NONE, GL_COLOR_ATTACHMENT0};
  c->DrawBuffers(2, second);
  c->Rectf(-1, -1, 1, 1);
  c->ReadBuffer(GL_COLOR_ATTACHMENT0);
  EXPECT_EQ(readPixel(*c, 0, 0), (RGBA{0, 255, 0, 255}));
  const GLenum twice[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT0};
  c->DrawBuffers(2, twice);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  const GLenum window[1] = {GL_BACK};
  c->DrawBuffers(1, window);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->DrawBuffers(9, both);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(c->GetError(), 0u);
}

// A 4x4 source with texel (i, j) = (60 i, 60 j, 0): blitted onto 8x8 mirrored in x, each source
// texel covers 2x2 pixels; destination x maps to source 3 - x / 2, y to y / 2.
TEST(FramebufferObject, BlitScalesAndMirrors) {
  auto c = makeContext(8, 8);
  std::vector<uint8_t> src(4 * 4 * 4);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      uint8_t* q = &src[size_t(j * 4 + i) * 4];
      q[0] = uint8_t(60 * i), q[1] = uint8_t(60 * j), q[2] = 0, q[3] = 255;
    }
  GLuint t = texture2D(*c, GL_RGBA8, 4, 4, src.data());
  GLuint f = genFramebuffer(*c);
  c->BindFramebuffer(GL_READ_FRAMEBUFFER, f);
  c->FramebufferTexture(2, GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0, 0);
  ASSERT_EQ(c->CheckFramebufferStatus(GL_READ_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  c->BlitFramebuffer(4, 0, 0, 4, 0, 0, 8, 8, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  ASSERT_EQ(c->GetError(), 0u);
  c->BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  auto p = pixels(*c, 8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      EXPECT_EQ(pixelAt(p, 8, x, y), (RGBA{60 * (3 - x / 2), 60 * (y / 2), 0, 255})) << x << "," << y;

  // Upside down into the lower-left 4x4 under a scissor box of its left half.
  c->ClearColor(0, 0, 0, 0);
  c->Clear(GL_COLOR_BUFFER_BIT);
  c->BindFramebuffer(GL_READ_FRAMEBUFFER, f);
  c->Enable(GL_SCISSOR_TEST);
  c->Scissor(0, 0, 2, 8);
  c->BlitFramebuffer(0, 0, 4, 4, 0, 4, 4, 0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  c->Disable(GL_SCISSOR_TEST);
  c->BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  p = pixels(*c, 8, 8);
  EXPECT_EQ(pixelAt(p, 8, 1, 0), (RGBA{60, 180, 0, 255}));
  EXPECT_EQ(pixelAt(p, 8, 0, 3), (RGBA{0, 0, 0, 255}));
  EXPECT_EQ(pixelAt(p, 8, 2, 0), (RGBA{0, 0, 0, 0})) << "outside the scissor box";
  EXPECT_EQ(pixelAt(p, 8, 5, 5), (RGBA{0, 0, 0, 0})) << "outside the destination";
  EXPECT_EQ(c->GetError(), 0u);
}

// Red 0 and 255 side by side stretched over 4 pixels: source positions 0.25, 0.75, 1.25, 1.75
// give 0, 0.25 * 255, 0.75 * 255, 255 between the texel centres (clamped at the edges).
TEST(FramebufferObject, BlitFiltersLinearly) {
  auto c = makeContext(4, 1);
  const uint8_t src[8] = {0, 0, 0, 255, 255, 0, 0, 255};
  GLuint t = texture2D(*c, GL_RGBA8, 2, 1, src);
  GLuint f = genFramebuffer(*c);
  c->BindFramebuffer(GL_READ_FRAMEBUFFER, f);
  c->FramebufferTexture(2, GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0, 0);
  c->BlitFramebuffer(0, 0, 2, 1, 0, 0, 4, 1, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  ASSERT_EQ(c->GetError(), 0u);
  c->BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  auto p = pixels(*c, 4, 1);
  EXPECT_EQ(pixelAt(p, 4, 0, 0)[0], 0);
  EXPECT_EQ(pixelAt(p, 4, 1, 0)[0], 64);
  EXPECT_EQ(pixelAt(p, 4, 2, 0)[0], 191);
  EXPECT_EQ(pixelAt(p, 4, 3, 0)[0], 255);
  c->BlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_DEPTH_BUFFER_BIT, GL_LINEAR);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION)) << "depth is never filtered";
  c->BlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_ACCUM_BUFFER_BIT, GL_NEAREST);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  c->BlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_COLOR_BUFFER_BIT, GL_LINEAR_MIPMAP_LINEAR);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
}

// Depth and stencil from the window into a framebuffer object with NEAREST, then read there.
TEST(FramebufferObject, BlitCopiesDepthAndStencil) {
  auto c = makeContext(4, 4);
  c->ClearDepth(0.25);
  c->ClearStencil(7);
  c->Clear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  GLuint f = genFramebuffer(*c);
  c->BindFramebuffer(GL_DRAW_FRAMEBUFFER, f);
  GLuint color = renderbuffer(*c, GL_RGBA8, 4, 4), ds = renderbuffer(*c, GL_DEPTH24_STENCIL8, 4, 4);
  c->FramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  c->FramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, ds);
  c->BlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, GL_NEAREST);
  ASSERT_EQ(c->GetError(), 0u);
  c->BindFramebuffer(GL_READ_FRAMEBUFFER, f);
  float d = 0;
  uint8_t s = 0;
  c->ReadPixels(2, 2, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
  c->ReadPixels(2, 2, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
  EXPECT_NEAR(d, 0.25f, 1e-6);
  EXPECT_EQ(s, 7);
  // A 16-bit depth buffer is another format: no depth blit between them.
  GLuint d16 = renderbuffer(*c, GL_DEPTH_COMPONENT16, 4, 4);
  c->FramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, 0);
  c->FramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d16);
  c->BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  c->BlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
}

// Renderbuffers are held against vgpu's memory limit (16 bytes a pixel, as texels): past it
// GL_OUT_OF_MEMORY with a message and the old storage kept; deleting gives the bytes back.
TEST(FramebufferObject, RenderbuffersAreHeldAgainstTheMemoryLimit) {
  const uint64_t saved = memoryLimit();
  setMemoryLimit(uint64_t(64) << 20);
  {
    auto c = makeContext(4, 4);
    GLuint r = renderbuffer(*c, GL_RGBA8, 1024, 1024);  // 16 MiB
    EXPECT_EQ(c->GetError(), 0u);
    c->RenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8, 4096, 2048);  // 128 MiB
    EXPECT_EQ(c->GetError(), GLenum(GL_OUT_OF_MEMORY));
    bool said = false;
    for (const std::string& m : c->takeDeviceMessages()) said |= m.find("4096x2048 renderbuffer") != std::string::npos;
    EXPECT_TRUE(said);
    GLint w = 0;
    c->GetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &w);
    EXPECT_EQ(w, 1024);
    for (int i = 0; i < 8; ++i) {  // 8 x 16 MiB in turn: each delete gives its bytes back
      c->DeleteRenderbuffers(1, &r);
      r = renderbuffer(*c, GL_RGBA8, 1024, 1024);
      ASSERT_EQ(c->GetError(), 0u) << i;
    }
  }
  setMemoryLimit(saved);
}

// The window's left half red, right half blue, depth 0.25: copied into textures and read back
// through a framebuffer object.
TEST(FramebufferObject, CopyTexImageTakesTheReadFramebuffer) {
  auto c = makeContext(4, 4);
  c->ClearColor(0, 0, 1, 1);
  c->ClearDepth(0.25);
  c->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  pixelSpace(*c, 4, 4);
  c->Color4f(1, 0, 0, 1);
  c->Rectf(0, 0, 2, 4);
  GLuint t = texture2D(*c, GL_RGBA8, 1, 1);
  c->CopyTexImage(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 4, 4, 0);
  ASSERT_EQ(c->GetError(), 0u);
  // Texels (0..1, 0..1) from the window's (1..2, 2..3): red then blue in each row.
  c->CopyTexSubImage(GL_TEXTURE_2D, 0, 0, 0, 0, 1, 2, 2, 2);
  ASSERT_EQ(c->GetError(), 0u);
  c->CopyTexSubImage(GL_TEXTURE_2D, 0, 3, 3, 0, 0, 0, 2, 2);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE)) << "past the level";
  GLuint d = texture2D(*c, GL_DEPTH_COMPONENT24, 1, 1, nullptr, GL_DEPTH_COMPONENT, GL_FLOAT);
  c->CopyTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 0, 0, 4, 4, 0);
  ASSERT_EQ(c->GetError(), 0u);
  GLuint f = genFramebuffer(*c);
  c->BindFramebuffer(GL_FRAMEBUFFER, f);
  c->FramebufferTexture(2, GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0, 0);
  c->FramebufferTexture(2, GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, d, 0, 0);
  ASSERT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_COMPLETE));
  EXPECT_EQ(readPixel(*c, 0, 0), (RGBA{255, 0, 0, 255}));
  EXPECT_EQ(readPixel(*c, 1, 1), (RGBA{0, 0, 255, 255}));
  EXPECT_EQ(readPixel(*c, 2, 3), (RGBA{0, 0, 255, 255}));
  EXPECT_EQ(readPixel(*c, 1, 3), (RGBA{255, 0, 0, 255}));
  float z = 0;
  c->ReadPixels(3, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
  EXPECT_NEAR(z, 0.25f, 1e-6);
  GLint bits[4] = {-1, -1, -1, -1};
  c->GetIntegerv(GL_RED_BITS, &bits[0]);
  c->GetIntegerv(GL_ALPHA_BITS, &bits[1]);
  c->GetIntegerv(GL_DEPTH_BITS, &bits[2]);
  c->GetIntegerv(GL_STENCIL_BITS, &bits[3]);
  EXPECT_EQ(bits[0], 8);
  EXPECT_EQ(bits[1], 8);
  EXPECT_EQ(bits[2], 24);
  EXPECT_EQ(bits[3], 0);
  EXPECT_EQ(c->GetError(), 0u);
}

// --- multisampling ---------------------------------------------------------------------

GLuint multisampleRenderbuffer(ctx::Context& c, GLsizei samples, GLenum format, int w, int h) {
  GLuint r = 0;
  c.GenRenderbuffers(1, &r);
  c.BindRenderbuffer(GL_RENDERBUFFER, r);
  c.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
  return r;
}

// A 4x4 framebuffer of 4-sample RGBA8 and DEPTH24_STENCIL8 renderbuffers, bound.
GLuint multisampleFramebuffer(ctx::Context& c) {
  GLuint f = genFramebuffer(c);
  c.BindFramebuffer(GL_FRAMEBUFFER, f);
  c.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                            multisampleRenderbuffer(c, 4, GL_RGBA8, 4, 4));
  c.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            multisampleRenderbuffer(c, 4, GL_DEPTH24_STENCIL8, 4, 4));
  return f;
}

TEST(FramebufferObject, MultisampleRenderbuffersAndTheirFramebuffer) {
  auto c = makeContext(8, 8);
  GLint v = -1;
  c->GetIntegerv(GL_SAMPLES, &v);
  EXPECT_EQ(v, 0) << "the window has one sample";
  c->GetIntegerv(GL_SAMPLE_BUFFERS, &v);
  EXPECT_EQ(v, 0);
  // A request for 1 to 4 samples gets 4, the one count there is; 0 is single-sampled.
  for (GLsizei asked : {1, 2, 3, 4}) {
    multisampleRenderbuffer(*c, asked, GL_RGBA8, 4, 4);
    c->GetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &v);
    EXPECT_EQ(v, 4) << asked << " samples asked";
  }
  multisampleRenderbuffer(*c, 0, GL_RGBA8, 4, 4);
  c->GetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &v);
  EXPECT_EQ(v, 0);
  EXPECT_EQ(c->GetError(), 0u);

  GLuint f = multisampleFramebuffer(*c);
  EXPECT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_COMPLETE));
  c->GetIntegerv(GL_SAMPLES, &v);
  EXPECT_EQ(v, 4);
  c->GetIntegerv(GL_SAMPLE_BUFFERS, &v);
  EXPECT_EQ(v, 1);
  // A single-sampled depth buffer beside 4-sample colour.
  c->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                             renderbuffer(*c, GL_DEPTH24_STENCIL8, 4, 4));
  EXPECT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE));
  // A texture has one sample too.
  c->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, 0);
  c->FramebufferTexture(2, GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, texture2D(*c, GL_RGBA8, 4, 4), 0, 0);
  EXPECT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE));
  c->FramebufferTexture(2, GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, 0, 0, 0);
  EXPECT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_COMPLETE));
  c->GetIntegerv(GL_SAMPLES, &v);
  EXPECT_EQ(v, 4);
  (void)f;
}

TEST(FramebufferObject, MultisamplePixelsAreReadOnlyThroughABlit) {
  auto c = makeContext(8, 8);
  multisampleFramebuffer(*c);
  ASSERT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_COMPLETE));
  uint8_t p[4] = {7, 7, 7, 7};
  c->ReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(p[0], 7) << "nothing written";
  c->CopyPixels(0, 0, 1, 1, GL_COLOR);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  GLuint t = texture2D(*c, GL_RGBA8, 4, 4);
  c->CopyTexImage(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 4, 4, 0);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  (void)t;
}

TEST(FramebufferObject, BlitResolvesAHalfCoveredPixelToTheMean) {
  auto c = makeContext(8, 8);
  GLuint ms = multisampleFramebuffer(*c);
  c->Viewport(0, 0, 4, 4);
  c->ClearColor(0, 0, 0, 0);
  c->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  pixelSpace(*c, 4, 4);
  // Red 0.8 left of x = 1.5: pixel 1 has its samples at x 1.375 and 1.125 inside (GL's standard
  // 4x positions), 1.875 and 1.625 outside, so it resolves to (204 + 204 + 0 + 0) / 4 = 102.
  c->Color4f(0.8f, 0, 0, 1);
  c->Rectf(0, 0, 1.5f, 4);
  GLuint single = genFramebuffer(*c);
  c->BindFramebuffer(GL_DRAW_FRAMEBUFFER, single);
  c->FramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffer(*c, GL_RGBA8, 4, 4));
  c->BindFramebuffer(GL_READ_FRAMEBUFFER, ms);
  // Scaling a multisampled source is refused; so is a rectangle of another size.
  c->BlitFramebuffer(0, 0, 4, 4, 0, 0, 2, 2, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->BlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 3, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->BlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  EXPECT_EQ(c->GetError(), 0u);
  c->BindFramebuffer(GL_READ_FRAMEBUFFER, single);
  EXPECT_EQ(readPixel(*c, 0, 1), (RGBA{204, 0, 0, 255}));
  EXPECT_EQ(readPixel(*c, 1, 1), (RGBA{102, 0, 0, 128})) << "alpha: (255 + 255 + 0 + 0) / 4 = 127.5, to even";
  EXPECT_EQ(readPixel(*c, 2, 1), (RGBA{0, 0, 0, 0}));

  // A single-sampled source fills every sample of a multisampled destination: resolving back
  // gives the pixel itself.
  c->BindFramebuffer(GL_DRAW_FRAMEBUFFER, ms);
  c->BlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  c->BindFramebuffer(GL_READ_FRAMEBUFFER, ms);
  c->BindFramebuffer(GL_DRAW_FRAMEBUFFER, single);
  c->ClearColor(0, 1, 0, 1);
  c->Clear(GL_COLOR_BUFFER_BIT);
  c->BlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  c->BindFramebuffer(GL_READ_FRAMEBUFFER, single);
  EXPECT_EQ(readPixel(*c, 1, 1), (RGBA{102, 0, 0, 128}));
  EXPECT_EQ(c->GetError(), 0u);
}

TEST(FramebufferObject, MultisampleStateQueriesAndAttribStack) {
  auto c = makeContext(8, 8);
  EXPECT_TRUE(c->IsEnabled(GL_MULTISAMPLE)) << "GL 2.1 table 6.17: initially TRUE";
  EXPECT_FALSE(c->IsEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE));
  GLfloat value = -1;
  c->GetFloatv(GL_SAMPLE_COVERAGE_VALUE, &value);
  EXPECT_EQ(value, 1.0f);
  c->SampleCoverage(2.0f, GL_TRUE);
  c->GetFloatv(GL_SAMPLE_COVERAGE_VALUE, &value);
  EXPECT_EQ(value, 1.0f) << "clamped to [0, 1]";
  c->SampleCoverage(0.25f, GL_TRUE);
  GLboolean invert = GL_FALSE;
  c->GetBooleanv(GL_SAMPLE_COVERAGE_INVERT, &invert);
  EXPECT_EQ(invert, GL_TRUE);
  c->PushAttrib(GL_MULTISAMPLE_BIT);
  c->SampleCoverage(0.75f, GL_FALSE);
  c->Enable(GL_SAMPLE_COVERAGE);
  c->Disable(GL_MULTISAMPLE);
  c->PopAttrib();
  c->GetFloatv(GL_SAMPLE_COVERAGE_VALUE, &value);
  EXPECT_EQ(value, 0.25f);
  EXPECT_FALSE(c->IsEnabled(GL_SAMPLE_COVERAGE));
  EXPECT_TRUE(c->IsEnabled(GL_MULTISAMPLE));
  EXPECT_EQ(c->GetError(), 0u);
}

// --- packed depth-stencil formats -------------------------------------------------------

TEST(FramebufferObject, CopyTexImageOfADepthStencilFormatCopiesDepth) {
  auto c = makeContext(4, 4);
  c->ClearColor(1, 0, 0, 1);
  c->ClearDepth(0.25);
  c->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (GLenum format : {GLenum(GL_DEPTH24_STENCIL8), GLenum(GL_DEPTH32F_STENCIL8), GLenum(GL_DEPTH_STENCIL)}) {
    texture2D(*c, GL_RGBA8, 1, 1);
    c->CopyTexImage(GL_TEXTURE_2D, 0, format, 0, 0, 4, 4, 0);
    ASSERT_EQ(c->GetError(), 0u) << std::hex << format;
    float depth[16];
    c->GetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    ASSERT_EQ(c->GetError(), 0u) << "a depth texture";
    EXPECT_NEAR(depth[5], 0.25f, 1e-6) << "the depth buffer's 0.25, not the red colour's 1";
  }
}

TEST(FramebufferObject, Depth32fStencil8RenderbuffersKeepDepthAndStencil) {
  auto c = makeContext(8, 8);
  GLuint f = genFramebuffer(*c);
  c->BindFramebuffer(GL_FRAMEBUFFER, f);
  c->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffer(*c, GL_RGBA8, 4, 4));
  GLuint ds = renderbuffer(*c, GL_DEPTH32F_STENCIL8, 4, 4);
  c->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, ds);
  ASSERT_EQ(status(*c), GLenum(GL_FRAMEBUFFER_COMPLETE));
  GLint v[2] = {0, 0};
  c->GetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_DEPTH_SIZE, &v[0]);
  c->GetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_STENCIL_SIZE, &v[1]);
  EXPECT_EQ(v[0], 32);
  EXPECT_EQ(v[1], 8);
  c->GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &v[0]);
  EXPECT_EQ(v[0], GL_FLOAT);
  c->Viewport(0, 0, 4, 4);
  c->ClearColor(0, 0, 0, 1);
  c->ClearDepth(0.5);
  c->ClearStencil(0);
  c->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  pixelSpace(*c, 4, 4);
  // Left half: stencil 1 (colour and depth untouched); then green where the stencil is 1.
  c->Enable(GL_STENCIL_TEST);
  c->StencilFunc(GL_ALWAYS, 1, 0xff);
  c->StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  c->ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  c->Rectf(0, 0, 2, 4);
  c->ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  c->StencilFunc(GL_EQUAL, 1, 0xff);
  c->StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  c->Color4f(0, 1, 0, 1);
  c->Rectf(0, 0, 4, 4);
  c->Disable(GL_STENCIL_TEST);
  // Rebinding writes the surface back into the renderbuffers and reads it again.
  c->BindFramebuffer(GL_FRAMEBUFFER, 0);
  c->BindFramebuffer(GL_FRAMEBUFFER, f);
  EXPECT_EQ(readPixel(*c, 1, 1), (RGBA{0, 255, 0, 255}));
  EXPECT_EQ(readPixel(*c, 3, 1), (RGBA{0, 0, 0, 255}));
  uint32_t packed[2] = {0, 0};
  c->ReadPixels(1, 1, 1, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, &packed[0]);
  EXPECT_EQ(packed[0], (8388608u << 8) | 1u) << "depth 0.5 in the top 24 bits, stencil 1";
  float fz[2] = {0, 0};
  c->ReadPixels(3, 1, 1, 1, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, fz);
  uint32_t stencilWord = 99;
  std::memcpy(&stencilWord, &fz[1], 4);
  EXPECT_NEAR(fz[0], 0.5f, 1e-6);
  EXPECT_EQ(stencilWord, 0u);
  EXPECT_EQ(c->GetError(), 0u);
  // A blit of depth between DEPTH32F_STENCIL8 and DEPTH24_STENCIL8 is refused (formats differ).
  GLuint g = genFramebuffer(*c);
  c->BindFramebuffer(GL_DRAW_FRAMEBUFFER, g);
  c->FramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffer(*c, GL_RGBA8, 4, 4));
  c->FramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                             renderbuffer(*c, GL_DEPTH24_STENCIL8, 4, 4));
  ASSERT_EQ(c->CheckFramebufferStatus(GL_DRAW_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  c->BlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
}

TEST(FramebufferObject, DepthStencilPixelsIntoTextures) {
  auto c = makeContext(8, 8);
  // GL_UNSIGNED_INT_24_8: depth 0x400000 / 0xffffff and 0xffffff (stencil 5 dropped).
  const uint32_t words[2] = {(0x400000u << 8) | 5u, (0xffffffu << 8) | 5u};
  texture2D(*c, GL_DEPTH24_STENCIL8, 2, 1, reinterpret_cast<const uint8_t*>(words), GL_DEPTH_STENCIL,
            GL_UNSIGNED_INT_24_8);
  ASSERT_EQ(c->GetError(), 0u);
  float depth[2] = {0, 0};
  c->GetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
  EXPECT_NEAR(depth[0], 4194304.0 / 16777215.0, 1e-7);
  EXPECT_EQ(depth[1], 1.0f);
  // GL_FLOAT_32_UNSIGNED_INT_24_8_REV into GL_DEPTH32F_STENCIL8: float depths, unclamped.
  struct {
    float d;
    uint32_t s;
  } pairs[2] = {{0.375f, 3}, {1.5f, 4}};
  texture2D(*c, GL_DEPTH32F_STENCIL8, 2, 1, reinterpret_cast<const uint8_t*>(pairs), GL_DEPTH_STENCIL,
            GL_FLOAT_32_UNSIGNED_INT_24_8_REV);
  ASSERT_EQ(c->GetError(), 0u);
  c->GetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
  EXPECT_EQ(depth[0], 0.375f);
  EXPECT_EQ(depth[1], 1.5f) << "a float depth format keeps depths past 1";
  // No data, as programs allocate a shadow map.
  texture2D(*c, GL_DEPTH32F_STENCIL8, 4, 4, nullptr, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV);
  EXPECT_EQ(c->GetError(), 0u);
  // Errors: another type with GL_DEPTH_STENCIL, the packed type with another format, a colour format.
  texture2D(*c, GL_DEPTH24_STENCIL8, 2, 1, nullptr, GL_DEPTH_STENCIL, GL_FLOAT);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  texture2D(*c, GL_DEPTH24_STENCIL8, 2, 1, nullptr, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT_24_8);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  texture2D(*c, GL_RGBA8, 2, 1, nullptr, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  uint8_t rgba[8];
  c->ReadPixels(0, 0, 2, 1, GL_RGBA, GL_UNSIGNED_INT_24_8, rgba);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->ReadPixels(0, 0, 1, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_BYTE, rgba);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
}

TEST(FramebufferObject, DrawPixelsOfDepthStencilWritesBoth) {
  auto c = makeContext(4, 4);
  c->ClearDepth(1.0);
  c->ClearStencil(0);
  c->Clear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  pixelSpace(*c, 4, 4);
  c->RasterPos4f(1, 1, 0, 1);
  c->Enable(GL_DEPTH_TEST);
  c->DepthFunc(GL_ALWAYS);
  const uint32_t word = (0x800000u << 8) | 9u;  // depth 0x800000 / 0xffffff, stencil 9
  c->DrawPixels(1, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, &word);
  ASSERT_EQ(c->GetError(), 0u);
  uint32_t out = 0;
  c->ReadPixels(1, 1, 1, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, &out);
  EXPECT_EQ(out, word);
  c->ReadPixels(0, 0, 1, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, &out);
  EXPECT_EQ(out, 0xffffffu << 8) << "elsewhere: the cleared depth 1, stencil 0";
}

}  // namespace
}  // namespace vgpu::testing
