// Debugging a draw of an apitrace trace: the pixel's history in a frame selects the draw (the
// last that covers the pixel, or a given call), and a DrawSource replays the trace on vgpu with
// the debug observer on the context of that draw's call.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "session.h"
#include "vgpu/json.h"
#include "vgpu/replay.h"

namespace vgpu::debugger {

// A pixel's history in a frame and the draw it selects.
struct TraceSelection {
  std::string path;
  int frame = 0, x = 0, y = 0;
  std::vector<replay::PixelEvent> events;  // every draw of the frame that covers the pixel, in order
  int chosen = -1;                         // index into events
  bool read = false;                       // the history was read (the trace, frame and pixel exist)
  const replay::PixelEvent& draw() const { return events[size_t(chosen)]; }
};

// Replays frames 0..frame of the trace for the history of pixel (x, y) and selects the last draw
// that covers it, or the last of call `call` (>= 0). False with "FILE: error: ..." in *error when
// the trace cannot be read, the frame or pixel does not exist, or no draw (of the call) covers it;
// out->events is filled even then. Replay messages go to `log`.
bool selectTraceDraw(const std::string& path, int frame, int x, int y, int call, TraceSelection* out,
                     std::string* error, std::ostream& log);

// The history as text: a heading line, a line per draw, and the selected one.
std::vector<std::string> historyLines(const TraceSelection& s);
// ... and as one JSON object ("event": "history").
Json historyJson(const TraceSelection& s);

// The draws of call `call` in frames 0..frame of the trace at `path`, replayed on vgpu's GL
// library; the shader sources are what the draw's program was given (glShaderSource), each
// listed on its own, or the generated fixed-function GLSL.
DrawSource traceSource(const std::string& path, int frame, unsigned call);

}  // namespace vgpu::debugger
