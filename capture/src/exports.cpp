// The capturing library's exports: every function of the GL library's table (gl_table.inc) and
// the OSMesa API, each recording its call and forwarding it to vgpu's library.
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include "recorder.h"

#define VGPU_CAPTURE_EXPORT extern "C" __attribute__((visibility("default")))

#define VGPU_GL_FUNCTION(ret, name, params, args)                  \
  VGPU_CAPTURE_EXPORT ret name params {                             \
    static vgpu::capture::Function<ret params> vgpu_capture_fn_(#name, #params); \
    return vgpu_capture_fn_ args;                                   \
  }
#define VGPU_GL_ALIAS(ret, name, params, args, target) VGPU_GL_FUNCTION(ret, name, params, args)
#include "gl_table.inc"

VGPU_GL_FUNCTION(OSMesaContext, OSMesaCreateContext, (GLenum format, OSMesaContext sharelist), (format, sharelist))
VGPU_GL_FUNCTION(OSMesaContext, OSMesaCreateContextExt,
                 (GLenum format, GLint depthBits, GLint stencilBits, GLint accumBits, OSMesaContext sharelist),
                 (format, depthBits, stencilBits, accumBits, sharelist))
VGPU_GL_FUNCTION(OSMesaContext, OSMesaCreateContextAttribs, (const int* attribList, OSMesaContext sharelist),
                 (attribList, sharelist))
VGPU_GL_FUNCTION(void, OSMesaDestroyContext, (OSMesaContext ctx), (ctx))
VGPU_GL_FUNCTION(GLboolean, OSMesaMakeCurrent, (OSMesaContext ctx, void* buffer, GLenum type, GLsizei width, GLsizei height),
                 (ctx, buffer, type, width, height))
VGPU_GL_FUNCTION(OSMesaContext, OSMesaGetCurrentContext, (void), ())
VGPU_GL_FUNCTION(void, OSMesaPixelStore, (GLint pname, GLint value), (pname, value))
VGPU_GL_FUNCTION(void, OSMesaGetIntegerv, (GLint pname, GLint* value), (pname, value))
VGPU_GL_FUNCTION(GLboolean, OSMesaGetDepthBuffer,
                 (OSMesaContext c, GLint* width, GLint* height, GLint* bytesPerValue, void** buffer),
                 (c, width, height, bytesPerValue, buffer))
VGPU_GL_FUNCTION(GLboolean, OSMesaGetColorBuffer,
                 (OSMesaContext c, GLint* width, GLint* height, GLint* format, void** buffer),
                 (c, width, height, format, buffer))
VGPU_GL_FUNCTION(void, OSMesaColorClamp, (GLboolean enable), (enable))

// The program's own pointers must come back here, so that calls through them are recorded.
VGPU_CAPTURE_EXPORT OSMESAproc OSMesaGetProcAddress(const char* funcName) {
  if (!funcName) return nullptr;
  static void* self = [] {
    Dl_info info;
    return dladdr(reinterpret_cast<void*>(&OSMesaGetProcAddress), &info) ? dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD)
                                                                           : nullptr;
  }();
  void* p = self ? dlsym(self, funcName) : nullptr;
  if (p && vgpu::capture::real(funcName)) return reinterpret_cast<OSMESAproc>(p);
  return nullptr;
}
