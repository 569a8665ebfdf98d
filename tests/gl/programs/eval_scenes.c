/* Evaluators and pixel maps as OpenGL 1.x programs use them: Bezier curves from glMap1 drawn by
 * glEvalMesh1 (lines and points) and by glEvalCoord1 inside a display list, a rational curve, a
 * lit Bezier surface from glMap2 with GL_AUTO_NORMAL drawn by glEvalMesh2, a textured and
 * coloured surface, its wireframe and grid points, and the pixel maps: glDrawPixels of colour
 * indices through the I_TO_* maps, GL_MAP_COLOR's tables in glTexImage2D and glReadPixels,
 * S_TO_S in a stencil glReadPixels: one scene per tile of the image. (Mesa 22's llvmpipe
 * ignores the index arithmetic and S_TO_S in glDrawPixels and looks up B_TO_B and A_TO_A
 * wrongly there, so the program does not use those.)
 * Built against <GL/osmesa.h>; runs unchanged on Mesa's libOSMesa and on vgpu's.
 *
 * usage: eval_scenes OUT.png     (prints GL_RENDERER on stderr) */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glext.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum { TILE = 128, COLS = 4, ROWS = 2, W = TILE * COLS, H = TILE * ROWS };
#include "osmesa_program.h"

static void tile(int col, int row, int perspective) { tileView(col * TILE, row * TILE, TILE, perspective); }

/* A 4 x 4 bicubic patch: a hill over [-0.8, 0.8]^2 with a dip at one corner. */
static GLfloat patch[4][4][3];
static void makePatch(void) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      patch[i][j][0] = -0.8f + 0.533f * (float)i;
      patch[i][j][1] = -0.8f + 0.533f * (float)j;
      patch[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 0.9f : (i == 0 && j == 0) ? -0.6f : 0.0f;
    }
}

int main(int argc, char** argv) {
  const char* out = outputPath(argc, argv);
  if (!out) return 2;
  OSMesaContext ctx;
  unsigned char* buffer = startContext(&ctx, 0);
  if (!buffer) return 1;
  glClearColor(0.1f, 0.1f, 0.14f, 1);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  makePatch();

  /* Tile 0,0: two cubic Bezier curves by glEvalMesh1 (GL_LINE), coloured by a MAP1_COLOR_4
   * map, and the second one's points by glEvalMesh1 (GL_POINT). */
  tile(0, 0, 0);
  const GLfloat curve[4][3] = {{-0.9f, -0.8f, 0}, {-0.4f, 0.9f, 0}, {0.4f, -0.9f, 0}, {0.9f, 0.8f, 0}};
  const GLfloat curveColors[3][4] = {{1, 0.2f, 0.2f, 1}, {0.2f, 1, 0.2f, 1}, {0.3f, 0.4f, 1, 1}};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &curve[0][0]);
  glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 3, &curveColors[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP1_COLOR_4);
  glLineWidth(2);
  glMapGrid1f(40, 0, 1);
  glEvalMesh1(GL_LINE, 0, 40);
  glLineWidth(1);
  glTranslatef(0, 0.15f, 0);
  glScalef(0.8f, -0.6f, 1);
  glPointSize(3);
  glMapGrid1d(12, 0.0, 1.0);
  glEvalMesh1(GL_POINT, 0, 12);
  glPointSize(1);
  glDisable(GL_MAP1_COLOR_4);

  /* Tile 1,0: a curve by glEvalCoord1f between glBegin and glEnd, compiled into a display list
   * and called twice with different current colours (the evaluated vertices take the current
   * colour), and a rational quadratic (MAP1_VERTEX_4): a quarter circle from glMap1d. */
  tile(1, 0, 0);
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i <= 30; ++i) glEvalCoord1f((GLfloat)i / 30.0f);
  glEnd();
  glEndList();
  glColor3f(1, 0.8f, 0.2f);
  glCallList(list);
  glTranslatef(0, -0.3f, 0);
  glColor3f(0.2f, 0.9f, 1);
  glCallList(list);
  glLoadIdentity();
  const double w = sqrt(0.5);
  const GLdouble arc[3][4] = {{0.7, 0, 0, 1}, {0.7 * w, 0.7 * w, 0, w}, {0, 0.7, 0, 1}};
  glMap1d(GL_MAP1_VERTEX_4, 0, 1, 4, 3, &arc[0][0]);
  glEnable(GL_MAP1_VERTEX_4);
  glColor3f(1, 1, 1);
  glMapGrid1f(24, 0, 1);
  glEvalMesh1(GL_LINE, 0, 24);
  glDisable(GL_MAP1_VERTEX_4);
  glDisable(GL_MAP1_VERTEX_3);
  glDeleteLists(list, 1);

  /* Tile 2,0: the lit patch, normals by GL_AUTO_NORMAL, filled by glEvalMesh2. */
  tile(2, 0, 1);
  const GLfloat lightPos[] = {1, 2, 3, 0}, diffuse[] = {0.9f, 0.6f, 0.3f, 1}, specular[] = {0.6f, 0.6f, 0.6f, 1};
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, lightPos);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30);
  glTranslatef(0, 0, -2.6f);
  glRotatef(-55, 1, 0, 0);
  glRotatef(25, 0, 0, 1);
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, &patch[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glMapGrid2f(16, 0, 1, 16, 0, 1);
  glEvalMesh2(GL_FILL, 0, 16, 0, 16);

  /* Tile 3,0: the same patch under a rational map (MAP2_VERTEX_4, weights on the middle row),
   * lit, its normals from the projected surface, part of the grid only. */
  tile(3, 0, 1);
  GLfloat rational[4][4][4];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const float wt = (j == 1 || j == 2) ? 2.0f : 1.0f;
      for (int c = 0; c < 3; ++c) rational[i][j][c] = patch[i][j][c] * wt;
      rational[i][j][3] = wt;
    }
  glTranslatef(0, 0, -2.6f);
  glRotatef(-60, 1, 0, 0);
  glRotatef(-30, 0, 0, 1);
  glMap2f(GL_MAP2_VERTEX_4, 0, 1, 16, 4, 0, 1, 4, 4, &rational[0][0][0]);
  glEnable(GL_MAP2_VERTEX_4);
  glMapGrid2d(20, 0.0, 1.0, 20, 0.0, 1.0);
  glEvalMesh2(GL_FILL, 2, 18, 0, 20);
  glDisable(GL_MAP2_VERTEX_4);
  glDisable(GL_AUTO_NORMAL);
  glDisable(GL_LIGHTING);

  /* Tile 0,1: the patch textured (MAP2_TEXTURE_COORD_2 over a checker) and coloured
   * (MAP2_COLOR_4), inside glPushAttrib(GL_EVAL_BIT) that puts the enables back. */
  tile(0, 1, 1);
  GLubyte checker[8][8][3];
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const GLubyte v = ((x ^ y) & 1) ? 255 : 60;
      checker[y][x][0] = v, checker[y][x][1] = v, checker[y][x][2] = v;
    }
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  const GLfloat texCorners[2][2][2] = {{{0, 0}, {0, 1}}, {{1, 0}, {1, 1}}};
  const GLfloat colorCorners[2][2][4] = {{{1, 0.3f, 0.3f, 1}, {0.3f, 1, 0.3f, 1}}, {{0.3f, 0.3f, 1, 1}, {1, 1, 0.3f, 1}}};
  glPushAttrib(GL_EVAL_BIT);
  glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 4, 2, 0, 1, 2, 2, &texCorners[0][0][0]);
  glMap2f(GL_MAP2_COLOR_4, 0, 1, 8, 2, 0, 1, 4, 2, &colorCorners[0][0][0]);
  glEnable(GL_MAP2_TEXTURE_COORD_2);
  glEnable(GL_MAP2_COLOR_4);
  glTranslatef(0, 0, -2.6f);
  glRotatef(-50, 1, 0, 0);
  glMapGrid2f(12, 0, 1, 12, 0, 1);
  glEvalMesh2(GL_FILL, 0, 12, 0, 12);
  glPopAttrib();
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(1, &tex);

  /* Tile 1,1: the patch's wireframe (glEvalMesh2 GL_LINE) and its grid points by glEvalPoint2,
   * the colour map still defined but disabled by the glPopAttrib above. */
  tile(1, 1, 1);
  glTranslatef(0, 0, -2.6f);
  glRotatef(-50, 1, 0, 0);
  glRotatef(20, 0, 0, 1);
  glColor3f(0.5f, 0.9f, 0.6f);
  glMapGrid2f(8, 0, 1, 8, 0, 1);
  glEvalMesh2(GL_LINE, 0, 8, 0, 8);
  glColor3f(1, 0.4f, 0.4f);
  glPointSize(3);
  glBegin(GL_POINTS);
  for (int j = 0; j <= 8; j += 2)
    for (int i = 0; i <= 8; i += 2) glEvalPoint2(i, j);
  glEnd();
  glPointSize(1);
  glDisable(GL_MAP2_VERTEX_3);
  glDisable(GL_DEPTH_TEST);

  /* Tile 2,1: a gradient through GL_MAP_COLOR (red inverted, green in four steps, blue in two,
   * alpha halved) into a texture by glTexImage2D, drawn on a quad; and glDrawPixels of colour
   * indices through the I_TO_R/G/B/A maps. */
  GLubyte gradient[32][32][4];
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      gradient[y][x][0] = (GLubyte)(x * 8), gradient[y][x][1] = (GLubyte)(y * 8);
      gradient[y][x][2] = (GLubyte)(255 - x * 4), gradient[y][x][3] = 255;
    }
  GLfloat invert[256], steps[4] = {0, 0.33f, 0.66f, 1}, twoBlue[2] = {0.2f, 0.9f}, half[2] = {0.5f, 0.5f};
  for (int i = 0; i < 256; ++i) invert[i] = 1.0f - (float)i / 255.0f;
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, invert);
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 4, steps);
  glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, twoBlue);
  glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 2, half);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  GLuint mapped;
  glGenTextures(1, &mapped);
  glBindTexture(GL_TEXTURE_2D, mapped);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, gradient);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  tile(2, 1, 0);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0); glVertex2f(-0.875f, -0.875f);
  glTexCoord2f(1, 0); glVertex2f(-0.125f, -0.875f);
  glTexCoord2f(1, 1); glVertex2f(-0.125f, -0.125f);
  glTexCoord2f(0, 1); glVertex2f(-0.875f, -0.125f);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(1, &mapped);
  const GLushort toRed[4] = {0, 65535, 20000, 65535}, toGreen[4] = {0, 30000, 65535, 65535};
  const GLuint toBlue[4] = {0xffffffffu, 0, 0x80000000u, 0xffffffffu}, toAlpha[4] = {0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu};
  glPixelMapusv(GL_PIXEL_MAP_I_TO_R, 4, toRed);
  glPixelMapusv(GL_PIXEL_MAP_I_TO_G, 4, toGreen);
  glPixelMapuiv(GL_PIXEL_MAP_I_TO_B, 4, toBlue);
  glPixelMapuiv(GL_PIXEL_MAP_I_TO_A, 4, toAlpha);
  GLubyte indices[16][16];
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) indices[y][x] = (GLubyte)((x / 4 + y / 4) % 4 + 4 * (x % 2));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glWindowPos2i(2 * TILE + 70, TILE + 64);
  glPixelZoom(3, 3);
  glDrawPixels(16, 16, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, indices);
  glPixelZoom(1, 1);

  /* Tile 3,1: glReadPixels through the maps: the texture's quad read back with GL_MAP_COLOR
   * (mapped a second time) and drawn again; stencil indices drawn, read back through S_TO_S
   * (GL_MAP_STENCIL) and drawn as luminance. */
  static GLubyte readBack[24][24][4];
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(2 * TILE + 12, TILE + 12, 24, 24, GL_RGBA, GL_UNSIGNED_BYTE, readBack);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glWindowPos2i(3 * TILE + 8, TILE + 8);
  glPixelZoom(2, 2);
  glDrawPixels(24, 24, GL_RGBA, GL_UNSIGNED_BYTE, readBack);
  glPixelZoom(1, 1);
  GLubyte stencilRows[32][32];
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) stencilRows[y][x] = (GLubyte)((x / 4 + y / 8) % 8);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glWindowPos2i(3 * TILE + 64, TILE + 64);
  glDrawPixels(32, 32, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencilRows);
  const GLuint sToS[8] = {255, 0, 255, 128, 0, 255, 64, 0};
  glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 8, sToS);
  glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
  GLubyte mappedStencil[32][32];
  glReadPixels(3 * TILE + 64, TILE + 64, 32, 32, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, mappedStencil);
  glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
  glWindowPos2i(3 * TILE + 60, TILE + 60);
  glPixelZoom(2, 2);
  glDrawPixels(32, 32, GL_LUMINANCE, GL_UNSIGNED_BYTE, mappedStencil);
  glPixelZoom(1, 1);

  return finish(ctx, buffer, out);
}
