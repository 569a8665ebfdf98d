// vgpu debug FILE.shader_test (--pixel X,Y | --vertex N) [--draw K] [--script FILE] [--json] [--trace] [--png OUT]
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "args.h"
#include "commands.h"
#include "vgpu/debugger.h"
#include "vgpu/replay.h"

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

std::string color(const float* c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f, %.3f)", c[0], c[1], c[2], c[3]);
  return buf;
}

// vgpu debug FILE.trace --frame F --pixel X,Y [--call N]: the pixel's history in the frame and
// the draw it selects.
int debugTrace(const std::string& path, int frame, int x, int y, int call) {
  std::string error;
  std::vector<replay::PixelEvent> events = replay::pixelHistory(path, frame, x, y, &error, std::cerr);
  if (!error.empty()) {
    std::cerr << error << "\n";
    return 1;
  }
  std::cout << "history of pixel (" << x << ", " << y << ") in frame " << frame << ": " << events.size()
            << " draws cover it\n";
  const replay::PixelEvent* chosen = nullptr;
  for (const auto& e : events) {
    std::cout << "  call " << e.call << " " << e.function << " (draw " << e.draw << ", "
              << (e.fixedFunctionVertex ? "fixed-function" : "GLSL") << " vertex, "
              << (e.fixedFunctionFragment ? "fixed-function" : "GLSL") << " fragment): ";
    bool same = true;
    for (int k = 0; k < 4; ++k) same = same && e.before[k] == e.after[k];
    if (e.discarded) std::cout << "discarded by the fragment shader";
    else if (e.depthFailed) std::cout << "depth test failed (fragment depth " << e.depth << ")";
    else if (same) std::cout << "fragment " << color(e.fragment) << " left the pixel " << color(e.before)
                             << " (alpha or stencil test, masks, or blending to the same colour)";
    else std::cout << "written: fragment " << color(e.fragment) << ", pixel " << color(e.before) << " -> "
                   << color(e.after);
    std::cout << "\n";
    if (call >= 0 ? e.call == unsigned(call) : true) chosen = &e;
  }
  if (call >= 0 && !chosen) {
    std::cerr << path << ": error: call " << call << " does not draw pixel (" << x << ", " << y << ") in frame "
              << frame << "\n";
    return 1;
  }
  if (!chosen) {
    std::cerr << path << ": error: no draw of frame " << frame << " covers pixel (" << x << ", " << y << ")\n";
    return 1;
  }
  std::cout << "selected: call " << chosen->call << " " << chosen->function << " (draw " << chosen->draw << ")\n";
  std::cout << "stepping through a trace's shaders is not available yet: debug the draw's shaders from a "
               "shader_test\n";
  return 0;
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
      "usage: vgpu debug FILE.trace --frame F --pixel X,Y [--call N]\n"
      "  Replays an apitrace trace on vgpu up to frame F and prints the pixel's history: every draw of\n"
      "  the frame that covers it, with what became of its fragment (discarded, depth-failed, written\n"
      "  with the colour before and after), and the draw selected (the last, or call N).\n";
  DebugOptions options;
  std::string script;
  int frame = -1, call = -1;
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
  const std::string& p = options.path;
  if (p.size() > 6 && p.compare(p.size() - 6, 6, ".trace") == 0) {
    if (options.target.kind != DebugTarget::Kind::Pixel || frame < 0) {
      std::cerr << "vgpu debug: a trace is debugged at a pixel of a frame: --frame F --pixel X,Y\n";
      return 2;
    }
    return debugTrace(p, frame, options.target.x, options.target.y, call);
  }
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
