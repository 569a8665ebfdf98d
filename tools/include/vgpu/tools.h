// vgpu tools: the commands built on the devices and the shader_test runner: compare (vgpu
// against Mesa), conformance (the piglit corpus against the expectations, shader_tests and
// glslparser tests), glslparsertest (one compiler test), render (one fragment shader on a
// full-window rectangle).
//
// Errors: each entry point prints what went wrong (file:line where there is one) to its output
// stream and returns the process exit status; nothing is thrown.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace vgpu {

struct CompareOptions {
  std::string diffPath;  // when set: side by side vgpu | mesa | difference, as PNG
  std::string first = "vgpu", second = "mesa";  // the two backends
  double allowedPercent = 0;  // the share of pixels (percent) that may differ beyond the tolerance
};
// Renders the test with both backends and prints the largest channel difference, the number of
// differing pixels and the PSNR. Returns 0 when every pixel agrees within the test's probe
// tolerance, 1 when not, 2 when a backend cannot run it.
int compareShaderTest(const std::string& path, const CompareOptions& options, std::ostream& out);
// The comparison itself, of two w x h RGBA images (top row first) with a probe tolerance per
// channel (as a fraction of 255, rounded up to bytes as piglit does): prints the same report and
// returns 1 when a pixel differs beyond it, 0 when none does, 2 when the sizes are wrong or the
// difference image cannot be written.
int compareImages(const std::vector<uint8_t>& first, const std::vector<uint8_t>& second, int w, int h,
                  const float tolerance[4], const CompareOptions& options, std::ostream& out);
// compareImages on two PNG files (first and second name them in the report) with one tolerance
// for every channel; 2 when one cannot be read or their sizes differ.
int comparePngFiles(const std::string& firstPath, const std::string& secondPath, float tolerance,
                    const CompareOptions& options, std::ostream& out);

// How far two RGBA images of one size are apart (what compareImages reports): the largest channel
// difference, the pixels that differ at all and beyond the tolerance, the PSNR over the compared
// channels.
struct ImageDifference {
  int maxDiff = 0;
  int maxChannel[4] = {0, 0, 0, 0};
  size_t differing = 0, beyond = 0, pixels = 0;
  double psnr = 0;  // infinity when identical
};
// Compares a and b (width x height, RGBA8) channel by channel, the first `channels` of each pixel
// (3 ignores alpha); tolerance[k] is in 1/255. When sideBySide is given it receives a | b |
// difference x16 (opaque, 3*width x height).
ImageDifference measureImages(const uint8_t* a, const uint8_t* b, int width, int height, const int tolerance[4],
                              int channels = 4, std::vector<uint8_t>* sideBySide = nullptr);

struct TraceCompareOptions {
  std::string diffDir;  // when set: DIR/frame-0000.png ... side by side for the frames that differ
  std::string first = "vgpu", second = "mesa";
  int firstFrame = 0, lastFrame = -1;
  int tolerance = 3;  // per channel, in 1/255
  int progress = -1;
};
// Replays the trace on both libraries and prints, per frame, the largest channel difference, the
// differing pixels and the PSNR. Returns 0 when every frame agrees within the tolerance and
// replayed completely on both, 1 when not, 2 when a replay fails.
int compareTrace(const std::string& path, const TraceCompareOptions& options, std::ostream& out);

struct ConformanceOptions {
  std::string backend = "vgpu";
  std::string list;          // test list (TSV, paths in the first column); default: the corpus list
  std::string root;          // directory the listed paths are relative to; default: piglit's
  std::string expectations;  // expectations TSV (path, mesa, vgpu); default: the project's
  std::string jsonPath;      // when set, a JSON report of every test
  std::vector<std::string> filters;  // run only paths containing one of these
  int jobs = 0;                      // parallel tests; 0: one per core
  double timeoutSeconds = 60;        // per test; a test that takes longer is a "timeout"
  std::string executable;            // the vgpu binary that runs each test (default: this one)
  int progress = -1;                 // progress bar: 1 on, 0 off, -1 when the output is a terminal
  bool updateExpectations = false;   // write this run's results into the backend's column
};
// Runs the corpus, each test in its own process (a crash or hang ends only that test), prints a
// summary by directory, every test whose result differs from its expectation and, last,
// "N passed, N warned, N failed, N skipped". A result comes from the test's PIGLIT: line and its
// exit status together (one that disagrees with the line is a crash). Returns 1 when any test's
// result differs from the expectations (a regression, any other change, an unexpected pass, or a
// test with no expected result for the backend), 0 when none does or when updateExpectations
// wrote this run's results into the file, 2 when the run cannot start.
int runConformance(const ConformanceOptions& options, std::ostream& out);

// piglit's glslparsertest on vgpu: ARGS are FILE pass|fail [GLSL_VERSION] [--check-link]
// [EXTENSION...]. Compiles the unit alone (and links it alone with --check-link), prints the
// log and piglit's result line; returns 0 pass, 1 fail, 77 skip (a GLSL version above 1.20 or
// a required extension), 2 for bad arguments.
int runParserTest(const std::vector<std::string>& args, std::ostream& out);

struct RenderOptions {
  std::string fragmentPath;  // required
  std::string vertexPath;    // optional: piglit's passthrough vertex shader otherwise
  std::string outputPath;    // PNG
  int width = 250, height = 250;
  std::vector<std::pair<std::string, std::string>> uniforms;  // NAME=VALUE: "1.0", "0.5 0.5 1 1", "3"
  std::string backend = "vgpu";
};
// Draws one full-window rectangle with the fragment shader and writes the image.
int renderFragment(const RenderOptions& options, std::ostream& out);

}  // namespace vgpu
