// The table by name: vgpu::gl::lookup, implemented, functionNames (OSMesaGetProcAddress uses
// lookup for the GL functions).
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>

#include "api.h"
#include "vgpu/gl.h"

#define VGPU_GL_FUNCTION(ret, name, params, args) extern "C" ret vgpu_default_##name params;
#define VGPU_GL_ALIAS(ret, name, params, args, target) extern "C" ret vgpu_default_##name params;
#include "gl_table.inc"
#undef VGPU_GL_FUNCTION
#undef VGPU_GL_ALIAS

namespace {

// An exception never leaves a GL call into the program: it becomes a GL error.
void failed(const char* name, const std::exception* e) {
  if (e && dynamic_cast<const std::bad_alloc*>(e)) return vgpu::gl::recordError(GL_OUT_OF_MEMORY);
  std::fprintf(stderr, "vgpu: internal error in %s: %s\n", name, e ? e->what() : "unknown exception");
  vgpu::gl::recordError(GL_INVALID_OPERATION);
}

}  // namespace

// The entry points the program calls (the exported symbols, OSMesaGetProcAddress, lookup).
#define VGPU_GL_FUNCTION(ret, name, params, args)                                   \
  extern "C" ret vgpu_guarded_##name params {                                       \
    std::unique_lock<std::recursive_mutex> objects;                                 \
    if (std::recursive_mutex* m = vgpu::gl::currentObjectsMutex()) objects = std::unique_lock(*m); \
    try {                                         \
      return vgpu_##name args;                    \
    } catch (const std::exception& e) {           \
      failed(#name, &e);                          \
    } catch (...) {                               \
      failed(#name, nullptr);                     \
    }                                             \
    return vgpu::gl::zero<ret>();                 \
  }
#define VGPU_GL_ALIAS(ret, name, params, args, target) VGPU_GL_FUNCTION(ret, name, params, args)
#include "gl_table.inc"
#undef VGPU_GL_FUNCTION
#undef VGPU_GL_ALIAS

namespace vgpu::gl {
namespace {

struct Row {
  const char* name;
  Proc proc;           // guarded entry point
  Proc implementation; // vgpu_gl*: an implementation or the default
  Proc fallback;       // the default the row has when nobody implements it
  const char* target;  // alias rows: the command it is the same as
};

const Row kRows[] = {
#define VGPU_GL_FUNCTION(ret, name, params, args) \
  {#name, reinterpret_cast<Proc>(&vgpu_guarded_##name), reinterpret_cast<Proc>(&vgpu_##name), \
   reinterpret_cast<Proc>(&vgpu_default_##name), nullptr},
#define VGPU_GL_ALIAS(ret, name, params, args, target) \
  {#name, reinterpret_cast<Proc>(&vgpu_guarded_##name), reinterpret_cast<Proc>(&vgpu_##name), \
   reinterpret_cast<Proc>(&vgpu_default_##name), #target},
#include "gl_table.inc"
#undef VGPU_GL_FUNCTION
#undef VGPU_GL_ALIAS
};

const Row* find(const char* name) {
  if (!name) return nullptr;
  auto less = [](const Row& r, const char* n) { return std::strcmp(r.name, n) < 0; };
  const Row* end = kRows + sizeof(kRows) / sizeof(kRows[0]);
  const Row* it = std::lower_bound(kRows, end, name, less);
  return it != end && std::strcmp(it->name, name) == 0 ? it : nullptr;
}

}  // namespace

Proc lookup(const char* name) {
  const Row* r = find(name);
  return r ? r->proc : nullptr;
}

bool implemented(const char* name) {
  const Row* r = find(name);
  if (!r) return false;
  if (r->implementation != r->fallback) return true;
  return r->target && implemented(r->target);
}

std::vector<std::string> functionNames() {
  std::vector<std::string> out;
  for (const Row& r : kRows) out.push_back(r.name);
  return out;
}

}  // namespace vgpu::gl
