// vgpu debug: opens the session, then reads commands from the terminal (line editing), a script
// or standard input.
#include <istream>
#include <ostream>

#include "console.h"
#include "line_editor.h"
#include "vgpu/debugger.h"

namespace vgpu {

int debugShaderTest(const DebugOptions& options, std::istream& in, std::ostream& out, bool interactive) {
  std::string error;
  auto session = debugger::Session::open(options.path, options.target, options.draw, &error);
  if (!session) {
    if (options.json) out << Json::object().set("event", "error").set("message", error).dump() << "\n";
    else out << error << "\n";
    return 1;
  }
  debugger::Console console(*session, out, options.json);
  console.banner();
  if (options.trace) {
    console.trace();
    return 0;
  }
  debugger::LineEditor editor;
  std::string line, last;
  for (;;) {
    out.flush();
    if (interactive) {
      if (!editor.read("(vgpu) ", &line)) break;
      // An empty line repeats the last motion or list, as in gdb.
      if (line.find_first_not_of(" \t") == std::string::npos) line = last;
      else last = line;
    } else {
      if (!std::getline(in, line)) break;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!options.json && line.find_first_not_of(" \t") != std::string::npos) out << "(vgpu) " << line << "\n";
    }
    if (!console.execute(line)) break;
  }
  out.flush();
  return 0;
}

}  // namespace vgpu
