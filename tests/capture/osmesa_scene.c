/* An OSMesa program as users write them: a 64x64 context, a lit, depth-tested scene in
 * immediate mode and a display list, read back and written as a binary PPM (argv[1]). */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char** argv) {
  enum { W = 64, H = 64 };
  static unsigned char buffer[W * H * 4];
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
    fprintf(stderr, "no OSMesa context\n");
    return 1;
  }
  GLfloat light[4] = {0.0f, 0.0f, 1.0f, 0.0f};
  GLfloat red[4] = {0.9f, 0.1f, 0.1f, 1.0f};
  glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex3f(-0.8f, -0.8f, 0.0f);
  glVertex3f(0.8f, -0.8f, 0.0f);
  glVertex3f(0.0f, 0.8f, 0.0f);
  glEnd();
  glEndList();
  glCallList(list);
  glDisable(GL_LIGHTING);
  glColor3f(0.2f, 0.9f, 0.2f);
  glRectf(-0.9f, 0.5f, -0.5f, 0.9f);
  glFinish();
  if (argc > 1) {
    FILE* f = fopen(argv[1], "wb");
    if (!f) return 1;
    fprintf(f, "P6\n%d %d\n255\n", W, H);
    for (int y = H - 1; y >= 0; --y)
      for (int x = 0; x < W; ++x) fwrite(&buffer[(y * W + x) * 4], 1, 3, f);
    fclose(f);
  }
  OSMesaDestroyContext(ctx);
  return 0;
}
