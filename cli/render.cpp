// vgpu render --frag F [--vert V] [--size WxH] [--uniform NAME=VALUE]... [--backend B] -o OUT.png
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "commands.h"
#include "vgpu/runtime.h"

namespace vgpu::cli {

int render(int argc, char** argv) {
  const char* usage =
      "usage: vgpu render --frag F.frag [--vert V.vert] [--size WxH] [--uniform NAME=VALUE]...\n"
      "                   [--backend vgpu|mesa] -o OUT.png\n"
      "  Draws one full-window rectangle with the fragment shader (default size 250x250). A VALUE is\n"
      "  one number per component: --uniform color=\"1 0.5 0 1\".\n";
  RenderOptions o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&](std::string* dst) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "vgpu render: %s needs a value\n", a.c_str());
        return false;
      }
      *dst = argv[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") {
      std::fputs(usage, stdout);
      return 0;
    } else if (a == "--frag") {
      if (!value(&o.fragmentPath)) return 2;
    } else if (a == "--vert") {
      if (!value(&o.vertexPath)) return 2;
    } else if (a == "-o" || a == "--output") {
      if (!value(&o.outputPath)) return 2;
    } else if (a == "--backend") {
      if (!value(&o.backend)) return 2;
    } else if (a == "--size") {
      if (!value(&v)) return 2;
      int w = 0, h = 0;
      char x = 0;
      if (std::sscanf(v.c_str(), "%d%c%d", &w, &x, &h) != 3 || (x != 'x' && x != 'X') || w <= 0 || h <= 0) {
        std::fprintf(stderr, "vgpu render: --size takes WIDTHxHEIGHT, like 512x512\n");
        return 2;
      }
      o.width = w;
      o.height = h;
    } else if (a == "--uniform") {
      if (!value(&v)) return 2;
      size_t eq = v.find('=');
      if (eq == std::string::npos || eq == 0) {
        std::fprintf(stderr, "vgpu render: --uniform takes NAME=VALUE\n");
        return 2;
      }
      o.uniforms.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    } else {
      std::fprintf(stderr, "vgpu render: unknown argument '%s'\n%s", a.c_str(), usage);
      return 2;
    }
  }
  if (o.fragmentPath.empty() || o.outputPath.empty()) {
    std::fputs(usage, stderr);
    return 2;
  }
  return renderFragment(o, std::cout);
}

}  // namespace vgpu::cli
