// End-to-end runs on each device (Mesa, then vgpu's own): the interpreter's commands reach the
// device and the probes read what it drew. Skipped where a device cannot be created (failed
// under VGPU_REQUIRE_DEPENDENCIES=1).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "dependencies.h"
#include "png_read.h"
#include "test_util.h"
#include "vgpu/device.h"
#include "vgpu/tools.h"

namespace vgpu::testing {
namespace {

class DeviceRunner : public ::testing::TestWithParam<std::string> {};

#define REQUIRE_DEVICE(gl)                       \
  std::string why_;                              \
  auto gl = createDevice(GetParam(), &why_);     \
  if (!gl) VGPU_MISSING_DEPENDENCY(why_);

using shader_test::Result;

TEST_P(DeviceRunner, ShaderTestPassesAndFails) {
  REQUIRE_DEVICE(gl);
  const std::string text =
      "[require]\nGLSL >= 1.20\n[vertex shader passthrough]\n[fragment shader]\nuniform vec4 c;\n"
      "void main() { gl_FragColor = c; }\n[test]\nuniform vec4 c 0.0 1.0 0.0 1.0\ndraw rect -1 -1 1 2\n"
      "probe rect rgba (0, 0, 125, 250) (0, 1, 0, 1)\nprobe rgba 200 10 0 0 0 0\n";
  auto o = runText(text, *gl);
  EXPECT_EQ(o.result, Result::Pass) << o.output;
  o = runText(text + "probe rgba 200 10 0 1 0 1\n", *gl);
  EXPECT_EQ(o.result, Result::Fail);
  EXPECT_NE(o.output.find("Probe color at (200,10)\n  Expected: 0.000000 1.000000 0.000000 1.000000\n"
                          "  Observed: 0.000000 0.000000 0.000000 0.000000"),
            std::string::npos)
      << o.output;
}

TEST_P(DeviceRunner, CompileErrorsReachTheOutput) {
  REQUIRE_DEVICE(gl);
  auto o = runText("[require]\nGLSL >= 1.10\n[fragment shader]\nvoid main() { gl_FragColor = undefined; }\n[test]\n",
                   *gl);
  EXPECT_EQ(o.result, Result::Fail);
  EXPECT_NE(o.output.find("Failed to compile FS"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("undefined"), std::string::npos) << o.output;
}

TEST_P(DeviceRunner, FixedFunctionLightingCommands) {
  REQUIRE_DEVICE(gl);
  // One directional light: scene ambient 0.2 x material ambient 0.2, plus a red diffuse term.
  auto o = runText(
      "[require]\nGLSL >= 1.10\n[test]\nenable GL_LIGHTING\nenable GL_LIGHT0\nnormal 0 0 1\n"
      "light 0 GL_DIFFUSE 1 0 0 1\nlight 0 GL_POSITION 0 0 1 0\nmaterial GL_FRONT GL_DIFFUSE 1 1 1 1\n"
      "draw rect -1 -1 2 2\nprobe all rgba 1.0 0.04 0.04 1.0\n"
      "lightmodel GL_LIGHT_MODEL_AMBIENT 0 0 0 1\ndraw rect -1 -1 2 2\nprobe all rgba 1.0 0.0 0.0 1.0\n"
      "disable GL_LIGHTING\ncolor 0 0 1 1\ndraw rect -1 -1 2 2\nprobe all rgba 0 0 1 1\n",
      *gl);
  EXPECT_EQ(o.result, Result::Pass) << o.output;
}

TEST_P(DeviceRunner, MatrixAndFogCommands) {
  REQUIRE_DEVICE(gl);
  // The rectangle moved right by one NDC unit covers only the right half.
  auto o = runText(
      "[require]\nGLSL >= 1.10\n[test]\ncolor 1 1 1 1\nmatrix GL_MODELVIEW translate 1 0 0\n"
      "draw rect -1 -1 2 2\nprobe rgba 10 10 0 0 0 0\nprobe rgba 200 10 1 1 1 1\n"
      "matrix GL_MODELVIEW identity\nenable GL_FOG\nfog GL_FOG_MODE GL_LINEAR\nfog GL_FOG_START 0\n"
      "fog GL_FOG_END 2\nfog GL_FOG_COLOR 0 0 0 1\nmatrix GL_MODELVIEW translate 0 0 -1\n"
      "clear color 0 0 0 0\nclear\ndraw rect -1 -1 2 2\nprobe all rgb 0.5 0.5 0.5\n",
      *gl);
  EXPECT_EQ(o.result, Result::Pass) << o.output;
}

TEST_P(DeviceRunner, VertexDataAndDrawArrays) {
  REQUIRE_DEVICE(gl);
  auto o = runText(
      "[require]\nGLSL >= 1.10\n[vertex shader]\nattribute vec4 pos;\nattribute vec4 col;\nvarying vec4 c;\n"
      "void main() { gl_Position = pos; c = col; }\n[fragment shader]\nvarying vec4 c;\n"
      "void main() { gl_FragColor = c; }\n[vertex data]\npos/float/2 col/float/4\n-1 -1 1 0 1 1\n1 -1 1 0 1 1\n"
      "-1 1 1 0 1 1\n1 1 1 0 1 1\n[test]\ndraw arrays GL_TRIANGLE_STRIP 0 4\nprobe all rgba 1 0 1 1\n",
      *gl);
  EXPECT_EQ(o.result, Result::Pass) << o.output;
}

TEST_P(DeviceRunner, LegacyVertexDataColumnsFeedTheFixedFunction) {
  REQUIRE_DEVICE(gl);
  // Flat shading takes the last vertex's colour: the second triangle of the strip is blue.
  auto o = runText(
      "[require]\nGLSL >= 1.10\n[vertex data]\ngl_Vertex/float/2 gl_Color/float/4 gl_MultiTexCoord1/float/2\n"
      "-1 -1 1 0 0 1 0 0\n1 -1 1 0 0 1 1 0\n-1 1 0 1 0 1 0 1\n1 1 0 0 1 1 1 1\n[test]\nshade model flat\n"
      "draw arrays GL_TRIANGLE_STRIP 0 4\nprobe rgba 240 240 0 0 1 1\nprobe rgba 5 5 0 1 0 1\n",
      *gl);
  EXPECT_EQ(o.result, Result::Pass) << o.output;
}

TEST_P(DeviceRunner, RunShaderTestPrintsPiglitsLastLine) {
  std::string why;
  if (!createDevice(GetParam(), &why)) VGPU_MISSING_DEPENDENCY(why);
  const std::string path = ::testing::TempDir() + "vgpu_run_test_" + GetParam() + ".shader_test";
  std::ofstream(path) << "[require]\nGLSL >= 1.10\n[fragment shader]\nvoid main() { gl_FragColor = vec4(1); }\n"
                         "[test]\ndraw rect -1 -1 2 2\nprobe all rgba 1 1 1 1\n";
  std::ostringstream out;
  RunOptions ro;
  ro.backend = GetParam();
  ro.pngPath = ::testing::TempDir() + "vgpu_run_test_" + GetParam() + ".png";
  EXPECT_EQ(runShaderTest(path, ro, out), 0) << out.str();
  EXPECT_EQ(out.str(), "PIGLIT: {\"result\": \"pass\" }\n");
  std::ifstream png(ro.pngPath, std::ios::binary);
  char sig[8] = {};
  png.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");

  CompareOptions co;
  co.first = co.second = GetParam();
  std::ostringstream cmp;
  EXPECT_EQ(compareShaderTest(path, co, cmp), 0) << cmp.str();
  EXPECT_NE(cmp.str().find("PSNR: inf"), std::string::npos) << cmp.str();

  std::ostringstream skip;
  std::ofstream(path) << "[require]\nGLSL >= 9.90\n[test]\n";
  EXPECT_EQ(runShaderTest(path, ro, skip), 77);
  EXPECT_NE(skip.str().find("PIGLIT: {\"result\": \"skip\" }"), std::string::npos);
  std::remove(path.c_str());
  std::remove(ro.pngPath.c_str());
}

TEST_P(DeviceRunner, RenderSetsUniformsByTheirType) {
  std::string why;
  if (!createDevice(GetParam(), &why)) VGPU_MISSING_DEPENDENCY(why);
  const std::string frag = ::testing::TempDir() + "vgpu_render_test_" + GetParam() + ".frag";
  std::ofstream(frag) << "uniform vec4 color;\nuniform int n;\nvoid main() { gl_FragColor = color * float(n); }\n";
  RenderOptions ro;
  ro.backend = GetParam();
  ro.fragmentPath = frag;
  ro.outputPath = ::testing::TempDir() + "vgpu_render_test_" + GetParam() + ".png";
  ro.width = 16;
  ro.height = 8;
  ro.uniforms = {{"color", "0.25 0.5 0 0.5"}, {"n", "2"}};
  std::ostringstream out;
  EXPECT_EQ(renderFragment(ro, out), 0) << out.str();
  // color * float(n) = (0.5, 1, 0, 1) on every pixel: bytes (127.5 -> 128 or 127, 255, 0, 255).
  Image img;
  ASSERT_TRUE(readPng(ro.outputPath, &img)) << ro.outputPath;
  ASSERT_EQ(img.width, 16);
  ASSERT_EQ(img.height, 8);
  int wrong = 0;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x) {
      const uint8_t* p = img.at(x, y);
      bool ok = (p[0] == 127 || p[0] == 128) && p[1] == 255 && p[2] == 0 && p[3] == 255;
      if (!ok && wrong++ < 3)
        ADD_FAILURE() << "pixel (" << x << ", " << y << ") is " << int(p[0]) << " " << int(p[1]) << " " << int(p[2]) << " "
                      << int(p[3]);
    }
  EXPECT_EQ(wrong, 0);
  ro.uniforms = {{"color", "1 2"}};
  std::ostringstream bad;
  EXPECT_EQ(renderFragment(ro, bad), 1);
  EXPECT_NE(bad.str().find("expected 4 numbers"), std::string::npos) << bad.str();
  std::remove(frag.c_str());
  std::remove(ro.outputPath.c_str());
}

INSTANTIATE_TEST_SUITE_P(Devices, DeviceRunner, ::testing::Values("mesa", "vgpu"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace vgpu::testing
