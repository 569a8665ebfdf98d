// vgpu's device on its own: GL state, its defaults (GL 2.1 state tables 6.5-6.39) and the error
// each bad call records (GL 2.1 section 2.5: the first error sticks until glGetError reads it,
// and the call changes nothing).
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include "vgpu/device.h"

namespace vgpu {
namespace {

class ContextState : public ::testing::Test {
 protected:
  void SetUp() override {
    gl = createContext();
    ASSERT_NE(gl, nullptr);
    gl->createFramebuffer(32, 16);
  }
  std::unique_ptr<GLApi> gl;
};

TEST_F(ContextState, TheFramebufferSetsViewportAndScissor) {
  GLint v[4] = {-1, -1, -1, -1};
  gl->GetIntegerv(GL_VIEWPORT, v);
  EXPECT_EQ(v[0], 0);
  EXPECT_EQ(v[1], 0);
  EXPECT_EQ(v[2], 32);
  EXPECT_EQ(v[3], 16);
  gl->GetIntegerv(GL_SCISSOR_BOX, v);
  EXPECT_EQ(v[2], 32);
  EXPECT_EQ(v[3], 16);
  EXPECT_EQ(gl->GetError(), GLenum(GL_NO_ERROR));
}

TEST_F(ContextState, CapabilitiesStartAsTheSpecSaysAndToggle) {
  EXPECT_FALSE(gl->IsEnabled(GL_DEPTH_TEST));
  EXPECT_FALSE(gl->IsEnabled(GL_BLEND));
  EXPECT_FALSE(gl->IsEnabled(GL_LIGHTING));
  EXPECT_TRUE(gl->IsEnabled(GL_DITHER));  // the one capability GL 2.1 enables by default
  gl->Enable(GL_DEPTH_TEST);
  gl->Enable(GL_LIGHT3);
  EXPECT_TRUE(gl->IsEnabled(GL_DEPTH_TEST));
  EXPECT_TRUE(gl->IsEnabled(GL_LIGHT3));
  EXPECT_FALSE(gl->IsEnabled(GL_LIGHT2));
  gl->Disable(GL_DEPTH_TEST);
  EXPECT_FALSE(gl->IsEnabled(GL_DEPTH_TEST));
  EXPECT_EQ(gl->GetError(), GLenum(GL_NO_ERROR));
}

TEST_F(ContextState, TheFirstErrorSticksUntilRead) {
  gl->Enable(0x1234);                // not a capability
  gl->Viewport(0, 0, -1, 4);         // negative size
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(gl->GetError(), GLenum(GL_NO_ERROR));
  gl->Viewport(0, 0, -1, 4);
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_VALUE));
  GLint v[4];
  gl->GetIntegerv(GL_VIEWPORT, v);
  EXPECT_EQ(v[2], 32) << "a failing call changes nothing";
}

TEST_F(ContextState, ClearValuesAndDepthRangeReadBack) {
  gl->ClearColor(0.25f, 0.5f, 0.75f, 1.0f);
  GLfloat c[4] = {};
  gl->GetFloatv(GL_COLOR_CLEAR_VALUE, c);
  EXPECT_EQ(c[0], 0.25f);
  EXPECT_EQ(c[1], 0.5f);
  EXPECT_EQ(c[2], 0.75f);
  EXPECT_EQ(c[3], 1.0f);
  gl->DepthRange(-2.0, 0.5);  // clamped to [0, 1] (section 2.11.1)
  GLfloat r[2] = {};
  gl->GetFloatv(GL_DEPTH_RANGE, r);
  EXPECT_EQ(r[0], 0.0f);
  EXPECT_EQ(r[1], 0.5f);
}

TEST_F(ContextState, MatrixStackComposesColumnMajorAndUnderflows) {
  gl->MatrixMode(GL_MODELVIEW);
  gl->LoadIdentity();
  gl->Translatef(1, 2, 3);
  gl->Scalef(2, 2, 2);
  GLfloat m[16] = {};
  gl->GetFloatv(GL_MODELVIEW_MATRIX, m);
  // T(1,2,3) * S(2): the diagonal is 2, the translation column (elements 12..14) is 1, 2, 3.
  EXPECT_EQ(m[0], 2.0f);
  EXPECT_EQ(m[5], 2.0f);
  EXPECT_EQ(m[10], 2.0f);
  EXPECT_EQ(m[15], 1.0f);
  EXPECT_EQ(m[12], 1.0f);
  EXPECT_EQ(m[13], 2.0f);
  EXPECT_EQ(m[14], 3.0f);
  EXPECT_EQ(m[1], 0.0f);
  gl->PushMatrix();
  gl->LoadIdentity();
  gl->PopMatrix();
  gl->GetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[12], 1.0f) << "PopMatrix restores the pushed matrix";
  EXPECT_EQ(gl->GetError(), GLenum(GL_NO_ERROR));
  gl->PopMatrix();  // only one matrix on the stack
  EXPECT_EQ(gl->GetError(), GLenum(GL_STACK_UNDERFLOW));
}

TEST_F(ContextState, StringsNameTheDevice) {
  EXPECT_EQ(gl->GetString(GL_VERSION).rfind("2.1", 0), 0u);
  EXPECT_EQ(gl->GetString(GL_SHADING_LANGUAGE_VERSION), "1.20");
  EXPECT_NE(gl->GetString(GL_RENDERER).find("vgpu"), std::string::npos);
  EXPECT_EQ(gl->GetString(0x1234), "");
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(ContextState, ImplementationLimitsAreThoseOfGL21) {
  GLint n = 0;
  gl->GetIntegerv(GL_MAX_LIGHTS, &n);
  EXPECT_GE(n, 8);  // GL 2.1 table 6.37 minimums
  gl->GetIntegerv(GL_MAX_CLIP_PLANES, &n);
  EXPECT_GE(n, 6);
  gl->GetIntegerv(GL_MAX_TEXTURE_UNITS, &n);
  EXPECT_GE(n, 2);
  gl->GetIntegerv(GL_MAX_VERTEX_ATTRIBS, &n);
  EXPECT_GE(n, 16);
  gl->GetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &n);
  EXPECT_GE(n, 32);
  gl->GetIntegerv(GL_DEPTH_BITS, &n);
  EXPECT_EQ(n, 24);
  gl->GetIntegerv(GL_STENCIL_BITS, &n);
  EXPECT_EQ(n, 8);
}

}  // namespace
}  // namespace vgpu
