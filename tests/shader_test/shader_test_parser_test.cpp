#include <gtest/gtest.h>

#include <cmath>

#include "vgpu/shader_test.h"
#include "gl_enums.h"

namespace vgpu::shader_test {
namespace {

TEST(ShaderTestParser, SplitsSectionsWithLineNumbers) {
  const std::string text =
      "# comment\n[require]\nGLSL >= 1.20\n\n[vertex shader]\nvoid main() { gl_Position = gl_Vertex; }\n"
      "[fragment shader]\nvoid main() { gl_FragColor = vec4(1); }\n\n[test]\n  draw rect -1 -1 2 2\n# c\n"
      "probe all rgba 1 1 1 1\n";
  Script s;
  std::string err;
  ASSERT_TRUE(parseScript("a.shader_test", text, &s, &err)) << err;
  ASSERT_EQ(s.require.size(), 1u);
  EXPECT_EQ(s.require[0].text, "GLSL >= 1.20");
  EXPECT_EQ(s.require[0].number, 3);
  ASSERT_EQ(s.shaders.size(), 2u);
  EXPECT_EQ(s.shaders[0].stage, 0x8B31u);
  EXPECT_EQ(s.shaders[0].source, "void main() { gl_Position = gl_Vertex; }\n");
  EXPECT_EQ(s.shaders[1].firstLine, 7);
  EXPECT_FALSE(s.shaders[0].hasVersion);
  ASSERT_EQ(s.test.size(), 2u);
  EXPECT_EQ(s.test[0].text, "draw rect -1 -1 2 2");
  EXPECT_EQ(s.test[0].number, 11);
  EXPECT_EQ(s.test[1].number, 13);
}

TEST(ShaderTestParser, VersionSearchCoversTheRestOfTheFile) {
  // shader_runner looks for "#version " from the section to the end of the file.
  const std::string text =
      "[require]\nGLSL >= 1.20\n[vertex shader]\nvoid main() {}\n[fragment shader]\n#version 110\nvoid main() {}\n";
  Script s;
  std::string err;
  ASSERT_TRUE(parseScript("a", text, &s, &err));
  EXPECT_TRUE(s.shaders[0].hasVersion);
  EXPECT_TRUE(s.shaders[1].hasVersion);
}

TEST(ShaderTestParser, UnknownSectionIsAnErrorWithItsLine) {
  Script s;
  std::string err;
  EXPECT_FALSE(parseScript("b.shader_test", "[require]\nGLSL >= 1.10\n[vertex shadr]\n", &s, &err));
  EXPECT_NE(err.find("b.shader_test:3: error: unknown section"), std::string::npos) << err;
}

TEST(ShaderTestParser, MissingRequireIsAnError) {
  Script s;
  std::string err;
  EXPECT_FALSE(parseScript("c", "[test]\nclear\n", &s, &err));
  EXPECT_NE(err.find("[require] section missing"), std::string::npos);
}

TEST(ShaderTestParser, SectionsNobodyRunsAreRecorded) {
  Script s;
  std::string err;
  ASSERT_TRUE(parseScript("d", "[require]\nGLSL >= 1.10\n[vertex program]\n!!ARBvp1.0\nEND\n[test]\n", &s, &err));
  EXPECT_NE(s.unsupported.find("[vertex program]"), std::string::npos);
}

TEST(ShaderTestParser, PassthroughUsesPiglitsVertexShader) {
  Script s;
  std::string err;
  ASSERT_TRUE(parseScript("e", "[require]\nGLSL >= 1.10\n[vertex shader passthrough]\n[test]\n", &s, &err));
  ASSERT_EQ(s.shaders.size(), 1u);
  EXPECT_TRUE(s.shaders[0].passthrough);
  EXPECT_NE(s.shaders[0].source.find("attribute vec4 piglit_vertex;"), std::string::npos);
}

TEST(Cursor, NumbersInPiglitSpellings) {
  Cursor c("1.5 -2 0x3f800000 inf 1e-10;");
  float f;
  ASSERT_TRUE(c.parseFloat(&f));
  EXPECT_EQ(f, 1.5f);
  ASSERT_TRUE(c.parseFloat(&f));
  EXPECT_EQ(f, -2.0f);
  ASSERT_TRUE(c.parseFloat(&f));
  EXPECT_EQ(f, 1.0f);  // a bit pattern
  ASSERT_TRUE(c.parseFloat(&f));
  EXPECT_TRUE(std::isinf(f));
  ASSERT_TRUE(c.parseFloat(&f));
  EXPECT_FLOAT_EQ(f, 1e-10f);
  EXPECT_FALSE(c.parseFloat(&f));  // ";" is not a number
}

TEST(Cursor, IntegersWrapAsPiglitDoes) {
  Cursor c("0xffffffff 010 -7 12x");
  int i;
  ASSERT_TRUE(c.parseInt(&i));
  EXPECT_EQ(i, -1);
  ASSERT_TRUE(c.parseInt(&i));
  EXPECT_EQ(i, 8);
  ASSERT_TRUE(c.parseInt(&i));
  EXPECT_EQ(i, -7);
  EXPECT_FALSE(c.parseInt(&i));
}

TEST(Cursor, KeywordNeedsAWholeWord) {
  Cursor c("lightmodel GL_LIGHT_MODEL_TWO_SIDE 1");
  EXPECT_FALSE(c.keyword("light"));
  EXPECT_TRUE(c.keyword("lightmodel"));
}

TEST(GlEnums, NamesAndValues) {
  GLenum e = 0;
  ASSERT_TRUE(glEnumFromName("GL_TRIANGLE_STRIP", &e));
  EXPECT_EQ(e, 5u);
  ASSERT_TRUE(glEnumFromName("GL_LIGHT_MODEL_COLOR_CONTROL", &e));
  EXPECT_EQ(e, 0x81F8u);
  ASSERT_TRUE(glEnumFromName("GL_VERTEX_PROGRAM_TWO_SIDE", &e));
  EXPECT_EQ(e, 0x8643u);
  EXPECT_FALSE(glEnumFromName("GL_NOT_AN_ENUM", &e));
  EXPECT_EQ(glEnumName(0x0500), "GL_INVALID_ENUM");
}

}  // namespace
}  // namespace vgpu::shader_test
