// A GLApi that records calls and holds a float framebuffer, for testing the shader_test
// interpreter without a GPU. Generated from device.h's GLApi (every method), then given the
// behaviour the tests need.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "vgpu/device.h"

namespace vgpu::testing {

class FakeDevice : public GLApi {
 public:
  std::string deviceName() const override { return "fake"; }
  void createFramebuffer(int width, int height, bool floatColor) override { (void)floatColor; width_ = width; height_ = height; color_.assign(size_t(width) * height * 4, 0.0f); log("createFramebuffer " + std::to_string(width) + "x" + std::to_string(height)); }
  GLenum GetError() override { GLenum e = error_; error_ = 0; return e; }
  void GetIntegerv(GLenum pname, GLint* data) override { auto it = integers.find(pname); *data = it == integers.end() ? 0 : it->second; }
  void GetFloatv(GLenum pname, GLfloat* data) override { (void)pname; (void)data; }
  std::string GetString(GLenum name) override { if (name == 0x1F02) return version; if (name == 0x8B8C) return glslVersion; if (name == 0x1F03) return extensions; return "fake"; }
  GLboolean IsEnabled(GLenum cap) override { (void)cap; return 0; }
  void Finish() override {  }
  GLuint CreateShader(GLenum type) override { log("CreateShader " + std::to_string(type)); return ++nextName_; }
  void ShaderSource(GLuint shader, const std::vector<std::string>& strings) override { (void)shader; std::string all; for (auto& s : strings) all += s; sources.push_back(all); }
  void CompileShader(GLuint shader) override { (void)shader; }
  void GetShaderiv(GLuint shader, GLenum pname, GLint* params) override { (void)shader; *params = pname == 0x8B81 ? (compileOk ? 1 : 0) : 0; }
  std::string GetShaderInfoLog(GLuint shader) override { (void)shader; return compileOk ? "" : "0:1(1): error: fake compile error"; }
  void DeleteShader(GLuint shader) override { (void)shader; }
  GLuint CreateProgram() override { return ++nextName_; }
  void AttachShader(GLuint program, GLuint shader) override { (void)program; (void)shader; }
  void DetachShader(GLuint program, GLuint shader) override { (void)program; (void)shader; }
  void BindAttribLocation(GLuint program, GLuint index, const std::string& name) override { (void)program; (void)index; (void)name; }
  void LinkProgram(GLuint program) override { (void)program; log("LinkProgram"); }
  void ValidateProgram(GLuint program) override { (void)program; }
  void GetProgramiv(GLuint program, GLenum pname, GLint* params) override { (void)program; *params = pname == 0x8B82 ? (linkOk ? 1 : 0) : 0; }
  std::string GetProgramInfoLog(GLuint program) override { (void)program; return linkOk ? "" : "error: fake link error"; }
  void UseProgram(GLuint program) override { log("UseProgram " + std::to_string(program)); }
  void DeleteProgram(GLuint program) override { (void)program; }
  GLint GetUniformLocation(GLuint program, const std::string& name) override { (void)program; auto it = uniformLocations.find(name); return it == uniformLocations.end() ? -1 : it->second; }
  GLint GetAttribLocation(GLuint program, const std::string& name) override { (void)program; auto it = attribLocations.find(name); return it == attribLocations.end() ? -1 : it->second; }
  void GetActiveUniform(GLuint program, GLuint index, GLint* size, GLenum* type, std::string* name) override { (void)program; (void)index; (void)size; (void)type; (void)name; }
  void GetActiveAttrib(GLuint program, GLuint index, GLint* size, GLenum* type, std::string* name) override { (void)program; (void)index; (void)size; (void)type; (void)name; }
  void Uniformfv(GLint location, int components, GLsizei count, const GLfloat* v) override { std::string s = "Uniformfv " + std::to_string(location) + " " + std::to_string(components); for (int i = 0; i < components * count; ++i) s += " " + fmt(v[i]); log(s); }
  void Uniformiv(GLint location, int components, GLsizei count, const GLint* v) override { std::string s = "Uniformiv " + std::to_string(location) + " " + std::to_string(components); for (int i = 0; i < components * count; ++i) s += " " + std::to_string(v[i]); log(s); }
  void Uniformuiv(GLint location, int components, GLsizei count, const GLuint* v) override { std::string s = "Uniformuiv " + std::to_string(location) + " " + std::to_string(components); for (int i = 0; i < components * count; ++i) s += " " + std::to_string(v[i]); log(s); }
  void UniformMatrixfv(GLint location, int columns, int rows, GLsizei count, GLboolean transpose, const GLfloat* v) override { (void)transpose; std::string s = "UniformMatrixfv " + std::to_string(location) + " " + std::to_string(columns) + "x" + std::to_string(rows); for (int i = 0; i < columns * rows * count; ++i) s += " " + fmt(v[i]); log(s); }
  GLuint GenBuffer() override { return ++nextName_; }
  void BindBuffer(GLenum target, GLuint buffer) override { log("BindBuffer " + std::to_string(target) + " " + std::to_string(buffer)); }
  void BufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) override { (void)target; (void)size; (void)data; (void)usage; }
  void BufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) override { (void)target; (void)offset; (void)size; (void)data; }
  void DeleteBuffer(GLuint buffer) override { (void)buffer; }
  void VertexAttribPointer(GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride, const void* pointer) override { (void)type; (void)normalized; log("VertexAttribPointer " + std::to_string(index) + " " + std::to_string(size) + " stride " + std::to_string(stride) + " offset " + std::to_string(reinterpret_cast<uintptr_t>(pointer))); }
  void EnableVertexAttribArray(GLuint index) override { (void)index; }
  void DisableVertexAttribArray(GLuint index) override { (void)index; }
  void VertexAttrib4fv(GLuint index, const GLfloat* v) override { (void)index; (void)v; }
  void LegacyArrayPointer(GLenum array, GLint size, GLenum type, GLsizei stride, const void* pointer) override { (void)type; log("LegacyArrayPointer " + std::to_string(array) + " " + std::to_string(size)); if (array == 0x8074 && size == 4 && stride == 0) lastRect.assign(static_cast<const float*>(pointer), static_cast<const float*>(pointer) + 16); }
  void EnableClientState(GLenum array) override { (void)array; }
  void DisableClientState(GLenum array) override { (void)array; }
  void ClientActiveTexture(GLenum texture) override { (void)texture; }
  void Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) override { log("Color4f " + fmt(r) + " " + fmt(g) + " " + fmt(b) + " " + fmt(a)); }
  void SecondaryColor3f(GLfloat r, GLfloat g, GLfloat b) override { (void)r; (void)g; (void)b; }
  void Normal3f(GLfloat x, GLfloat y, GLfloat z) override { (void)x; (void)y; (void)z; }
  void MultiTexCoord4f(GLenum texture, GLfloat s, GLfloat t, GLfloat r, GLfloat q) override { (void)texture; (void)s; (void)t; (void)r; (void)q; }
  void FogCoordf(GLfloat f) override { (void)f; }
  void DrawArrays(GLenum mode, GLint first, GLsizei count) override { log("DrawArrays " + std::to_string(mode) + " " + std::to_string(first) + " " + std::to_string(count)); if (fillOnDraw) for (size_t i = 0; i < color_.size(); ++i) color_[i] = drawColor[i % 4]; }
  void DrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) override { (void)mode; (void)count; (void)type; (void)indices; }
  void Enable(GLenum cap) override { if (badCaps.count(cap)) { error_ = 0x0500; return; } log("Enable " + std::to_string(cap)); }
  void Disable(GLenum cap) override { log("Disable " + std::to_string(cap)); }
  void Viewport(GLint x, GLint y, GLsizei w, GLsizei h) override { (void)x; (void)y; (void)w; (void)h; }
  void Scissor(GLint x, GLint y, GLsizei w, GLsizei h) override { (void)x; (void)y; (void)w; (void)h; }
  void DepthRange(GLdouble n, GLdouble f) override { (void)n; (void)f; }
  void DepthFunc(GLenum func) override { (void)func; }
  void DepthMask(GLboolean flag) override { (void)flag; }
  void ColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) override { (void)r; (void)g; (void)b; (void)a; }
  void StencilFunc(GLenum func, GLint ref, GLuint mask) override { (void)func; (void)ref; (void)mask; }
  void StencilOp(GLenum sfail, GLenum dpfail, GLenum dppass) override { (void)sfail; (void)dpfail; (void)dppass; }
  void StencilMask(GLuint mask) override { (void)mask; }
  void ClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) override { clearColor_[0] = r; clearColor_[1] = g; clearColor_[2] = b; clearColor_[3] = a; }
  void ClearDepth(GLdouble d) override { (void)d; }
  void ClearStencil(GLint s) override { (void)s; }
  void Clear(GLbitfield mask) override { log("Clear " + std::to_string(mask)); if (mask & 0x4000) for (size_t i = 0; i < color_.size(); ++i) color_[i] = clearColor_[i % 4]; }
  void BlendFuncSeparate(GLenum srcRGB, GLenum dstRGB, GLenum srcAlpha, GLenum dstAlpha) override { (void)srcAlpha; (void)dstAlpha; log("BlendFuncSeparate " + std::to_string(srcRGB) + " " + std::to_string(dstRGB)); }
  void BlendEquationSeparate(GLenum modeRGB, GLenum modeAlpha) override { (void)modeRGB; (void)modeAlpha; }
  void BlendColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) override { (void)r; (void)g; (void)b; (void)a; }
  void LogicOp(GLenum op) override { (void)op; }
  void AlphaFunc(GLenum func, GLfloat ref) override { (void)func; (void)ref; }
  void CullFace(GLenum mode) override { (void)mode; }
  void FrontFace(GLenum mode) override { (void)mode; }
  void PolygonMode(GLenum face, GLenum mode) override { (void)face; (void)mode; }
  void PolygonOffset(GLfloat factor, GLfloat units) override { (void)factor; (void)units; }
  void PointSize(GLfloat size) override { (void)size; }
  void LineWidth(GLfloat width) override { (void)width; }
  void ShadeModel(GLenum mode) override { (void)mode; }
  void ProvokingVertex(GLenum mode) override { (void)mode; }
  void Hint(GLenum target, GLenum mode) override { (void)target; (void)mode; }
  void ClipPlane(GLenum plane, const GLdouble* equation) override { log("ClipPlane " + std::to_string(plane) + " " + fmt(float(equation[0])) + " " + fmt(float(equation[3]))); }
  void MatrixMode(GLenum mode) override { log("MatrixMode " + std::to_string(mode)); }
  void LoadIdentity() override { log("LoadIdentity"); }
  void LoadMatrixf(const GLfloat* m) override { (void)m; }
  void MultMatrixf(const GLfloat* m) override { (void)m; }
  void Translatef(GLfloat x, GLfloat y, GLfloat z) override { log("Translatef " + fmt(x) + " " + fmt(y) + " " + fmt(z)); }
  void Rotatef(GLfloat angleDegrees, GLfloat x, GLfloat y, GLfloat z) override { (void)angleDegrees; (void)x; (void)y; (void)z; }
  void Scalef(GLfloat x, GLfloat y, GLfloat z) override { (void)x; (void)y; (void)z; }
  void Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) override { log("Ortho " + fmt(float(l)) + " " + fmt(float(r)) + " " + fmt(float(b)) + " " + fmt(float(t)) + " " + fmt(float(n)) + " " + fmt(float(f))); }
  void Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) override { (void)l; (void)r; (void)b; (void)t; (void)n; (void)f; }
  void PushMatrix() override { ++stackDepth_; }
  void PopMatrix() override { if (stackDepth_ == 0) { error_ = 0x0504; return; } --stackDepth_; }
  void Lightfv(GLenum light, GLenum pname, const GLfloat* params) override { log("Lightfv " + std::to_string(light) + " " + std::to_string(pname) + " " + fmt(params[0])); }
  void LightModelfv(GLenum pname, const GLfloat* params) override { log("LightModelfv " + std::to_string(pname) + " " + fmt(params[0])); }
  void Materialfv(GLenum face, GLenum pname, const GLfloat* params) override { log("Materialfv " + std::to_string(face) + " " + std::to_string(pname) + " " + fmt(params[0])); }
  void ColorMaterial(GLenum face, GLenum mode) override { (void)face; (void)mode; }
  void Fogfv(GLenum pname, const GLfloat* params) override { log("Fogfv " + std::to_string(pname) + " " + fmt(params[0])); }
  void TexEnvfv(GLenum target, GLenum pname, const GLfloat* params) override { (void)target; (void)pname; (void)params; }
  void TexGenfv(GLenum coord, GLenum pname, const GLfloat* params) override { (void)coord; (void)pname; (void)params; }
  void PointParameterfv(GLenum pname, const GLfloat* params) override { (void)pname; (void)params; }
  GLuint GenTexture() override { return ++nextName_; }
  void DeleteTexture(GLuint texture) override { (void)texture; }
  void ActiveTexture(GLenum unit) override { (void)unit; }
  void BindTexture(GLenum target, GLuint texture) override { (void)target; (void)texture; }
  void TexImage(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth, GLint border, GLenum format, GLenum type, const void* pixels) override { (void)level; (void)internalFormat; (void)border; log("TexImage " + std::to_string(target) + " " + std::to_string(width) + "x" + std::to_string(height)); if (pixels && type == 0x1406 && format == 0x1908) lastTexels.assign(static_cast<const float*>(pixels), static_cast<const float*>(pixels) + size_t(width) * height * depth * 4); }
  void TexParameteri(GLenum target, GLenum pname, GLint param) override { log("TexParameteri " + std::to_string(target) + " " + std::to_string(pname) + " " + std::to_string(param)); }
  void TexParameterfv(GLenum target, GLenum pname, const GLfloat* params) override { (void)target; (void)pname; (void)params; }
  void GenerateMipmap(GLenum target) override { (void)target; }
  void PixelStorei(GLenum pname, GLint param) override { (void)pname; (void)param; }
  void ReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, void* data) override { readPixels(x, y, w, h, format, type, data); }

  // --- what the tests set and read ---
  std::string version = "2.1 fake", glslVersion = "1.20", extensions = "GL_ARB_fake";
  std::map<GLenum, GLint> integers = {{0x0D32, 6}};  // GL_MAX_CLIP_PLANES
  bool compileOk = true, linkOk = true;
  std::map<std::string, GLint> uniformLocations, attribLocations;
  std::set<GLenum> badCaps;                 // Enable() of these records GL_INVALID_ENUM
  bool fillOnDraw = false;                  // DrawArrays paints the whole framebuffer drawColor
  float drawColor[4] = {0, 0, 0, 0};
  std::vector<std::string> calls;           // the logged calls, in order
  std::vector<std::string> sources;         // shader sources as compiled
  std::vector<float> lastRect, lastTexels;
  void setPixel(int x, int y, const float* rgba) {
    for (int k = 0; k < 4; ++k) color_[(size_t(y) * width_ + x) * 4 + k] = rgba[k];
  }
  bool called(const std::string& prefix) const {
    for (auto& c : calls)
      if (c.rfind(prefix, 0) == 0) return true;
    return false;
  }

 private:
  static std::string fmt(float f) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", f);
    return b;
  }
  void log(const std::string& s) { calls.push_back(s); }
  void readPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, void* data) {
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const float* p = &color_[(size_t(y + j) * width_ + (x + i)) * 4];
        size_t o = size_t(j) * w + i;
        if (format == 0x1902) {  // GL_DEPTH_COMPONENT
          static_cast<float*>(data)[o] = 1.0f;
        } else if (type == 0x1406) {  // GL_FLOAT: what an RGBA8 buffer returns, k/255
          for (int k = 0; k < 4; ++k) static_cast<float*>(data)[o * 4 + k] = float(int(p[k] * 255.0f + 0.5f)) / 255.0f;
        } else {
          for (int k = 0; k < 4; ++k) static_cast<uint8_t*>(data)[o * 4 + k] = uint8_t(int(p[k] * 255.0f + 0.5f));
        }
      }
  }
  int width_ = 0, height_ = 0;
  std::vector<float> color_;
  float clearColor_[4] = {0, 0, 0, 0};
  GLenum error_ = 0;
  GLuint nextName_ = 0;
  int stackDepth_ = 0;
};

}  // namespace vgpu::testing
