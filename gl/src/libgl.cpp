// libGL.so.1: the same GL symbols as libOSMesa.so.8, each forwarding through libOSMesa's entry
// point table, so a library linked with libGL.so.1 (libGLU) and a program linked with
// libOSMesa.so.8 share one engine and one current context.
#include <GL/gl.h>
#include <GL/glext.h>

extern "C" void (*const vgpu_gl_entry_points[])();

namespace {

enum Index {
#define VGPU_GL_FUNCTION(ret, name, params, args) kIndex_##name,
#define VGPU_GL_ALIAS(ret, name, params, args, target) VGPU_GL_FUNCTION(ret, name, params, args)
#include "gl_table.inc"
#undef VGPU_GL_FUNCTION
#undef VGPU_GL_ALIAS
};

}  // namespace

#define VGPU_GL_FUNCTION(ret, name, params, args)                                   \
  extern "C" GLAPI ret GLAPIENTRY name params {                                     \
    using Fn = ret(*) params;                                                       \
    return reinterpret_cast<Fn>(vgpu_gl_entry_points[kIndex_##name]) args;          \
  }
#define VGPU_GL_ALIAS(ret, name, params, args, target) VGPU_GL_FUNCTION(ret, name, params, args)
#include "gl_table.inc"
