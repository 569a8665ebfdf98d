// Soak of vgpu's device from many threads: each thread makes its own context (createContext),
// links one program and draws FRAMES frames (clear, uniforms, a triangle fan from a buffer, a
// texture, a read back of one pixel that is checked against the value computed by hand). The
// process's resident memory is printed every REPORT frames of thread 0, so a run shows whether
// memory stays flat. Exit status 1 when a pixel is wrong or a GL error is raised.
//   device_soak [THREADS] [FRAMES] [REPORT]      (defaults 8, 10000, 1000)
#define GL_GLEXT_PROTOTYPES 0
#include <GL/gl.h>
#include <GL/glext.h>
#include <vgpu/device.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace {

long residentMiB() {
  std::ifstream f("/proc/self/statm");
  long pages = 0, resident = 0;
  f >> pages >> resident;
  return resident * 4096 / (1 << 20);
}

const char* kVertex =
    "attribute vec2 pos;\n"
    "varying vec2 uv;\n"
    "void main() { uv = pos * 0.5 + 0.5; gl_Position = vec4(pos, 0.0, 1.0); }\n";
const char* kFragment =
    "uniform float level;\n"
    "uniform sampler2D tex;\n"
    "varying vec2 uv;\n"
    "void main() { gl_FragColor = vec4(level, texture2D(tex, uv).g, 0.25, 1.0); }\n";

std::atomic<int> failures{0};

void fail(int thread, int frame, const std::string& what) {
  if (failures.fetch_add(1) < 10) std::fprintf(stderr, "thread %d frame %d: %s\n", thread, frame, what.c_str());
}

void soak(int thread, int frames, int report) {
  vgpu::ContextOptions o;
  o.threads = 1;
  auto gl = vgpu::createContext(o);
  gl->createFramebuffer(32, 32);
  GLuint vs = gl->CreateShader(GL_VERTEX_SHADER), fs = gl->CreateShader(GL_FRAGMENT_SHADER);
  gl->ShaderSource(vs, {kVertex});
  gl->ShaderSource(fs, {kFragment});
  gl->CompileShader(vs);
  gl->CompileShader(fs);
  GLuint prog = gl->CreateProgram();
  gl->AttachShader(prog, vs);
  gl->AttachShader(prog, fs);
  gl->LinkProgram(prog);
  GLint linked = 0;
  gl->GetProgramiv(prog, GL_LINK_STATUS, &linked);
  if (!linked) return fail(thread, 0, "link: " + gl->GetProgramInfoLog(prog));
  gl->UseProgram(prog);
  const float quad[] = {-1, -1, 1, -1, 1, 1, -1, 1};
  GLuint buf = gl->GenBuffer();
  gl->BindBuffer(GL_ARRAY_BUFFER, buf);
  gl->BufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  GLint pos = gl->GetAttribLocation(prog, "pos");
  gl->VertexAttribPointer(GLuint(pos), 2, GL_FLOAT, 0, 0, nullptr);
  gl->EnableVertexAttribArray(GLuint(pos));
  GLint level = gl->GetUniformLocation(prog, "level"), tex = gl->GetUniformLocation(prog, "tex");
  const GLint unit = 0;
  gl->Uniformiv(tex, 1, 1, &unit);
  for (int frame = 0; frame < frames; ++frame) {
    // A new 4x4 texture each frame (green = frame % 2), deleted at the end of the frame.
    GLuint t = gl->GenTexture();
    gl->BindTexture(GL_TEXTURE_2D, t);
    std::vector<uint8_t> texels(4 * 4 * 4, 0);
    for (size_t i = 0; i < 16; ++i) texels[i * 4 + 1] = frame % 2 ? 255 : 0;
    gl->TexImage(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    const float l = float(frame % 256) / 255.0f;
    gl->Uniformfv(level, 1, 1, &l);
    gl->ClearColor(0, 0, 1, 1);
    gl->Clear(GL_COLOR_BUFFER_BIT);
    gl->DrawArrays(GL_TRIANGLE_FAN, 0, 4);
    uint8_t px[4] = {0, 0, 0, 0};
    gl->ReadPixels(thread % 32, frame % 32, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    gl->DeleteTexture(t);
    // By hand: red is frame % 256, green the texture's, blue 0.25 * 255 rounded, alpha 255.
    if (px[0] != frame % 256 || px[1] != (frame % 2 ? 255 : 0) || px[2] != 64 || px[3] != 255)
      fail(thread, frame, "pixel " + std::to_string(px[0]) + "," + std::to_string(px[1]) + "," +
                              std::to_string(px[2]) + "," + std::to_string(px[3]));
    if (GLenum e = gl->GetError()) fail(thread, frame, "GL error " + std::to_string(e));
    for (const std::string& m : gl->takeDeviceMessages()) fail(thread, frame, m);
    if (thread == 0 && (frame % report == 0 || frame == frames - 1)) {
      std::printf("frame %d: resident %ld MiB\n", frame, residentMiB());
      std::fflush(stdout);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int threads = argc > 1 ? std::atoi(argv[1]) : 8;
  const int frames = argc > 2 ? std::atoi(argv[2]) : 10000;
  const int report = argc > 3 ? std::max(1, std::atoi(argv[3])) : 1000;
  if (threads < 1 || frames < 1) {
    std::fprintf(stderr, "usage: device_soak [THREADS] [FRAMES] [REPORT]\n");
    return 2;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(soak, t, frames, report);
  for (auto& th : pool) th.join();
  std::printf("%d threads x %d frames: %d failures; resident %ld MiB at the end\n", threads, frames, failures.load(),
              residentMiB());
  return failures.load() ? 1 : 0;
}
