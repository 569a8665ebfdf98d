// vgpu capture on an OSMesa program: apitrace's own `apitrace dump` lists exactly the calls the
// program makes (written out by hand from tests/capture/osmesa_scene.c), with their values, and
// the capture replays.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "dependencies.h"
#include "vgpu/png.h"

namespace fs = std::filesystem;

namespace {

std::string run(const std::string& cmd, int* status) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  if (!p) return out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  *status = pclose(p);
  return out;
}

}  // namespace

TEST(Capture, ApitraceDumpListsTheCallsTheProgramMade) {
  if (access("/usr/bin/apitrace", X_OK) != 0) VGPU_MISSING_DEPENDENCY("apitrace (Debian package apitrace)");
  char dir[] = "/tmp/vgpu-capture-XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  std::string trace = std::string(dir) + "/scene.trace";
  int status = 0;
  std::string out = run(std::string(VGPU_EXE) + " capture -o " + trace + " -- " + OSMESA_SCENE + " " + dir + "/scene.ppm",
                        &status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find("scene.trace: 28 calls"), std::string::npos) << out;

  std::string dump = run("apitrace dump --color=never " + trace, &status);
  ASSERT_EQ(status, 0) << dump;
  std::vector<std::string> names;
  std::istringstream lines(dump);
  for (std::string line; std::getline(lines, line);) {
    size_t sp = line.find(' '), paren = line.find('(');
    if (line.empty() || line[0] < '0' || line[0] > '9' || sp == std::string::npos || paren == std::string::npos) continue;
    names.push_back(line.substr(sp + 1, paren - sp - 1));
  }
  const std::vector<std::string> expected = {
      "OSMesaCreateContextExt", "OSMesaMakeCurrent", "glClearColor", "glClear", "glEnable", "glEnable", "glEnable",
      "glLightfv", "glMaterialfv", "glMatrixMode", "glLoadIdentity", "glOrtho", "glMatrixMode", "glGenLists",
      "glNewList", "glBegin", "glNormal3f", "glVertex3f", "glVertex3f", "glVertex3f", "glEnd", "glEndList",
      "glCallList", "glDisable", "glColor3f", "glRectf", "glFinish", "OSMesaDestroyContext"};
  EXPECT_EQ(names, expected) << dump;
  // Arrays the GL reads are recorded as arrays (GL_LIGHT0 = 16384, GL_POSITION = 4611, GL_FRONT =
  // 1028, GL_AMBIENT_AND_DIFFUSE = 5634), doubles as doubles, results as results.
  EXPECT_NE(dump.find("glLightfv(light = 16384, pname = 4611, params = {0, 0, 1, 0})"), std::string::npos) << dump;
  EXPECT_NE(dump.find("glMaterialfv(face = 1028, pname = 5634, params = {0.9, 0.1, 0.1, 1})"), std::string::npos)
      << dump;
  EXPECT_NE(dump.find("glOrtho(left = -1, right = 1, bottom = -1, top = 1, zNear = -1, zFar = 1)"), std::string::npos)
      << dump;
  EXPECT_NE(dump.find("OSMesaMakeCurrent(ctx = 0x"), std::string::npos) << dump;
  EXPECT_NE(dump.find(", type = 5121, width = 64, height = 64) = 1"), std::string::npos) << dump;
  EXPECT_NE(dump.find("glGenLists(range = 1) = "), std::string::npos) << dump;

  // The capture replays: one frame (the program never swaps) of the program's size, with the lit
  // triangle and the background worked out by hand: red = 0.2 * 0.9 (the light model's ambient
  // times the material's) + 0.9 (diffuse, N.L = 1), clamped to 1; green and blue 0.2 * 0.1 + 0.1.
  std::string png = std::string(dir) + "/replayed";
  std::string replayed = run(std::string(VGPU_EXE) + " replay --no-progress --backend mesa " + trace + " --png-dir " + png,
                             &status);
  EXPECT_EQ(status, 0) << replayed;
  EXPECT_NE(replayed.find("1 frames (0 incomplete), 28 calls"), std::string::npos) << replayed;
  int w = 0, h = 0;
  std::vector<uint8_t> rgba;
  std::string err;
  ASSERT_TRUE(vgpu::readPng(png + "/frame-0000.png", &w, &h, &rgba, &err)) << err;
  ASSERT_EQ(w, 64);
  ASSERT_EQ(h, 64);
  auto near = [&](int x, int y, int r, int g, int b) {
    const uint8_t* p = &rgba[(size_t(y) * 64 + x) * 4];
    EXPECT_LE(std::abs(p[0] - r), 1) << x << "," << y;
    EXPECT_LE(std::abs(p[1] - g), 1) << x << "," << y;
    EXPECT_LE(std::abs(p[2] - b), 1) << x << "," << y;
  };
  near(32, 40, 255, 31, 31);  // the triangle (image rows from the top)
  near(60, 60, 26, 51, 77);   // the clear colour (0.1, 0.2, 0.3)
  near(8, 8, 51, 230, 51);    // the unlit rectangle (0.2, 0.9, 0.2)
  fs::remove_all(dir);
}
