// Draw speed, vgpu beside Mesa in one run, milliseconds per draw and the ratio for
// each scene:
//   phong      1024x1024 full-window rectangles with the per-pixel 3-light lighting
//              shader of the VM benchmark (and a discard no driver can prove dead)
//   flat       1024x1024 rectangles of a constant colour (the raster's fixed cost)
//   triangles  20,000 triangles lit per vertex (3 lights), 512x512, depth test
//   texture    1024x1024 rectangles sampling a mipmapped 256x256 texture 4 times
//              per pixel, bilinear within the level (GL_LINEAR_MIPMAP_NEAREST)
// --frag and --vert time other shaders on the rectangle instead (the vertex shader
// gets gl_Vertex in -1..1).
//
//   build/draw_speed [--scene phong|flat|triangles|texture] [--size WxH] [--draws N]
//                    [--threads T] [--frag F.frag] [--vert V.vert]
#include <vgpu/device.h>

#include <GL/gl.h>
#include <GL/glext.h>

#include <chrono>
#include <cmath>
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


const char* kFlat = "void main() { gl_FragColor = vec4(0.2, 0.4, 0.6, 1.0); }\n";

const char* kLitVertex = R"(
uniform vec3 lpos[3];
uniform vec3 lcol[3];
varying vec4 c;
void main() {
  gl_Position = gl_Vertex;
  vec3 n = normalize(gl_Normal);
  vec3 col = vec3(0.1);
  for (int i = 0; i < 3; i++) col += lcol[i] * max(dot(n, normalize(lpos[i] - gl_Vertex.xyz)), 0.0);
  c = vec4(col, 1.0);
}
)";
const char* kLitFragment = "varying vec4 c;\nvoid main() { gl_FragColor = c; }\n";

const char* kTexVertex = R"(
varying vec2 uv;
void main() {
  gl_Position = gl_Vertex;
  uv = gl_Vertex.xy * 0.5 + 0.5;
}
)";
const char* kTexFragment = R"(
uniform sampler2D t;
varying vec2 uv;
void main() {
  vec4 a = texture2D(t, uv) + texture2D(t, uv * 1.7 + 0.1) + texture2D(t, uv * 3.1 + 0.3) +
           texture2D(t, uv * 0.6 + 0.5);
  gl_FragColor = a * 0.25;
}
)";

// What a scene draws: the full-window rectangle, or a triangle list with normals.
struct Geometry {
  std::vector<float> positions, normals;  // xyz, xyz per vertex; empty: the rectangle
  bool depthTest = false, texture = false;
};

Geometry triangleGrid() {
  Geometry g;
  g.depthTest = true;
  const int cells = 100;  // 100 x 100 cells, 2 triangles each
  for (int y = 0; y < cells; ++y)
    for (int x = 0; x < cells; ++x) {
      float x0 = -1 + 2.0f * x / cells, x1 = -1 + 2.0f * (x + 1) / cells;
      float y0 = -1 + 2.0f * y / cells, y1 = -1 + 2.0f * (y + 1) / cells;
      float z = 0.5f * std::sin(x * 0.37f) * std::cos(y * 0.23f);
      const float v[6][2] = {{x0, y0}, {x1, y0}, {x0, y1}, {x1, y0}, {x1, y1}, {x0, y1}};
      for (const auto& p : v) {
        g.positions.insert(g.positions.end(), {p[0], p[1], z});
        g.normals.insert(g.normals.end(), {p[0] * 0.5f, p[1] * 0.5f, 1.0f});
      }
    }
  return g;
}

struct Result {
  bool ok = false;
  double msPerDraw = 0;
  std::string error;
  float center[4] = {};
};

Result measure(vgpu::GLApi& gl, int w, int h, int draws, const std::string& vertex, const std::string& fragment,
               const Geometry& geo = {}) {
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
  GLenum mode = GL_TRIANGLE_STRIP;
  GLsizei count = 4;
  if (geo.positions.empty()) {
    gl.LegacyArrayPointer(GL_VERTEX_ARRAY, 2, GL_FLOAT, 0, quad);
  } else {
    gl.LegacyArrayPointer(GL_VERTEX_ARRAY, 3, GL_FLOAT, 0, geo.positions.data());
    gl.LegacyArrayPointer(GL_NORMAL_ARRAY, 3, GL_FLOAT, 0, geo.normals.data());
    gl.EnableClientState(GL_NORMAL_ARRAY);
    mode = GL_TRIANGLES;
    count = GLsizei(geo.positions.size() / 3);
  }
  gl.EnableClientState(GL_VERTEX_ARRAY);
  if (geo.depthTest) {
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);  // every draw passes where the first did
  }
  if (geo.texture) {
    const int size = 256;
    std::vector<unsigned char> texels(size_t(size) * size * 4);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        unsigned char* t = &texels[(size_t(y) * size + x) * 4];
        t[0] = (unsigned char)(x ^ y);
        t[1] = (unsigned char)(x * 3);
        t[2] = ((x / 16 + y / 16) & 1) ? 255 : 40;
        t[3] = 255;
      }
    GLuint tex = gl.GenTexture();
    gl.BindTexture(GL_TEXTURE_2D, tex);
    gl.TexImage(GL_TEXTURE_2D, 0, GL_RGBA8, size, size, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    gl.GenerateMipmap(GL_TEXTURE_2D);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    if (GLint l = gl.GetUniformLocation(prog, "t"); l >= 0) {
      const GLint unit = 0;
      gl.Uniformiv(l, 1, 1, &unit);
    }
  }
  gl.ClearColor(0, 0, 0, 1);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.DrawArrays(mode, 0, count);  // warm-up: compiles and caches what a first draw needs
  gl.Finish();
  auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < draws; ++i) gl.DrawArrays(mode, 0, count);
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

struct Scene {
  std::string name, what;
  int w, h;
  std::string vertex, fragment;
  Geometry geo;
};

int main(int argc, char** argv) {
  int w = 0, h = 0, draws = 0, threads = 0;
  std::string only, vertex, fragment, custom;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--size" && i + 1 < argc && std::sscanf(argv[i + 1], "%dx%d", &w, &h) == 2) ++i;
    else if (a == "--draws" && i + 1 < argc) draws = std::atoi(argv[++i]);
    else if (a == "--threads" && i + 1 < argc) threads = std::atoi(argv[++i]);
    else if (a == "--scene" && i + 1 < argc) only = argv[++i];
    else if ((a == "--frag" || a == "--vert") && i + 1 < argc) {
      std::string path = argv[++i];
      if (!readFile(path, a == "--frag" ? &fragment : &vertex)) {
        std::fprintf(stderr, "draw_speed: cannot read %s\n", path.c_str());
        return 2;
      }
      custom = path;
    } else {
      std::fprintf(stderr,
                   "usage: draw_speed [--scene phong|flat|triangles|texture] [--size WxH] [--draws N] [--threads T]"
                   " [--frag F] [--vert V]\n");
      return 2;
    }
  }
  if (w < 0 || h < 0 || draws < 0 || (w == 0) != (h == 0)) {
    std::fprintf(stderr, "draw_speed: size and draw count must be positive\n");
    return 2;
  }
  std::vector<Scene> scenes;
  if (!custom.empty()) {
    scenes.push_back({"custom", custom, 1024, 1024, vertex.empty() ? kVertex : vertex,
                      fragment.empty() ? lightingShader("  if (c.r < -1.0) discard;\n") : fragment, {}});
  } else {
    scenes.push_back({"phong", "per-pixel 3-light Phong with a discard", 1024, 1024, kVertex,
                      lightingShader("  if (c.r < -1.0) discard;\n"), {}});
    scenes.push_back({"flat", "constant colour", 1024, 1024, kVertex, kFlat, {}});
    scenes.push_back({"triangles", "20,000 triangles lit per vertex, depth test", 512, 512, kLitVertex, kLitFragment,
                      triangleGrid()});
    Geometry tex;
    tex.texture = true;
    scenes.push_back({"texture", "4 bilinear mipmapped samples per pixel", 1024, 1024, kTexVertex, kTexFragment, tex});
    if (!only.empty()) {
      std::erase_if(scenes, [&](const Scene& s) { return s.name != only; });
      if (scenes.empty()) {
        std::fprintf(stderr, "draw_speed: no scene named '%s'\n", only.c_str());
        return 2;
      }
    }
  }
  vgpu::ContextOptions options;
  options.threads = threads;
  auto ours = vgpu::createContext(options);
  std::string why;
  auto mesa = vgpu::createMesaContext(&why);
  if (!mesa) std::printf("mesa: unavailable (%s)\n", why.c_str());
  else std::printf("mesa: %s\n", mesa->deviceName().c_str());
  std::printf("%-10s %-46s %9s %9s %7s\n", "scene", "", "vgpu ms", "mesa ms", "ratio");
  for (const Scene& sc : scenes) {
    int sw = w ? w : sc.w, sh = h ? h : sc.h;
    int n = draws ? draws : (sc.name == "flat" ? 100 : 20);
    Result a = measure(*ours, sw, sh, n, sc.vertex, sc.fragment, sc.geo);
    if (!a.ok) {
      std::fprintf(stderr, "vgpu: %s: %s\n", sc.name.c_str(), a.error.c_str());
      return 1;
    }
    char label[96];
    std::snprintf(label, sizeof label, "%s, %dx%d, %d draws", sc.what.c_str(), sw, sh, n);
    if (!mesa) {
      std::printf("%-10s %-46s %9.2f %9s %7s\n", sc.name.c_str(), label, a.msPerDraw, "-", "-");
      continue;
    }
    Result b = measure(*mesa, sw, sh, n, sc.vertex, sc.fragment, sc.geo);
    if (!b.ok) {
      std::fprintf(stderr, "mesa: %s: %s\n", sc.name.c_str(), b.error.c_str());
      return 1;
    }
    std::printf("%-10s %-46s %9.2f %9.2f %7.2f\n", sc.name.c_str(), label, a.msPerDraw, b.msPerDraw,
                a.msPerDraw / b.msPerDraw);
    std::printf("%-10s centre pixel: vgpu (%.4f %.4f %.4f)  mesa (%.4f %.4f %.4f)\n", "", a.center[0], a.center[1],
                a.center[2], b.center[0], b.center[1], b.center[2]);
  }
  return 0;
}
