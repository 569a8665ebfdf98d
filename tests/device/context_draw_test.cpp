// vgpu's device on its own: draws read back with ReadPixels. Expected colours are derived by
// hand from GL 2.1 (pixel centres at half-integers, colours to 8 bits with ties to even).
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "vgpu/device.h"

namespace vgpu {
namespace {

using RGBA = std::array<int, 4>;

class ContextDraw : public ::testing::Test {
 protected:
  static constexpr int kW = 8, kH = 8;
  void SetUp() override {
    gl = createContext();
    ASSERT_NE(gl, nullptr);
    gl->createFramebuffer(kW, kH);
    gl->ClearColor(0, 0, 0, 0);
    gl->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  RGBA pixel(int x, int y) {
    uint8_t p[4] = {};
    gl->ReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    return {p[0], p[1], p[2], p[3]};
  }
  // Triangles from 3-component positions through the fixed-function vertex array.
  void drawTriangles(const std::vector<float>& xyz) {
    gl->LegacyArrayPointer(GL_VERTEX_ARRAY, 3, GL_FLOAT, 0, xyz.data());
    gl->EnableClientState(GL_VERTEX_ARRAY);
    gl->DrawArrays(GL_TRIANGLES, 0, GLsizei(xyz.size() / 3));
  }
  void drawQuad(float z) { drawTriangles({-1, -1, z, 1, -1, z, 1, 1, z, -1, -1, z, 1, 1, z, -1, 1, z}); }
  // Compiles and links a vertex and a fragment shader and makes the program current.
  GLuint useProgram(const char* vsText, const char* fsText) {
    GLuint vs = gl->CreateShader(GL_VERTEX_SHADER);
    gl->ShaderSource(vs, {vsText});
    gl->CompileShader(vs);
    GLuint fs = gl->CreateShader(GL_FRAGMENT_SHADER);
    gl->ShaderSource(fs, {fsText});
    gl->CompileShader(fs);
    GLuint p = gl->CreateProgram();
    gl->AttachShader(p, vs);
    gl->AttachShader(p, fs);
    gl->LinkProgram(p);
    gl->UseProgram(p);
    return p;
  }
  std::unique_ptr<GLApi> gl;
};

TEST_F(ContextDraw, ClearRoundsToEightBitsWithTiesToEven) {
  gl->ClearColor(0.25f, 0.5f, 0.75f, 1.0f);
  gl->Clear(GL_COLOR_BUFFER_BIT);
  // 63.75 -> 64, 127.5 -> 128 (even), 191.25 -> 191
  EXPECT_EQ(pixel(0, 0), (RGBA{64, 128, 191, 255}));
  EXPECT_EQ(pixel(7, 7), (RGBA{64, 128, 191, 255}));
}

TEST_F(ContextDraw, FixedFunctionTriangleCoversPixelsByTheirCentres) {
  gl->Color4f(1, 0, 0, 1);
  drawTriangles({-1, -1, 0, 1, -1, 0, -1, 1, 0});  // the lower-left half: covers x + y + 1 < 8
  EXPECT_EQ(pixel(0, 0), (RGBA{255, 0, 0, 255}));
  EXPECT_EQ(pixel(2, 3), (RGBA{255, 0, 0, 255}));
  EXPECT_EQ(pixel(6, 0), (RGBA{255, 0, 0, 255}));
  EXPECT_EQ(pixel(4, 4), (RGBA{0, 0, 0, 0}));
  EXPECT_EQ(pixel(7, 7), (RGBA{0, 0, 0, 0}));
  EXPECT_EQ(gl->GetError(), GLenum(GL_NO_ERROR));
}

TEST_F(ContextDraw, DepthTestKeepsTheNearerSurface) {
  gl->Enable(GL_DEPTH_TEST);
  gl->DepthFunc(GL_LESS);
  gl->Color4f(0, 1, 0, 1);
  drawQuad(-0.5f);
  gl->Color4f(1, 0, 0, 1);
  drawQuad(0.5f);  // farther: rejected everywhere
  EXPECT_EQ(pixel(3, 3), (RGBA{0, 255, 0, 255}));
  GLfloat depth = -1;
  gl->ReadPixels(3, 3, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  EXPECT_NEAR(depth, 0.25f, 1e-6f);  // z = -0.5 maps to (z + 1) / 2 in the default depth range
  gl->DepthFunc(GL_GREATER);
  gl->Color4f(0, 0, 1, 1);
  drawQuad(0.5f);  // now farther wins
  EXPECT_EQ(pixel(3, 3), (RGBA{0, 0, 255, 255}));
}

TEST_F(ContextDraw, ScissorLimitsClearAndDraw) {
  gl->Enable(GL_SCISSOR_TEST);
  gl->Scissor(0, 0, 4, 8);
  gl->ClearColor(1, 1, 1, 1);
  gl->Clear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(pixel(3, 5), (RGBA{255, 255, 255, 255}));
  EXPECT_EQ(pixel(4, 5), (RGBA{0, 0, 0, 0}));
  gl->Scissor(6, 0, 2, 8);
  gl->Color4f(0, 0, 1, 1);
  drawQuad(0);
  EXPECT_EQ(pixel(7, 1), (RGBA{0, 0, 255, 255}));
  EXPECT_EQ(pixel(5, 1), (RGBA{0, 0, 0, 0}));
  EXPECT_EQ(pixel(1, 1), (RGBA{255, 255, 255, 255}));
}

TEST_F(ContextDraw, BlendingMixesSourceAndDestination) {
  gl->ClearColor(0, 0, 1, 1);
  gl->Clear(GL_COLOR_BUFFER_BIT);
  gl->Enable(GL_BLEND);
  gl->BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
  gl->Color4f(1, 0, 0, 0.5f);
  drawQuad(0);
  const RGBA p = pixel(2, 2);
  // 0.5 * 255 of red over 0.5 * 255 of blue: 127.5 each, within one step of 8-bit blending.
  EXPECT_NEAR(p[0], 128, 1);
  EXPECT_EQ(p[1], 0);
  EXPECT_NEAR(p[2], 128, 1);
  EXPECT_EQ(p[3], 128);  // GL_ONE, GL_ZERO: the source alpha, 127.5 -> 128
}

TEST_F(ContextDraw, GlslProgramWritesItsUniform) {
  GLuint p = useProgram("void main() { gl_Position = gl_Vertex; }\n",
                         "uniform vec4 c;\nvoid main() { gl_FragColor = c * 2.0; }\n");
  const GLfloat c[4] = {0.1f, 0.2f, 0.3f, 0.5f};
  gl->Uniformfv(gl->GetUniformLocation(p, "c"), 4, 1, c);
  drawQuad(0);
  // 0.2 * 255 = 51, 0.4 * 255 = 102, 0.6 * 255 = 153, 1.0 * 255 = 255
  EXPECT_EQ(pixel(5, 2), (RGBA{51, 102, 153, 255}));
  EXPECT_EQ(gl->GetError(), GLenum(GL_NO_ERROR));
}

// GL_CLAMP_VERTEX_COLOR is TRUE in GL 2.1: vertex colours are clamped to [0, 1] before they
// are interpolated. Left vertices (0, 1, 0.5), right ones (4, -3, 0.5): at the centre of pixel
// x = 5 (t = (2 * 5.5 / 8 - 1 + 1) / 2 = 0.6875 across), red is 0.6875 -> 175 and green
// 0.3125 -> 80 when clamped first; unclamped they would be 2.75 -> 255 and -1.75 -> 0.
TEST_F(ContextDraw, VertexColoursAreClampedBeforeInterpolation) {
  const std::vector<float> xyz = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, -1, 0, 1, 1, 0, -1, 1, 0};
  std::vector<float> rgba;
  for (size_t v = 0; v < 6; ++v) {
    const bool right = xyz[v * 3] > 0;
    for (float c : {right ? 4.0f : 0.0f, right ? -3.0f : 1.0f, 0.5f, 1.0f}) rgba.push_back(c);
  }
  const RGBA expected{175, 80, 128, 255};
  // The fixed-function stage.
  gl->LegacyArrayPointer(GL_COLOR_ARRAY, 4, GL_FLOAT, 0, rgba.data());
  gl->EnableClientState(GL_COLOR_ARRAY);
  drawTriangles(xyz);
  EXPECT_EQ(pixel(5, 3), expected);
  // A GLSL vertex shader writing gl_FrontColor, and one writing the secondary colour.
  for (const char* vsText :
       {"void main() { gl_Position = gl_Vertex; gl_FrontColor = gl_Color; }\n",
        "void main() { gl_Position = gl_Vertex; gl_FrontSecondaryColor = gl_Color; gl_FrontColor = vec4(0.0); }\n"}) {
    SCOPED_TRACE(vsText);
    useProgram(vsText, "void main() { gl_FragColor = gl_Color + gl_SecondaryColor; }\n");
    gl->Clear(GL_COLOR_BUFFER_BIT);
    drawTriangles(xyz);
    EXPECT_EQ(pixel(5, 3), expected);
    gl->UseProgram(0);
  }
  EXPECT_EQ(gl->GetError(), GLenum(GL_NO_ERROR));
}

TEST_F(ContextDraw, BadDrawsRecordErrorsAndDrawNothing) {
  gl->Color4f(1, 1, 1, 1);
  std::vector<float> tri = {-1, -1, 0, 1, -1, 0, -1, 1, 0};
  gl->LegacyArrayPointer(GL_VERTEX_ARRAY, 3, GL_FLOAT, 0, tri.data());
  gl->EnableClientState(GL_VERTEX_ARRAY);
  gl->DrawArrays(0x1234, 0, 3);
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_ENUM));
  gl->DrawArrays(GL_TRIANGLES, 0, -3);
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(pixel(0, 0), (RGBA{0, 0, 0, 0}));
  uint8_t p[4];
  gl->ReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  EXPECT_EQ(gl->GetError(), GLenum(GL_INVALID_VALUE));
}

// A fragment shader that reads no input is shaded once per worker and draw, and its
// colours reused (raster's uniform outputs), yet the instruction budget counts every batch,
// as shading each would: a triangle over a 64x64 window is 64 batches of 8x8 pixels, so it
// needs 64 times the budget one 8x8 batch needs (found here by bisection on an 8x8 window).
TEST(ContextDrawBudget, AShaderThatReadsNoInputIsChargedEveryBatch) {
  const char* vs = "void main() { gl_Position = gl_Vertex; }";
  const char* fs =
      "uniform float u;\n"
      "void main() {\n"
      "  vec4 c = vec4(0.0);\n"
      "  for (int i = 0; i < 40; ++i) c += vec4(u, 0.5 * u, 0.25, 1.0) * 0.01;\n"
      "  gl_FragColor = c;\n"
      "}\n";
  // True when a triangle over the whole size x size window draws within `budget`.
  auto drawsWithin = [&](uint64_t budget, int size, uint8_t* centre) {
    ContextOptions options;
    options.threads = 1;
    options.instructionBudget = budget;
    auto gl = createContext(options);
    gl->createFramebuffer(size, size);
    GLuint vsh = gl->CreateShader(GL_VERTEX_SHADER), fsh = gl->CreateShader(GL_FRAGMENT_SHADER);
    gl->ShaderSource(vsh, {vs});
    gl->ShaderSource(fsh, {fs});
    gl->CompileShader(vsh);
    gl->CompileShader(fsh);
    GLuint p = gl->CreateProgram();
    gl->AttachShader(p, vsh);
    gl->AttachShader(p, fsh);
    gl->LinkProgram(p);
    gl->UseProgram(p);
    const float one = 1.0f;
    gl->Uniformfv(gl->GetUniformLocation(p, "u"), 1, 1, &one);
    const float cover[6] = {-1, -1, 3, -1, -1, 3};  // one triangle over the whole window
    gl->LegacyArrayPointer(GL_VERTEX_ARRAY, 2, GL_FLOAT, 0, cover);
    gl->EnableClientState(GL_VERTEX_ARRAY);
    gl->DrawArrays(GL_TRIANGLES, 0, 3);
    if (centre) gl->ReadPixels(size / 2, size / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, centre);
    bool exceeded = false;
    for (const std::string& m : gl->takeDeviceMessages())
      if (m.find("instruction budget exceeded") != std::string::npos) exceeded = true;
    return !exceeded;
  };
  uint64_t lo = 1, hi = uint64_t(1) << 24;  // lo fails, hi passes
  ASSERT_FALSE(drawsWithin(lo, 8, nullptr));
  ASSERT_TRUE(drawsWithin(hi, 8, nullptr));
  while (hi - lo > 1) {
    const uint64_t mid = lo + (hi - lo) / 2;
    (drawsWithin(mid, 8, nullptr) ? hi : lo) = mid;
  }
  const uint64_t perBatch = hi;
  EXPECT_GT(perBatch, 40u * 64u);  // the loop's 40 iterations, each several instructions on 64 lanes
  uint8_t centre[4] = {};
  EXPECT_TRUE(drawsWithin(64 * perBatch, 64, centre));
  // 40 steps of 0.01 * (1, 0.5, 0.25, 1): (0.4, 0.2, 0.1, 0.4) * 255 = 102, 51, 25.5, 102, within a
  // step (the float sums round).
  EXPECT_NEAR(centre[0], 102, 1);
  EXPECT_NEAR(centre[1], 51, 1);
  EXPECT_NEAR(centre[2], 26, 1);
  EXPECT_NEAR(centre[3], 102, 1);
  EXPECT_FALSE(drawsWithin(64 * perBatch - 1, 64, nullptr));
}

}  // namespace
}  // namespace vgpu
