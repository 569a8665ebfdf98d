// The replayer on Mesa's libOSMesa against apitrace's own retracer (eglretrace on llvmpipe) for
// the captured programs, and on traces written here: window-system calls, object names mapped
// from the trace's to the library's, calls beyond GL 2.1, unknown calls, bad traces.
#include <vgpu/png.h>
#include <vgpu/replay.h>
#include <vgpu/trace.h>

#include <gtest/gtest.h>

#include "dependencies.h"
#include "trace_writing.h"
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

using namespace vgpu;
using namespace vgpu::testing;
namespace fs = std::filesystem;

namespace {

std::string tempDir() {
  char dir[] = "/tmp/vgpu-replay-XXXXXX";
  return mkdtemp(dir) ? dir : "/tmp";
}

struct Frames {
  std::vector<replay::FrameReport> reports;
  std::vector<replay::Image> images;
  replay::Result result;
  std::string log;
};

Frames replayOn(const std::string& backend, const std::string& path) {
  Frames f;
  std::string err;
  auto lib = replay::openLibrary(backend, &err);
  EXPECT_NE(lib, nullptr) << err;
  if (!lib) return f;
  replay::Options o;
  o.progress = 0;
  o.onFrame = [&](const replay::FrameReport& r, const replay::Image& img) {
    f.reports.push_back(r);
    f.images.push_back(img);
  };
  std::ostringstream log;
  f.result = replay::replay(path, *lib, o, log);
  f.log = log.str();
  return f;
}

bool haveMesa() {
  std::string err;
  return replay::openLibrary("mesa", &err) != nullptr;
}

}  // namespace

TEST(Replay, CapturedProgramsOnMesaMatchApitracesOwnRetracerExactly) {
  if (access("/usr/bin/eglretrace", X_OK) != 0 || !haveMesa())
    VGPU_MISSING_DEPENDENCY("eglretrace (apitrace) and libOSMesa.so.8 (libosmesa6)");
  for (const char* name : {"glxgears", "superquadrics", "morph3d"}) {
    std::string trace = std::string(VGPU_TEST_SOURCE_DIR) + "/tests/trace/data/" + name + ".trace";
    std::string dir = tempDir();
    std::string cmd = "WAFFLE_PLATFORM=surfaceless_egl eglretrace -s " + dir + "/ref- " + trace + " >/dev/null 2>&1";
    ASSERT_EQ(system(cmd.c_str()), 0) << cmd;
    std::vector<std::string> refs;
    for (auto& e : fs::directory_iterator(dir)) refs.push_back(e.path());
    std::sort(refs.begin(), refs.end());  // named by call number, zero-padded
    Frames f = replayOn("mesa", trace);
    ASSERT_EQ(f.result.error, "") << name;
    ASSERT_EQ(f.images.size(), refs.size()) << name;
    for (size_t i = 0; i < refs.size(); ++i) {
      int w = 0, h = 0;
      std::vector<uint8_t> ref;
      std::string err;
      ASSERT_TRUE(readPng(refs[i], &w, &h, &ref, &err)) << err;
      ASSERT_EQ(w, f.images[i].width) << name << " frame " << i;
      ASSERT_EQ(h, f.images[i].height) << name << " frame " << i;
      // The swap's call number names apitrace's snapshot.
      EXPECT_NE(refs[i].find(std::to_string(f.reports[i].lastCall) + ".png"), std::string::npos) << refs[i];
      size_t differing = 0;
      for (size_t p = 0; p < ref.size(); p += 4)
        for (int k = 0; k < 3; ++k) differing += ref[p + k] != f.images[i].rgba[p + k];
      EXPECT_EQ(differing, 0u) << name << " frame " << i;
      EXPECT_TRUE(f.reports[i].incomplete.empty()) << name << " frame " << i;
    }
    fs::remove_all(dir);
  }
}

TEST(Replay, ObjectNamesAndUniformLocationsAreMappedFromTheTraces) {
  if (!haveMesa()) VGPU_MISSING_DEPENDENCY("libOSMesa.so.8 (Debian package libosmesa6)");
  std::string dir = tempDir();
  // Names no GL would choose on a fresh context: only a mapped replay draws blue.
  std::string path = writeTrace(dir, [](trace::Writer& w) {
    clearTo(w, 1, 0, 0);
    trace::Value prog = useProgram(w, "void main() { gl_Position = gl_Vertex; }",
                                   "uniform vec4 c; void main() { gl_FragColor = c; }");
    trace::Value loc = trace::Value::sint(99);
    w.write(w.function("glGetUniformLocation", {"program", "name"}), {prog, trace::Value::string("c")}, &loc);
    w.write(w.function("glUniform4f", {"location", "v0", "v1", "v2", "v3"}),
            {loc, trace::Value::real(0.f), trace::Value::real(0.f), trace::Value::real(1.f), trace::Value::real(1.f)});
    quad(w);
  });
  Frames f = replayOn("mesa", path);
  ASSERT_EQ(f.result.error, "");
  ASSERT_EQ(f.images.size(), 1u);
  ASSERT_EQ(f.images[0].width, 8);
  const uint8_t* px = &f.images[0].rgba[(4 * 8 + 4) * 4];
  EXPECT_EQ(px[0], 0);
  EXPECT_EQ(px[1], 0);
  EXPECT_EQ(px[2], 255);
  fs::remove_all(dir);
}

// A glReadPixels into a pixel pack buffer is a query that changes the buffer: the replay runs it
// (with the traced offset, not a buffer of its own), so that the buffer then drawn from as the
// unpack buffer holds the red read before the green clear.
TEST(Replay, ReadsIntoAPixelPackBufferAreReplayed) {
  std::string dir = tempDir();
  std::string path = writeTrace(dir, [](trace::Writer& w) {
    enum : int64_t { kPack = 0x88EB, kUnpack = 0x88EC, kStreamCopy = 0x88E2, kRgba = 0x1908, kUByte = 0x1401 };
    clearTo(w, 1, 0, 0);
    const trace::Value buffer = trace::Value::uint(4321);  // a name no GL would choose first
    w.write(w.function("glGenBuffers", {"n", "buffers"}), {trace::Value::sint(1), trace::Value::array({buffer})});
    auto* bind = w.function("glBindBuffer", {"target", "buffer"});
    w.write(bind, {trace::Value::uint(kPack), buffer});
    w.write(w.function("glBufferData", {"target", "size", "data", "usage"}),
            {trace::Value::uint(kPack), trace::Value::sint(8 * 8 * 4), trace::Value::null(),
             trace::Value::uint(kStreamCopy)});
    w.write(w.function("glReadPixels", {"x", "y", "width", "height", "format", "type", "pixels"}),
            {trace::Value::sint(0), trace::Value::sint(0), trace::Value::sint(8), trace::Value::sint(8),
             trace::Value::uint(kRgba), trace::Value::uint(kUByte), trace::Value::null()});
    w.write(bind, {trace::Value::uint(kPack), trace::Value::uint(0)});
    clearTo(w, 0, 1, 0);
    w.write(bind, {trace::Value::uint(kUnpack), buffer});
    w.write(w.function("glWindowPos2i", {"x", "y"}), {trace::Value::sint(0), trace::Value::sint(0)});
    w.write(w.function("glDrawPixels", {"width", "height", "format", "type", "pixels"}),
            {trace::Value::sint(8), trace::Value::sint(8), trace::Value::uint(kRgba), trace::Value::uint(kUByte),
             trace::Value::null()});
  });
  for (const char* backend : {"vgpu", "mesa"}) {
    if (std::string(backend) == "mesa" && !haveMesa()) continue;
    Frames f = replayOn(backend, path);
    ASSERT_EQ(f.result.error, "") << backend;
    ASSERT_EQ(f.images.size(), 1u) << backend;
    EXPECT_EQ(f.reports[0].incomplete.size(), 0u) << backend;
    const uint8_t* px = &f.images[0].rgba[(4 * 8 + 4) * 4];
    EXPECT_EQ(px[0], 255) << backend;
    EXPECT_EQ(px[1], 0) << backend;
    EXPECT_EQ(px[2], 0) << backend;
  }
  fs::remove_all(dir);
}

TEST(Replay, CallsBeyondGL21AreSkippedAndMarkTheFrameIncomplete) {
  if (!haveMesa()) VGPU_MISSING_DEPENDENCY("libOSMesa.so.8 (Debian package libosmesa6)");
  std::string dir = tempDir();
  std::string path = writeTrace(dir, [](trace::Writer& w) {
    clearTo(w, 0, 1, 0);
    auto* vao = w.function("glGenVertexArrays", {"n", "arrays"});
    w.write(vao, {trace::Value::sint(1), trace::Value::array({trace::Value::uint(1)})});
    w.write(vao, {trace::Value::sint(1), trace::Value::array({trace::Value::uint(2)})});
    w.write(w.function("myOwnFunction", {"x"}), {trace::Value::sint(1)});
    w.write(w.function("myOwnFunction", {"x"}), {trace::Value::sint(2)});
  });
  Frames f = replayOn("mesa", path);
  ASSERT_EQ(f.result.error, "");
  ASSERT_EQ(f.reports.size(), 1u);
  ASSERT_EQ(f.reports[0].incomplete.size(), 1u);
  EXPECT_EQ(f.reports[0].incomplete[0], "glGenVertexArrays beyond GL 2.1 (2 calls)");
  // Said once per function, with the first call's number.
  EXPECT_EQ(f.log,
            "call 5: glGenVertexArrays is beyond OpenGL 2.1 and the extensions vgpu offers; skipped\n"
            "call 7: warning: unknown function myOwnFunction; skipped\n");
  EXPECT_EQ(f.images[0].rgba[1], 255);  // the clear before still happened
  fs::remove_all(dir);
}

TEST(Replay, ATruncatedTraceEndsWithAnErrorNamingTheCall) {
  if (!haveMesa()) VGPU_MISSING_DEPENDENCY("libOSMesa.so.8 (Debian package libosmesa6)");
  std::string dir = tempDir();
  // A 1.5 MiB texture: the trace spans two compressed chunks, the second holding the end of
  // call 3's pixels.
  std::string path = writeTrace(dir, [](trace::Writer& w) {
    std::vector<uint8_t> pixels(1536 * 256 * 4, 0x80);
    w.write(w.function("glTexImage2D", {"target", "level", "internalformat", "width", "height", "border", "format",
                                        "type", "pixels"}),
            {trace::Value::uint(0x0DE1), trace::Value::sint(0), trace::Value::sint(0x1908), trace::Value::sint(1536),
             trace::Value::sint(256), trace::Value::sint(0), trace::Value::uint(0x1908), trace::Value::uint(0x1401),
             trace::Value::blob(pixels.data(), pixels.size())});
    clearTo(w, 0, 0, 1);
  });
  // Cut the second chunk short.
  fs::resize_file(path, fs::file_size(path) - 3);
  Frames f = replayOn("mesa", path);
  EXPECT_NE(f.result.error.find("t.trace: call 3: error: truncated trace: the file ends inside the compressed chunk"),
            std::string::npos)
      << f.result.error;
  EXPECT_EQ(f.images.size(), 0u);
  Frames missing = replayOn("mesa", dir + "/none.trace");
  EXPECT_NE(missing.result.error.find("none.trace: error: cannot open"), std::string::npos) << missing.result.error;
  fs::remove_all(dir);
}

TEST(Replay, FrameRanges) {
  int a = 0, b = 0;
  EXPECT_TRUE(replay::parseFrameRange("2-5", &a, &b));
  EXPECT_EQ(a, 2);
  EXPECT_EQ(b, 5);
  EXPECT_TRUE(replay::parseFrameRange("3-", &a, &b));
  EXPECT_EQ(b, -1);
  EXPECT_TRUE(replay::parseFrameRange("4", &a, &b));
  EXPECT_EQ(a, 4);
  EXPECT_EQ(b, 4);
  EXPECT_FALSE(replay::parseFrameRange("5-2", &a, &b));
  EXPECT_FALSE(replay::parseFrameRange("x", &a, &b));
  EXPECT_FALSE(replay::parseFrameRange("1-2x", &a, &b));
  EXPECT_FALSE(replay::parseFrameRange("-1", &a, &b));
}
