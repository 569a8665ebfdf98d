// The vertex stage on several threads against the serial one (ContextOptions::threads = 1,
// the reference): the same output bits for every vertex, and the same instruction-budget
// errors at the same budgets. Each vertex is drawn as a point on its own pixel of a float
// framebuffer, so that the pixel holds that vertex's varying as the vertex stage computed it.
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "vgpu/device.h"

namespace vgpu {
namespace {

constexpr int kSize = 128;  // window; one point per pixel

// `a` costs a number of loop turns that depends on the vertex (so batches differ in cost);
// `b` is written only where gl_Vertex.y > 0 (elsewhere it reads 0 whatever the batch before).
const char* kVertex = R"(
uniform float scale;
varying vec4 a;
varying vec4 b;
void main() {
  vec2 cell = gl_MultiTexCoord0.xy;
  gl_Position = vec4((cell + 0.5) / 64.0 - 1.0, 0.0, 1.0);
  vec4 s = gl_Vertex;
  vec4 acc = vec4(0.0);
  int n = int(abs(s.x) * 13.0);
  for (int i = 0; i < n; ++i) acc += sin(s * float(i) * scale + acc.yzwx);
  a = fract(acc * 0.37 + s);
  if (s.y > 0.0) b = fract(vec4(s.z * s.w, pow(abs(s.x), 1.7), 1.0 / (s.y + 0.1), exp(s.z)));
}
)";
const char* kFragment = R"(
uniform int which;
varying vec4 a;
varying vec4 b;
void main() { gl_FragColor = which == 0 ? a : b; }
)";

struct Mesh {
  std::vector<float> position, cell;  // xyzw, st per vertex
  std::vector<uint32_t> indices;      // empty: DrawArrays
};

// Vertices on every pixel; indexed meshes repeat some and take them out of order.
Mesh randomMesh(std::mt19937& rng, bool indexed) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Mesh m;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      m.position.insert(m.position.end(), {u(rng), u(rng), u(rng), u(rng)});
      m.cell.insert(m.cell.end(), {float(x), float(y)});
    }
  if (indexed) {
    const uint32_t n = kSize * kSize;
    for (uint32_t i = 0; i < n; ++i) m.indices.push_back((i * 7919u) % n);
    for (uint32_t i = 0; i < n / 3; ++i) m.indices.push_back(std::uniform_int_distribution<uint32_t>(0, n - 1)(rng));
  }
  return m;
}

struct Drawn {
  std::vector<uint32_t> a, b;  // the pixels' float bits, `which` 0 and 1
  std::vector<std::string> messages;
};

std::unique_ptr<GLApi> makeContext(int threads, uint64_t budget) {
  ContextOptions options;
  options.threads = threads;
  options.instructionBudget = budget;
  auto gl = createContext(options);
  gl->createFramebuffer(kSize, kSize, true);
  return gl;
}

GLuint makeProgram(GLApi& gl, const char* vertex, const char* fragment) {
  GLuint vs = gl.CreateShader(GL_VERTEX_SHADER), fs = gl.CreateShader(GL_FRAGMENT_SHADER);
  gl.ShaderSource(vs, {vertex});
  gl.ShaderSource(fs, {fragment});
  gl.CompileShader(vs);
  gl.CompileShader(fs);
  GLuint p = gl.CreateProgram();
  gl.AttachShader(p, vs);
  gl.AttachShader(p, fs);
  gl.LinkProgram(p);
  GLint linked = 0;
  gl.GetProgramiv(p, GL_LINK_STATUS, &linked);
  EXPECT_TRUE(linked) << gl.GetProgramInfoLog(p);
  gl.UseProgram(p);
  return p;
}

void bindMesh(GLApi& gl, const Mesh& m) {
  gl.LegacyArrayPointer(GL_VERTEX_ARRAY, 4, GL_FLOAT, 0, m.position.data());
  gl.LegacyArrayPointer(GL_TEXTURE_COORD_ARRAY, 2, GL_FLOAT, 0, m.cell.data());
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
}

void draw(GLApi& gl, const Mesh& m) {
  if (m.indices.empty()) gl.DrawArrays(GL_POINTS, 0, GLsizei(m.position.size() / 4));
  else gl.DrawElements(GL_POINTS, GLsizei(m.indices.size()), GL_UNSIGNED_INT, m.indices.data());
}

std::vector<uint32_t> readBits(GLApi& gl) {
  std::vector<float> f(size_t(kSize) * kSize * 4);
  gl.ReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_FLOAT, f.data());
  std::vector<uint32_t> bits(f.size());
  std::memcpy(bits.data(), f.data(), f.size() * 4);
  return bits;
}

Drawn drawMesh(int threads, const Mesh& m, float scale) {
  Drawn d;
  auto gl = makeContext(threads, uint64_t(1) << 32);
  GLuint p = makeProgram(*gl, kVertex, kFragment);
  gl->Uniformfv(gl->GetUniformLocation(p, "scale"), 1, 1, &scale);
  bindMesh(*gl, m);
  for (int which = 0; which < 2; ++which) {
    gl->Uniformiv(gl->GetUniformLocation(p, "which"), 1, 1, &which);
    gl->ClearColor(0, 0, 0, 0);
    gl->Clear(GL_COLOR_BUFFER_BIT);
    draw(*gl, m);
    (which == 0 ? d.a : d.b) = readBits(*gl);
  }
  d.messages = gl->takeDeviceMessages();
  return d;
}

TEST(VertexStageThreads, SameOutputsAsTheSerialStage) {
  std::mt19937 rng(17);
  for (int round = 0; round < 4; ++round) {
    const Mesh m = randomMesh(rng, round % 2 == 1);
    const float scale = 0.5f + 0.25f * float(round);
    const Drawn ref = drawMesh(1, m, scale);
    ASSERT_TRUE(ref.messages.empty()) << ref.messages[0];
    // Not a blank image: every pixel holds its vertex's `a`; `b` is zero where gl_Vertex.y <= 0.
    size_t zeroA = 0, zeroB = 0, expectZeroB = 0;
    for (size_t px = 0; px < size_t(kSize) * kSize; ++px) {
      zeroA += ref.a[px * 4] == 0 && ref.a[px * 4 + 1] == 0;
      zeroB += ref.b[px * 4] == 0 && ref.b[px * 4 + 1] == 0 && ref.b[px * 4 + 2] == 0 && ref.b[px * 4 + 3] == 0;
    }
    // The last vertex drawn on a pixel decides it: DrawArrays draws each once, in cell order.
    if (m.indices.empty()) {
      for (size_t v = 0; v < m.position.size() / 4; ++v) expectZeroB += m.position[v * 4 + 1] <= 0.0f;
      EXPECT_EQ(zeroB, expectZeroB);
    }
    EXPECT_LT(zeroA, size_t(kSize));
    EXPECT_GT(zeroB, size_t(kSize) * kSize / 4);
    for (int threads : {2, 3, 4}) {
      const Drawn d = drawMesh(threads, m, scale);
      EXPECT_TRUE(d.messages.empty());
      ASSERT_EQ(d.a.size(), ref.a.size());
      for (size_t i = 0; i < ref.a.size(); ++i) {
        ASSERT_EQ(d.a[i], ref.a[i]) << "round " << round << ", " << threads << " threads, a at word " << i;
        ASSERT_EQ(d.b[i], ref.b[i]) << "round " << round << ", " << threads << " threads, b at word " << i;
      }
    }
  }
}

// Vertices outside the view volume (no fragment runs), whose loop turns differ per vertex.
const char* kCostly = R"(
uniform float scale;
varying vec4 a;
void main() {
  vec4 acc = vec4(0.0);
  int n = int(abs(gl_Vertex.x) * 20.0);
  for (int i = 0; i < n; ++i) acc += cos(acc * scale + float(i));
  a = acc;
  gl_Position = vec4(5.0, 5.0, 0.0, 1.0);
}
)";
const char* kFlat = "varying vec4 a;\nvoid main() { gl_FragColor = a; }\n";

// The device messages of one draw of `m` within `budget`.
std::vector<std::string> budgetDraw(int threads, uint64_t budget, const Mesh& m) {
  auto gl = makeContext(threads, budget);
  GLuint p = makeProgram(*gl, kCostly, kFlat);
  const float scale = 0.75f;
  gl->Uniformfv(gl->GetUniformLocation(p, "scale"), 1, 1, &scale);
  bindMesh(*gl, m);
  draw(*gl, m);
  return gl->takeDeviceMessages();
}

TEST(VertexStageThreads, TheBudgetStopsTheDrawWhereTheSerialStageStops) {
  std::mt19937 rng(5);
  const Mesh m = randomMesh(rng, false);
  // The least budget the serial stage draws within: lo fails, hi passes.
  uint64_t lo = 1, hi = uint64_t(1) << 32;
  ASSERT_FALSE(budgetDraw(1, lo, m).empty());
  ASSERT_TRUE(budgetDraw(1, hi, m).empty());
  while (hi - lo > 1) {
    const uint64_t mid = lo + (hi - lo) / 2;
    (budgetDraw(1, mid, m).empty() ? hi : lo) = mid;
  }
  // 256 batches of 64 lanes: the least budget is the sum of their costs, far above one batch's.
  EXPECT_GT(hi, uint64_t(64) * 256 * 20);
  for (uint64_t budget : {hi, hi - 1, hi - 64, hi / 2 + 1, hi / 3, hi / 200}) {
    const std::vector<std::string> ref = budgetDraw(1, budget, m);
    if (budget == hi) {
      EXPECT_TRUE(ref.empty());
    } else {
      ASSERT_EQ(ref.size(), 1u);
    }
    if (!ref.empty()) {
      EXPECT_NE(ref[0].find("instruction budget exceeded"), std::string::npos) << ref[0];
    }
    for (int threads : {2, 4}) {
      EXPECT_EQ(budgetDraw(threads, budget, m), ref) << budget << ", " << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace vgpu
