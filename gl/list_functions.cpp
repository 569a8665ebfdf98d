// vgpu_gl_functions [--missing]: the GL functions of the library's table, one a line; with
// --missing only those it does not implement yet (gl/update_readme.sh puts them in the README).
#include <cstdio>
#include <cstring>

#include "vgpu/gl.h"

int main(int argc, char** argv) {
  const bool missing = argc > 1 && std::strcmp(argv[1], "--missing") == 0;
  if (argc > 2 || (argc == 2 && !missing)) {
    std::fprintf(stderr, "usage: vgpu_gl_functions [--missing]\n");
    return 2;
  }
  for (const std::string& name : vgpu::gl::functionNames())
    if (!missing || !vgpu::gl::implemented(name.c_str())) std::printf("%s\n", name.c_str());
  return 0;
}
