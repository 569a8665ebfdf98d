// vgpu replay FILE.trace [--frames A-B] [--png-dir DIR] [--backend vgpu|mesa]
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "args.h"
#include "commands.h"
#include "vgpu/replay.h"

namespace vgpu::cli {

int replay(int argc, char** argv) {
  const char* usage =
      "usage: vgpu replay FILE.trace [--frames A-B] [--png-dir DIR] [--backend vgpu|mesa] [--no-progress]\n"
      "  Replays an apitrace trace of a GL program on vgpu's GL library (or on Mesa's libOSMesa),\n"
      "  contexts becoming offscreen contexts of the trace's drawable size. A frame ends at each\n"
      "  swap-buffers call; --png-dir writes DIR/frame-0000.png, ... for the frames kept (--frames:\n"
      "  A-B, A- or A, counted from 0). Calls beyond OpenGL 2.1 are skipped and their frames\n"
      "  reported incomplete. Exit status: 0 when every frame replayed completely, 1 when some\n"
      "  frame is incomplete, 2 on errors (an unreadable trace: the message names the call).\n";
  std::string path, frames, backend = "vgpu";
  replay::Options options;
  Args args("replay", argc, argv, usage);
  while (args.next()) {
    if (args.help()) return 0;
    if (args.value("--frames", &frames)) {
      if (!args.failed() && !replay::parseFrameRange(frames, &options.firstFrame, &options.lastFrame))
        args.fail("--frames takes A-B, A- or A (frame numbers from 0), not '" + frames + "'");
    } else if (args.value("--png-dir", &options.pngDir) || args.value("--backend", &backend)) {
    } else if (args.is("--no-progress")) {
      options.progress = 0;
    } else if (args.operand() && path.empty()) {
      path = args.arg();
    } else if (args.operand()) {
      args.fail("one trace at a time", true);
    } else {
      args.unknown();
    }
  }
  if (args.failed()) return 2;
  if (path.empty()) return args.usageError();
  if (!options.pngDir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options.pngDir, ec);
    if (ec) {
      std::cerr << "vgpu replay: " << options.pngDir << ": " << ec.message() << "\n";
      return 2;
    }
  }
  std::string error;
  auto lib = replay::openLibrary(backend, &error);
  if (!lib) {
    std::cerr << "vgpu replay: " << error << "\n";
    return 2;
  }
  replay::Result r = replay::replay(path, *lib, options, std::cerr);
  int incomplete = 0;
  for (const auto& f : r.frames) {
    if (f.incomplete.empty()) continue;
    ++incomplete;
    std::cout << "frame " << f.index << " (calls " << f.firstCall << "-" << f.lastCall << ") is incomplete:";
    for (size_t i = 0; i < f.incomplete.size(); ++i) std::cout << (i ? "; " : " ") << f.incomplete[i];
    std::cout << "\n";
  }
  char line[256];
  std::snprintf(line, sizeof line, "%s: %zu frames (%d incomplete), %u calls replayed on %s in %.3f s\n",
                path.c_str(), r.frames.size(), incomplete, r.calls, lib->name.c_str(), r.seconds);
  std::cout << line;
  if (!options.pngDir.empty() && !r.frames.empty()) {
    std::snprintf(line, sizeof line, "wrote %s/frame-%04d.png ... frame-%04d.png\n", options.pngDir.c_str(),
                  r.frames.front().index, r.frames.back().index);
    std::cout << line;
  }
  if (!r.error.empty()) {
    std::cerr << r.error << "\n";
    return 2;
  }
  return incomplete ? 1 : 0;
}

}  // namespace vgpu::cli
