// vgpu's own GL library, linked into this process: its table for the GL functions, its OSMesa
// functions for the contexts.
#include <vgpu/gl.h>
#include <vgpu/replay.h>

#include <GL/osmesa.h>

#include <cstring>

namespace vgpu::replay {

std::unique_ptr<Library> openVgpuLibrary() {
  auto lib = std::make_unique<Library>();
  lib->name = "vgpu";
  lib->lookup = [](const char* fn) -> Proc {
    if (!strcmp(fn, "OSMesaCreateContextExt")) return reinterpret_cast<Proc>(&OSMesaCreateContextExt);
    if (!strcmp(fn, "OSMesaMakeCurrent")) return reinterpret_cast<Proc>(&OSMesaMakeCurrent);
    if (!strcmp(fn, "OSMesaDestroyContext")) return reinterpret_cast<Proc>(&OSMesaDestroyContext);
    if (!strcmp(fn, "OSMesaPixelStore")) return reinterpret_cast<Proc>(&OSMesaPixelStore);
    return gl::lookup(fn);
  };
  lib->implemented = [](const char* fn) { return gl::implemented(fn); };
  return lib;
}

}  // namespace vgpu::replay
