// vgpu compare FILE.trace: the trace replayed on two GL libraries, frame by frame.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <sstream>

#include "vgpu/png.h"
#include "vgpu/replay.h"
#include "vgpu/tools.h"

namespace vgpu {
namespace {

struct Replayed {
  std::vector<replay::FrameReport> frames;
  std::vector<replay::Image> images;
  std::string error;
  double seconds = 0;
};

bool replayOn(const std::string& backend, const std::string& path, const TraceCompareOptions& o, Replayed* r,
              std::ostream& out) {
  std::string err;
  auto lib = replay::openLibrary(backend, &err);
  if (!lib) {
    out << err << "\n";
    return false;
  }
  replay::Options options;
  options.firstFrame = o.firstFrame;
  options.lastFrame = o.lastFrame;
  options.progress = o.progress;
  options.onFrame = [r](const replay::FrameReport&, const replay::Image& img) { r->images.push_back(img); };
  std::ostringstream log;
  replay::Result result = replay::replay(path, *lib, options, log);
  std::istringstream lines(log.str());
  for (std::string line; std::getline(lines, line);) out << backend << ": " << line << "\n";
  r->frames = result.frames;
  r->error = result.error;
  r->seconds = result.seconds;
  if (!result.error.empty()) {
    out << backend << ": " << result.error << "\n";
    return false;
  }
  return true;
}

}  // namespace

int compareTrace(const std::string& path, const TraceCompareOptions& o, std::ostream& out) {
  Replayed a, b;
  if (!replayOn(o.first, path, o, &a, out) || !replayOn(o.second, path, o, &b, out)) return 2;
  if (!o.diffDir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.diffDir, ec);
    if (ec) {
      out << o.diffDir << ": " << ec.message() << "\n";
      return 2;
    }
  }
  int tol[4] = {o.tolerance, o.tolerance, o.tolerance, o.tolerance};
  bool ok = a.frames.size() == b.frames.size();
  if (!ok)
    out << o.first << " replayed " << a.frames.size() << " frames, " << o.second << " " << b.frames.size() << "\n";
  size_t n = std::min(a.frames.size(), b.frames.size());
  char line[512];
  for (size_t i = 0; i < n; ++i) {
    const replay::Image &x = a.images[i], &y = b.images[i];
    const int index = a.frames[i].index;
    std::string incomplete;
    for (auto* f : {&a.frames[i], &b.frames[i]})
      for (auto& why : f->incomplete) incomplete += (incomplete.empty() ? "" : "; ") + why;
    if (x.width != y.width || x.height != y.height || x.width == 0) {
      std::snprintf(line, sizeof line, "frame %d: sizes differ (%dx%d, %dx%d)\n", index, x.width, x.height, y.width,
                    y.height);
      out << line;
      ok = false;
      continue;
    }
    std::vector<uint8_t> side;
    // A window's alpha is not seen: RGB only, as apitrace's snapshots.
    ImageDifference d = measureImages(x.rgba.data(), y.rgba.data(), x.width, x.height, tol, 3,
                                      o.diffDir.empty() ? nullptr : &side);
    std::string psnr = std::isinf(d.psnr) ? "inf" : (std::snprintf(line, sizeof line, "%.2f", d.psnr), line);
    std::snprintf(line, sizeof line,
                  "frame %d (calls %u-%u, %dx%d): max channel difference %d, differing pixels %zu (%.3f%%), %zu beyond "
                  "%d/255, PSNR %s dB%s\n",
                  index, a.frames[i].firstCall, a.frames[i].lastCall, x.width, x.height, d.maxDiff, d.differing,
                  100.0 * d.differing / d.pixels, d.beyond, o.tolerance, psnr.c_str(),
                  incomplete.empty() ? "" : ", incomplete");
    out << line;
    if (!incomplete.empty()) out << "  incomplete: " << incomplete << "\n";
    if (d.beyond || !incomplete.empty()) ok = false;
    if (!o.diffDir.empty() && d.differing) {
      std::snprintf(line, sizeof line, "%s/frame-%04d.png", o.diffDir.c_str(), index);
      std::string err;
      if (!writePng(line, x.width * 3, x.height, side.data(), &err)) {
        out << err << "\n";
        return 2;
      }
      out << "  wrote " << line << " (" << o.first << " | " << o.second << " | difference x16)\n";
    }
  }
  std::snprintf(line, sizeof line, "%zu frames; replay took %.3f s on %s, %.3f s on %s\n", n, a.seconds,
                o.first.c_str(), b.seconds, o.second.c_str());
  out << line;
  out << (ok ? "every frame agrees within the tolerance\n" : "some frames differ beyond the tolerance or are incomplete\n");
  return ok ? 0 : 1;
}

}  // namespace vgpu
