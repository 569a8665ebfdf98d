// The shader_test interpreter on a recording fake device: what GL calls each command makes,
// and what it reports.
#include <gtest/gtest.h>

#include "fake_device.h"
#include "test_util.h"

namespace vgpu::testing {
namespace {

using shader_test::Result;

const char* kHeader =
    "[require]\nGLSL >= 1.10\n[vertex shader]\nvoid main() { gl_Position = gl_Vertex; }\n"
    "[fragment shader]\nvoid main() { gl_FragColor = vec4(1.0); }\n[test]\n";

TEST(Interpreter, PrependsTheRequiredVersion) {
  FakeDevice gl;
  auto o = runText("[require]\nGLSL >= 1.20\n[fragment shader]\nvoid main() {}\n[test]\n", gl);
  EXPECT_EQ(o.result, Result::Pass) << o.output;
  ASSERT_EQ(gl.sources.size(), 1u);
  EXPECT_EQ(gl.sources[0].rfind("#version 120\n", 0), 0u);
}

TEST(Interpreter, KeepsAnExplicitVersion) {
  FakeDevice gl;
  runText("[require]\nGLSL >= 1.20\n[fragment shader]\n#version 110\nvoid main() {}\n[test]\n", gl);
  ASSERT_EQ(gl.sources.size(), 1u);
  EXPECT_EQ(gl.sources[0].rfind("#version 110", 0), 0u);
}

TEST(Interpreter, CompileFailureFailsWithTheLog) {
  FakeDevice gl;
  gl.compileOk = false;
  auto o = runText(kHeader, gl);
  EXPECT_EQ(o.result, Result::Fail);
  EXPECT_NE(o.output.find("Failed to compile VS: 0:1(1): error: fake compile error"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("t.shader_test:3: error"), std::string::npos) << o.output;
}

TEST(Interpreter, RequirementsSkipWithTheReason) {
  FakeDevice gl;
  auto o = runText("[require]\nGLSL >= 1.30\n[test]\n", gl);
  EXPECT_EQ(o.result, Result::Skip);
  EXPECT_NE(o.output.find("Test requires GLSL >= 1.30.  Actual version 1.20."), std::string::npos) << o.output;
  o = runText("[require]\nGLSL >= 1.10\nGL >= 3.0\n[test]\n", gl);
  EXPECT_EQ(o.result, Result::Skip);
  o = runText("[require]\nGLSL >= 1.10\nGL_ARB_missing\n[test]\n", gl);
  EXPECT_EQ(o.result, Result::Skip);
  EXPECT_NE(o.output.find("GL_ARB_missing"), std::string::npos);
  gl.integers[0x8B4B] = 32;  // GL_MAX_VARYING_COMPONENTS
  o = runText("[require]\nGLSL >= 1.10\nGL_MAX_VARYING_COMPONENTS >= 64\n[test]\n", gl);
  EXPECT_EQ(o.result, Result::Skip);
  EXPECT_NE(o.output.find("The driver supports 32"), std::string::npos) << o.output;
  o = runText(std::string(kHeader).replace(0, 23, "[require]\nGLSL >= 1.10\nGL_ARB_fake\nSIZE 20 10\n"), gl);
  EXPECT_EQ(o.result, Result::Pass) << o.output;
  EXPECT_TRUE(gl.called("createFramebuffer 20x10"));
}

TEST(Interpreter, ClearClearsOnlyWhatWasNamed) {
  FakeDevice gl;
  runText(std::string(kHeader) + "clear\nclear color 0 0 1 0\nclear\n", gl);
  std::vector<std::string> clears;
  for (auto& c : gl.calls)
    if (c.rfind("Clear ", 0) == 0) clears.push_back(c);
  ASSERT_EQ(clears.size(), 2u);
  EXPECT_EQ(clears[0], "Clear 0");
  EXPECT_EQ(clears[1], "Clear 16384");
}

TEST(Interpreter, UniformsCallTheMatchingEntryPoint) {
  FakeDevice gl;
  gl.uniformLocations = {{"c", 3}, {"m", 7}, {"i", 2}};
  auto o = runText(std::string(kHeader) +
                       "uniform vec4 c 1 0.5 0x3f800000 0\nuniform mat3x2 m 1 2 3 4 5 6\nuniform ivec2 i 0x10 -3\n"
                       "uniform float 5 2.5\n",
                   gl);
  EXPECT_EQ(o.result, Result::Pass) << o.output;
  EXPECT_TRUE(gl.called("Uniformfv 3 4 1 0.5 1 0"));
  EXPECT_TRUE(gl.called("UniformMatrixfv 7 3x2 1 2 3 4 5 6"));
  EXPECT_TRUE(gl.called("Uniformiv 2 2 16 -3"));
  EXPECT_TRUE(gl.called("Uniformfv 5 1 2.5"));  // a location given by number
}

TEST(Interpreter, UnknownUniformFailsWithItsLine) {
  FakeDevice gl;
  auto o = runText(std::string(kHeader) + "uniform float nope 1\n", gl);
  EXPECT_EQ(o.result, Result::Fail);
  EXPECT_NE(o.output.find("t.shader_test:8: error: cannot get location of uniform \"nope\""), std::string::npos)
      << o.output;
}

TEST(Interpreter, BadValuesAndUnknownCommandsFailWithTheLine) {
  FakeDevice gl;
  gl.uniformLocations = {{"f", 1}};
  auto o = runText(std::string(kHeader) + "uniform float f abc\n", gl);
  EXPECT_EQ(o.result, Result::Fail);
  EXPECT_NE(o.output.find("t.shader_test:8: error: bad value"), std::string::npos) << o.output;
  o = runText(std::string(kHeader) + "\ndraw rectangle 0 0 1 1\n", gl);
  EXPECT_EQ(o.result, Result::Fail);
  EXPECT_NE(o.output.find("t.shader_test:9: error: unknown command \"draw rectangle 0 0 1 1\""), std::string::npos)
      << o.output;
  o = runText(std::string(kHeader) + "draw rect -1 -1 2\n", gl);
  EXPECT_EQ(o.result, Result::Fail);
  EXPECT_NE(o.output.find("expected a rectangle coordinate, got the end of the line"), std::string::npos) << o.output;
  gl.badCaps = {0x0B50};
  o = runText(std::string(kHeader) + "enable GL_LIGHTING\n", gl);
  EXPECT_EQ(o.result, Result::Fail);
  EXPECT_NE(o.output.find("glEnable raised GL_INVALID_ENUM"), std::string::npos) << o.output;
}

TEST(Interpreter, ProbesUsePiglitsTolerancesAndMessages) {
  FakeDevice gl;
  gl.fillOnDraw = true;
  gl.drawColor[0] = 0.5f;  // stored as 128/255
  gl.drawColor[1] = 1.0f;
  gl.drawColor[3] = 1.0f;
  // Pixel probes compare floats with 0.01; rectangles compare bytes with ceil(0.01 * 255) = 3.
  auto o = runText(std::string(kHeader) +
                       "draw rect -1 -1 2 2\nprobe rgba 1 1 0.5 1 0 1\nprobe rect rgba (0, 0, 4, 4) (0.5, 1, 0, 1)\n"
                       "probe all rgb 0.5 1 0\nrelative probe rgb (0.5, 0.5) (0.5, 1.0, 0.0)\n",
                   gl);
  EXPECT_EQ(o.result, Result::Pass) << o.output;
  o = runText(std::string(kHeader) + "draw rect -1 -1 2 2\nprobe rgba 3 4 0.515 1 0 1\n", gl);
  EXPECT_EQ(o.result, Result::Fail);
  EXPECT_NE(o.output.find("Probe color at (3,4)\n  Expected: 0.515000 1.000000 0.000000 1.000000\n"
                          "  Observed: 0.501961 1.000000 0.000000 1.000000\n"),
            std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("Test failure on line 9"), std::string::npos);
  // The expected colour is truncated to bytes: 0.52 * 255 = 132.6 -> 132, 4 away from 128.
  o = runText(std::string(kHeader) + "draw rect -1 -1 2 2\nprobe all rgba 0.52 1 0 1\n", gl);
  EXPECT_EQ(o.result, Result::Fail);
  EXPECT_NE(o.output.find("Probe color at (0,0)\n  Expected: 132 255 0 255\n  Observed: 128 255 0 255"),
            std::string::npos)
      << o.output;
  o = runText(std::string(kHeader) + "draw rect -1 -1 2 2\ntolerance 0.02 0.02 0.02 0.02\nprobe all rgba 0.52 1 0 1\n", gl);
  EXPECT_EQ(o.result, Result::Pass) << o.output;
  o = runText(std::string(kHeader) + "draw rect -1 -1 2 2\nprobe warn all rgba 0 0 0 0\n", gl);
  EXPECT_EQ(o.result, Result::Warn);
  o = runText(std::string(kHeader) + "probe rgba 250 0 0 0 0 0\n", gl);
  EXPECT_EQ(o.result, Result::Fail);
  EXPECT_NE(o.output.find("outside the 250x250 window"), std::string::npos) << o.output;
}

// The run's result is its worst line's, as piglit merges results: a failing probe stays a failure
// whatever warns after it, and a warn is not undone by passing lines.
TEST(Interpreter, TheWorstResultOfTheLinesIsKept) {
  FakeDevice gl;
  gl.fillOnDraw = true;
  gl.drawColor[1] = 1.0f;
  gl.drawColor[3] = 1.0f;  // draws (0, 1, 0, 1)
  const std::string fail = "probe all rgba 1 0 0 1\n", warn = "probe warn all rgba 0 0 1 1\n",
                    pass = "probe all rgba 0 1 0 1\n";
  auto o = runText(std::string(kHeader) + "draw rect -1 -1 2 2\n" + fail + warn, gl);
  EXPECT_EQ(o.result, Result::Fail) << o.output;
  EXPECT_NE(o.output.find("Test failure on line 9"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("Test failure on line 10"), std::string::npos) << o.output;
  o = runText(std::string(kHeader) + "draw rect -1 -1 2 2\n" + warn + fail + pass, gl);
  EXPECT_EQ(o.result, Result::Fail) << o.output;
  o = runText(std::string(kHeader) + "draw rect -1 -1 2 2\n" + warn + pass, gl);
  EXPECT_EQ(o.result, Result::Warn) << o.output;
  o = runText(std::string(kHeader) + "draw rect -1 -1 2 2\n" + pass + warn + pass, gl);
  EXPECT_EQ(o.result, Result::Warn) << o.output;
}

TEST(Interpreter, DrawRectOrthoConvertsWindowCoordinates) {
  FakeDevice gl;
  auto o = runText(std::string(kHeader) + "draw rect ortho 0 125 125 125\n", gl);
  EXPECT_EQ(o.result, Result::Pass) << o.output;
  ASSERT_EQ(gl.lastRect.size(), 16u);
  EXPECT_FLOAT_EQ(gl.lastRect[0], -1.0f);
  EXPECT_FLOAT_EQ(gl.lastRect[1], 0.0f);
  EXPECT_FLOAT_EQ(gl.lastRect[12], 0.0f);
  EXPECT_FLOAT_EQ(gl.lastRect[13], 1.0f);
  EXPECT_FLOAT_EQ(gl.lastRect[15], 1.0f);
}

TEST(Interpreter, DrawRectUsesPiglitVertexWhenTheProgramHasIt) {
  FakeDevice gl;
  gl.attribLocations = {{"piglit_vertex", 0}};
  runText("[require]\nGLSL >= 1.10\n[vertex shader passthrough]\n[fragment shader]\nvoid main() {}\n[test]\n"
          "draw rect tex -1 -1 2 2 0 0 1 1\n",
          gl);
  EXPECT_TRUE(gl.called("VertexAttribPointer 0 4 stride 0 offset 0"));
  EXPECT_TRUE(gl.called("VertexAttribPointer 1 2 stride 0 offset 64"));
  EXPECT_FALSE(gl.called("LegacyArrayPointer"));
}

TEST(Interpreter, LinkErrorExpectations) {
  FakeDevice gl;
  gl.linkOk = false;
  auto o = runText(std::string(kHeader) + "link error\n", gl);
  EXPECT_EQ(o.result, Result::Pass) << o.output;
  o = runText(std::string(kHeader), gl);  // a link failure nobody expected
  EXPECT_EQ(o.result, Result::Fail);
  EXPECT_NE(o.output.find("Failed to link:\nerror: fake link error"), std::string::npos) << o.output;
  o = runText(std::string(kHeader) + "draw rect -1 -1 2 2\n", gl);
  EXPECT_EQ(o.result, Result::Fail);
  gl.linkOk = true;
  o = runText(std::string(kHeader) + "link error\n", gl);
  EXPECT_EQ(o.result, Result::Fail);
  EXPECT_NE(o.output.find("shader link error expected, but it was successful!"), std::string::npos);
}

TEST(Interpreter, NoShaderSectionRunsOnTheFixedFunction) {
  FakeDevice gl;
  auto o = runText("[require]\nGLSL >= 1.10\n[test]\ncolor 0 1 0 1\ndraw rect -1 -1 2 2\n", gl);
  EXPECT_EQ(o.result, Result::Pass) << o.output;
  EXPECT_TRUE(gl.called("Color4f 0 1 0 1"));
  EXPECT_TRUE(gl.called("LegacyArrayPointer 32884 4"));  // GL_VERTEX_ARRAY
  EXPECT_FALSE(gl.called("LinkProgram"));
}

TEST(Interpreter, FixedFunctionStateCommands) {
  FakeDevice gl;
  auto o = runText(std::string(kHeader) +
                       "light 0 GL_POSITION float 0.2 0.5 0.8 0.1\nlight 1 GL_SPOT_CUTOFF 45\n"
                       "lightmodel GL_LIGHT_MODEL_COLOR_CONTROL GL_SEPARATE_SPECULAR_COLOR\n"
                       "material GL_FRONT_AND_BACK GL_SHININESS 32\nfog GL_FOG_MODE GL_LINEAR\n"
                       "blend func GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA\nmatrix GL_MODELVIEW translate 1 2 3\n"
                       "matrix GL_PROJECTION ortho -1 1 -1 1 -1 1\nmatrix GL_MODELVIEW push\nmatrix GL_MODELVIEW pop\n"
                       "clip plane 2 1 0 0 0.5\nenable GL_CLIP_PLANE2\n",
                   gl);
  EXPECT_EQ(o.result, Result::Pass) << o.output;
  EXPECT_TRUE(gl.called("Lightfv 16384 4611 0.2"));   // GL_LIGHT0, GL_POSITION
  EXPECT_TRUE(gl.called("Lightfv 16385 4614 45"));    // GL_LIGHT1, GL_SPOT_CUTOFF
  EXPECT_TRUE(gl.called("LightModelfv 33272 33274"));  // the enum value as a float
  EXPECT_TRUE(gl.called("Materialfv 1032 5633 32"));
  EXPECT_TRUE(gl.called("Fogfv 2917 9729"));
  EXPECT_TRUE(gl.called("BlendFuncSeparate 770 771"));
  EXPECT_TRUE(gl.called("Translatef 1 2 3"));
  EXPECT_TRUE(gl.called("Ortho -1 1 -1 1 -1 1"));
  EXPECT_TRUE(gl.called("ClipPlane 12290 1 0.5"));
  EXPECT_EQ(gl.calls.back(), "Enable 12290");
  o = runText(std::string(kHeader) + "matrix GL_MODELVIEW pop\n", gl);
  EXPECT_EQ(o.result, Result::Fail);
  EXPECT_NE(o.output.find("t.shader_test:8: error: matrix pop raised GL_STACK_UNDERFLOW"), std::string::npos)
      << o.output;
  o = runText(std::string(kHeader) + "light 9 GL_DIFFUSE 1 1 1 1\n", gl);
  EXPECT_EQ(o.result, Result::Fail);
  o = runText(std::string(kHeader) + "light 0 GL_DIFFUSE 1 1 1\n", gl);
  EXPECT_EQ(o.result, Result::Fail);  // GL_DIFFUSE takes four values
  o = runText(std::string(kHeader) + "material GL_FRONT GL_POSITION 1 1 1 1\n", gl);
  EXPECT_EQ(o.result, Result::Fail);
}

TEST(Interpreter, TextureRgbwHasPiglitsQuadrants) {
  FakeDevice gl;
  auto o = runText(std::string(kHeader) + "texture rgbw 0 (4, 2)\ntexparameter 2D min linear\n", gl);
  EXPECT_EQ(o.result, Result::Pass) << o.output;
  ASSERT_EQ(gl.lastTexels.size(), 4u * 2 * 4);
  auto texel = [&](int x, int y) { return &gl.lastTexels[(y * 4 + x) * 4]; };
  EXPECT_EQ(texel(0, 0)[0], 1.0f);  // red bottom left
  EXPECT_EQ(texel(3, 0)[1], 1.0f);  // green bottom right
  EXPECT_EQ(texel(3, 0)[0], 0.0f);
  EXPECT_EQ(texel(0, 1)[2], 1.0f);  // blue top left
  EXPECT_EQ(texel(3, 1)[0] + texel(3, 1)[1] + texel(3, 1)[2], 3.0f);  // white top right
  EXPECT_TRUE(gl.called("TexParameteri 3553 10241 9729"));
  EXPECT_TRUE(gl.called("Enable 3553"));
}

TEST(Interpreter, VertexDataColumnsBecomeAttributePointers) {
  FakeDevice gl;
  gl.attribLocations = {{"vertex", 3}, {"data", 5}};
  auto o = runText(std::string(kHeader).replace(std::string(kHeader).find("[test]"), 6,
                                                "[vertex data]\nvertex/float/3 data/float/4 gl_Color/float/4\n"
                                                "0 0 0  1 2 3 4  1 0 0 1\n1 1 1  5 6 7 8  0 1 0 1 # comment\n[test]") +
                       "draw arrays GL_TRIANGLES 0 2\ndraw arrays GL_TRIANGLES 1 2\n",
                   gl);
  EXPECT_EQ(o.result, Result::Fail);  // the second draw goes beyond the two rows
  EXPECT_NE(o.output.find("cannot draw beyond the 2 rows"), std::string::npos) << o.output;
  EXPECT_TRUE(gl.called("VertexAttribPointer 3 3 stride 44 offset 0"));
  EXPECT_TRUE(gl.called("VertexAttribPointer 5 4 stride 44 offset 12"));
  EXPECT_TRUE(gl.called("LegacyArrayPointer 32886 4"));  // GL_COLOR_ARRAY
  EXPECT_TRUE(gl.called("DrawArrays 4 0 2"));
}

}  // namespace
}  // namespace vgpu::testing
