// Traces written by tests as a GLX program would make them (trace::Writer, apitrace's format):
// a context made current on a drawable, the calls a test writes, and a swap.
#pragma once

#include <gtest/gtest.h>
#include <vgpu/trace.h>

#include <cstdint>
#include <functional>
#include <string>
#include <utility>

namespace vgpu::testing {

// GL enums used by the helpers and their tests, from <GL/gl.h>.
enum : int64_t {
  kColorBufferBit = 0x4000, kQuads = 0x0007, kVertexShader = 0x8B31, kFragmentShader = 0x8B30,
};

// Writes DIR/t.trace: glXCreateContext, glXMakeCurrent on a size x size drawable (its fake
// glViewport), the calls `body` writes, and glXSwapBuffers (one frame). Returns the path.
inline std::string writeTrace(const std::string& dir, const std::function<void(trace::Writer&)>& body,
                              int size = 8) {
  std::string path = dir + "/t.trace";
  trace::Writer w;
  EXPECT_TRUE(w.open(path));
  trace::Value ctx = trace::Value::pointer(0x1000);
  w.write(w.function("glXCreateContext", {"dpy", "vis", "shareList", "direct"}),
          {trace::Value::pointer(0x10), trace::Value::pointer(0x20), trace::Value::null(), trace::Value::boolean(true)},
          &ctx);
  w.write(w.function("glXMakeCurrent", {"dpy", "drawable", "ctx"}),
          {trace::Value::pointer(0x10), trace::Value::uint(77), ctx});
  w.write(w.function("glViewport", {"x", "y", "width", "height"}),
          {trace::Value::sint(0), trace::Value::sint(0), trace::Value::sint(size), trace::Value::sint(size)}, nullptr,
          trace::kFake);
  body(w);
  w.write(w.function("glXSwapBuffers", {"dpy", "drawable"}), {trace::Value::pointer(0x10), trace::Value::uint(77)});
  EXPECT_TRUE(w.close());
  return path;
}

inline void clearTo(trace::Writer& w, float r, float g, float b) {
  w.write(w.function("glClearColor", {"red", "green", "blue", "alpha"}),
          {trace::Value::real(r), trace::Value::real(g), trace::Value::real(b), trace::Value::real(1.0f)});
  w.write(w.function("glClear", {"mask"}), {trace::Value::uint(kColorBufferBit)});
}

// A quad over the whole window in immediate mode (glBegin(GL_QUADS) .. glEnd).
inline void quad(trace::Writer& w) {
  auto* v = w.function("glVertex2f", {"x", "y"});
  w.write(w.function("glBegin", {"mode"}), {trace::Value::uint(kQuads)});
  for (auto [x, y] : {std::pair{-1.f, -1.f}, {1.f, -1.f}, {1.f, 1.f}, {-1.f, 1.f}})
    w.write(v, {trace::Value::real(x), trace::Value::real(y)});
  w.write(w.function("glEnd", {}), {});
}

// A GLSL program from these sources, made current, with names no GL would choose on a fresh
// context (1234, 1235 the shaders, 5678 the program): only a replay that maps names uses it.
inline trace::Value useProgram(trace::Writer& w, const std::string& vertex, const std::string& fragment) {
  trace::Value vs = trace::Value::uint(1234), fs = trace::Value::uint(1235), prog = trace::Value::uint(5678);
  auto* create = w.function("glCreateShader", {"type"});
  auto* source = w.function("glShaderSource", {"shader", "count", "string", "length"});
  auto* compile = w.function("glCompileShader", {"shader"});
  auto* attach = w.function("glAttachShader", {"program", "shader"});
  for (auto [shader, type, text] : {std::tuple{vs, kVertexShader, vertex}, {fs, kFragmentShader, fragment}}) {
    w.write(create, {trace::Value::uint(uint64_t(type))}, &shader);
    w.write(source, {shader, trace::Value::sint(1), trace::Value::array({trace::Value::string(text)}),
                     trace::Value::null()});
    w.write(compile, {shader});
  }
  w.write(w.function("glCreateProgram", {}), {}, &prog);
  w.write(attach, {prog, vs});
  w.write(attach, {prog, fs});
  w.write(w.function("glLinkProgram", {"program"}), {prog});
  w.write(w.function("glUseProgram", {"program"}), {prog});
  return prog;
}

}  // namespace vgpu::testing
