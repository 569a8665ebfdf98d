// What objects are and hold: glIs*, glGetShaderSource, glGetAttachedShaders, uniform values read
// back as set (floats, a matrix, an int, a sampler's unit), buffer parameters, contents and
// mapping, and two-sided stencil state.
#include "device_test_util.h"

namespace vgpu::testing {
namespace {

GLuint compiled(ctx::Context& c, GLenum type, const std::string& source) {
  GLuint s = c.CreateShader(type);
  c.ShaderSource(s, {source.substr(0, 20), source.substr(20)});  // two strings, joined back
  c.CompileShader(s);
  return s;
}

const char* kVs = "uniform mat2 m;\nuniform int count;\nvoid main() { gl_Position = vec4(m[1] * float(count), 0.0, 1.0); }\n";
const char* kFs = "uniform vec3 tint;\nuniform sampler2D tex;\nvoid main() { gl_FragColor = vec4(tint, 1.0) * texture2D(tex, vec2(0.5)); }\n";

TEST(Objects, NamesAreWhatTheyWereMadeAs) {
  auto c = makeContext(4, 4);
  GLuint vs = compiled(*c, GL_VERTEX_SHADER, kVs);
  GLuint p = c->CreateProgram();
  GLuint t = c->GenTexture();
  EXPECT_TRUE(c->IsShader(vs));
  EXPECT_FALSE(c->IsProgram(vs));
  EXPECT_TRUE(c->IsProgram(p));
  EXPECT_FALSE(c->IsShader(p));
  EXPECT_FALSE(c->IsTexture(t));  // a name, not yet a texture: bound once it is one
  c->BindTexture(GL_TEXTURE_2D, t);
  EXPECT_TRUE(c->IsTexture(t));
  c->DeleteTexture(t);
  EXPECT_FALSE(c->IsTexture(t));
  GLuint b = c->GenBuffer();
  c->BindBuffer(GL_ARRAY_BUFFER, b);
  EXPECT_TRUE(c->IsBuffer(b));
  c->DeleteBuffer(b);
  EXPECT_FALSE(c->IsBuffer(b));
  EXPECT_FALSE(c->IsBuffer(0));
  EXPECT_EQ(c->GetError(), 0u);
}

TEST(Objects, ShaderSourceAndAttachedShadersComeBack) {
  auto c = makeContext(4, 4);
  GLuint vs = compiled(*c, GL_VERTEX_SHADER, kVs), fs = compiled(*c, GL_FRAGMENT_SHADER, kFs);
  char text[512] = {};
  GLsizei length = -1;
  c->GetShaderSource(vs, sizeof text, &length, text);
  EXPECT_EQ(std::string(text), kVs);
  EXPECT_EQ(length, GLsizei(std::string(kVs).size()));
  c->GetShaderSource(vs, 8, &length, text);  // cut to the buffer, terminated
  EXPECT_EQ(std::string(text), std::string(kVs).substr(0, 7));
  EXPECT_EQ(length, 7);
  GLuint p = c->CreateProgram();
  c->AttachShader(p, vs);
  c->AttachShader(p, fs);
  GLuint out[4] = {};
  GLsizei count = -1;
  c->GetAttachedShaders(p, 4, &count, out);
  EXPECT_EQ(count, 2);
  EXPECT_EQ(out[0], vs);
  EXPECT_EQ(out[1], fs);
  c->GetAttachedShaders(p, 1, &count, out);
  EXPECT_EQ(count, 1);
  c->GetShaderSource(p, 8, &length, text);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));  // a program, not a shader
  c->GetShaderSource(9999, 8, &length, text);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
}

TEST(Objects, UniformsReadBackAsSet) {
  auto c = makeContext(4, 4);
  GLuint p = c->CreateProgram();
  c->AttachShader(p, compiled(*c, GL_VERTEX_SHADER, kVs));
  c->AttachShader(p, compiled(*c, GL_FRAGMENT_SHADER, kFs));
  c->LinkProgram(p);
  c->UseProgram(p);
  const GLint tint = c->GetUniformLocation(p, "tint"), m = c->GetUniformLocation(p, "m");
  const GLint count = c->GetUniformLocation(p, "count"), tex = c->GetUniformLocation(p, "tex");
  ASSERT_GE(tint, 0);
  ASSERT_GE(m, 0);
  ASSERT_GE(count, 0);
  ASSERT_GE(tex, 0);
  const GLfloat t[3] = {0.25f, 0.5f, 2.0f}, mat[4] = {1, 2, 3, 4};
  c->Uniformfv(tint, 3, 1, t);
  c->UniformMatrixfv(m, 2, 2, 1, GL_FALSE, mat);
  const GLint n = 7, unit = 3;
  c->Uniformiv(count, 1, 1, &n);
  c->Uniformiv(tex, 1, 1, &unit);
  GLfloat f[4] = {};
  c->GetUniformfv(p, tint, f);
  EXPECT_EQ(f[0], 0.25f);
  EXPECT_EQ(f[1], 0.5f);
  EXPECT_EQ(f[2], 2.0f);
  c->GetUniformfv(p, m, f);
  EXPECT_EQ(f[2], 3.0f);  // column-major: m[1][0]
  EXPECT_EQ(f[3], 4.0f);
  GLint i = 0;
  c->GetUniformiv(p, count, &i);
  EXPECT_EQ(i, 7);
  c->GetUniformiv(p, tex, &i);
  EXPECT_EQ(i, 3);
  c->GetUniformfv(p, count, f);
  EXPECT_EQ(f[0], 7.0f);  // an int read as a float
  EXPECT_EQ(c->GetError(), 0u);
  c->GetUniformfv(p, 99, f);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  GLuint unlinked = c->CreateProgram();
  c->GetUniformfv(unlinked, 0, f);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
}

TEST(Objects, BuffersMapAndReadBack) {
  auto c = makeContext(4, 4);
  c->BindBuffer(GL_ARRAY_BUFFER, c->GenBuffer());
  const uint8_t data[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  c->BufferData(GL_ARRAY_BUFFER, 8, data, GL_DYNAMIC_DRAW);
  GLint v = 0;
  c->GetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
  EXPECT_EQ(v, 8);
  c->GetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &v);
  EXPECT_EQ(v, GL_DYNAMIC_DRAW);
  c->GetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &v);
  EXPECT_EQ(v, GL_FALSE);
  auto* p = static_cast<uint8_t*>(c->MapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE));
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p[5], 6);
  p[5] = 60;
  void* pointer = nullptr;
  c->GetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &pointer);
  EXPECT_EQ(pointer, p);
  c->GetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &v);
  EXPECT_EQ(v, GL_READ_WRITE);
  // Mapped: no second map, no sub-data, no draw from it.
  EXPECT_EQ(c->MapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY), nullptr);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->BufferSubData(GL_ARRAY_BUFFER, 0, 1, data);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  c->LegacyArrayPointer(GL_VERTEX_ARRAY, 2, GL_FLOAT, 0, nullptr);
  c->EnableClientState(GL_VERTEX_ARRAY);
  c->DrawArrays(GL_POINTS, 0, 1);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(c->UnmapBuffer(GL_ARRAY_BUFFER), GLboolean(GL_TRUE));
  EXPECT_EQ(c->UnmapBuffer(GL_ARRAY_BUFFER), GLboolean(GL_FALSE));
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_OPERATION));
  uint8_t back[3] = {};
  c->GetBufferSubData(GL_ARRAY_BUFFER, 4, 3, back);
  EXPECT_EQ(back[0], 5);
  EXPECT_EQ(back[1], 60);  // what the program wrote through the mapping
  EXPECT_EQ(back[2], 7);
  c->GetBufferSubData(GL_ARRAY_BUFFER, 6, 3, back);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(c->MapBuffer(GL_ARRAY_BUFFER, 0x1234), nullptr);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
}

TEST(Objects, StencilStateIsSeparatePerFace) {
  auto c = makeContext(4, 4);
  c->StencilFuncSeparate(GL_BACK, GL_EQUAL, 5, 0x0f);
  c->StencilOpSeparate(GL_FRONT, GL_ZERO, GL_INCR, GL_REPLACE);
  c->StencilMaskSeparate(GL_BACK, 0x3c);
  EXPECT_EQ(c->GetError(), 0u);
  GLint v = 0;
  c->GetIntegerv(GL_STENCIL_FUNC, &v);
  EXPECT_EQ(v, GL_ALWAYS);
  c->GetIntegerv(GL_STENCIL_BACK_FUNC, &v);
  EXPECT_EQ(v, GL_EQUAL);
  c->GetIntegerv(GL_STENCIL_BACK_REF, &v);
  EXPECT_EQ(v, 5);
  c->GetIntegerv(GL_STENCIL_FAIL, &v);
  EXPECT_EQ(v, GL_ZERO);
  c->GetIntegerv(GL_STENCIL_BACK_FAIL, &v);
  EXPECT_EQ(v, GL_KEEP);
  c->GetIntegerv(GL_STENCIL_BACK_WRITEMASK, &v);
  EXPECT_EQ(v, 0x3c);
  c->GetIntegerv(GL_STENCIL_WRITEMASK, &v);
  EXPECT_EQ(v, 0xff);
  c->StencilFuncSeparate(0x1234, GL_EQUAL, 0, 0);
  EXPECT_EQ(c->GetError(), GLenum(GL_INVALID_ENUM));
  // Drawn: a back-facing (clockwise) rectangle passes only where the back test does.
  pixelSpace(*c, 4, 4);
  c->Enable(GL_STENCIL_TEST);
  c->ClearStencil(5);
  c->Clear(GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
  c->Color4f(1, 1, 1, 1);
  c->Begin(GL_QUADS);  // clockwise in window coordinates: back-facing
  c->Vertex4f(0, 0, 0, 1), c->Vertex4f(0, 4, 0, 1), c->Vertex4f(4, 4, 0, 1), c->Vertex4f(4, 0, 0, 1);
  c->End();
  EXPECT_EQ(countNot(pixels(*c, 4, 4), {255, 255, 255, 255}), 0);  // back: EQUAL 5 passes
  c->StencilFuncSeparate(GL_BACK, GL_NOTEQUAL, 5, 0xff);
  c->Clear(GL_COLOR_BUFFER_BIT);
  c->Begin(GL_QUADS);
  c->Vertex4f(0, 0, 0, 1), c->Vertex4f(0, 4, 0, 1), c->Vertex4f(4, 4, 0, 1), c->Vertex4f(4, 0, 0, 1);
  c->End();
  EXPECT_EQ(countNot(pixels(*c, 4, 4), {0, 0, 0, 0}), 0);  // back: NOTEQUAL 5 fails everywhere
}

}  // namespace
}  // namespace vgpu::testing
