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
      "  --png OUT writes the rendered frame with the pixel's 2x2 quad outlined.\n"
      "usage: vgpu debug FILE.trace --frame F (--pixel X,Y [--call C] [--vertex V] | --call C --vertex V)\n"
      "                  [--script FILE] [--json] [--trace] [--png OUT]\n"
      "  Replays an apitrace trace on vgpu up to frame F, prints the pixel's history (every draw of the\n"
      "  frame that covers it, with what became of its fragment: discarded, alpha-, stencil- or depth-failed,\n"
      "  or written with the colour before and after), then debugs the last of those draws (or the last of call C): its\n"
      "  fragment at the pixel, or its vertex V, in its GLSL or generated fixed-function shader, with the\n"
      "  same commands and options. Without a pixel: vertex V of the last draw of call C that has it.\n";
  DebugOptions options;
  std::string script;
  int frame = -1, call = -1;
  bool haveTarget = false, havePixel = false, haveVertex = false;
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
      options.pixelX = x;
      options.pixelY = y;
      havePixel = haveTarget = true;
    } else if (args.value("--vertex", &v)) {
      int n = 0;
      if (args.failed()) break;
      if (!parseInt(v, &n) || n < 0) args.fail("--vertex expects a vertex index (0, 1, ...), got '" + v + "'");
      options.target.vertex = n;
      haveVertex = haveTarget = true;
    } else if (args.value("--draw", &v)) {
      if (args.failed()) break;
      if (!parseInt(v, &options.draw) || options.draw < 1)
        args.fail("--draw expects a draw number (1 is the first draw), got '" + v + "'");
    } else if (args.value("--png", &options.png)) {
    } else if (args.value("--frame", &v)) {
      if (args.failed()) break;
      if (!parseInt(v, &frame) || frame < 0) args.fail("--frame expects a frame number (0 is the first), got '" + v + "'");
    } else if (args.value("--call", &v)) {
      if (args.failed()) break;
      if (!parseInt(v, &call) || call < 0) args.fail("--call expects a call number, got '" + v + "'");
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
  // --vertex debugs a vertex (of the draw the pixel selects, for a trace), else the pixel's fragment.
  options.target.kind = haveVertex ? DebugTarget::Kind::Vertex : DebugTarget::Kind::Pixel;
  options.target.x = options.pixelX;
  options.target.y = options.pixelY;
  const bool trace = isTracePath(options.path);
  if (trace) {
    if (frame < 0 || (!havePixel && (!haveVertex || call < 0))) {
      std::cerr << "vgpu debug: a trace is debugged at a pixel of a frame (--frame F --pixel X,Y), or at a vertex "
                   "of a call's draw (--frame F --call C --vertex V)\n";
      return 2;
    }
    options.tracePixel = havePixel;
    if (options.draw) {
      std::cerr << "vgpu debug: --draw is for a shader_test; a trace's draw is chosen by --call N\n";
      return 2;
    }
    options.frame = frame;
    options.call = call;
  } else if (havePixel && haveVertex) {
    std::cerr << "vgpu debug: --pixel and --vertex together are for a trace; a shader_test debugs one of them\n";
    return 2;
  } else if (frame >= 0 || call >= 0) {
    std::cerr << "vgpu debug: --frame and --call are for a trace (FILE.trace)\n";
    return 2;
  }
  auto session = [&](std::istream& in, bool interactive) {
    return trace ? debugTrace(options, in, std::cout, std::cerr, interactive)
                 : debugShaderTest(options, in, std::cout, interactive);
  };
  if (!script.empty()) {
    std::ifstream in(script);
    if (!in) {
      std::fprintf(stderr, "vgpu debug: cannot read the script '%s'\n", script.c_str());
      return 2;
    }
    return session(in, false);
  }
  bool tty = isatty(STDIN_FILENO) && isatty(STDOUT_FILENO) && !options.json;
  return session(std::cin, tty);
}

}  // namespace vgpu::cli
