// vgpu debug FILE.shader_test (--pixel X,Y | --vertex N) [--draw K] [--script FILE] [--json] [--trace] [--png OUT]
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "args.h"
#include "commands.h"
#include "vgpu/debugger.h"

namespace vgpu::cli {

namespace {

bool parseInt(const std::string& s, int* out) {
  if (s.empty() || s.size() > 9) return false;
  size_t i = s[0] == '-' ? 1 : 0;
  if (i == s.size()) return false;
  for (size_t k = i; k < s.size(); ++k)
    if (s[k] < '0' || s[k] > '9') return false;
  *out = std::stoi(s);
  return true;
}

}  // namespace

int debug(int argc, char** argv) {
  const char* usage =
      "usage: vgpu debug FILE.shader_test (--pixel X,Y | --vertex N) [--draw K] [--script FILE] [--json] [--trace] [--png OUT]\n"
      "  Runs the test up to draw K (default: the last draw that covers the pixel / draws the vertex) and\n"
      "  debugs that fragment (pixel in GL window coordinates, origin bottom-left) or vertex with gdb's\n"
      "  commands (type 'help'). Commands come from the terminal, --script FILE or standard input.\n"
      "  --json prints one JSON object per event; --trace prints every executed line and what it changed.\n"
      "  --png OUT writes the rendered frame with the pixel's 2x2 quad outlined.\n";
  DebugOptions options;
  std::string script;
  bool haveTarget = false;
  Args args("debug", argc, argv, usage);
  while (args.next()) {
    std::string v;
    if (args.help()) return 0;
    if (args.value("--pixel", &v)) {
      size_t comma = v.find(',');
      int x = 0, y = 0;
      if (args.failed()) break;
      if (comma == std::string::npos || !parseInt(v.substr(0, comma), &x) || !parseInt(v.substr(comma + 1), &y))
        args.fail("--pixel expects X,Y (two integers), got '" + v + "'");
      options.target.kind = DebugTarget::Kind::Pixel;
      options.target.x = x;
      options.target.y = y;
      haveTarget = true;
    } else if (args.value("--vertex", &v)) {
      int n = 0;
      if (args.failed()) break;
      if (!parseInt(v, &n) || n < 0) args.fail("--vertex expects a vertex index (0, 1, ...), got '" + v + "'");
      options.target.kind = DebugTarget::Kind::Vertex;
      options.target.vertex = n;
      haveTarget = true;
    } else if (args.value("--draw", &v)) {
      if (args.failed()) break;
      if (!parseInt(v, &options.draw) || options.draw < 1)
        args.fail("--draw expects a draw number (1 is the first draw), got '" + v + "'");
    } else if (args.value("--png", &options.png)) {
    } else if (args.value("--script", &script)) {
    } else if (args.is("--json")) {
      options.json = true;
    } else if (args.is("--trace")) {
      options.trace = true;
    } else if (args.operand() && options.path.empty()) {
      options.path = args.arg();
    } else if (args.operand()) {
      args.fail("one test file at a time", true);
    } else {
      args.unknown();
    }
  }
  if (args.failed()) return 2;
  if (options.path.empty() || !haveTarget) return args.usageError();
  if (!script.empty()) {
    std::ifstream in(script);
    if (!in) {
      std::fprintf(stderr, "vgpu debug: cannot read the script '%s'\n", script.c_str());
      return 2;
    }
    return debugShaderTest(options, in, std::cout, false);
  }
  bool tty = isatty(STDIN_FILENO) && isatty(STDOUT_FILENO) && !options.json;
  return debugShaderTest(options, std::cin, std::cout, tty);
}

}  // namespace vgpu::cli
