// vgpu compare FILE.shader_test [--diff OUT.png] [--backends A,B]
// vgpu compare A.png B.png [--tolerance N] [--allow P] [--diff OUT.png]
// vgpu compare FILE.trace [--diff DIR] [--frames A-B] [--tolerance N] [--backends A,B]
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "args.h"
#include "commands.h"
#include "vgpu/replay.h"
#include "vgpu/tools.h"

namespace vgpu::cli {

namespace {

bool isPng(const std::string& path) { return path.size() > 4 && path.compare(path.size() - 4, 4, ".png") == 0; }

}  // namespace

int compare(int argc, char** argv) {
  const char* usage =
      "usage: vgpu compare FILE.shader_test [--diff OUT.png] [--backends vgpu,mesa]\n"
      "       vgpu compare A.png B.png [--tolerance N] [--allow PERCENT] [--diff OUT.png]\n"
      "  Renders the test with both backends (or reads the two images); prints the largest channel\n"
      "  difference, the number of differing pixels and the PSNR; --diff writes first | second |\n"
      "  difference side by side. Images agree when every channel is within the tolerance (the\n"
      "  test's, or N/255 for images, default 3) on all pixels but PERCENT% of them (default 0).\n"
      "  Exit status: 0 when the images agree, 1 when not, 2 on errors.\n"
      "usage: vgpu compare FILE.trace [--diff DIR] [--frames A-B] [--tolerance N] [--backends vgpu,mesa]\n"
      "  Replays an apitrace trace on both GL libraries; prints per frame the largest channel\n"
      "  difference, the differing pixels and the PSNR; --diff writes DIR/frame-NNNN.png (first |\n"
      "  second | difference) for the frames that differ. Exit status: 0 when every frame agrees\n"
      "  within N/255 per channel (default 3) and replayed completely, 1 when not, 2 on errors.\n";
  CompareOptions options;
  int tolerance = 3;
  std::string allow;
  std::vector<std::string> paths;
  TraceCompareOptions traceOptions;
  std::string frames;
  Args args("compare", argc, argv, usage);
  while (args.next()) {
    std::string b;
    if (args.help()) return 0;
    if (args.value("--diff", &options.diffPath)) continue;
    if (args.integer("--tolerance", 0, &tolerance)) continue;
    if (args.value("--allow", &allow)) {
      char* end = nullptr;
      options.allowedPercent = std::strtod(allow.c_str(), &end);
      if (allow.empty() || *end || options.allowedPercent < 0 || options.allowedPercent > 100)
        args.fail("--allow takes a percentage from 0 to 100, got '" + allow + "'");
      continue;
    }
    if (args.value("--frames", &frames)) {
      if (!args.failed() && !replay::parseFrameRange(frames, &traceOptions.firstFrame, &traceOptions.lastFrame))
        args.fail("--frames takes A-B, A- or A (frame numbers from 0), not '" + frames + "'");
      continue;
    }
    if (args.value("--backends", &b)) {
      size_t comma = b.find(',');
      if (args.failed()) break;
      if (comma == std::string::npos) args.fail("--backends takes two names, like vgpu,mesa");
      options.first = b.substr(0, comma);
      options.second = comma == std::string::npos ? "" : b.substr(comma + 1);
    } else if (args.operand() && paths.size() < 2) {
      paths.push_back(args.arg());
    } else if (args.operand()) {
      args.fail("one test file or two images at a time", true);
    } else {
      args.unknown();
    }
  }
  if (args.failed()) return 2;
  if (paths.empty()) return args.usageError();
  const std::string& path = paths[0];
  if (paths.size() == 1 && path.size() > 6 && path.compare(path.size() - 6, 6, ".trace") == 0) {
    traceOptions.diffDir = options.diffPath;
    traceOptions.first = options.first;
    traceOptions.second = options.second;
    traceOptions.tolerance = tolerance;
    return compareTrace(path, traceOptions, std::cout);
  }
  if (paths.size() == 2 || isPng(paths[0])) {
    if (paths.size() != 2 || !isPng(paths[0]) || !isPng(paths[1])) {
      std::cerr << "vgpu compare: two PNG images, or one shader_test file\n";
      return 2;
    }
    if (tolerance > 255) {
      std::cerr << "vgpu compare: --tolerance is at most 255\n";
      return 2;
    }
    options.first = paths[0];
    options.second = paths[1];
    return comparePngFiles(paths[0], paths[1], float(tolerance) / 255.0f, options, std::cout);
  }
  return compareShaderTest(paths[0], options, std::cout);
}

}  // namespace vgpu::cli
