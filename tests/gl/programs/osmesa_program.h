/* What the OSMesa test programs share: a context of W x H RGBA pixels made current on a buffer
 * of the program's, GL_RENDERER on stderr (run_program.sh checks which library ran), and the
 * buffer written as a PNG (bottom row last). Each program defines W and H first. */
#include <GL/osmesa.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>

/* The usage check of a program whose one argument is OUT.png: its path, or null (and a message). */
static const char* outputPath(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s OUT.png\n", argv[0]);
    return NULL;
  }
  return argv[1];
}

/* A current context over a new buffer, or null (and a message). */
static unsigned char* startContext(OSMesaContext* ctx, GLint accumBits) {
  *ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, accumBits, NULL);
  unsigned char* buffer = (unsigned char*)malloc((size_t)W * H * 4);
  if (!*ctx || !buffer || !OSMesaMakeCurrent(*ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
    fprintf(stderr, "no OSMesa context\n");
    free(buffer);
    return NULL;
  }
  fprintf(stderr, "GL_RENDERER: %s\n", (const char*)glGetString(GL_RENDERER));
  return buffer;
}

/* The viewport of the size x size tile at (x, y) with a projection: perspective (a frustum of
 * half-width 0.5 at z = -1, to -10) or orthographic over [-1, 1]; the modelview identity. */
static inline void tileView(int x, int y, int size, int perspective) {
  glViewport(x, y, size, size);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (perspective)
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10);
  else
    glOrtho(-1, 1, -1, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

/* W x H pixels of `channels` bytes (4: RGBA, 3: RGB), bottom row first, as a PNG. */
static int writePng(const char* path, const unsigned char* pixels, int channels) {
  FILE* f = fopen(path, "wb");
  if (!f) return 0;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    fclose(f);
    return 0;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, W, H, 8, channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < H; ++y)
    png_write_row(png, (png_bytep)(pixels + (size_t)(H - 1 - y) * W * (size_t)channels));
  png_write_end(png, NULL);
  png_destroy_write_struct(&png, &info);
  fclose(f);
  return 1;
}

#ifdef GL_GLEXT_PROTOTYPES
/* A GLSL program from the two sources; a link failure prints its log and exits 1 (for the
 * programs that define GL_GLEXT_PROTOTYPES, as the GL 2.0 entry points need). */
static inline GLuint linkProgram(const char* vs, const char* fs) {
  GLuint v = glCreateShader(GL_VERTEX_SHADER), f = glCreateShader(GL_FRAGMENT_SHADER), p = glCreateProgram();
  GLint ok = 0;
  char log[2048];
  glShaderSource(v, 1, &vs, NULL);
  glShaderSource(f, 1, &fs, NULL);
  glCompileShader(v);
  glCompileShader(f);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    glGetProgramInfoLog(p, sizeof log, NULL, log);
    fprintf(stderr, "link failed: %s\n", log);
    exit(1);
  }
  glDeleteShader(v);
  glDeleteShader(f);
  return p;
}
#endif

/* glFinish, the GL error check, the PNG and the context's end: the program's exit status. */
static int finish(OSMesaContext ctx, unsigned char* buffer, const char* path) {
  glFinish();
  GLenum err = glGetError();
  if (err != GL_NO_ERROR) fprintf(stderr, "GL error 0x%x\n", err);
  if (!writePng(path, buffer, 4)) {
    fprintf(stderr, "cannot write %s\n", path);
    return 1;
  }
  OSMesaDestroyContext(ctx);
  free(buffer);
  return err == GL_NO_ERROR ? 0 : 1;
}
