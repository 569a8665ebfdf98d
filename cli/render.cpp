// vgpu render --frag F [--vert V] [--size WxH] [--uniform NAME=VALUE]... [--backend B] -o OUT.png
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "args.h"
#include "commands.h"
#include "vgpu/tools.h"

namespace vgpu::cli {

int render(int argc, char** argv) {
  const char* usage =
      "usage: vgpu render --frag F.frag [--vert V.vert] [--size WxH] [--uniform NAME=VALUE]...\n"
      "                   [--backend vgpu|mesa] -o OUT.png\n"
      "  Draws one full-window rectangle with the fragment shader (default size 250x250). A VALUE is\n"
      "  one number per component: --uniform color=\"1 0.5 0 1\".\n";
  RenderOptions o;
  Args args("render", argc, argv, usage);
  while (args.next()) {
    std::string v;
    if (args.help()) return 0;
    if (args.value("--frag", &o.fragmentPath) || args.value("--vert", &o.vertexPath) ||
        args.value("-o", &o.outputPath) || args.value("--output", &o.outputPath) ||
        args.value("--backend", &o.backend))
      continue;
    if (args.value("--size", &v)) {
      int w = 0, h = 0;
      char x = 0, extra = 0;
      if (args.failed()) break;
      if (std::sscanf(v.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w <= 0 || h <= 0)
        args.fail("--size takes WIDTHxHEIGHT, like 512x512");
      o.width = w;
      o.height = h;
    } else if (args.value("--uniform", &v)) {
      size_t eq = v.find('=');
      if (args.failed()) break;
      if (eq == std::string::npos || eq == 0) args.fail("--uniform takes NAME=VALUE");
      else o.uniforms.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    } else {
      args.unknown();
    }
  }
  if (args.failed()) return 2;
  if (o.fragmentPath.empty() || o.outputPath.empty()) {
    std::fputs(usage, stderr);
    return 2;
  }
  return renderFragment(o, std::cout);
}

}  // namespace vgpu::cli
