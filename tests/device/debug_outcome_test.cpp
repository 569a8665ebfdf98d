// What a debug observer learns of a draw at a pixel (the pixel history of `vgpu debug
// FILE.trace`): which per-fragment test rejected the fragment, in GL's order (alpha, stencil,
// depth), or that it was written, with the pixel before and after.
#include "device_test_util.h"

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

}  // namespace
}  // namespace vgpu::testing
