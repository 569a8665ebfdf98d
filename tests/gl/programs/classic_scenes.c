/* OpenGL 1.x as the programs of its time draw: glBegin/glEnd with per-vertex colours, normals
 * and texture coordinates in every primitive mode, display lists (one compiled, called at three
 * places, and a set called through glListBase/glCallLists), glPushAttrib/glPopAttrib around
 * lighting, glRect, wireframe polygons, glRasterPos/glWindowPos with glBitmap text,
 * glDrawPixels zoomed, glCopyPixels, and linear fog: one scene per tile of the image.
 * Built against <GL/osmesa.h>; runs unchanged on Mesa's libOSMesa and on vgpu's.
 *
 * usage: classic_scenes OUT.png     (prints GL_RENDERER on stderr) */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glext.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum { TILE = 128, COLS = 4, ROWS = 2, W = TILE * COLS, H = TILE * ROWS };
#include "osmesa_program.h"

static void tile(int col, int row, int perspective) { tileView(col * TILE, row * TILE, TILE, perspective); }

/* A lit prism around the y axis: quad strip sides with a normal per column, fan caps. */
static void prism(int sides) {
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= sides; ++i) {
    double a = 2 * M_PI * i / sides;
    glNormal3d(cos(a), 0, sin(a));
    glVertex3d(0.3 * cos(a), 0.35, 0.3 * sin(a));
    glVertex3d(0.3 * cos(a), -0.35, 0.3 * sin(a));
  }
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  glNormal3s(0, 1, 0);
  glVertex3f(0, 0.35f, 0);
  for (int i = sides; i >= 0; --i) {
    float a = (float)(2 * M_PI * i / sides);
    glVertex3f(0.3f * cosf(a), 0.35f, 0.3f * sinf(a));
  }
  glEnd();
}

/* An 8x8 glyph: a box with a cross, one byte a row, bottom row first. */
static const GLubyte glyph[8] = {0xff, 0xc3, 0xa5, 0x99, 0x99, 0xa5, 0xc3, 0xff};

int main(int argc, char** argv) {
  const char* out = outputPath(argc, argv);
  if (!out) return 2;
  OSMesaContext ctx;
  unsigned char* buffer = startContext(&ctx, 0);
  if (!buffer) return 1;
  glClearColor(0.12f, 0.12f, 0.16f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  /* Tile 0,0: smooth-shaded triangles and a flat-shaded quad, colours of four types. */
  tile(0, 0, 0);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.9f);
  glColor3ub(0, 255, 0); glVertex2f(0.1f, -0.9f);
  glColor3d(0, 0, 1); glVertex2f(-0.4f, 0.1f);
  glEnd();
  glShadeModel(GL_FLAT);
  glBegin(GL_QUADS);
  glColor4us(65535, 49151, 0, 65535);
  glVertex2i(0, 0); glVertex2f(0.9f, 0); glVertex2f(0.9f, 0.9f);
  glColor3b(127, 0, 127);
  glVertex2f(0, 0.9f);
  glEnd();
  glShadeModel(GL_SMOOTH);

  /* Tile 1,0: a display list of a lit prism, called at three places; the lighting state is
   * pushed and popped around it. */
  tile(1, 0, 1);
  GLuint prismList = glGenLists(1);
  glNewList(prismList, GL_COMPILE);
  prism(12);
  glEndList();
  glPushAttrib(GL_LIGHTING_BIT | GL_ENABLE_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_COLOR_MATERIAL);
  const GLfloat lightPos[] = {1, 2, 3, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, lightPos);
  glTranslatef(0, 0, -3);
  const float place[3][3] = {{-0.6f, 0.4f, 0}, {0.6f, 0.4f, -0.5f}, {0, -0.5f, 0.3f}};
  for (int i = 0; i < 3; ++i) {
    glPushMatrix();
    glTranslatef(place[i][0], place[i][1], place[i][2]);
    glRotatef(25.0f * (float)i + 20, 1, 0, 0);
    glColor3f(i == 0 ? 0.9f : 0.3f, i == 1 ? 0.9f : 0.3f, i == 2 ? 0.9f : 0.3f);
    glCallList(prismList);
    glPopMatrix();
  }
  glPopAttrib();
  if (glIsEnabled(GL_LIGHTING) || glIsEnabled(GL_DEPTH_TEST)) fprintf(stderr, "glPopAttrib left lighting on\n");

  /* Tile 2,0: lines, a line loop, a line strip and points. */
  tile(2, 0, 0);
  glBegin(GL_LINES);
  for (int i = 0; i < 8; ++i) {
    glColor3f(1, (float)i / 8, 0);
    glVertex2f(-0.9f, -0.9f + 0.1f * (float)i);
    glVertex2f(-0.1f, -0.5f + 0.1f * (float)i);
  }
  glEnd();
  glColor3f(0.3f, 0.8f, 1);
  glBegin(GL_LINE_LOOP);
  for (int i = 0; i < 5; ++i) glVertex2d(0.5 + 0.35 * cos(i * 4 * M_PI / 5), 0.5 + 0.35 * sin(i * 4 * M_PI / 5));
  glEnd();
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i <= 16; ++i) glVertex2f(-0.9f + 0.1f * (float)i, 0.6f + 0.2f * sinf((float)i));
  glEnd();
  glPointSize(3);
  glBegin(GL_POINTS);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      glColor3f((float)i / 5, (float)j / 5, 1);
      glVertex2f(0.15f + 0.13f * (float)i, -0.9f + 0.13f * (float)j);
    }
  glEnd();
  glPointSize(1);

  /* Tile 3,0: glRect with blending, a wireframe polygon, a triangle strip. */
  tile(3, 0, 0);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4ub(255, 64, 64, 160);
  glRectf(-0.8f, -0.8f, 0.3f, 0.3f);
  glColor4f(64 / 255.0f, 128 / 255.0f, 1, 0.5f);
  glRecti(-1, -1, 1, 0);
  glDisable(GL_BLEND);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor3f(1, 1, 0.4f);
  glBegin(GL_POLYGON);
  for (int i = 0; i < 6; ++i) glVertex2d(0.5 + 0.4 * cos(i * M_PI / 3), 0.5 + 0.4 * sin(i * M_PI / 3));
  glEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i < 8; ++i) {
    glColor3f(0.2f, (float)(i % 2), 0.6f);
    glVertex2f(-0.9f + 0.1f * (float)i, 0.45f + 0.3f * (float)(i % 2));
  }
  glEnd();

  /* Tile 0,1: a checker texture modulated by vertex colours, texture coordinates per vertex. */
  tile(0, 1, 1);
  GLubyte checker[16][16][3];
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      GLubyte v = ((x / 4 + y / 4) % 2) ? 255 : 40;
      checker[y][x][0] = v, checker[y][x][1] = v, checker[y][x][2] = (GLubyte)(255 - v / 2);
    }
  GLuint texture;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  glTranslatef(0, 0, -2);
  glRotatef(-60, 1, 0, 0);
  glBegin(GL_QUADS);
  glColor3f(1, 1, 1); glTexCoord2f(0, 0); glVertex3f(-0.8f, -0.8f, 0);
  glColor3f(1, 0.5f, 0.5f); glTexCoord2i(2, 0); glVertex3f(0.8f, -0.8f, 0);
  glColor3f(0.5f, 1, 0.5f); glTexCoord2d(2, 2); glVertex3f(0.8f, 0.8f, 0);
  glColor3f(0.5f, 0.5f, 1); glTexCoord2s(0, 2); glVertex3f(-0.8f, 0.8f, 0);
  glEnd();
  glDisable(GL_TEXTURE_2D);

  /* Tile 1,1: glBitmap text at raster positions (object and window coordinates). */
  tile(1, 1, 0);
  glColor3f(0.4f, 1, 0.4f);
  glRasterPos2f(-0.9f, 0.6f);
  for (int i = 0; i < 10; ++i) glBitmap(8, 8, 0, 0, 10, 0, glyph);
  glColor3f(1, 0.6f, 0.2f);
  glRasterPos3f(-0.9f, 0.0f, 0);
  for (int i = 0; i < 6; ++i) glBitmap(8, 8, 0, 0, 12, 4, glyph);
  glColor3f(0.6f, 0.6f, 1);
  glWindowPos2i(TILE + 10, TILE + 10);
  for (int i = 0; i < 8; ++i) glBitmap(8, 8, 0, 0, 13, 0, glyph);

  /* Tile 2,1: a gradient through glDrawPixels, zoomed, and a copy of it by glCopyPixels. */
  tile(2, 1, 0);
  GLubyte gradient[32][32][4];
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      gradient[y][x][0] = (GLubyte)(x * 8), gradient[y][x][1] = (GLubyte)(y * 8);
      gradient[y][x][2] = 128, gradient[y][x][3] = 255;
    }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glWindowPos2i(2 * TILE + 8, TILE + 8);
  glPixelZoom(2, 2);
  glDrawPixels(32, 32, GL_RGBA, GL_UNSIGNED_BYTE, gradient);
  glPixelZoom(1, 1);
  glWindowPos2i(2 * TILE + 80, TILE + 80);
  glCopyPixels(2 * TILE + 8, TILE + 8, 40, 40, GL_COLOR);

  /* Tile 3,1: quads receding into linear fog, each a list called through glCallLists. */
  tile(3, 1, 1);
  GLuint base = glGenLists(4);
  for (int i = 0; i < 4; ++i) {
    glNewList(base + (GLuint)i, GL_COMPILE);
    glColor3f(i % 2 ? 1.0f : 0.3f, 0.4f, i % 2 ? 0.3f : 1.0f);
    glBegin(GL_QUADS);
    glVertex3f(-0.5f, -0.5f, 0); glVertex3f(0.5f, -0.5f, 0); glVertex3f(0.5f, 0.5f, 0); glVertex3f(-0.5f, 0.5f, 0);
    glEnd();
    glTranslatef(0.35f, 0.2f, -1.5f);
    glEndList();
  }
  const GLfloat fogColor[] = {0.12f, 0.12f, 0.16f, 1};
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 1.5f);
  glFogf(GL_FOG_END, 7);
  glFogfv(GL_FOG_COLOR, fogColor);
  glTranslatef(-0.6f, -0.4f, -1.6f);
  const GLubyte order[4] = {0, 1, 2, 3};
  glListBase(base);
  glCallLists(4, GL_UNSIGNED_BYTE, order);
  glDisable(GL_FOG);
  glDeleteLists(base, 4);
  glDeleteLists(prismList, 1);

  return finish(ctx, buffer, out);
}
