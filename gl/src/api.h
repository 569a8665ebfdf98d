// What an implementation file of the library's GL functions needs: the GL types, a declaration
// of every vgpu_gl* function of gl_table.inc (so a definition with another signature is a
// compile error), and the current context's device. See gl_table.inc for how to add one.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <vgpu/device.h>

#include <mutex>

// Marks the definition of a table function (C linkage: one symbol per name).
#define VGPU_GL_IMPL extern "C"

#define VGPU_GL_FUNCTION(ret, name, params, args) extern "C" ret vgpu_##name params;
#define VGPU_GL_ALIAS(ret, name, params, args, target) extern "C" ret vgpu_##name params;
#include "gl_table.inc"
#undef VGPU_GL_FUNCTION
#undef VGPU_GL_ALIAS

// The same functions as the program calls them: an exception becomes a GL error.
#define VGPU_GL_FUNCTION(ret, name, params, args) extern "C" ret vgpu_guarded_##name params;
#define VGPU_GL_ALIAS(ret, name, params, args, target) extern "C" ret vgpu_guarded_##name params;
#include "gl_table.inc"
#undef VGPU_GL_FUNCTION
#undef VGPU_GL_ALIAS

namespace vgpu::ctx {
class Context;
}

namespace vgpu::gl {

struct Context;

// The calling thread's current context, or null.
Context* current();
// The device of the calling thread's current context, or null (a GL call with no current
// context then does nothing, as with Mesa).
GLApi* device();
// The same device as vgpu's Context (device/src/context/context.h), for the GL 2.1
// compatibility calls beyond GLApi (immediate mode, display lists, ...); null with no context.
ctx::Context* vgpuContext();
// A zero of type T (null pointer, 0, or nothing for void): the return of a call that fails.
template <class T>
T zero() {
  return T();
}

// Records `error` in the current context unless an error is already pending.
void recordError(GLenum error);

// The mutex of the current context's share group (null with no context): each GL call holds it,
// so that contexts sharing objects in several threads never touch them at once.
std::recursive_mutex* currentObjectsMutex();

}  // namespace vgpu::gl
