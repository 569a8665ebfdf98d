// What a debug observer learns of a draw at a pixel (the pixel history of `vgpu debug
// FILE.trace`): which per-fragment test rejected the fragment, in GL's order (alpha, stencil,
// depth), or that it was written, with the pixel before and after.
#include "device_test_util.h"

#include <algorithm>
#include <map>

namespace vgpu::testing {
namespace {

class Recorder : public DebugObserver {
 public:
  vm::DebugHook* beginDraw(int, const DebugStage&, const DebugStage&) override { return nullptr; }
  void endDraw(const DebugOutcome& o) override { outcomes.push_back(o); }
  std::vector<DebugOutcome> outcomes;
};

// A 4x4 window, the observer on pixel (1, 2), a rectangle over the window at depth 0.5.
struct Scene {
  std::unique_ptr<ctx::Context> c = makeContext(4, 4);
  Recorder rec;
  Scene() {
    DebugTarget t;
    t.kind = DebugTarget::Kind::Pixel;
    t.x = 1;
    t.y = 2;
    setDebugObserver(*c, &rec, t);
    pixelSpace(*c, 4, 4);
    c->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  }
  const DebugOutcome& draw(float alpha) {
    c->Color4f(1, 0, 0, alpha);
    c->Rectf(0, 0, 4, 4);
    return rec.outcomes.back();
  }
};

TEST(DebugOutcome, AlphaTestRejects) {
  Scene s;
  s.c->Enable(GL_ALPHA_TEST);
  s.c->AlphaFunc(GL_GREATER, 0.5f);
  const DebugOutcome& o = s.draw(0.25f);
  EXPECT_TRUE(o.covered);
  EXPECT_TRUE(o.alphaFailed);
  EXPECT_FALSE(o.stencilFailed);
  EXPECT_FALSE(o.depthFailed);
  EXPECT_EQ(o.after[0], 0.0f);  // nothing written
  EXPECT_FALSE(s.draw(0.75f).alphaFailed);
  EXPECT_EQ(s.rec.outcomes.back().after[0], 1.0f);
}

TEST(DebugOutcome, StencilTestRejectsByFace) {
  Scene s;
  s.c->Enable(GL_STENCIL_TEST);
  s.c->StencilFuncSeparate(GL_FRONT, GL_EQUAL, 1, 0xff);  // the stencil buffer holds 0
  s.c->StencilFuncSeparate(GL_BACK, GL_EQUAL, 0, 0xff);
  EXPECT_TRUE(s.draw(1).stencilFailed);  // glRect is counter-clockwise: front-facing
  s.c->FrontFace(GL_CW);                 // now it is back-facing, and the back test passes
  const DebugOutcome& o = s.draw(1);
  EXPECT_FALSE(o.stencilFailed);
  EXPECT_EQ(o.after[0], 1.0f);
}

TEST(DebugOutcome, DepthTestRejectsAfterTheOthersPass) {
  Scene s;
  s.c->Enable(GL_DEPTH_TEST);
  EXPECT_FALSE(s.draw(1).depthFailed);  // 0.5 < 1 (the cleared depth)
  const DebugOutcome& o = s.draw(1);    // 0.5 < 0.5 fails
  EXPECT_TRUE(o.depthFailed);
  EXPECT_FALSE(o.alphaFailed);
  // An alpha test that fails first is the one reported.
  s.c->Enable(GL_ALPHA_TEST);
  s.c->AlphaFunc(GL_NEVER, 0);
  const DebugOutcome& a = s.draw(1);
  EXPECT_TRUE(a.alphaFailed);
  EXPECT_FALSE(a.depthFailed);
}


TEST(DebugOutcome, AScissoredPixelIsShadedButNothingIsWritten) {
  Scene s;
  s.c->Enable(GL_SCISSOR_TEST);
  s.c->Scissor(2, 2, 2, 2);  // (1, 2) is left of it
  s.c->Enable(GL_DEPTH_TEST);
  s.c->Enable(GL_STENCIL_TEST);
  s.c->StencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
  s.c->StencilFunc(GL_ALWAYS, 7, 0xff);
  const DebugOutcome& o = s.draw(0.5f);
  EXPECT_TRUE(o.covered);
  EXPECT_TRUE(o.scissored);
  EXPECT_FALSE(o.depthFailed || o.stencilFailed || o.alphaFailed || o.discarded);
  EXPECT_EQ(o.fragmentColor[0], 1.0f);  // what the shader made of glColor4f(1, 0, 0, 0.5)
  EXPECT_EQ(o.fragmentColor[3], 0.5f);
  EXPECT_EQ(o.after[0], 0.0f);
  // The pixel's depth and stencil are as the clear left them; inside the scissor the draw wrote.
  float depth = 0;
  uint8_t stencil = 9;
  s.c->ReadPixels(1, 2, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  s.c->ReadPixels(1, 2, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &stencil);
  EXPECT_EQ(depth, 1.0f);
  EXPECT_EQ(stencil, 0);
  s.c->ReadPixels(3, 3, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &stencil);
  EXPECT_EQ(stencil, 7);
  auto px = pixels(*s.c, 4, 4);
  EXPECT_EQ(pixelAt(px, 4, 3, 3)[0], 255);
  EXPECT_EQ(pixelAt(px, 4, 1, 2)[0], 0);
  // The fragment shaded for the history is not an occlusion query's: the scissor holds 4 pixels
  // (the depth test off: the draw before wrote their depth 0.5).
  s.c->Disable(GL_DEPTH_TEST);
  GLuint q = 0;
  s.c->GenQueries(1, &q);
  s.c->BeginQuery(GL_SAMPLES_PASSED, q);
  s.draw(1);
  s.c->EndQuery(GL_SAMPLES_PASSED);
  GLuint passed = 0;
  s.c->GetQueryObjectuiv(q, GL_QUERY_RESULT, &passed);
  EXPECT_EQ(passed, 4u);
  // A scissor that holds the pixel: not scissored, written.
  s.c->Scissor(0, 0, 2, 4);
  const DebugOutcome& in = s.draw(1);
  EXPECT_FALSE(in.scissored);
  EXPECT_EQ(in.after[0], 1.0f);
  // Without the scissor test the rectangle does not matter.
  s.c->Scissor(3, 3, 1, 1);
  s.c->Disable(GL_SCISSOR_TEST);
  EXPECT_FALSE(s.draw(1).scissored);
}

TEST(DebugOutcome, TheDrawsStateIsTheOneItRanWith) {
  Scene s;
  s.c->Enable(GL_BLEND);
  s.c->BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
  s.c->Enable(GL_ALPHA_TEST);
  s.c->AlphaFunc(GL_GEQUAL, 0.25f);
  s.c->DepthFunc(GL_LEQUAL);
  s.c->DepthMask(GL_FALSE);
  s.c->ColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  s.c->StencilFuncSeparate(GL_BACK, GL_NOTEQUAL, 3, 0x0f);
  s.c->StencilOpSeparate(GL_BACK, GL_INCR, GL_DECR_WRAP, GL_INVERT);
  s.c->ShadeModel(GL_FLAT);
  GLuint tex = s.c->GenTexture();
  s.c->ActiveTexture(GL_TEXTURE2);
  s.c->BindTexture(GL_TEXTURE_2D, tex);
  const uint8_t texels[2 * 4 * 4] = {};
  s.c->TexImage(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  s.c->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  s.c->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  s.c->Enable(GL_TEXTURE_2D);
  s.c->ActiveTexture(GL_TEXTURE0);
  const DebugDrawState& d = s.draw(1).state;
  EXPECT_EQ(d.mode, GLenum(GL_POLYGON));  // glRect is Begin(POLYGON) with four vertices (GL 2.1 2.11)
  EXPECT_EQ(d.count, 4);
  EXPECT_EQ(d.program, 0u);
  EXPECT_EQ(d.width, 4);
  auto has = [&](GLenum cap) { return std::find(d.enabled.begin(), d.enabled.end(), cap) != d.enabled.end(); };
  EXPECT_TRUE(has(GL_BLEND));
  EXPECT_TRUE(has(GL_ALPHA_TEST));
  EXPECT_FALSE(has(GL_DEPTH_TEST));
  EXPECT_FALSE(has(GL_LIGHTING));
  EXPECT_EQ(d.blendSrcRGB, GLenum(GL_SRC_ALPHA));
  EXPECT_EQ(d.blendDstRGB, GLenum(GL_ONE_MINUS_SRC_ALPHA));
  EXPECT_EQ(d.blendSrcAlpha, GLenum(GL_ONE));
  EXPECT_EQ(d.blendDstAlpha, GLenum(GL_ZERO));
  EXPECT_EQ(d.alphaFunc, GLenum(GL_GEQUAL));
  EXPECT_EQ(d.alphaRef, 0.25f);
  EXPECT_EQ(d.depthFunc, GLenum(GL_LEQUAL));
  EXPECT_FALSE(d.depthMask);
  EXPECT_TRUE(d.colorMask[0] && !d.colorMask[1] && d.colorMask[2] && !d.colorMask[3]);
  EXPECT_EQ(d.stencil[0].func, GLenum(GL_ALWAYS));
  EXPECT_EQ(d.stencil[1].func, GLenum(GL_NOTEQUAL));
  EXPECT_EQ(d.stencil[1].ref, 3);
  EXPECT_EQ(d.stencil[1].valueMask, 0x0fu);
  EXPECT_EQ(d.stencil[1].fail, GLenum(GL_INCR));
  EXPECT_EQ(d.stencil[1].depthFail, GLenum(GL_DECR_WRAP));
  EXPECT_EQ(d.stencil[1].pass, GLenum(GL_INVERT));
  EXPECT_EQ(d.shadeModel, GLenum(GL_FLAT));
  EXPECT_EQ(d.viewport[2], 4);
  // The fixed function samples unit 2's 2D texture.
  ASSERT_EQ(d.textures.size(), 1u);
  const DebugDrawState::Texture& t = d.textures[0];
  EXPECT_EQ(t.unit, 2);
  EXPECT_EQ(t.target, GLenum(GL_TEXTURE_2D));
  EXPECT_EQ(t.name, tex);
  EXPECT_EQ(t.width, 4);
  EXPECT_EQ(t.height, 2);
  EXPECT_EQ(t.internalFormat, GLenum(GL_RGBA8));
  EXPECT_EQ(t.minFilter, GLenum(GL_NEAREST));
  EXPECT_EQ(t.magFilter, GLenum(GL_LINEAR));
  EXPECT_EQ(t.wrapS, GLenum(GL_REPEAT));
  EXPECT_EQ(t.wrapT, GLenum(GL_CLAMP_TO_EDGE));
  EXPECT_TRUE(t.complete);
}

TEST(DebugOutcome, AProgramsSamplersNameTheirUnits) {
  Scene s;
  auto shader = [&](GLenum type, const char* src) {
    GLuint sh = s.c->CreateShader(type);
    s.c->ShaderSource(sh, {src});
    s.c->CompileShader(sh);
    return sh;
  };
  GLuint p = s.c->CreateProgram();
  s.c->AttachShader(p, shader(GL_VERTEX_SHADER, "void main() { gl_Position = ftransform(); }"));
  s.c->AttachShader(p, shader(GL_FRAGMENT_SHADER,
                              "uniform sampler2D a; uniform samplerCube b;\n"
                              "void main() { gl_FragColor = texture2D(a, vec2(0.5)) + textureCube(b, vec3(1.0)); }"));
  s.c->LinkProgram(p);
  s.c->UseProgram(p);
  const GLint five = 5, one = 1;
  s.c->Uniformiv(s.c->GetUniformLocation(p, "a"), 1, 1, &five);
  s.c->Uniformiv(s.c->GetUniformLocation(p, "b"), 1, 1, &one);
  ASSERT_EQ(s.c->GetError(), GLenum(GL_NO_ERROR));
  const DebugDrawState& d = s.draw(1).state;
  EXPECT_EQ(d.program, p);
  ASSERT_EQ(d.textures.size(), 2u);
  std::map<std::string, const DebugDrawState::Texture*> by;
  for (const auto& t : d.textures) by[t.sampler] = &t;
  ASSERT_TRUE(by.count("a") && by.count("b"));
  EXPECT_EQ(by["a"]->unit, 5);
  EXPECT_EQ(by["a"]->target, GLenum(GL_TEXTURE_2D));
  EXPECT_EQ(by["b"]->unit, 1);
  EXPECT_EQ(by["b"]->target, GLenum(GL_TEXTURE_CUBE_MAP));
  EXPECT_FALSE(by["a"]->complete);  // nothing bound: the default texture has no image
  EXPECT_EQ(by["a"]->name, 0u);
}

}  // namespace
}  // namespace vgpu::testing
