// GL enum names, as the shader_test format spells them (GL_TRIANGLES, GL_LIGHT0 ...).
#pragma once

#include <string>
#include <string_view>

#include "vgpu/shader_test.h"

namespace vgpu::shader_test {

// Looks a GL_* name up; false when the name is not a GL enum.
bool glEnumFromName(std::string_view name, GLenum* value);
// glEnumName (vgpu/shader_test.h) names values.

}  // namespace vgpu::shader_test
