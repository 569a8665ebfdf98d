// The pixel history of a trace's frame, and a trace's draws as a DrawSource.
#include "trace_source.h"

#include <cstdio>
#include <sstream>

namespace vgpu::debugger {

namespace {

std::string colour(const float* c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f, %.3f)", c[0], c[1], c[2], c[3]);
  return buf;
}

bool unchanged(const replay::PixelEvent& e) {
  for (int k = 0; k < 4; ++k)
    if (e.before[k] != e.after[k]) return false;
  return true;
}

// What became of the draw's fragment at the pixel.
const char* fate(const replay::PixelEvent& e) {
  if (e.scissored) return "scissored";
  if (e.discarded) return "discarded";
  if (e.alphaFailed) return "alpha-failed";
  if (e.stencilFailed) return "stencil-failed";
  if (e.depthFailed) return "depth-failed";
  return unchanged(e) ? "unchanged" : "written";
}

std::string pixelName(int x, int y) { return "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")"; }

std::string drawName(const replay::PixelEvent& e) {
  return "call " + std::to_string(e.call) + " " + e.function + " (draw " + std::to_string(e.draw) + ")";
}

Json colourJson(const float* c) {
  Json a = Json::array();
  for (int k = 0; k < 4; ++k) a.push(double(c[k]));
  return a;
}

}  // namespace

bool selectTraceDraw(const std::string& path, int frame, int x, int y, int call, TraceSelection* out,
                     std::string* error, std::ostream& log) {
  out->path = path;
  out->frame = frame;
  out->x = x;
  out->y = y;
  out->chosen = -1;
  out->read = false;
  out->events = replay::pixelHistory(path, frame, x, y, error, log);
  if (!error->empty()) return false;
  out->read = true;
  for (size_t i = 0; i < out->events.size(); ++i)
    if (call < 0 || out->events[i].call == unsigned(call)) out->chosen = int(i);
  if (out->chosen >= 0) return true;
  if (call >= 0)
    *error = path + ": error: call " + std::to_string(call) + " does not draw " + pixelName(x, y) + " in frame " +
             std::to_string(frame);
  else
    *error = path + ": error: no draw of frame " + std::to_string(frame) + " covers " + pixelName(x, y);
  return false;
}

std::vector<std::string> historyLines(const TraceSelection& s) {
  std::vector<std::string> lines;
  lines.push_back("history of " + pixelName(s.x, s.y) + " in frame " + std::to_string(s.frame) + ": " +
                  std::to_string(s.events.size()) + (s.events.size() == 1 ? " draw covers it" : " draws cover it"));
  for (const auto& e : s.events) {
    std::string l = "  call " + std::to_string(e.call) + " " + e.function + " (draw " + std::to_string(e.draw) + ", " +
                    (e.fixedFunctionVertex ? "fixed-function" : "GLSL") + " vertex, " +
                    (e.fixedFunctionFragment ? "fixed-function" : "GLSL") + " fragment): ";
    if (e.scissored) l += "outside the scissor rectangle (fragment " + colour(e.fragment) + ", nothing written)";
    else if (e.discarded) l += "discarded by the fragment shader";
    else if (e.alphaFailed) l += "alpha test failed (fragment alpha " + std::to_string(e.fragment[3]) + ")";
    else if (e.stencilFailed) l += "stencil test failed";
    else if (e.depthFailed) l += "depth test failed (fragment depth " + std::to_string(e.depth) + ")";
    else if (unchanged(e))
      l += "fragment " + colour(e.fragment) + " left the pixel " + colour(e.before) +
           " (colour masks, no colour buffer, or blending to the same colour)";
    else l += "written: fragment " + colour(e.fragment) + ", pixel " + colour(e.before) + " -> " + colour(e.after);
    lines.push_back(l);
  }
  if (s.chosen >= 0) lines.push_back("debugging " + drawName(s.draw()));
  return lines;
}

Json historyJson(const TraceSelection& s) {
  Json draws = Json::array();
  for (const auto& e : s.events)
    draws.push(Json::object()
                   .set("call", e.call)
                   .set("function", e.function)
                   .set("draw", e.draw)
                   .set("vertex", e.fixedFunctionVertex ? "fixed-function" : "GLSL")
                   .set("fragment", e.fixedFunctionFragment ? "fixed-function" : "GLSL")
                   .set("result", fate(e))
                   .set("shaderColor", colourJson(e.fragment))
                   .set("before", colourJson(e.before))
                   .set("after", colourJson(e.after))
                   .set("depth", double(e.depth)));
  Json j = Json::object()
               .set("event", "history")
               .set("trace", s.path)
               .set("frame", s.frame)
               .set("pixel", Json::array().push(s.x).push(s.y))
               .set("draws", draws);
  if (s.chosen >= 0) j.set("selected", Json::object().set("call", s.draw().call).set("draw", s.draw().draw));
  return j;
}

DrawSource traceSource(const std::string& path, int frame, unsigned call) {
  DrawSource src;
  src.path = path;
  src.drawer = "call " + std::to_string(call);
  // No text and no sections: a trace holds its shaders as the program passed them to
  // glShaderSource; the session lists each compiled source under its own name, with its own
  // line numbers (the fixed-function stages: the generated GLSL).
  src.replay = [path, frame, call](DebugObserver* observer, const DebugTarget& target, bool wantFrame, Replayed* out,
                                   std::string* error) {
    std::ostringstream log;
    bool reached = false;
    std::string function;
    replay::FrameReport report;
    replay::Result r = replay::replayCall(
        path, frame, call, observer, target, log, &function, [&](const replay::FrameReport& f, const replay::Image& img) {
          if (f.index != frame) return;
          reached = true;
          report = f;
          out->width = img.width;
          out->height = img.height;
          if (!wantFrame) return;
          // Opaque, as the window showed it and as vgpu replay writes its PNGs.
          out->frame = img.rgba;
          for (size_t k = 3; k < out->frame.size(); k += 4) out->frame[k] = 255;
        });
    out->log = log.str();
    if (!r.error.empty()) {
      *error = r.error;
      return false;
    }
    if (!reached) {
      *error = path + ": error: the trace has " + std::to_string(r.frames.size()) + " frames, not frame " +
               std::to_string(frame);
      return false;
    }
    if (function.empty() || call < report.firstCall || call > report.lastCall) {
      *error = path + ": error: call " + std::to_string(call) + " is not in frame " + std::to_string(frame) +
               " (calls " + std::to_string(report.firstCall) + " to " + std::to_string(report.lastCall) + ")";
      return false;
    }
    out->origin = "call " + std::to_string(call) + " " + function + " in frame " + std::to_string(frame);
    return true;
  };
  return src;
}

}  // namespace vgpu::debugger

namespace vgpu {

bool isTracePath(const std::string& p) { return p.size() > 6 && p.compare(p.size() - 6, 6, ".trace") == 0; }

}  // namespace vgpu
