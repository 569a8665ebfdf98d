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

#include "soak_util.h"

namespace {

void draw(int thread, int frames, int every) {
  vgpu::ContextOptions o;
  o.threads = 1;
  auto gl = vgpu::createContext(o);
  gl->createFramebuffer(32, 32);
  GLuint vs = gl->CreateShader(GL_VERTEX_SHADER), fs = gl->CreateShader(GL_FRAGMENT_SHADER);
  gl->ShaderSource(vs, {soak::kVertex});
  gl->ShaderSource(fs, {soak::kFragment});
  gl->CompileShader(vs);
  gl->CompileShader(fs);
  GLuint prog = gl->CreateProgram();
  gl->AttachShader(prog, vs);
  gl->AttachShader(prog, fs);
  gl->LinkProgram(prog);
  GLint linked = 0;
  gl->GetProgramiv(prog, GL_LINK_STATUS, &linked);
  if (!linked) return soak::fail(thread, 0, "link: " + gl->GetProgramInfoLog(prog));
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
    // A new texture each frame, deleted at the end of the frame.
    GLuint t = gl->GenTexture();
    gl->BindTexture(GL_TEXTURE_2D, t);
    const std::vector<uint8_t> texels = soak::texels(frame);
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
    soak::check(thread, frame, px);
    if (GLenum e = gl->GetError()) soak::fail(thread, frame, "GL error " + std::to_string(e));
    for (const std::string& m : gl->takeDeviceMessages()) soak::fail(thread, frame, m);
    soak::report(thread, frame, frames, every);
  }
}

}  // namespace

int main(int argc, char** argv) { return soak::run(argc, argv, "device_soak", draw); }
