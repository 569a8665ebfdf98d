// vgpu debug FILE.shader_test (--pixel X,Y | --vertex N) [--draw K] [--script FILE] [--json] [--trace]
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "commands.h"
#include "vgpu/runtime.h"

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
      "usage: vgpu debug FILE.shader_test (--pixel X,Y | --vertex N) [--draw K] [--script FILE] [--json] [--trace]\n"
      "  Runs the test up to draw K (default: the last draw that covers the pixel / draws the vertex) and\n"
      "  debugs that fragment (pixel in GL window coordinates, origin bottom-left) or vertex with gdb's\n"
      "  commands (type 'help'). Commands come from the terminal, --script FILE or standard input.\n"
      "  --json prints one JSON object per event; --trace prints every executed line and what it changed.\n";
  DebugOptions options;
  std::string script;
  bool haveTarget = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&](const char* name) -> std::string {
      std::string n = name;
      if (a == n && i + 1 < argc) return argv[++i];
      if (a.rfind(n + "=", 0) == 0) return a.substr(n.size() + 1);
      return "\x01";
    };
    std::string v;
    if (a == "--help" || a == "-h") {
      std::fputs(usage, stdout);
      return 0;
    } else if ((v = value("--pixel")) != "\x01") {
      size_t comma = v.find(',');
      int x = 0, y = 0;
      if (comma == std::string::npos || !parseInt(v.substr(0, comma), &x) || !parseInt(v.substr(comma + 1), &y)) {
        std::fprintf(stderr, "vgpu debug: --pixel expects X,Y (two integers), got '%s'\n", v.c_str());
        return 2;
      }
      options.target.kind = DebugTarget::Kind::Pixel;
      options.target.x = x;
      options.target.y = y;
      haveTarget = true;
    } else if ((v = value("--vertex")) != "\x01") {
      int n = 0;
      if (!parseInt(v, &n) || n < 0) {
        std::fprintf(stderr, "vgpu debug: --vertex expects a vertex index (0, 1, ...), got '%s'\n", v.c_str());
        return 2;
      }
      options.target.kind = DebugTarget::Kind::Vertex;
      options.target.vertex = n;
      haveTarget = true;
    } else if ((v = value("--draw")) != "\x01") {
      if (!parseInt(v, &options.draw) || options.draw < 1) {
        std::fprintf(stderr, "vgpu debug: --draw expects a draw number (1 is the first draw), got '%s'\n", v.c_str());
        return 2;
      }
    } else if ((v = value("--script")) != "\x01") {
      script = v;
    } else if (a == "--json") {
      options.json = true;
    } else if (a == "--trace") {
      options.trace = true;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "vgpu debug: unknown option '%s'\n%s", a.c_str(), usage);
      return 2;
    } else if (options.path.empty()) {
      options.path = a;
    } else {
      std::fprintf(stderr, "vgpu debug: one test file at a time\n%s", usage);
      return 2;
    }
  }
  if (options.path.empty() || !haveTarget) {
    std::fputs(usage, stderr);
    return 2;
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
