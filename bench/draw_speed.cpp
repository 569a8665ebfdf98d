// Draw speed, vgpu beside Mesa in one run: a WxH window (default 1024x1024),
// the per-pixel lighting shader of the VM benchmark (with a discard no driver
// can prove dead), drawn N times (default 100) as full-window rectangles.
// Prints milliseconds per draw for each device and the ratio. --frag and --vert
// time other shaders the same way (the vertex shader gets gl_Vertex in -1..1).
//
//   build/draw_speed [--size WxH] [--draws N] [--threads T] [--frag F.frag] [--vert V.vert]
#include <vgpu/device.h>

#include <GL/gl.h>
#include <GL/glext.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lighting_shader.h"

namespace {

const char* kVertex = R"(
varying vec3 n;
varying vec3 v;
void main() {
  gl_Position = gl_Vertex;
  v = vec3(gl_Vertex.xy * 4.0, -3.0);
  n = normalize(vec3(gl_Vertex.xy, 1.0));
}
)";


struct Result {
  bool ok = false;
  double msPerDraw = 0;
  std::string error;
  float center[4] = {};
};

Result measure(vgpu::GLApi& gl, int w, int h, int draws, const std::string& vertex, const std::string& fragment) {
  Result r;
  gl.createFramebuffer(w, h, false);
  gl.Viewport(0, 0, w, h);
  GLuint vs = gl.CreateShader(GL_VERTEX_SHADER), fs = gl.CreateShader(GL_FRAGMENT_SHADER);
  gl.ShaderSource(vs, {vertex});
  gl.ShaderSource(fs, {fragment});
  gl.CompileShader(vs);
  gl.CompileShader(fs);
  GLuint prog = gl.CreateProgram();
  gl.AttachShader(prog, vs);
  gl.AttachShader(prog, fs);
  gl.LinkProgram(prog);
  GLint linked = 0;
  gl.GetProgramiv(prog, GL_LINK_STATUS, &linked);
  if (!linked) {
    r.error = "link failed: " + gl.GetProgramInfoLog(prog) + gl.GetShaderInfoLog(vs) + gl.GetShaderInfoLog(fs);
    return r;
  }
  gl.UseProgram(prog);
  const float lpos[9] = {2, 2, 2, -3, 1, 1, 0, -3, 4};
  const float lcol[9] = {1, 0.8f, 0.6f, 0.3f, 0.4f, 1, 0.5f, 0.5f, 0.5f};
  if (GLint l = gl.GetUniformLocation(prog, "lpos"); l >= 0) gl.Uniformfv(l, 3, 3, lpos);
  if (GLint l = gl.GetUniformLocation(prog, "lcol"); l >= 0) gl.Uniformfv(l, 3, 3, lcol);
  static const float quad[8] = {-1, -1, 1, -1, -1, 1, 1, 1};
  gl.LegacyArrayPointer(GL_VERTEX_ARRAY, 2, GL_FLOAT, 0, quad);
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.ClearColor(0, 0, 0, 1);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);  // warm-up: compiles and caches what a first draw needs
  gl.Finish();
  auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < draws; ++i) gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  gl.ReadPixels(w / 2, h / 2, 1, 1, GL_RGBA, GL_FLOAT, r.center);  // waits for the last draw
  auto t1 = std::chrono::steady_clock::now();
  r.msPerDraw = std::chrono::duration<double, std::milli>(t1 - t0).count() / draws;
  for (const std::string& m : gl.takeDeviceMessages()) r.error += m + "\n";
  r.ok = r.error.empty();
  return r;
}

}  // namespace

bool readFile(const std::string& path, std::string* out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  std::ostringstream ss;
  ss << f.rdbuf();
  *out = ss.str();
  return true;
}

int main(int argc, char** argv) {
  int w = 1024, h = 1024, draws = 100, threads = 0;
  std::string vertex = kVertex, fragment = lightingShader("  if (c.r < -1.0) discard;\n"), what = "the per-pixel lighting shader";
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--size" && i + 1 < argc && std::sscanf(argv[i + 1], "%dx%d", &w, &h) == 2) ++i;
    else if (a == "--draws" && i + 1 < argc) draws = std::atoi(argv[++i]);
    else if (a == "--threads" && i + 1 < argc) threads = std::atoi(argv[++i]);
    else if ((a == "--frag" || a == "--vert") && i + 1 < argc) {
      std::string path = argv[++i];
      if (!readFile(path, a == "--frag" ? &fragment : &vertex)) {
        std::fprintf(stderr, "draw_speed: cannot read %s\n", path.c_str());
        return 2;
      }
      what = path;
    } else {
      std::fprintf(stderr, "usage: draw_speed [--size WxH] [--draws N] [--threads T] [--frag F] [--vert V]\n");
      return 2;
    }
  }
  if (w <= 0 || h <= 0 || draws <= 0) {
    std::fprintf(stderr, "draw_speed: size and draw count must be positive\n");
    return 2;
  }
  vgpu::ContextOptions options;
  options.threads = threads;
  auto ours = vgpu::createContext(options);
  Result a = measure(*ours, w, h, draws, vertex, fragment);
  if (!a.ok) {
    std::fprintf(stderr, "vgpu: %s\n", a.error.c_str());
    return 1;
  }
  std::printf("%dx%d, %d full-window draws of %s\n", w, h, draws, what.c_str());
  std::printf("vgpu:  %9.2f ms per draw\n", a.msPerDraw);
  std::string why;
  auto mesa = vgpu::createMesaContext(&why);
  if (!mesa) {
    std::printf("mesa:  unavailable (%s)\n", why.c_str());
    return 0;
  }
  Result b = measure(*mesa, w, h, draws, vertex, fragment);
  if (!b.ok) {
    std::fprintf(stderr, "mesa: %s\n", b.error.c_str());
    return 1;
  }
  std::printf("mesa:  %9.2f ms per draw (%s)\n", b.msPerDraw, mesa->deviceName().c_str());
  std::printf("ratio: %9.2f (vgpu / mesa)\n", a.msPerDraw / b.msPerDraw);
  std::printf("centre pixel: vgpu (%.4f %.4f %.4f)  mesa (%.4f %.4f %.4f)\n", a.center[0], a.center[1], a.center[2],
              b.center[0], b.center[1], b.center[2]);
  return 0;
}
