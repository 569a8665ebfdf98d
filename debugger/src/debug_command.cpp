// vgpu debug: opens the session, then reads commands from the terminal (line editing), a script
// or standard input.
#include <istream>
#include <ostream>

#include "console.h"
#include "line_editor.h"
#include "trace_source.h"
#include "vgpu/debugger.h"
#include "vgpu/png.h"

#include <algorithm>
#include <cstdlib>

namespace vgpu {

namespace {

// The frame as the replay left it, with a ring around the debugged pixel's 2x2 quad (yellow,
// cyan where it touches the debugged pixel) drawn just outside it, so no shaded pixel is hidden.
bool writeMarkedFrame(const debugger::Session& s, const std::string& path, std::string* error) {
  int w = s.width(), h = s.height();
  std::vector<uint8_t> rgba = s.renderFrame(error);
  if (rgba.size() != size_t(w) * size_t(h) * 4) {
    if (error->empty()) *error = "error: the frame could not be read back";
    return false;
  }
  if (s.pixelSession()) {
    int qx = s.target().x & ~1, qy = s.target().y & ~1;
    for (int y = qy - 1; y <= qy + 2; ++y)
      for (int x = qx - 1; x <= qx + 2; ++x) {
        bool ring = x == qx - 1 || x == qx + 2 || y == qy - 1 || y == qy + 2;
        if (!ring || x < 0 || y < 0 || x >= w || y >= h) continue;
        bool touches = (x == s.target().x && std::abs(y - s.target().y) == 1) ||
                       (y == s.target().y && std::abs(x - s.target().x) == 1);
        uint8_t* p = &rgba[(size_t(h - 1 - y) * size_t(w) + size_t(x)) * 4];  // GL rows go up
        const uint8_t colour[4] = {uint8_t(touches ? 0 : 255), 255, uint8_t(touches ? 255 : 0), 255};
        std::copy(colour, colour + 4, p);
      }
  }
  return writePng(path, w, h, rgba.data(), error);
}

void printError(const DebugOptions& options, const std::string& error, std::ostream& out) {
  if (options.json) out << Json::object().set("event", "error").set("message", error).dump() << "\n";
  else out << error << "\n";
}

int runSession(std::unique_ptr<debugger::Session> session, const std::string& error, const DebugOptions& options,
               std::istream& in, std::ostream& out, bool interactive,
               const debugger::TraceSelection* history = nullptr) {
  if (!session) {
    printError(options, error, out);
    return 1;
  }
  if (!options.png.empty()) {
    std::string pngError;
    if (!writeMarkedFrame(*session, options.png, &pngError)) {
      out << pngError << "\n";
      return 1;
    }
  }
  debugger::Console console(*session, out, options.json);
  if (history) console.setHistory(debugger::historyLines(*history), debugger::historyJson(*history));
  console.banner();
  if (options.trace) {
    console.trace();
    return 0;
  }
  debugger::LineEditor editor;
  if (interactive) {
    std::vector<std::string> commands, words = {"locals", "args", "uniforms", "varyings", "inputs", "outputs",
                                                "globals", "frame", "breakpoints", "display", "program", "draw", "var",
                                                "precision"};
    for (const auto& c : debugger::Console::commands()) {
      commands.push_back(c.name);
      for (const char* a : c.aliases) commands.push_back(a);
    }
    for (size_t i = 0; i <= session->stepCount(); ++i)
      for (const auto* v : session->values(i))
        if (!debugger::compilerTemporary(v->name) && std::find(words.begin(), words.end(), v->name) == words.end())
          words.push_back(v->name);
    editor.setCompletions(commands, words);
  }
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

}  // namespace

int debugShaderTest(const DebugOptions& options, std::istream& in, std::ostream& out, bool interactive) {
  std::string error;
  auto session = debugger::Session::open(options.path, options.target, options.draw, &error);
  return runSession(std::move(session), error, options, in, out, interactive);
}

int debugTrace(const DebugOptions& options, std::istream& in, std::ostream& out, std::ostream& log, bool interactive) {
  std::string error;
  if (!options.tracePixel) {
    // A vertex of a call's draws: no pixel, no history.
    auto session = debugger::Session::open(debugger::traceSource(options.path, options.frame, unsigned(options.call)),
                                           options.target, 0, &error);
    return runSession(std::move(session), error, options, in, out, interactive);
  }
  debugger::TraceSelection selection;
  bool selected = debugger::selectTraceDraw(options.path, options.frame, options.pixelX, options.pixelY, options.call,
                                            &selection, &error, log);
  if (!selection.read) {
    printError(options, error, out);  // the trace, frame or pixel: no history to show
    return 1;
  }
  if (options.json) {
    out << debugger::historyJson(selection).dump() << "\n";
  } else {
    for (const std::string& line : debugger::historyLines(selection)) out << line << "\n";
  }
  if (!selected) {
    printError(options, error, out);
    return 1;
  }
  const replay::PixelEvent& e = selection.draw();
  auto session = debugger::Session::open(debugger::traceSource(options.path, options.frame, e.call), options.target,
                                         e.draw, &error);
  return runSession(std::move(session), error, options, in, out, interactive, &selection);
}

}  // namespace vgpu
