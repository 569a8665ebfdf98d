// The GL libraries a trace replays on: Mesa's libOSMesa.so.8 by dlopen, vgpu's own library
// (library_vgpu.cpp).
#include <vgpu/replay.h>

#include <dlfcn.h>

#include <cstring>

namespace vgpu::replay {

std::unique_ptr<Library> openVgpuLibrary();

std::unique_ptr<Library> openLibrary(const std::string& name, std::string* error) {
  if (name == "vgpu") return openVgpuLibrary();
  if (name == "mesa") {
    // RTLD_LOCAL: Mesa's GL symbols stay out of this process's namespace; every call goes
    // through the pointers OSMesaGetProcAddress gives.
    void* handle = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      *error = std::string("mesa: cannot load libOSMesa.so.8 (Debian package libosmesa6): ") + dlerror();
      return nullptr;
    }
    using GetProc = Proc (*)(const char*);
    auto getProc = reinterpret_cast<GetProc>(dlsym(handle, "OSMesaGetProcAddress"));
    if (!getProc) {
      *error = "mesa: libOSMesa.so.8 has no OSMesaGetProcAddress";
      dlclose(handle);
      return nullptr;
    }
    auto lib = std::make_unique<Library>();
    lib->name = "mesa";
    lib->handle = std::shared_ptr<void>(handle, [](void* h) { dlclose(h); });
    lib->lookup = [handle, getProc](const char* fn) -> Proc {
      if (void* p = dlsym(handle, fn)) return reinterpret_cast<Proc>(p);
      return getProc(fn);
    };
    lib->implemented = [lookup = lib->lookup](const char* fn) { return lookup(fn) != nullptr; };
    return lib;
  }
  *error = "unknown backend '" + name + "' (vgpu or mesa)";
  return nullptr;
}

}  // namespace vgpu::replay
