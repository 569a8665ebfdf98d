/* sRGB textures (GL 2.1, from EXT_texture_sRGB) as programs use them: an sRGB colour texture
 * magnified LINEAR and modulated by the vertex colour, a luminance one through a GLSL sampler,
 * a minified mipmapped one (glGenerateMipmap) drawn in perspective, and an sRGB texture
 * rendered into through a framebuffer object and then sampled (the framebuffer stores the
 * bytes as they are, the sampler converts them): one scene per tile of the image.
 * Built against <GL/osmesa.h>; runs unchanged on Mesa's libOSMesa and on vgpu's.
 *
 * usage: srgb_scenes OUT.png     (prints GL_RENDERER on stderr) */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>

enum { TILE = 64, COLS = 4, ROWS = 1, W = TILE * COLS, H = TILE * ROWS };
#include "osmesa_program.h"

static void tile(int col, int perspective) { tileView(col * TILE, 0, TILE, perspective); }

static void quad(float z0, float z1) {
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex3f(-0.8f, -0.8f, z0);
  glTexCoord2f(1, 0);
  glVertex3f(0.8f, -0.8f, z0);
  glTexCoord2f(1, 1);
  glVertex3f(0.8f, 0.8f, z1);
  glTexCoord2f(0, 1);
  glVertex3f(-0.8f, 0.8f, z1);
  glEnd();
}

static GLuint texture(GLenum internal, int w, int h, GLenum format, const unsigned char* texels, GLenum filter) {
  GLuint t;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexImage2D(GL_TEXTURE_2D, 0, (GLint)internal, w, h, 0, format, GL_UNSIGNED_BYTE, texels);
  return t;
}

int main(int argc, char** argv) {
  const char* out = outputPath(argc, argv);
  if (!out) return 2;
  OSMesaContext ctx;
  unsigned char* buffer = startContext(&ctx, 0);
  if (!buffer) return 1;
  glClearColor(0.1f, 0.1f, 0.14f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

  /* Tile 0: a 4 x 4 GL_SRGB8_ALPHA8 texture of strong colours, magnified LINEAR (the conversion
   * comes before filtering) and modulated by the colour of each corner, blended by its alpha. */
  tile(0, 0);
  static const unsigned char colours[4][4][4] = {
      {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}},
      {{0, 255, 255, 255}, {255, 0, 255, 200}, {128, 128, 128, 255}, {30, 60, 90, 255}},
      {{250, 200, 150, 255}, {10, 20, 30, 255}, {255, 255, 255, 128}, {64, 0, 192, 255}},
      {{0, 0, 0, 255}, {192, 192, 64, 255}, {100, 150, 200, 255}, {255, 128, 0, 255}}};
  GLuint t0 = texture(GL_SRGB8_ALPHA8, 4, 4, GL_RGBA, &colours[0][0][0], GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBegin(GL_QUADS);
  glColor3f(1, 1, 1);
  glTexCoord2f(0, 0);
  glVertex2f(-0.9f, -0.9f);
  glColor3f(1, 0.8f, 0.6f);
  glTexCoord2f(1, 0);
  glVertex2f(0.9f, -0.9f);
  glColor3f(0.7f, 1, 1);
  glTexCoord2f(1, 1);
  glVertex2f(0.9f, 0.9f);
  glColor3f(1, 1, 0.8f);
  glTexCoord2f(0, 1);
  glVertex2f(-0.9f, 0.9f);
  glEnd();
  glDisable(GL_BLEND);
  glDisable(GL_TEXTURE_2D);

  /* Tile 1: an 8 x 8 GL_SLUMINANCE8 ramp through a GLSL sampler, tinted by the shader. */
  tile(1, 0);
  unsigned char ramp[8 * 8];
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) ramp[y * 8 + x] = (unsigned char)(x * 32 + y * 4);
  GLuint t1 = texture(GL_SLUMINANCE8, 8, 8, GL_LUMINANCE, ramp, GL_NEAREST);
  const char* vs = "void main() { gl_TexCoord[0] = gl_MultiTexCoord0; gl_Position = ftransform(); }";
  const char* fs =
      "uniform sampler2D ramp;\n"
      "void main() { float l = texture2D(ramp, gl_TexCoord[0].st).r; gl_FragColor = vec4(l, l * 0.8, 1.0 - l, 1.0); }";
  GLuint program = linkProgram(vs, fs);
  glUseProgram(program);
  glUniform1i(glGetUniformLocation(program, "ramp"), 0);
  quad(0, 0);
  glUseProgram(0);

  /* Tile 2: a 32 x 32 GL_SRGB8 checker with its mipmaps (glGenerateMipmap averages the linear
   * values), minified NEAREST_MIPMAP_NEAREST on a plane going away. */
  tile(2, 1);
  static unsigned char checker[32][32][3];
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const int on = ((x / 2) + (y / 2)) & 1;
      checker[y][x][0] = (unsigned char)(on ? 255 : 20);
      checker[y][x][1] = (unsigned char)(on ? 230 : 60);
      checker[y][x][2] = (unsigned char)(on ? 40 : 200);
    }
  GLuint t2 = texture(GL_SRGB8, 32, 32, GL_RGB, &checker[0][0][0], GL_NEAREST_MIPMAP_NEAREST);
  glGenerateMipmap(GL_TEXTURE_2D);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glTranslatef(0, 0, -2.2f);
  glRotatef(-60, 1, 0, 0);
  glScalef(1.2f, 2.5f, 1);
  quad(0, 0);
  glDisable(GL_TEXTURE_2D);

  /* Tile 3: an sRGB texture rendered into through a framebuffer object (a shaded triangle on a
   * cleared background: the bytes are stored as they are), then sampled NEAREST onto a quad. */
  GLuint t3 = texture(GL_SRGB8_ALPHA8, 16, 16, GL_RGBA, NULL, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  GLuint fbo;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t3, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return fprintf(stderr, "the sRGB framebuffer is not complete\n"), 1;
  glViewport(0, 0, 16, 16);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0.5f, 0.25f, 0.75f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0.5f, 0);
  glVertex2f(-0.75f, -0.75f);
  glColor3f(0, 1, 0.5f);
  glVertex2f(0.75f, -0.75f);
  glColor3f(0.5f, 0, 1);
  glVertex2f(0, 0.75f);
  glEnd();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  tile(3, 0);
  glEnable(GL_TEXTURE_2D);
  quad(0, 0);
  glDisable(GL_TEXTURE_2D);

  glDeleteFramebuffers(1, &fbo);
  GLuint textures[4] = {t0, t1, t2, t3};
  glDeleteTextures(4, textures);
  glDeleteProgram(program);
  return finish(ctx, buffer, out);
}
