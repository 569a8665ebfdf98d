// vgpu replay: apitrace traces of GL programs replayed through a GL library's entry points by
// name (vgpu's own library, or Mesa's libOSMesa.so.8), as apitrace's retracers replay them:
// GLX and EGL become offscreen OSMesa contexts of the drawable's size, object names are mapped
// from the trace's to the library's, and each swap-buffers call ends a frame.
//
// Errors: replay() never throws; a trace it cannot read ends the replay with `error` set
// ("FILE: call N: error: ..."); calls it cannot make are counted in the report and said once
// per function on the log stream.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace vgpu::trace {
struct Call;
}
namespace vgpu {
class DebugObserver;
struct DebugTarget;
}  // namespace vgpu

namespace vgpu::replay {

using Proc = void (*)();

// A GL library to replay on: its entry points (GL and OSMesa) by name.
struct Library {
  std::string name;                       // "vgpu", "mesa"
  std::function<Proc(const char*)> lookup;
  // Whether the library really implements `name` (a function it exports but that only records
  // GL_INVALID_OPERATION is not): a frame that needs one is incomplete.
  std::function<bool(const char*)> implemented;
  std::shared_ptr<void> handle;  // keeps a dlopen'd library loaded
};
// "vgpu": vgpu's GL library in this process; "mesa": Debian's libOSMesa.so.8 (dlopen). Null,
// with the reason in *error, when it is not available.
std::unique_ptr<Library> openLibrary(const std::string& name, std::string* error);

// One frame's image: 8-bit RGBA, top row first.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
};

struct FrameReport {
  int index = 0;
  unsigned firstCall = 0, lastCall = 0;  // the frame's calls, the swap included
  int width = 0, height = 0;
  // Why the frame may not be what the program drew: "glFoo beyond GL 2.1 (3 calls)", ...
  std::vector<std::string> incomplete;
};

struct Options {
  int firstFrame = 0, lastFrame = -1;  // frames kept (inclusive); -1: to the end
  unsigned lastCall = ~0u;             // stop after this call (the debugger's --call)
  std::string pngDir;                  // when set: DIR/frame-0000.png ...
  int progress = -1;                   // progress bar on stderr: 1 on, 0 off, -1 when it is a terminal
  // Called with every frame kept, after it is read back.
  std::function<void(const FrameReport&, const Image&)> onFrame;
  // Called before each GL call is made (after its names are mapped): return false to skip it.
  std::function<bool(const trace::Call&)> beforeCall;
  // Called after each GL call that was made.
  std::function<void(const trace::Call&)> afterCall;
};

struct Result {
  std::string error;                 // empty when the trace was read to its end (or to lastFrame)
  std::vector<FrameReport> frames;   // every frame kept
  unsigned calls = 0;                // calls read
  double seconds = 0;                // wall time of the replay (reading included, PNG writing not)
};

// Replays the trace at `path` on `lib`. Messages (warnings, skipped calls) go to `log`.
Result replay(const std::string& path, Library& lib, const Options& options, std::ostream& log);

// What one draw of a frame did at a pixel (RenderDoc's pixel history for legacy GL).
struct PixelEvent {
  unsigned call = 0;      // the draw's call number in the trace
  std::string function;   // glDrawArrays, glEnd, glCallList, ...
  int draw = 0;           // 1-based draw in its context's life
  bool fixedFunctionVertex = false, fixedFunctionFragment = false;
  bool scissored = false;  // covered, but outside the scissor rectangle
  bool discarded = false, alphaFailed = false, stencilFailed = false, depthFailed = false;
  float fragment[4] = {0, 0, 0, 0};  // the fragment shader's colour, before blending
  float before[4] = {0, 0, 0, 0}, after[4] = {0, 0, 0, 0};  // the pixel around the draw
  float depth = 0;
};
// Replays frames 0..frame on vgpu's library and returns every draw of `frame` whose primitives
// cover pixel (x, y) (GL window coordinates, origin bottom-left), in order. Sets *error (and
// returns what it has) when the trace cannot be read or the frame does not exist.
std::vector<PixelEvent> pixelHistory(const std::string& path, int frame, int x, int y, std::string* error,
                                     std::ostream& log);

// Replays frames 0..lastFrame of the trace on vgpu's library with `observer` (null: none)
// attached for `target` to the device of the context current at call `call`, from just before
// that call to just after it: the observer sees exactly the draws the call makes, numbered in
// their context's life. `onFrame` gets each frame's report and image. Sets *function to the
// call's function when the call was made (else "": past the last frame, or no such call).
Result replayCall(const std::string& path, int lastFrame, unsigned call, DebugObserver* observer,
                  const DebugTarget& target, std::ostream& log, std::string* function,
                  const std::function<void(const FrameReport&, const Image&)>& onFrame = {});

// Parses "A-B", "A-" or "A" into firstFrame/lastFrame; false on a malformed range.
bool parseFrameRange(const std::string& text, int* first, int* last);

}  // namespace vgpu::replay
