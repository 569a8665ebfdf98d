// vgpu's GL library layer (libOSMesa.so.8, libGL.so.1) as seen from C++ inside the project:
// its table of GL entry points by name.
#pragma once

#include <string>
#include <vector>

namespace vgpu::gl {

using Proc = void (*)();

// The entry point called `name` ("glDrawArrays", "glCreateShaderObjectARB", "OSMesaMakeCurrent"),
// or null when the library has no such function. The pointer calls vgpu's implementation.
Proc lookup(const char* name);

// Whether the library implements `name` (false: the call records GL_INVALID_OPERATION).
// An alias is implemented when it or its target is.
bool implemented(const char* name);

// Every GL function of the table, sorted by name.
std::vector<std::string> functionNames();

}  // namespace vgpu::gl
