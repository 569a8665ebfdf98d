// Soak of the GL library through its C API, as a threaded program uses it: each thread makes its
// own OSMesa context, makes it current on its own buffer, and draws FRAMES frames with the same
// scene as device_soak (a program, a buffer, a new texture each frame, one pixel read back and
// checked by hand), then destroys the context; every fourth frame also compiles a display list
// of an immediate-mode quad and calls it. Resident memory every REPORT frames of thread 0.
//   gl_soak [THREADS] [FRAMES] [REPORT]      (defaults 8, 10000, 1000)
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glext.h>

#include "soak_util.h"

namespace {

void draw(int thread, int frames, int every) {
  std::vector<uint8_t> buffer(32 * 32 * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 32, 32))
    return soak::fail(thread, 0, "no OSMesa context");
  GLuint vs = glCreateShader(GL_VERTEX_SHADER), fs = glCreateShader(GL_FRAGMENT_SHADER);
  glShaderSource(vs, 1, &soak::kVertex, nullptr);
  glShaderSource(fs, 1, &soak::kFragment, nullptr);
  glCompileShader(vs);
  glCompileShader(fs);
  GLuint prog = glCreateProgram();
  glAttachShader(prog, vs);
  glAttachShader(prog, fs);
  glLinkProgram(prog);
  GLint linked = 0;
  glGetProgramiv(prog, GL_LINK_STATUS, &linked);
  if (!linked) return soak::fail(thread, 0, "link failed");
  const float quad[] = {-1, -1, 1, -1, 1, 1, -1, 1};
  GLuint buf = 0;
  glGenBuffers(1, &buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  const GLint pos = glGetAttribLocation(prog, "pos");
  glVertexAttribPointer(GLuint(pos), 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(GLuint(pos));
  const GLint level = glGetUniformLocation(prog, "level"), tex = glGetUniformLocation(prog, "tex");
  for (int frame = 0; frame < frames; ++frame) {
    glUseProgram(prog);
    glUniform1i(tex, 0);
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    const std::vector<uint8_t> texels = soak::texels(frame);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glUniform1f(level, float(frame % 256) / 255.0f);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    uint8_t px[4] = {0, 0, 0, 0};
    glReadPixels(thread % 32, frame % 32, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glDeleteTextures(1, &t);
    soak::check(thread, frame, px);
    if (frame % 4 == 0) {
      // A display list of an immediate-mode quad in the fixed function, drawn over one corner.
      glUseProgram(0);
      GLuint list = glGenLists(1);
      glNewList(list, GL_COMPILE);
      glColor3ub(255, 0, 255);
      glBegin(GL_QUADS);
      glVertex2f(-1, -1), glVertex2f(-0.5f, -1), glVertex2f(-0.5f, -0.5f), glVertex2f(-1, -0.5f);
      glEnd();
      glEndList();
      glCallList(list);
      glDeleteLists(list, 1);
      uint8_t corner[4] = {0, 0, 0, 0};
      glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, corner);
      if (corner[0] != 255 || corner[1] != 0 || corner[2] != 255) soak::fail(thread, frame, "display list quad");
    }
    if (GLenum e = glGetError()) soak::fail(thread, frame, "GL error " + std::to_string(e));
    soak::report(thread, frame, frames, every);
  }
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
}

}  // namespace

int main(int argc, char** argv) { return soak::run(argc, argv, "gl_soak", draw); }
