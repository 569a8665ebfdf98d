#include "gl_enums.h"

#include <algorithm>
#include <cstdio>
#include <iterator>

namespace vgpu::shader_test {
namespace {

struct Entry {
  std::string_view name;
  GLenum value;
};

// Sorted by name (the generator writes them so), which lets lookups bisect.
constexpr Entry kEnums[] = {
#include "gl_enums.inc"
};

}  // namespace

bool glEnumFromName(std::string_view name, GLenum* value) {
  auto it = std::lower_bound(std::begin(kEnums), std::end(kEnums), name,
                             [](const Entry& e, std::string_view n) { return e.name < n; });
  if (it == std::end(kEnums) || it->name != name) return false;
  *value = it->value;
  return true;
}

std::string glEnumName(GLenum value) {
  for (const Entry& e : kEnums)
    if (e.value == value && e.name.find("_BIT") == std::string_view::npos) return std::string(e.name);
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", value);
  return buf;
}

}  // namespace vgpu::shader_test
