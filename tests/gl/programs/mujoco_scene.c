/* MuJoCo's renderer on an OSMesa context, as MuJoCo's users render without a GPU: load a model,
 * mjr_makeContext, mjr_render, mjr_readPixels, write a PNG. Runs unchanged on Mesa's libOSMesa
 * and on vgpu's.
 *
 * usage: mujoco_scene MODEL.xml [--offsamples N] [--frames N] OUT.png   (prints GL_RENDERER on
 * stderr; --offsamples replaces the model's multisample count of the offscreen buffer, 4 by
 * default; with --frames, renders N frames and prints the time per frame) */
#include <GL/osmesa.h>
#include <mujoco/mujoco.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

enum { W = 320, H = 240 };
#include "osmesa_program.h"

int main(int argc, char** argv) {
  int frames = 0, offsamples = -1;
  while (argc >= 5 && (strcmp(argv[2], "--frames") == 0 || strcmp(argv[2], "--offsamples") == 0)) {
    *(strcmp(argv[2], "--frames") == 0 ? &frames : &offsamples) = atoi(argv[3]);
    for (int i = 2; i + 2 < argc; ++i) argv[i] = argv[i + 2];
    argc -= 2;
  }
  if (argc != 3) {
    fprintf(stderr, "usage: %s MODEL.xml [--offsamples N] [--frames N] OUT.png\n", argv[0]);
    return 2;
  }
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  static unsigned char buffer[W * H * 4];
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
    fprintf(stderr, "no OSMesa context\n");
    return 1;
  }
  fprintf(stderr, "GL_RENDERER: %s\n", (const char*)glGetString(GL_RENDERER));
  char error[1000] = "";
  mjModel* m = mj_loadXML(argv[1], NULL, error, sizeof error);
  if (!m) {
    fprintf(stderr, "%s: %s\n", argv[1], error);
    return 1;
  }
  if (offsamples >= 0) m->vis.quality.offsamples = offsamples;
  fprintf(stderr, "offsamples: %d\n", m->vis.quality.offsamples);
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  mjvCamera cam;
  mjvOption opt;
  mjvScene scn;
  mjrContext con;
  mjv_defaultCamera(&cam);
  mjv_defaultOption(&opt);
  mjv_defaultScene(&scn);
  mjr_defaultContext(&con);
  cam.lookat[0] = 0, cam.lookat[1] = 0, cam.lookat[2] = 0.2;
  cam.distance = 3.0, cam.azimuth = 60, cam.elevation = -25;
  mjv_makeScene(m, &scn, 1000);
  mjr_makeContext(m, &con, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  mjrRect viewport = {0, 0, W, H};
  mjv_updateScene(m, d, &opt, NULL, &cam, mjCAT_ALL, &scn);
  mjr_render(viewport, &scn, &con);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, "vgpu", "MuJoCo", &con);
  if (frames > 0) {
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (int i = 0; i < frames; ++i) {
      mjv_updateScene(m, d, &opt, NULL, &cam, mjCAT_ALL, &scn);
      mjr_render(viewport, &scn, &con);
    }
    glFinish();
    clock_gettime(CLOCK_MONOTONIC, &t1);
    printf("%.3f ms/frame\n", ((t1.tv_sec - t0.tv_sec) * 1e3 + (t1.tv_nsec - t0.tv_nsec) / 1e6) / frames);
    mjr_render(viewport, &scn, &con);
  }
  static unsigned char rgb[W * H * 3];
  mjr_readPixels(rgb, NULL, viewport, &con);
  GLenum err = glGetError();
  if (err) fprintf(stderr, "GL error 0x%x\n", err);
  int ok = writePng(argv[2], rgb, 3);
  mjr_freeContext(&con);
  mjv_freeScene(&scn);
  mj_deleteData(d);
  mj_deleteModel(m);
  OSMesaDestroyContext(ctx);
  return ok && !err ? 0 : 1;
}
