/* Multisampling as a program uses it: a framebuffer object of 4-sample colour and depth-stencil
 * renderbuffers, drawn into and resolved by glBlitFramebuffer into the OSMesa buffer. One scene
 * per tile: edges at many angles (the sample positions and the resolve), interpenetrating
 * triangles (depth per sample), a stencil mask drawn with antialiased edges (stencil per sample),
 * alpha-to-coverage over an alpha ramp, glSampleCoverage with and without invert, blending at
 * edges, GL_MULTISAMPLE disabled, a GLSL shader that discards (run once per pixel), and lines of
 * widths 1 and 3 and points of size 5 (rectangles and squares covering samples).
 * Built against <GL/osmesa.h>; runs unchanged on Mesa's libOSMesa and on vgpu's.
 *
 * usage: msaa_scene OUT.png     (prints GL_RENDERER on stderr) */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glext.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum { TILE = 64, COLS = 5, ROWS = 2, W = TILE * COLS, H = TILE * ROWS };
#include "osmesa_program.h"

static void tile(int col, int row) {
  glViewport(col * TILE, row * TILE, TILE, TILE);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

/* Thin wedges around the centre: every edge angle crosses pixels at all coverages. */
static void wedges(int count) {
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < count; ++i) {
    double a0 = 2 * M_PI * i / count, a1 = 2 * M_PI * (i + 0.5) / count;
    glColor3f((float)(i % 3 == 0), (float)(i % 3 == 1), (float)(i % 3 == 2));
    glVertex2d(0.05 * cos(a0), 0.05 * sin(a0));
    glVertex2d(0.97 * cos(a0), 0.97 * sin(a0));
    glVertex2d(0.97 * cos(a1), 0.97 * sin(a1));
  }
  glEnd();
}

static void disk(double r, int sides) {
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(0, 0);
  for (int i = 0; i <= sides; ++i) glVertex2d(r * cos(2 * M_PI * i / sides), r * sin(2 * M_PI * i / sides));
  glEnd();
}

static GLuint discardProgram(void) {
  static const char* vs = "void main() { gl_Position = ftransform(); gl_TexCoord[0] = gl_MultiTexCoord0; }";
  static const char* fs =
      "void main() {\n"
      "  vec2 p = gl_TexCoord[0].xy * 6.0;\n"
      "  if (fract(p.x) + fract(p.y) > 1.2) discard;\n"
      "  gl_FragColor = vec4(gl_TexCoord[0].xy, 0.5, 1.0);\n"
      "}\n";
  return linkProgram(vs, fs);
}

int main(int argc, char** argv) {
  const char* out = outputPath(argc, argv);
  if (!out) return 2;
  OSMesaContext ctx;
  unsigned char* buffer = startContext(&ctx, 0);
  if (!buffer) return 1;

  GLint maxSamples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  GLuint fbo, rb[2];
  glGenFramebuffers(1, &fbo);
  glGenRenderbuffers(2, rb);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, W, H);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH24_STENCIL8, W, H);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  fprintf(stderr, "GL_MAX_SAMPLES %d, GL_SAMPLES %d\n", maxSamples, samples);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE || samples != 4) {
    fprintf(stderr, "no complete 4-sample framebuffer\n");
    return 1;
  }
  glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  /* 0: edges at every angle. */
  tile(0, 0);
  wedges(24);

  /* 1: two triangles through each other: the depth test decides per sample along the seam. */
  tile(1, 0);
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0.5f, 0);
  glVertex3f(-0.9f, -0.8f, -0.6f);
  glVertex3f(0.9f, -0.6f, 0.6f);
  glVertex3f(0.0f, 0.9f, 0.0f);
  glColor3f(0, 0.6f, 1);
  glVertex3f(-0.9f, 0.7f, 0.7f);
  glVertex3f(0.8f, 0.9f, -0.5f);
  glVertex3f(0.1f, -0.9f, 0.1f);
  glEnd();
  glDisable(GL_DEPTH_TEST);

  /* 2: a disk written to the stencil buffer only, then a quad where the stencil is 1. */
  tile(2, 0);
  glEnable(GL_STENCIL_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  disk(0.8, 7);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilFunc(GL_EQUAL, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glColor3f(1, 1, 0.3f);
  glRectf(-1, -1, 1, 1);
  glDisable(GL_STENCIL_TEST);

  /* 3: alpha-to-coverage over a ramp of alpha from 0 to 1 (and alpha-to-one in the top half). */
  tile(3, 0);
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glBegin(GL_QUADS);
  glColor4f(1, 1, 1, 0);
  glVertex2f(-1, -1);
  glColor4f(1, 1, 1, 1);
  glVertex2f(1, -1);
  glVertex2f(1, 0);
  glColor4f(1, 1, 1, 0);
  glVertex2f(-1, 0);
  glEnd();
  glEnable(GL_SAMPLE_ALPHA_TO_ONE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBegin(GL_QUADS);
  glColor4f(0.2f, 1, 0.4f, 0);
  glVertex2f(-1, 0);
  glColor4f(0.2f, 1, 0.4f, 1);
  glVertex2f(1, 0);
  glVertex2f(1, 1);
  glColor4f(0.2f, 1, 0.4f, 0);
  glVertex2f(-1, 1);
  glEnd();
  glDisable(GL_BLEND);
  glDisable(GL_SAMPLE_ALPHA_TO_ONE);
  glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);

  /* 4: glSampleCoverage: a quarter, a half, three quarters, and a half inverted. */
  tile(0, 1);
  glEnable(GL_SAMPLE_COVERAGE);
  static const float values[4] = {0.25f, 0.5f, 0.75f, 0.5f};
  for (int i = 0; i < 4; ++i) {
    glSampleCoverage(values[i], i == 3 ? GL_TRUE : GL_FALSE);
    glColor3f(1, 0.3f + 0.2f * (float)i, 0.2f);
    glRectf(-0.9f + 0.45f * (float)i, -0.9f, -0.5f + 0.45f * (float)i, 0.9f);
  }
  glSampleCoverage(1, GL_FALSE);
  glDisable(GL_SAMPLE_COVERAGE);

  /* 5: blended antialiased edges over a disk. */
  tile(1, 1);
  glColor3f(0.2f, 0.9f, 0.9f);
  disk(0.6, 5);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(1, 0.2f, 0.6f, 0.5f);
  glPushMatrix();
  glRotatef(17, 0, 0, 1);
  glRectf(-0.7f, -0.25f, 0.7f, 0.25f);
  glPopMatrix();
  glDisable(GL_BLEND);

  /* 6: GL_MULTISAMPLE disabled: the pixel centre decides for every sample. */
  tile(2, 1);
  glDisable(GL_MULTISAMPLE);
  wedges(9);
  glEnable(GL_MULTISAMPLE);

  /* 7: a GLSL shader that discards, run once per pixel on a rotated square. */
  tile(3, 1);
  GLuint program = discardProgram();
  glUseProgram(program);
  glRotatef(30, 0, 0, 1);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(-0.7f, -0.7f);
  glTexCoord2f(1, 0);
  glVertex2f(0.7f, -0.7f);
  glTexCoord2f(1, 1);
  glVertex2f(0.7f, 0.7f);
  glTexCoord2f(0, 1);
  glVertex2f(-0.7f, 0.7f);
  glEnd();
  glUseProgram(0);

  /* 8: lines of width 1 through the centre, and points of size 5 along a diagonal. */
  tile(4, 0);
  glColor3f(1, 1, 0.5f);
  glBegin(GL_LINES);
  for (int i = 0; i < 12; ++i) {
    double a = M_PI * i / 12;
    glVertex2d(0.9 * cos(a), 0.9 * sin(a));
    glVertex2d(-0.9 * cos(a), -0.9 * sin(a));
  }
  glEnd();
  glColor3f(1, 0.4f, 1);
  glPointSize(5);
  glBegin(GL_POINTS);
  for (int i = 0; i < 16; ++i) glVertex2d(-0.8 + 0.1 * i, -0.7 + 0.093 * i);
  glEnd();
  glPointSize(1);

  /* 9: lines of width 3. */
  tile(4, 1);
  glLineWidth(3);
  glBegin(GL_LINES);
  for (int i = 0; i < 6; ++i) {
    double a = M_PI * i / 6 + 0.1;
    glVertex2d(0.9 * cos(a), 0.9 * sin(a));
    glVertex2d(-0.9 * cos(a), -0.9 * sin(a));
  }
  glEnd();
  glLineWidth(1);

  /* The resolve into the OSMesa buffer. */
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo);
  glDeleteRenderbuffers(2, rb);
  return finish(ctx, buffer, out);
}
