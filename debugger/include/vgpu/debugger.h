// vgpu debugger: `vgpu debug` and `vgpu dap`: one invocation of one draw of a shader_test,
// recorded on vgpu's device and navigated with gdb's commands or the Debug Adapter Protocol.
//
// Errors (one convention for the whole debugger): nothing throws across a function of this layer.
// - Opening a session returns null with the message in *error ("FILE: error: ...").
// - Operations that can fail on user input (a breakpoint spec, an expression, set var) return an
//   empty optional / an Evaluated or string holding the message; every message starts "error: ".
// - Motions cannot fail: they return a typed Stop (step, entry, breakpoint, function breakpoint,
//   watch, history, end).
// - The console prints each message (text, or a JSON "error" event) and goes on; the debug adapter
//   answers the request with success false and the message, and goes on.
// - The programs below return 1 when the session cannot start or the input breaks, else 0.
#pragma once

#include <iosfwd>
#include <string>

#include "vgpu/device.h"

namespace vgpu {

struct DebugOptions {
  std::string path;    // the shader_test (or the trace, for debugTrace)
  DebugTarget target;  // a pixel (GL window coordinates) or a vertex index
  int draw = 0;        // 1-based draw; 0: the last draw that covers the pixel / draws the vertex
  // A trace: the history of pixel (pixelX, pixelY) in frame `frame` selects the draw (the last
  // that covers it, or the last of call `call` when >= 0); `target` is that pixel or a vertex.
  // Without a pixel (tracePixel false), a vertex of the last draw of call `call` that has it.
  int frame = -1, call = -1;
  int pixelX = 0, pixelY = 0;
  bool tracePixel = true;
  bool json = false;   // one JSON object per event instead of gdb-like text
  bool trace = false;  // print every executed line with the variables it changed, then exit
  std::string png;     // non-empty: write the frame there, the pixel's quad outlined (pixel sessions)
};
// Runs a session: commands from `in` (with line editing on the terminal when interactive), output
// to `out`. Returns 1 when the session cannot start (bad file, pixel outside the window, no draw
// covers it), else 0; bad commands print an error and the session goes on.
int debugShaderTest(const DebugOptions& options, std::istream& in, std::ostream& out, bool interactive);

// Whether `path` names an apitrace trace (FILE.trace) rather than a shader_test.
bool isTracePath(const std::string& path);

// The same for a draw of an apitrace trace (FILE.trace): replays it on vgpu up to the frame,
// prints the pixel's history (text, or a JSON "history" event), then runs the session on the
// selected draw, in its GLSL or generated fixed-function shader. Replay warnings go to `log`.
// Returns 1 when the trace cannot be read, the frame or pixel does not exist or no draw covers
// the pixel, else 0.
int debugTrace(const DebugOptions& options, std::istream& in, std::ostream& out, std::ostream& log, bool interactive);

// A Debug Adapter Protocol server (Content-Length framed JSON) on in/out until disconnect or end
// of input. Returns 0 after a disconnect, 1 when the input ends or breaks the framing.
int serveDebugAdapter(std::istream& in, std::ostream& out);

}  // namespace vgpu
