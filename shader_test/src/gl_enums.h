// GL enum names, as the shader_test format spells them (GL_TRIANGLES, GL_LIGHT0 ...).
#pragma once

#include <string>
#include <string_view>

#include "vgpu/device.h"

namespace vgpu::shader_test {

// Looks a GL_* name up; false when the name is not a GL enum.
bool glEnumFromName(std::string_view name, GLenum* value);
// A name for the value (the alphabetically first of equal ones), or its hex spelling.
std::string glEnumName(GLenum value);

}  // namespace vgpu::shader_test
