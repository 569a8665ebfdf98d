// glDrawBuffer and glReadBuffer on a context with one colour buffer (front and back at once, as
// for Mesa's OSMesa contexts): which names it takes, GL_NONE writing no colour while depth still
// is written, the state in glGet, display lists and the attribute stack.
#include "device_test_util.h"

namespace vgpu::testing {
namespace {

GLint drawBuffer(ctx::Context& c) {
  GLint v = -1;
  c.GetIntegerv(GL_DRAW_BUFFER, &v);
  return v;
}

TEST(DrawBuffer, NamesOfTheOneBufferAreTakenOthersAreErrors) {
  auto c = makeContext(4, 4);
  EXPECT_EQ(drawBuffer(*c), GL_FRONT);
  for (GLenum b : {GL_BACK, GL_FRONT_AND_BACK, GL_LEFT, GL_BACK_LEFT, GL_FRONT_LEFT, GL_NONE, GL_FRONT}) {
    c->DrawBuffer(b);
    EXPECT_EQ(c->GetError(), 0u) << b;
    EXPECT_EQ(drawBuffer(*c), GLint(b));
  }
  for (GLenum b : {GL_RIGHT, GL_BACK_RIGHT, GL_AUX0}) {
    c->DrawBuffer(b);
    EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION)) << b;
  }
  c->DrawBuffer(0x1234);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(drawBuffer(*c), GL_FRONT);  // a refused call changes nothing
  c->ReadBuffer(GL_BACK);
  EXPECT_EQ(c->GetError(), 0u);
  GLint r = 0;
  c->GetIntegerv(GL_READ_BUFFER, &r);
  EXPECT_EQ(r, GL_BACK);
  c->ReadBuffer(GL_NONE);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
}

TEST(DrawBuffer, NoneWritesNoColourButDepth) {
  auto c = makeContext(4, 4);
  pixelSpace(*c, 4, 4);
  c->ClearColor(0, 0, 1, 1);
  c->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  c->Enable(GL_DEPTH_TEST);
  c->DrawBuffer(GL_NONE);
  c->ClearColor(1, 0, 0, 1);
  c->Clear(GL_COLOR_BUFFER_BIT);  // no colour buffer: nothing cleared
  c->Color4f(0, 1, 0, 1);
  c->Rectf(0, 0, 4, 4);  // at depth 0.5: writes depth only
  EXPECT_EQ(countNot(pixels(*c, 4, 4), {0, 0, 255, 255}), 0);
  c->DrawBuffer(GL_BACK);
  c->Color4f(1, 1, 0, 1);
  c->Rectf(0, 0, 4, 4);  // the same depth again: GL_LESS fails everywhere
  EXPECT_EQ(countNot(pixels(*c, 4, 4), {0, 0, 255, 255}), 0);
  c->DepthFunc(GL_LEQUAL);
  c->Rectf(0, 0, 4, 4);
  EXPECT_EQ(countNot(pixels(*c, 4, 4), {255, 255, 0, 255}), 0);
}

TEST(DrawBuffer, ListsAndTheAttributeStackKeepIt) {
  auto c = makeContext(4, 4);
  c->NewList(1, GL_COMPILE);
  c->DrawBuffer(GL_NONE);
  c->EndList();
  EXPECT_EQ(drawBuffer(*c), GL_FRONT);  // compiled, not run
  c->PushAttrib(GL_COLOR_BUFFER_BIT);
  c->CallList(1);
  EXPECT_EQ(drawBuffer(*c), GL_NONE);
  c->PopAttrib();
  EXPECT_EQ(drawBuffer(*c), GL_FRONT);
  c->ClearColor(0, 1, 0, 1);
  c->Clear(GL_COLOR_BUFFER_BIT);  // colour writes are back with GL_FRONT
  EXPECT_EQ(countNot(pixels(*c, 4, 4), {0, 255, 0, 255}), 0);
}

}  // namespace
}  // namespace vgpu::testing
