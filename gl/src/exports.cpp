// The exported GL symbols of libOSMesa.so.8: each calls the table's function (guarded: an
// exception becomes a GL error). Also the
// one table libGL.so.1's forwarders call through, so that both libraries reach one engine.
#include "api.h"

#define VGPU_GL_FUNCTION(ret, name, params, args) \
  extern "C" GLAPI ret GLAPIENTRY name params { return vgpu_guarded_##name args; }
#define VGPU_GL_ALIAS(ret, name, params, args, target) VGPU_GL_FUNCTION(ret, name, params, args)
#include "gl_table.inc"
#undef VGPU_GL_FUNCTION
#undef VGPU_GL_ALIAS

// In the order of gl_table.inc's rows (libGL.so.1 is built from the same table).
extern "C" GLAPI void (*const vgpu_gl_entry_points[])() = {
#define VGPU_GL_FUNCTION(ret, name, params, args) reinterpret_cast<void (*)()>(&vgpu_guarded_##name),
#define VGPU_GL_ALIAS(ret, name, params, args, target) VGPU_GL_FUNCTION(ret, name, params, args)
#include "gl_table.inc"
#undef VGPU_GL_FUNCTION
#undef VGPU_GL_ALIAS
};
