/* Pixel buffer objects as OpenGL 2.1 programs use them: a rendered tile read into a pack buffer
 * and drawn back from it as an unpack buffer, a texture uploaded from a buffer the program wrote
 * through glMapBuffer, a sub-image and the texture read back into a buffer and drawn from it,
 * a bitmap and a polygon stipple from a buffer, and a display list that took its pixels from a
 * buffer when it was compiled (the buffer changes afterwards): one scene per tile of the image.
 * Built against <GL/osmesa.h>; runs unchanged on Mesa's libOSMesa and on vgpu's.
 *
 * usage: pixel_buffer_scenes OUT.png     (prints GL_RENDERER on stderr) */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glext.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { TILE = 64, COLS = 4, ROWS = 2, W = TILE * COLS, H = TILE * ROWS };
#include "osmesa_program.h"

static void tile(int col, int row) { tileView(col * TILE, row * TILE, TILE, 0); }
static const void* at(uintptr_t offset) { return (const void*)offset; }
static void* atMutable(uintptr_t offset) { return (void*)offset; }

/* A quad over the tile with one colour a corner. */
static void shadedQuad(void) {
  glBegin(GL_QUADS);
  glColor3f(1, 0.2f, 0.1f);
  glVertex2f(-0.9f, -0.9f);
  glColor3f(0.1f, 0.9f, 0.3f);
  glVertex2f(0.9f, -0.7f);
  glColor3f(0.2f, 0.3f, 1);
  glVertex2f(0.7f, 0.9f);
  glColor3f(1, 1, 0.2f);
  glVertex2f(-0.8f, 0.6f);
  glEnd();
}

static void texturedQuad(void) {
  glEnable(GL_TEXTURE_2D);
  glColor3f(1, 1, 1);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(-0.8f, -0.8f);
  glTexCoord2f(1, 0);
  glVertex2f(0.8f, -0.8f);
  glTexCoord2f(1, 1);
  glVertex2f(0.8f, 0.8f);
  glTexCoord2f(0, 1);
  glVertex2f(-0.8f, 0.8f);
  glEnd();
  glDisable(GL_TEXTURE_2D);
}

int main(int argc, char** argv) {
  const char* out = outputPath(argc, argv);
  if (!out) return 2;
  OSMesaContext ctx;
  unsigned char* buffer = startContext(&ctx, 0);
  if (!buffer) return 1;
  glClearColor(0.1f, 0.1f, 0.14f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  GLuint buffers[6];
  glGenBuffers(6, buffers);

  /* Tile 0,0: a shaded quad, read into a pack buffer at offset 64 with rows padded to 8 bytes
   * (RGB at alignment 8); tile 1,0: the same bytes drawn back from the buffer bound as the
   * unpack buffer, with the same store, upside down (zoom 1, -1). */
  tile(0, 0);
  shadedQuad();
  glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers[0]);
  glBufferData(GL_PIXEL_PACK_BUFFER, 64 + TILE * TILE * 3 + TILE, NULL, GL_STREAM_COPY);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glReadPixels(0, 0, TILE, TILE, GL_RGB, GL_UNSIGNED_BYTE, atMutable(64));
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffers[0]);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glWindowPos2i(TILE, TILE);
  glPixelZoom(1, -1);
  glDrawPixels(TILE, TILE, GL_RGB, GL_UNSIGNED_BYTE, at(64));
  glPixelZoom(1, 1);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

  /* Tile 2,0: a 16 x 16 texture the program wrote through glMapBuffer, uploaded from the
   * buffer at offset 16 (a null pointer would be offset 0), drawn NEAREST. */
  tile(2, 0);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffers[1]);
  glBufferData(GL_PIXEL_UNPACK_BUFFER, 16 + 16 * 16 * 4, NULL, GL_STREAM_DRAW);
  unsigned char* texels = (unsigned char*)glMapBuffer(GL_PIXEL_UNPACK_BUFFER, GL_WRITE_ONLY);
  if (!texels) return fprintf(stderr, "glMapBuffer failed\n"), 1;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      unsigned char* t = texels + 16 + (y * 16 + x) * 4;
      const int odd = (x / 4 + y / 4) & 1;
      t[0] = (unsigned char)(odd ? 240 : 16 * x);
      t[1] = (unsigned char)(odd ? 200 : 16 * y);
      t[2] = (unsigned char)(odd ? 40 : 128);
      t[3] = 255;
    }
  glUnmapBuffer(GL_PIXEL_UNPACK_BUFFER);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, at(16));
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  texturedQuad();

  /* Tile 3,0: a 6 x 5 sub-image from another buffer (GL_UNPACK_ROW_LENGTH 8, skips of 1 row
   * and 2 pixels), then the whole level read into a pack buffer by glGetTexImage and drawn
   * from it, zoomed. */
  unsigned char sub[8 * 6 * 4];
  for (int i = 0; i < 8 * 6; ++i) {
    sub[i * 4] = (unsigned char)(30 + 4 * i);
    sub[i * 4 + 1] = 20;
    sub[i * 4 + 2] = (unsigned char)(250 - 5 * i);
    sub[i * 4 + 3] = 255;
  }
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffers[2]);
  glBufferData(GL_PIXEL_UNPACK_BUFFER, sizeof sub, sub, GL_STATIC_DRAW);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 8);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 5, 7, 6, 5, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers[3]);
  glBufferData(GL_PIXEL_PACK_BUFFER, 16 * 16 * 4, NULL, GL_STREAM_READ);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_BGRA, GL_UNSIGNED_BYTE, NULL);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffers[3]);
  glWindowPos2i(3 * TILE + 8, 8);
  glPixelZoom(3, 3);
  glDrawPixels(16, 16, GL_BGRA, GL_UNSIGNED_BYTE, NULL);
  glPixelZoom(1, 1);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);

  /* Tile 0,1: a 24 x 16 bitmap (an arrow) from a buffer, drawn three times in three colours. */
  unsigned char bits[4 + 3 * 16];
  memset(bits, 0, sizeof bits);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 24; ++x)
      if ((x >= 4 && x < 14 && y >= 6 && y < 10) || (x >= 14 && x - 14 < 8 - (y > 8 ? y - 8 : 8 - y)))
        bits[4 + y * 3 + x / 8] |= (unsigned char)(0x80 >> (x % 8));
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffers[4]);
  glBufferData(GL_PIXEL_UNPACK_BUFFER, sizeof bits, bits, GL_STATIC_DRAW);
  glWindowPos2i(6, TILE + 6);
  const GLfloat arrowColors[3][3] = {{1, 0.4f, 0.3f}, {0.3f, 1, 0.4f}, {0.4f, 0.6f, 1}};
  for (int i = 0; i < 3; ++i) {
    glColor3fv(arrowColors[i]);
    glWindowPos2i(6 + 10 * i, TILE + 6 + 18 * i);
    glBitmap(24, 16, 0, 0, 0, 0, (const GLubyte*)at(4));
  }

  /* Tile 1,1: a polygon stipple (diagonal stripes) from the same kind of buffer, filling a
   * shaded triangle. */
  unsigned char stipple[8 + 128];
  memset(stipple, 0, sizeof stipple);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      if (((x + y) / 4) % 2 == 0) stipple[8 + y * 4 + x / 8] |= (unsigned char)(0x80 >> (x % 8));
  glBufferData(GL_PIXEL_UNPACK_BUFFER, sizeof stipple, stipple, GL_STATIC_DRAW);
  glPolygonStipple((const GLubyte*)at(8));
  glEnable(GL_POLYGON_STIPPLE);
  tile(1, 1);
  glBegin(GL_TRIANGLES);  /* colours linear over the triangle (a quad's split is the driver's) */
  glColor3f(1, 0.3f, 0.2f);
  glVertex2f(-0.9f, -0.9f);
  glColor3f(0.2f, 1, 0.4f);
  glVertex2f(0.9f, -0.8f);
  glColor3f(0.3f, 0.4f, 1);
  glVertex2f(0, 0.9f);
  glEnd();
  glDisable(GL_POLYGON_STIPPLE);

  /* Tile 2,1: a display list compiled with glDrawPixels and glTexImage2D from a buffer, which
   * is then overwritten: the list draws what the buffer held at compile time. */
  unsigned char block[32 * 32 * 4];
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      unsigned char* p = block + (y * 32 + x) * 4;
      p[0] = (unsigned char)(8 * x);
      p[1] = (unsigned char)(255 - 8 * y);
      p[2] = (unsigned char)((x ^ y) * 8);
      p[3] = 255;
    }
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffers[5]);
  glBufferData(GL_PIXEL_UNPACK_BUFFER, sizeof block, block, GL_STATIC_DRAW);
  GLuint listTex;
  glGenTextures(1, &listTex);
  glBindTexture(GL_TEXTURE_2D, listTex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glWindowPos2i(2 * TILE + 4, TILE + 28);
  glDrawPixels(32, 32, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  glEndList();
  memset(block, 0, sizeof block);
  glBufferSubData(GL_PIXEL_UNPACK_BUFFER, 0, sizeof block, block);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  glCallList(list);
  /* Tile 3,1: the list's texture, drawn LINEAR and scaled. */
  tile(3, 1);
  texturedQuad();

  glDeleteLists(list, 1);
  glDeleteTextures(1, &tex);
  glDeleteTextures(1, &listTex);
  glDeleteBuffers(6, buffers);
  return finish(ctx, buffer, out);
}
