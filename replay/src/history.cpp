// Pixel history: the trace replayed on vgpu's library with an observer on every context's
// device, keeping what each draw of one frame did at one pixel.
#include <vgpu/device.h>
#include <vgpu/replay.h>
#include <vgpu/trace.h>

#include <cstring>
#include <ostream>

#include "api.h"

namespace vgpu::replay {
namespace {

class HistoryObserver : public DebugObserver {
 public:
  vm::DebugHook* beginDraw(int, const DebugStage& vertex, const DebugStage& fragment) override {
    ffVertex_ = vertex.fixedFunction;
    ffFragment_ = fragment.fixedFunction;
    return nullptr;  // the draws run in full; only their outcome at the pixel is kept
  }
  void endDraw(const DebugOutcome& o) override {
    if (frames != wanted || !o.covered) return;
    PixelEvent e;
    e.call = call ? call->no : 0;
    e.function = call ? call->name() : "";
    e.draw = o.draw;
    e.fixedFunctionVertex = ffVertex_;
    e.fixedFunctionFragment = ffFragment_;
    e.scissored = o.scissored;
    e.discarded = o.discarded;
    e.alphaFailed = o.alphaFailed;
    e.stencilFailed = o.stencilFailed;
    e.depthFailed = o.depthFailed;
    e.depth = o.fragmentDepth;
    memcpy(e.fragment, o.fragmentColor, sizeof e.fragment);
    memcpy(e.before, o.before, sizeof e.before);
    memcpy(e.after, o.after, sizeof e.after);
    events.push_back(e);
  }
  const trace::Call* call = nullptr;
  int frames = 0, wanted = 0;
  std::vector<PixelEvent> events;

 private:
  bool ffVertex_ = false, ffFragment_ = false;
};

}  // namespace

std::vector<PixelEvent> pixelHistory(const std::string& path, int frame, int x, int y, std::string* error,
                                     std::ostream& log) {
  std::string err;
  auto lib = openLibrary("vgpu", &err);
  if (!lib) {
    *error = err;
    return {};
  }
  HistoryObserver observer;
  observer.wanted = frame;
  DebugTarget target;
  target.kind = DebugTarget::Kind::Pixel;
  target.x = x;
  target.y = y;
  GLApi* attached = nullptr;
  Options o;
  o.progress = 0;
  o.lastFrame = frame;
  o.beforeCall = [&](const trace::Call& c) {
    // Each context has its own device: observe whichever is current.
    GLApi* dev = gl::device();
    if (dev && dev != attached) {
      setDebugObserver(*dev, &observer, target);
      attached = dev;
    }
    observer.call = &c;
    return true;
  };
  o.onFrame = [&](const FrameReport& r, const Image& img) {
    if (r.index == frame && (x < 0 || y < 0 || x >= img.width || y >= img.height))
      err = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside frame " + std::to_string(frame) +
            "'s " + std::to_string(img.width) + "x" + std::to_string(img.height) + " drawable";
    ++observer.frames;
  };
  // The contexts, and their devices, are gone when the replay returns: nothing to detach.
  Result r = replay(path, *lib, o, log);
  if (!r.error.empty()) *error = r.error;
  else if (!err.empty()) *error = path + ": error: " + err;
  else if (observer.frames <= frame)
    *error = path + ": error: the trace has " + std::to_string(observer.frames) + " frames (0 to " +
             std::to_string(observer.frames - 1) + "), not frame " + std::to_string(frame);
  return observer.events;
}

Result replayCall(const std::string& path, int lastFrame, unsigned call, DebugObserver* observer,
                  const DebugTarget& target, std::ostream& log, std::string* function,
                  const std::function<void(const FrameReport&, const Image&)>& onFrame) {
  function->clear();
  std::string err;
  auto lib = openLibrary("vgpu", &err);
  if (!lib) {
    Result r;
    r.error = err;
    return r;
  }
  GLApi* attached = nullptr;
  Options o;
  o.progress = 0;
  o.lastFrame = lastFrame;
  o.onFrame = onFrame;
  o.beforeCall = [&](const trace::Call& c) {
    if (c.no == call) {
      *function = c.name();
      // The device of the context the call draws in (each context has its own).
      if (GLApi* dev = gl::device(); dev && observer && setDebugObserver(*dev, observer, target)) attached = dev;
    }
    return true;
  };
  o.afterCall = [&](const trace::Call& c) {
    if (c.no == call && attached) setDebugObserver(*attached, nullptr, target);
    attached = nullptr;
  };
  return replay(path, *lib, o, log);
}

}  // namespace vgpu::replay
