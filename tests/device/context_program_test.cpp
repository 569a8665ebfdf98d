// vgpu's device on its own: shader objects, programs, their queries and errors
// (GL 2.1 section 2.15; errors as section 2.15 and the glUniform rules of 2.15.3 name them).
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include "vgpu/device.h"

namespace vgpu {
namespace {

class ContextProgram : public ::testing::Test {
 protected:
  void SetUp() override {
    gl = createContext();
    ASSERT_NE(gl, nullptr);
  }
  GLuint shader(GLenum type, const std::string& source) {
    GLuint s = gl->CreateShader(type);
    gl->ShaderSource(s, {source});
    gl->CompileShader(s);
    return s;
  }
  GLuint program(const std::string& vs, const std::string& fs) {
    GLuint p = gl->CreateProgram();
    gl->AttachShader(p, shader(GL_VERTEX_SHADER, vs));
    gl->AttachShader(p, shader(GL_FRAGMENT_SHADER, fs));
    gl->BindAttribLocation(p, 5, "pos");
    gl->LinkProgram(p);
    return p;
  }
  std::unique_ptr<GLApi> gl;
};

const char* kVs = "attribute vec4 pos;\nvoid main() { gl_Position = pos; }\n";
const char* kFs = "uniform vec4 color;\nuniform float unused;\nvoid main() { gl_FragColor = color; }\n";

TEST_F(ContextProgram, CompileStatusAndLogWithTheLine) {
  GLuint good = shader(GL_FRAGMENT_SHADER, kFs);
  GLint status = -1;
  gl->GetShaderiv(good, GL_COMPILE_STATUS, &status);
  EXPECT_EQ(status, GL_TRUE);
  GLuint bad = shader(GL_FRAGMENT_SHADER, "void main() {\n  gl_FragColor = vec4(1);\n  nonsense;\n}\n");
  gl->GetShaderiv(bad, GL_COMPILE_STATUS, &status);
  EXPECT_EQ(status, GL_FALSE);
  const std::string log = gl->GetShaderInfoLog(bad);
  EXPECT_NE(log.find(":3:"), std::string::npos) << log;
  EXPECT_NE(log.find("nonsense"), std::string::npos) << log;
}

TEST_F(ContextProgram, LinkedProgramReportsItsInterface) {
  GLuint p = program(kVs, kFs);
  GLint status = -1;
  gl->GetProgramiv(p, GL_LINK_STATUS, &status);
  ASSERT_EQ(status, GL_TRUE) << gl->GetProgramInfoLog(p);
  EXPECT_GE(gl->GetUniformLocation(p, "color"), 0);
  EXPECT_EQ(gl->GetUniformLocation(p, "nope"), -1);
  EXPECT_EQ(gl->GetAttribLocation(p, "pos"), 5) << "glBindAttribLocation before the link";
  GLint active = 0;
  gl->GetProgramiv(p, GL_ACTIVE_UNIFORMS, &active);
  ASSERT_GE(active, 1);
  bool found = false;
  for (GLint i = 0; i < active; ++i) {
    GLint size = 0;
    GLenum type = 0;
    std::string name;
    gl->GetActiveUniform(p, GLuint(i), &size, &type, &name);
    if (name == "color") {
      found = true;
      EXPECT_EQ(type, GLenum(GL_FLOAT_VEC4));
      EXPECT_EQ(size, 1);
    }
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(gl->GetError(), GLenum(GL_NO_ERROR));
}

TEST_F(ContextProgram, LinkFailsWithAMessageForAVaryingNoStageWrites) {
  GLuint p = program(kVs, "varying vec3 n;\nvoid main() { gl_FragColor = vec4(n, 1.0); }\n");
  GLint status = -1;
  gl->GetProgramiv(p, GL_LINK_STATUS, &status);
  EXPECT_EQ(status, GL_FALSE);
  EXPECT_NE(gl->GetProgramInfoLog(p).find("n"), std::string::npos);
  gl->UseProgram(p);  // a program that did not link cannot be used
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_OPERATION));
}

TEST_F(ContextProgram, ObjectErrors) {
  EXPECT_EQ(gl->CreateShader(0x1234), 0u);
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_ENUM));
  gl->UseProgram(9999);
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_VALUE));
  gl->CompileShader(9999);
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_VALUE));
  GLuint p = gl->CreateProgram();
  GLuint s = gl->CreateShader(GL_VERTEX_SHADER);
  gl->CompileShader(p);  // a program where a shader is expected
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_OPERATION));
  gl->AttachShader(p, s);
  gl->AttachShader(p, s);  // attached twice
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_OPERATION));
}

TEST_F(ContextProgram, UniformSettersCheckTheType) {
  GLuint p = program(kVs, kFs);
  gl->UseProgram(p);
  const GLint color = gl->GetUniformLocation(p, "color");
  const GLint v[4] = {1, 2, 3, 4};
  gl->Uniformiv(color, 4, 1, v);  // glUniform4iv on a vec4
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_OPERATION));
  const GLfloat f[4] = {1, 0, 0, 1};
  gl->Uniformfv(color, 3, 1, f);  // glUniform3fv on a vec4
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_OPERATION));
  gl->Uniformfv(color, 4, 1, f);
  EXPECT_EQ(gl->GetError(), GLenum(GL_NO_ERROR));
  gl->Uniformfv(-1, 4, 1, f);  // location -1 is silently ignored
  EXPECT_EQ(gl->GetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace vgpu
