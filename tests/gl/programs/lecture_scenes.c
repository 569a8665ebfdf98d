/* The lecture's scenes drawn by a plain OSMesa program: spheres lit by a directional, a point
 * and a spot light with materials, flat and Gouraud shading from the fixed function, normals as
 * colours and per-pixel lighting from GLSL programs, one scene per tile of the image.
 * Built against <GL/osmesa.h>; runs unchanged on Mesa's libOSMesa and on vgpu's.
 *
 * usage: lecture_scenes OUT.png     (prints GL_RENDERER on stderr) */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glext.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { TILE = 128, COLS = 4, ROWS = 2, W = TILE * COLS, H = TILE * ROWS };
enum { SLICES = 24, STACKS = 16 };
#include "osmesa_program.h"

static GLfloat sphereVertices[(SLICES + 1) * (STACKS + 1) * 3];
static GLuint sphereIndices[SLICES * STACKS * 6];

static void makeSphere(void) {
  int i = 0, k = 0;
  for (int st = 0; st <= STACKS; ++st) {
    double phi = M_PI * st / STACKS;
    for (int sl = 0; sl <= SLICES; ++sl) {
      double theta = 2 * M_PI * sl / SLICES;
      sphereVertices[i++] = (GLfloat)(sin(phi) * cos(theta));
      sphereVertices[i++] = (GLfloat)(cos(phi));
      sphereVertices[i++] = (GLfloat)(sin(phi) * sin(theta));
    }
  }
  for (int st = 0; st < STACKS; ++st)
    for (int sl = 0; sl < SLICES; ++sl) {
      GLuint a = st * (SLICES + 1) + sl, b = a + SLICES + 1;
      sphereIndices[k++] = a, sphereIndices[k++] = b, sphereIndices[k++] = a + 1;
      sphereIndices[k++] = a + 1, sphereIndices[k++] = b, sphereIndices[k++] = b + 1;
    }
}

/* A unit sphere: positions double as normals. */
static void drawSphere(void) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, sphereVertices);
  glNormalPointer(GL_FLOAT, 0, sphereVertices);
  glDrawElements(GL_TRIANGLES, SLICES * STACKS * 6, GL_UNSIGNED_INT, sphereIndices);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

/* A floor quad from a vertex buffer object: position and normal interleaved. */
static GLuint floorBuffer;
static void drawFloor(void) {
  glBindBuffer(GL_ARRAY_BUFFER, floorBuffer);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 6 * sizeof(GLfloat), (const void*)0);
  glNormalPointer(GL_FLOAT, 6 * sizeof(GLfloat), (const void*)(3 * sizeof(GLfloat)));
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

static void tile(int col, int row) {
  glViewport(col * TILE, (ROWS - 1 - row) * TILE, TILE, TILE);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, -0.2f, -4.0f);
  glRotatef(20, 1, 0, 0);
}

static void material(float r, float g, float b, float shininess) {
  GLfloat diffuse[] = {r, g, b, 1}, ambient[] = {r * 0.2f, g * 0.2f, b * 0.2f, 1};
  GLfloat specular[] = {0.8f, 0.8f, 0.8f, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
}

static void light(GLenum kind) {
  GLfloat white[] = {1, 1, 1, 1}, black[] = {0, 0, 0, 1};
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightfv(GL_LIGHT0, GL_AMBIENT, black);
  if (kind == 0) { /* directional, from the upper left front */
    GLfloat dir[] = {-1, 1, 1, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
  } else if (kind == 1) { /* point, with attenuation */
    GLfloat pos[] = {1.2f, 1.5f, 1.5f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.5f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.2f);
  } else { /* spot, aimed at the sphere from above */
    GLfloat pos[] = {0, 3, 1, 1}, dir[] = {0, -3, -1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 18.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8.0f);
  }
}

static void unlight(void) {
  glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0);
  glDisable(GL_LIGHT0);
  glDisable(GL_LIGHTING);
}

static const char* normalsVS =
    "#version 110\n"
    "varying vec3 n;\n"
    "void main() { n = gl_Normal; gl_Position = ftransform(); }\n";
static const char* normalsFS =
    "#version 110\n"
    "varying vec3 n;\n"
    "void main() { gl_FragColor = vec4(normalize(n) * 0.5 + 0.5, 1.0); }\n";
static const char* phongVS =
    "#version 120\n"
    "varying vec3 n, p;\n"
    "void main() {\n"
    "  n = gl_NormalMatrix * gl_Normal;\n"
    "  p = vec3(gl_ModelViewMatrix * gl_Vertex);\n"
    "  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;\n"
    "}\n";
static const char* phongFS =
    "#version 120\n"
    "varying vec3 n, p;\n"
    "uniform vec3 lightPos;\n"
    "uniform vec3 color;\n"
    "void main() {\n"
    "  vec3 N = normalize(n), L = normalize(lightPos - p), V = normalize(-p);\n"
    "  vec3 R = reflect(-L, N);\n"
    "  float d = max(dot(N, L), 0.0);\n"
    "  float s = d > 0.0 ? pow(max(dot(R, V), 0.0), 32.0) : 0.0;\n"
    "  gl_FragColor = vec4(color * (0.1 + d) + vec3(s), 1.0);\n"
    "}\n";

int main(int argc, char** argv) {
  const char* out = outputPath(argc, argv);
  if (!out) return 2;
  OSMesaContext ctx;
  unsigned char* buffer = startContext(&ctx, 0);
  if (!buffer) return 1;
  makeSphere();
  static const GLfloat floorQuad[] = {-2, -1, -2, 0, 1, 0, -2, -1, 2, 0, 1, 0,
                                      2, -1, -2, 0, 1, 0, 2, -1, 2, 0, 1, 0};
  glGenBuffers(1, &floorBuffer);
  glBindBuffer(GL_ARRAY_BUFFER, floorBuffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof floorQuad, floorQuad, GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);

  glClearColor(0.1f, 0.1f, 0.15f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);

  /* Row 0: the three lights (Gouraud), then a flat-shaded sphere. */
  for (int kind = 0; kind < 3; ++kind) {
    tile(kind, 0);
    light(kind);
    material(0.9f, 0.4f, 0.2f, 40);
    drawSphere();
    material(0.5f, 0.6f, 0.5f, 5);
    drawFloor();
    unlight();
  }
  tile(3, 0);
  light(0);
  glShadeModel(GL_FLAT);
  material(0.3f, 0.5f, 0.9f, 20);
  drawSphere();
  glShadeModel(GL_SMOOTH);
  unlight();

  /* Row 1: normals as colours, per-pixel Phong, two materials side by side, a blended sphere. */
  GLuint normals = linkProgram(normalsVS, normalsFS), phong = linkProgram(phongVS, phongFS);
  tile(0, 1);
  glUseProgram(normals);
  drawSphere();
  tile(1, 1);
  glUseProgram(phong);
  glUniform3f(glGetUniformLocation(phong, "lightPos"), 2, 2, 2);
  glUniform3f(glGetUniformLocation(phong, "color"), 0.2f, 0.7f, 0.3f);
  drawSphere();
  glUseProgram(0);
  tile(2, 1);
  light(0);
  glPushMatrix();
  glTranslatef(-0.55f, 0, 0);
  glScalef(0.5f, 0.5f, 0.5f);
  material(0.8f, 0.8f, 0.1f, 100);
  drawSphere();
  glPopMatrix();
  glPushMatrix();
  glTranslatef(0.55f, 0, 0);
  glScalef(0.5f, 0.5f, 0.5f);
  material(0.2f, 0.2f, 0.8f, 2);
  drawSphere();
  glPopMatrix();
  unlight();
  tile(3, 1);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(normals);
  drawSphere();
  glUseProgram(0);
  glDisable(GL_BLEND);

  return finish(ctx, buffer, out);
}
