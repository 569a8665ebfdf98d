// The library's table inside the project (vgpu::gl): names, lookup, aliases and the default of
// a function nobody implemented.
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "vgpu/gl.h"

// The weak default of a table row (gl/src/defaults.cpp), which an implementation replaces.
extern "C" void vgpu_default_glEvalPoint1(GLint i);

namespace {

TEST(GlTable, NamesAreSortedUniqueAndCoverGl21AndTheExtensions) {
  const std::vector<std::string> names = vgpu::gl::functionNames();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end());
  for (const char* n : {"glBegin", "glAccum", "glEvalMesh2", "glRenderMode", "glUniformMatrix4x3fv", "glBindFramebuffer",
                        "glBlitFramebuffer", "glRenderbufferStorageMultisample", "glGenerateMipmap",
                        "glGenFramebuffersEXT", "glBindBufferARB", "glActiveTextureARB", "glBeginQueryARB",
                        "glCreateShaderObjectARB", "glUseProgramObjectARB", "glGetObjectParameterivARB",
                        "glWindowPos3f", "glBlendEquationSeparate"})
    EXPECT_NE(vgpu::gl::lookup(n), nullptr) << n;
  // Not OpenGL 2.1 nor an extension the library offers.
  for (const char* n : {"glBindVertexArray", "glDrawArraysInstanced", "glGetStringi", "glXGetProcAddress",
                        "eglGetProcAddress", "glNoSuchFunction", ""})
    EXPECT_EQ(vgpu::gl::lookup(n), nullptr) << n;
  EXPECT_EQ(vgpu::gl::lookup(nullptr), nullptr);
  EXPECT_GT(names.size(), 700u);
}

TEST(GlTable, AnAliasCallsItsTarget) {
  std::vector<uint8_t> buf(4 * 4 * 4);
  OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 4, 4));
  EXPECT_TRUE(vgpu::gl::implemented("glBlendColorEXT"));
  EXPECT_TRUE(vgpu::gl::implemented("glCreateShaderObjectARB"));
  using CreateFn = GLhandleARB (*)(GLenum);
  auto create = reinterpret_cast<CreateFn>(vgpu::gl::lookup("glCreateShaderObjectARB"));
  GLhandleARB shader = create(GL_VERTEX_SHADER);
  EXPECT_NE(shader, 0u);
  using ParamFn = void (*)(GLhandleARB, GLenum, GLint*);
  auto param = reinterpret_cast<ParamFn>(vgpu::gl::lookup("glGetObjectParameterivARB"));
  GLint type = 0;
  param(shader, GL_OBJECT_TYPE_ARB, &type);
  EXPECT_EQ(type, GL_SHADER_OBJECT_ARB);
  param(shader, GL_OBJECT_SUBTYPE_ARB, &type);
  EXPECT_EQ(type, GL_VERTEX_SHADER);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
}

TEST(GlTable, AFunctionNobodyImplementedRecordsInvalidOperationAndSaysSoOnce) {
  // The first function the library lacks; with none, the default a row has until someone
  // implements it (glEvalPoint1's, called by its own symbol).
  std::string missing;
  for (const std::string& n : vgpu::gl::functionNames())
    if (!vgpu::gl::implemented(n.c_str())) {
      missing = n;
      break;
    }
  void (*fn)() = missing.empty() ? reinterpret_cast<void (*)()>(&vgpu_default_glEvalPoint1)
                                 : reinterpret_cast<void (*)()>(vgpu::gl::lookup(missing.c_str()));
  if (missing.empty()) missing = "glEvalPoint1";
  std::vector<uint8_t> buf(4 * 4 * 4);
  OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 4, 4));
  using GetErrorFn = GLenum (*)();
  auto getError = reinterpret_cast<GetErrorFn>(vgpu::gl::lookup("glGetError"));
  // The default ignores its arguments: called with none, it only records the error.
  testing::internal::CaptureStderr();
  fn();
  fn();
  const std::string said = testing::internal::GetCapturedStderr();
  EXPECT_EQ(getError(), GLenum(GL_INVALID_OPERATION)) << missing;
  EXPECT_EQ(getError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(said, "vgpu: " + missing + " is not implemented (GL_INVALID_OPERATION)\n");
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
}

}  // namespace
