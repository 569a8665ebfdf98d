// The default of every table function nobody has implemented: it records GL_INVALID_OPERATION
// and says once on stderr which function it was. Each default is a weak symbol, replaced at
// link time by a vgpu_gl* definition in gl/src/api/. An alias row's default calls its target.
#include <atomic>
#include <cstdio>

#include "api.h"

// A default ignores its arguments.
#pragma GCC diagnostic ignored "-Wunused-parameter"

namespace {

void unimplemented(const char* name, std::atomic<bool>& said) {
  if (!said.exchange(true)) std::fprintf(stderr, "vgpu: %s is not implemented (GL_INVALID_OPERATION)\n", name);
  vgpu::gl::recordError(GL_INVALID_OPERATION);
}

}  // namespace

#define VGPU_GL_FUNCTION(ret, name, params, args)        \
  extern "C" ret vgpu_default_##name params {            \
    static std::atomic<bool> said{false};                \
    unimplemented(#name, said);                          \
    return vgpu::gl::zero<ret>();                        \
  }                                                      \
  extern "C" __attribute__((weak, alias("vgpu_default_" #name))) ret vgpu_##name params;
#define VGPU_GL_ALIAS(ret, name, params, args, target) \
  extern "C" ret vgpu_default_##name params { return (ret)vgpu_##target args; } \
  extern "C" __attribute__((weak, alias("vgpu_default_" #name))) ret vgpu_##name params;
#include "gl_table.inc"
