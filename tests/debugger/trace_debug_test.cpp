// Debugging a draw of an apitrace trace: glxgears (fixed-function lighting in display lists),
// replayed on vgpu up to a frame. The values checked are worked out by hand from the calls of
// the trace (apitrace dump lists them):
//   call 9    glLightfv(GL_LIGHT0, GL_POSITION, {5, 5, 10, 0}) with the identity modelview
//   call 16   glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, {0.8, 0.1, 0, 1}) (the red gear)
//   call 1351-1357  glRotatef(20, 1, 0, 0), glRotatef(30, 0, 1, 0), glTranslatef(-3, -2, 0),
//                   glCallList(1): the red gear, whose front face has the normal (0, 0, 1)
// Pixel (60, 100) of frame 0 lies on that front face (flat shaded): its colour is GL's lighting
// equation with the scene ambient 0.2 and light 0's default diffuse 1.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "vgpu/debugger.h"
#include "vgpu/json.h"
#include "vgpu/png.h"
#include "trace_writing.h"

namespace vgpu {
namespace {

const std::string kGears = std::string(VGPU_TEST_SOURCE_DIR) + "/tests/trace/data/glxgears.trace";

// The red gear's front-face normal in eye coordinates: Rx(20) Ry(30) (0, 0, 1).
void eyeNormal(double n[3]) {
  const double pi = std::acos(-1.0), a = 20 * pi / 180, b = 30 * pi / 180;
  double x = std::sin(b), y = 0, z = std::cos(b);        // Ry(30)
  n[0] = x;
  n[1] = y * std::cos(a) - z * std::sin(a);              // Rx(20)
  n[2] = y * std::sin(a) + z * std::cos(a);
}
// n . L with L the light's direction normalize(5, 5, 10).
double nDotL() {
  double n[3];
  eyeNormal(n);
  return (5 * n[0] + 5 * n[1] + 10 * n[2]) / std::sqrt(150.0);
}

struct Session {
  int status = -1;
  std::string out, log;
};

// The fragment at pixel (x, y) of the draw the pixel selects in `frame`.
DebugOptions gears(int frame, int x, int y) {
  DebugOptions o;
  o.path = kGears;
  o.frame = frame;
  o.pixelX = o.target.x = x;
  o.pixelY = o.target.y = y;
  return o;
}

Session debugGears(int frame, int x, int y, const std::string& script, int vertex = -1, int call = -1, bool json = false) {
  DebugOptions o = gears(frame, x, y);
  o.call = call;
  if (vertex >= 0) {
    o.target.kind = DebugTarget::Kind::Vertex;
    o.target.vertex = vertex;
  }
  o.json = json;
  std::istringstream in(script);
  std::ostringstream out, log;
  Session r;
  r.status = debugTrace(o, in, out, log, false);
  r.out = out.str();
  r.log = log.str();
  return r;
}

// The numbers printed after `prefix` (the first one in the output): a vector's "(a, b, c, d)"
// or a scalar, up to the end of the line.
std::vector<double> numbersAfter(const std::string& out, const std::string& prefix) {
  std::vector<double> v;
  size_t p = out.find(prefix);
  if (p == std::string::npos) return v;
  p += prefix.size();
  std::string text = out.substr(p, out.find('\n', p) - p);
  size_t open = text.find('(');
  std::string list = open == std::string::npos ? text : text.substr(open + 1, text.find(')') - open - 1);
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(std::stod(item));
  return v;
}
// ... of "NAME = VALUE", as print shows it.
std::vector<double> printed(const std::string& out, const std::string& name) {
  return numbersAfter(out, "\n" + name + " = ");
}

TEST(TraceDebug, AFragmentOfGlxgearsStepsThroughTheFixedFunctionShader) {
  Session r = debugGears(0, 60, 100, "break main\nrun\nstep\nprint color\nreverse-step\nwhere\ncontinue\n");
  ASSERT_EQ(r.status, 0) << r.out << r.log;
  // The history: one draw covers the pixel, call 1357, and the debugger opens it.
  EXPECT_NE(r.out.find("history of pixel (60, 100) in frame 0: 1 draw covers it\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  call 1357 glCallList (draw 1, fixed-function vertex, fixed-function fragment): written"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("debugging call 1357 glCallList (draw 1)\n"), std::string::npos) << r.out;
  // The breakpoint stops in the generated fragment shader; a step runs its first line.
  EXPECT_NE(r.out.find("Breakpoint 1, main () at fixed-function fragment shader:7\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("main () at fixed-function fragment shader:8\n8\t    gl_FragColor = color;"), std::string::npos)
      << r.out;
  // color = gl_Color: the lit front face, c = a_cm * 0.2 + (n . L) d_cm (equation 2.5; no specular).
  std::vector<double> c = printed(r.out, "color");
  ASSERT_EQ(c.size(), 4u) << r.out;
  double d = nDotL();
  EXPECT_NEAR(c[0], 0.8 * 0.2 + d * 0.8, 1e-5);
  EXPECT_NEAR(c[1], 0.1 * 0.2 + d * 0.1, 1e-5);
  EXPECT_EQ(c[2], 0.0);
  EXPECT_EQ(c[3], 1.0);
  // reverse-step goes back to line 7; continue runs to the end: the pixel written is the colour
  // in 8 bits.
  EXPECT_NE(r.out.find("(vgpu) reverse-step\nmain () at fixed-function fragment shader:7\n"), std::string::npos)
      << r.out;
  std::vector<double> wrote = numbersAfter(
      r.out, "[the fragment shader finished] draw 1, fragment shader at pixel (60, 100), lane 0 of its quad: wrote ");
  ASSERT_EQ(wrote.size(), 4u) << r.out;
  EXPECT_NEAR(wrote[0], std::round((0.16 + 0.8 * d) * 255) / 255, 1e-6);
  EXPECT_NEAR(wrote[1], std::round((0.02 + 0.1 * d) * 255) / 255, 1e-6);
}

// A vertex shader breakpoint in a pixel session stops in each vertex of the primitive that made
// the pixel's fragment (the generated fixed-function vertex shader here): the gl_Position each one
// computes, through the viewport of the 300x300 drawable, makes a triangle that holds the pixel's
// centre. Then the fragment shader runs.
TEST(TraceDebug, AVertexBreakpointStopsInTheVerticesOfThePixelsPrimitive) {
  std::string step = "next\nprint gl_Position\ncontinue\n";
  Session r = debugGears(0, 60, 100, "break vertex:main\nrun\n" + step + step + step);
  ASSERT_EQ(r.status, 0) << r.out << r.log;
  std::regex stop(R"(\[Switching to thread (\d) \(vertex (\d+) \(index \d+\) of the triangle\)\]\nBreakpoint 1, main \(\) at fixed-function vertex shader:)");
  std::regex position(R"(gl_Position = vec4\(([-0-9.e]+), ([-0-9.e]+), ([-0-9.e]+), ([-0-9.e]+)\))");
  std::vector<std::array<double, 2>> win;
  std::vector<int> threads;
  for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), stop); it != std::sregex_iterator(); ++it)
    threads.push_back(std::stoi((*it)[1]));
  for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), position); it != std::sregex_iterator(); ++it) {
    double x = std::stod((*it)[1]), y = std::stod((*it)[2]), w = std::stod((*it)[4]);
    win.push_back({(x / w + 1) * 150, (y / w + 1) * 150});
  }
  EXPECT_EQ(threads, (std::vector<int>{1, 2, 3})) << r.out;
  ASSERT_EQ(win.size(), 3u) << r.out;
  // The pixel's centre is on the same side of each edge as the opposite vertex.
  const double px = 60.5, py = 100.5;
  for (int e = 0; e < 3; ++e) {
    const auto& a = win[size_t(e)];
    const auto& b = win[size_t((e + 1) % 3)];
    const auto& c = win[size_t((e + 2) % 3)];
    auto side = [&](double x, double y) { return (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]); };
    EXPECT_GT(side(px, py) * side(c[0], c[1]), 0.0) << "edge " << e << "\n" << r.out;
  }
  EXPECT_NE(r.out.find("[the fragment shader finished] draw 1, fragment shader at pixel (60, 100)"), std::string::npos)
      << r.out;
}

TEST(TraceDebug, AVertexOfTheDrawHasTheTracesLight) {
  Session r = debugGears(0, 60, 100,
                     "break 25\nrun\nprint gl_LightSource[0].position\nprint VP0\nprint normal\n"
                     "break fixed-function vertex shader:35\ncontinue\nnext\nprint frontNdotVP0\nreverse-next\n"
                     "print gl_FrontMaterial.diffuse\n",
                     0);
  ASSERT_EQ(r.status, 0) << r.out << r.log;
  EXPECT_NE(r.out.find("debugging call 1357 glCallList (draw 1)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Breakpoint 1 at fixed-function vertex shader, line 25\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Breakpoint 1, main () at fixed-function vertex shader:25\n"), std::string::npos) << r.out;
  // The light's position as call 9 set it (eye coordinates: the modelview was the identity).
  EXPECT_NE(r.out.find("\ngl_LightSource[0].position = vec4(5, 5, 10, 0)\n"), std::string::npos) << r.out;
  std::vector<double> vp = printed(r.out, "VP0"), n = printed(r.out, "normal");
  ASSERT_EQ(vp.size(), 3u) << r.out;
  ASSERT_EQ(n.size(), 3u) << r.out;
  double hand[3];
  eyeNormal(hand);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(vp[size_t(k)], (k == 2 ? 10 : 5) / std::sqrt(150.0), 1e-5) << k;
    EXPECT_NEAR(n[size_t(k)], hand[k], 1e-5) << k;
  }
  // A breakpoint by the listing's name; next runs line 35, the diffuse term.
  EXPECT_NE(r.out.find("Breakpoint 2, main () at fixed-function vertex shader:35\n"), std::string::npos) << r.out;
  std::vector<double> ndl = printed(r.out, "frontNdotVP0");
  ASSERT_EQ(ndl.size(), 1u) << r.out;
  EXPECT_NEAR(ndl[0], nDotL(), 1e-5);
  EXPECT_NE(r.out.find("(vgpu) reverse-next\nmain () at fixed-function vertex shader:35\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\ngl_FrontMaterial.diffuse = vec4(0.8, 0.1, 0, 1)\n"), std::string::npos) << r.out;
}

// Without a pixel: vertex V of the last draw of call C that has one. glxgears' gear() draws six
// primitives (front face, front teeth sides, back face, back teeth sides, outer teeth faces,
// inner cylinder), so call 1357's last draw is draw 6, the inner cylinder of the red gear
// (r0 = 1, width = 1), whose first vertex is (r0 cos 0, r0 sin 0, -width / 2) with the normal
// (-cos 0, -sin 0, 0).
TEST(TraceDebug, AVertexOfACallsLastDrawWithoutAPixel) {
  DebugOptions o = gears(0, 0, 0);
  o.tracePixel = false;
  o.call = 1357;
  o.target.kind = DebugTarget::Kind::Vertex;
  o.target.vertex = 0;
  std::istringstream in("print gl_Vertex\nprint gl_Normal\nbreak 24\nrun\nprint normal\ninfo draw\n");
  std::ostringstream out, log;
  ASSERT_EQ(debugTrace(o, in, out, log, false), 0) << out.str();
  const std::string r = out.str();
  EXPECT_EQ(r.find("history of"), std::string::npos) << r;
  EXPECT_NE(r.find("vgpu debug: " + kGears + ", draw 6, vertex shader for vertex 0 (lane 0)"), std::string::npos) << r;
  EXPECT_NE(r.find("\ngl_Vertex = vec4(1, 0, -0.5, 1)\n"), std::string::npos) << r;
  // info draw: the call (apitrace dump: 1357 glCallList(list = 1)) and the draw.
  EXPECT_NE(r.find("(vgpu) info draw\ncall 1357 glCallList in frame 0: draw 6, vertex shader for vertex 0"),
            std::string::npos)
      << r;
  std::vector<double> given = printed(r, "gl_Normal"), n = printed(r, "normal");
  ASSERT_EQ(given.size(), 3u) << r;
  ASSERT_EQ(n.size(), 3u) << r;
  EXPECT_EQ(given, (std::vector<double>{-1, 0, 0}));
  // Rx(20) Ry(30) (-1, 0, 0) = (-cos 30, -sin 30 sin 20, sin 30 cos 20).
  const double pi = std::acos(-1.0), a = 20 * pi / 180, b = 30 * pi / 180;
  EXPECT_NEAR(n[0], -std::cos(b), 1e-5);
  EXPECT_NEAR(n[1], -std::sin(b) * std::sin(a), 1e-5);
  EXPECT_NEAR(n[2], std::sin(b) * std::cos(a), 1e-5);

  // A call of another frame, a call that draws nothing, a vertex no draw of the call has.
  auto fails = [&](int frame, int call, int vertex) {
    DebugOptions bad = o;
    bad.frame = frame;
    bad.call = call;
    bad.target.vertex = vertex;
    std::istringstream none("");
    std::ostringstream msg;
    EXPECT_EQ(debugTrace(bad, none, msg, log, false), 1) << msg.str();
    return msg.str();
  };
  EXPECT_EQ(fails(0, 1401, 0), kGears + ": error: call 1401 is not in frame 0 (calls 0 to 1370)\n");
  EXPECT_NE(fails(2, 1357, 0).find(": error: call 1357 is not in frame 2 (calls "), std::string::npos);
  EXPECT_EQ(fails(0, 1358, 0), kGears + ": error: call 1358 made no draw\n");
  EXPECT_EQ(fails(0, 1357, 99999), kGears + ": error: no draw has a vertex 99999 (call 1357 made 6 draws)\n");
}

// An indexed draw shades each index it names once, in the order of first use: the invocation of a
// position in the draw is that of its index. glDrawElements(GL_TRIANGLES) of {0, 1, 2, 2, 1, 3}
// over four corners shades vertices 0-3 in lanes 0-3; position 3 fetches index 2 (lane 2) and
// position 5 index 3 (lane 3), though the draw shaded only four vertices.
TEST(TraceDebug, AVertexOfAnIndexedDrawIsTheInvocationOfItsIndex) {
  const std::string dir = ::testing::TempDir() + "/trace_debug_indexed";
  std::filesystem::create_directories(dir);
  const float corners[8] = {-1, -1, 1, -1, -1, 1, 1, 1};
  const uint16_t indices[6] = {0, 1, 2, 2, 1, 3};
  std::string path = testing::writeTrace(dir, [&](trace::Writer& w) {
    testing::clearTo(w, 0, 0, 0);
    testing::useProgram(w, "varying vec4 p;\nvoid main()\n{\n    p = gl_Vertex * 0.5;\n    gl_Position = gl_Vertex;\n}\n",
                        "varying vec4 p;\nvoid main() { gl_FragColor = p + 0.5; }\n");
    w.write(w.function("glVertexPointer", {"size", "type", "stride", "pointer"}),
            {trace::Value::sint(2), trace::Value::uint(0x1406 /* GL_FLOAT */), trace::Value::sint(0),
             trace::Value::blob(corners, sizeof corners)});
    w.write(w.function("glEnableClientState", {"array"}), {trace::Value::uint(0x8074 /* GL_VERTEX_ARRAY */)});
    w.write(w.function("glDrawElements", {"mode", "count", "type", "indices"}),
            {trace::Value::uint(4 /* GL_TRIANGLES */), trace::Value::sint(6), trace::Value::uint(0x1403 /* GL_UNSIGNED_SHORT */),
             trace::Value::blob(indices, sizeof indices)});
  });
  auto debugVertex = [&](int vertex, const std::string& script) {
    DebugOptions o;
    o.path = path;
    o.frame = 0;
    o.tracePixel = false;
    o.call = 18;  // 0-2 the window system, 3-4 the clear, 5-15 the program, 16-17 the array
    o.target.kind = DebugTarget::Kind::Vertex;
    o.target.vertex = vertex;
    std::istringstream in(script);
    std::ostringstream out, log;
    EXPECT_EQ(debugTrace(o, in, out, log, false), 0) << out.str() << log.str();
    return out.str();
  };
  std::string r = debugVertex(3, "break 4\nrun\nprint gl_Vertex\nquad gl_Vertex.x\n");
  EXPECT_NE(r.find("vertex shader for vertex 3 (lane 2)"), std::string::npos) << r;
  EXPECT_NE(r.find("\ngl_Vertex = vec4(-1, 1, 0, 1)\n"), std::string::npos) << r;  // corner 2, not corner 3
  EXPECT_NE(r.find("  lane 0 vertex 0 (index 0): gl_Vertex.x = -1\n"), std::string::npos) << r;
  EXPECT_NE(r.find("  lane 1 vertex 1 (index 1): gl_Vertex.x = 1\n"), std::string::npos) << r;
  EXPECT_NE(r.find("* lane 2 vertex 3 (index 2): gl_Vertex.x = -1\n"), std::string::npos) << r;
  EXPECT_NE(r.find("  lane 3 vertex 5 (index 3): gl_Vertex.x = 1\n"), std::string::npos) << r;
  r = debugVertex(5, "print gl_Vertex\nprint gl_Position\n");
  EXPECT_NE(r.find("vertex shader for vertex 5 (lane 3)"), std::string::npos) << r;
  EXPECT_NE(r.find("\ngl_Vertex = vec4(1, 1, 0, 1)\n"), std::string::npos) << r;
  std::filesystem::remove_all(dir);
}

TEST(TraceDebug, PngIsTheFrameWithTheQuadOutlined) {
  // Frame 2: the gears have turned about z, which leaves the red gear's face normal as it was;
  // the face still covers (60, 100).
  std::string png = ::testing::TempDir() + "/trace_debug_frame.png";
  DebugOptions o = gears(2, 60, 100);
  o.png = png;
  std::istringstream in("");
  std::ostringstream out, log;
  ASSERT_EQ(debugTrace(o, in, out, log, false), 0) << out.str();
  int w = 0, h = 0;
  std::vector<uint8_t> rgba;
  std::string error;
  ASSERT_TRUE(readPng(png, &w, &h, &rgba, &error)) << error;
  ASSERT_EQ(w, 300);
  ASSERT_EQ(h, 300);
  auto at = [&](int x, int y) { return &rgba[(size_t(h - 1 - y) * size_t(w) + size_t(x)) * 4]; };
  // The pixel: the lit front face in 8 bits (the debugged run shades only its quad; the PNG is
  // the whole frame replayed), opaque.
  const uint8_t* p = at(60, 100);
  double d = nDotL();
  EXPECT_EQ(int(p[0]), int(std::lround((0.16 + 0.8 * d) * 255)));
  EXPECT_EQ(int(p[1]), int(std::lround((0.02 + 0.1 * d) * 255)));
  EXPECT_EQ(int(p[2]), 0);
  EXPECT_EQ(int(p[3]), 255);
  // The ring around the quad (60..61, 100..101): yellow, cyan where it touches the pixel.
  const uint8_t* corner = at(59, 99);
  EXPECT_EQ(std::vector<int>(corner, corner + 4), (std::vector<int>{255, 255, 0, 255}));
  const uint8_t* left = at(59, 100);
  EXPECT_EQ(std::vector<int>(left, left + 4), (std::vector<int>{0, 255, 255, 255}));
  // The background (glxgears clears to (0, 0, 0, 0)) is written opaque, as the window shows it.
  const uint8_t* bg = at(2, 297);
  EXPECT_EQ(std::vector<int>(bg, bg + 4), (std::vector<int>{0, 0, 0, 255}));
}

TEST(TraceDebug, JsonHasTheHistoryThenTheSession) {
  Session r = debugGears(0, 60, 100, "print gl_FragCoord.xy\n", -1, -1, true);
  ASSERT_EQ(r.status, 0) << r.out;
  std::vector<Json> events;
  std::stringstream ss(r.out);
  std::string line;
  while (std::getline(ss, line)) {
    Json j;
    std::string error;
    ASSERT_TRUE(Json::parse(line, &j, &error)) << line << ": " << error;
    events.push_back(j);
  }
  ASSERT_GE(events.size(), 3u) << r.out;
  EXPECT_EQ(events[0]["event"].asString(), "history");
  ASSERT_EQ(events[0]["draws"].items().size(), 1u);
  EXPECT_EQ(events[0]["draws"].items()[0]["call"].asNumber(), 1357);
  EXPECT_EQ(events[0]["draws"].items()[0]["result"].asString(), "written");
  EXPECT_EQ(events[0]["selected"]["draw"].asNumber(), 1);
  EXPECT_EQ(events[1]["event"].asString(), "start");
  EXPECT_EQ(events[1]["stage"].asString(), "fragment");
  EXPECT_EQ(events[1]["origin"].asString(), "call 1357 glCallList in frame 0");
  // The pixel's centre.
  EXPECT_NE(r.out.find("vec2(60.5, 100.5)"), std::string::npos) << r.out;
}

TEST(TraceDebug, BadTargetsAreErrorsThatSayWhy) {
  // The top-left corner of glxgears' window is background: no draw covers it.
  Session r = debugGears(0, 2, 297, "");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("history of pixel (2, 297) in frame 0: 0 draws cover it\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(kGears + ": error: no draw of frame 0 covers pixel (2, 297)\n"), std::string::npos) << r.out;
  // The trace has 5 frames (apitrace counts the same: 5 glXSwapBuffers).
  r = debugGears(5, 60, 100, "");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, kGears + ": error: the trace has 5 frames (0 to 4), not frame 5\n");
  // A call that does not draw the pixel (1358 is the glPopMatrix after the red gear).
  r = debugGears(0, 60, 100, "", -1, 1358);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find(kGears + ": error: call 1358 does not draw pixel (60, 100) in frame 0\n"), std::string::npos)
      << r.out;
  r = debugGears(0, 300, 100, "");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("pixel (300, 100) is outside frame 0's 300x300 drawable"), std::string::npos) << r.out;
  // A vertex the draw does not have.
  r = debugGears(0, 60, 100, "", 1000000);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find(kGears + ": error: draw 1 does not have a vertex 1000000\n"), std::string::npos) << r.out;
}

// A GLSL program in a trace (written here: the captured programs are fixed-function): the
// listings are the sources the trace gave glShaderSource, with their own line numbers, and the
// uniform is what the trace's glUniform4f set through its own location (99, mapped).
TEST(TraceDebug, AGlslProgramIsListedAsTheTraceGaveIt) {
  const std::string dir = ::testing::TempDir() + "/trace_debug_glsl";
  std::filesystem::create_directories(dir);
  const std::string fragment =
      "uniform vec4 c;\n"
      "varying vec2 pos;\n"
      "void main()\n"
      "{\n"
      "    float k = pos.x * 0.5 + 0.5;\n"
      "    gl_FragColor = c * k;\n"
      "}\n";
  std::string path = testing::writeTrace(dir, [&](trace::Writer& w) {
    testing::clearTo(w, 1, 0, 0);
    trace::Value prog = testing::useProgram(w, "varying vec2 pos;\nvoid main()\n{\n    pos = gl_Vertex.xy;\n"
                                               "    gl_Position = gl_Vertex;\n}\n",
                                            fragment);
    trace::Value loc = trace::Value::sint(99);
    w.write(w.function("glGetUniformLocation", {"program", "name"}), {prog, trace::Value::string("c")}, &loc);
    w.write(w.function("glUniform4f", {"location", "v0", "v1", "v2", "v3"}),
            {loc, trace::Value::real(0.f), trace::Value::real(0.f), trace::Value::real(1.f), trace::Value::real(1.f)});
    testing::quad(w);
  });
  DebugOptions o;
  o.path = path;
  o.frame = 0;
  o.pixelX = o.target.x = 6;
  o.pixelY = o.target.y = 2;
  std::istringstream in("list 1\nbreak 6\nrun\nprint k\nprint c\nnext\n");
  std::ostringstream out, log;
  ASSERT_EQ(debugTrace(o, in, out, log, false), 0) << out.str() << log.str();
  const std::string r = out.str();
  // Calls 0-2 the window system, 3-4 the clear, 5-15 the program (two shaders of three calls
  // each, create, two attaches, link, use), 16-17 the uniform, 18-23 the quad (glBegin, four
  // glVertex2f, glEnd: the draw is made at glEnd).
  EXPECT_NE(r.find("  call 23 glEnd (draw 1, GLSL vertex, GLSL fragment): written"), std::string::npos) << r;
  // The fragment shader's own lines, numbered from 1.
  EXPECT_NE(r.find("(vgpu) list 1\n1\tuniform vec4 c;\n2\tvarying vec2 pos;\n"), std::string::npos) << r;
  EXPECT_NE(r.find("Breakpoint 1, main () at fragment shader:6\n6\t    gl_FragColor = c * k;\n"), std::string::npos)
      << r;
  // pos.x at the pixel's centre: (6.5 / 8) * 2 - 1 = 0.625, so k = 0.8125.
  EXPECT_NE(r.find("\nk = 0.8125\n"), std::string::npos) << r;
  EXPECT_NE(r.find("\nc = vec4(0, 0, 1, 1)\n"), std::string::npos) << r;
  // c * k = (0, 0, 0.8125, 0.8125), 207 / 255 in 8 bits.
  EXPECT_NE(r.find("wrote vec4(0, 0, " + std::to_string(207 / 255.0).substr(0, 8)), std::string::npos) << r;
  std::filesystem::remove_all(dir);
}

TEST(TraceDebug, HistoryHasTheScissoredDrawAndInfoDrawTheState) {
  const std::string dir = ::testing::TempDir() + "/trace_debug_scissor";
  std::filesystem::create_directories(dir);
  std::string path = testing::writeTrace(dir, [&](trace::Writer& w) {
    auto* en = w.function("glEnable", {"cap"});
    auto* dis = w.function("glDisable", {"cap"});
    auto* color = w.function("glColor4f", {"red", "green", "blue", "alpha"});
    testing::clearTo(w, 0, 0, 0);                                                 // calls 3, 4
    w.write(w.function("glScissor", {"x", "y", "width", "height"}),              // call 5
            {trace::Value::sint(0), trace::Value::sint(0), trace::Value::sint(4), trace::Value::sint(8)});
    w.write(en, {trace::Value::uint(0x0C11)});                                   // 6: GL_SCISSOR_TEST
    w.write(color, {trace::Value::real(0.f), trace::Value::real(1.f), trace::Value::real(0.f), trace::Value::real(1.f)});
    testing::quad(w);                                                             // 8-13: glEnd is 13
    w.write(dis, {trace::Value::uint(0x0C11)});                                  // 14
    w.write(w.function("glBlendFunc", {"sfactor", "dfactor"}),                   // 15
            {trace::Value::uint(0x0302), trace::Value::uint(0x0303)});          // SRC_ALPHA, ONE_MINUS_SRC_ALPHA
    w.write(en, {trace::Value::uint(0x0BE2)});                                   // 16: GL_BLEND
    w.write(color, {trace::Value::real(1.f), trace::Value::real(0.f), trace::Value::real(0.f), trace::Value::real(0.5f)});
    testing::quad(w);                                                             // 18-23: glEnd is 23
  });
  DebugOptions o;
  o.path = path;
  o.frame = 0;
  o.pixelX = o.target.x = 6;  // right of the scissor rectangle
  o.pixelY = o.target.y = 2;
  std::istringstream in("info draw\nhistory\n");
  std::ostringstream out, log;
  ASSERT_EQ(debugTrace(o, in, out, log, false), 0) << out.str() << log.str();
  const std::string r = out.str();
  EXPECT_NE(r.find("history of pixel (6, 2) in frame 0: 2 draws cover it\n"), std::string::npos) << r;
  // The first quad is shaded at the pixel (its green) but the scissor test keeps it out.
  EXPECT_NE(r.find("  call 13 glEnd (draw 1, fixed-function vertex, fixed-function fragment): outside the scissor "
                   "rectangle (fragment (0.000, 1.000, 0.000, 1.000), nothing written)\n"),
            std::string::npos)
      << r;
  // The second blends half red over opaque black with GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA:
  // red 0.5 -> 128/255, alpha 0.5 * 0.5 + 1 * 0.5 = 0.75 -> 191/255.
  EXPECT_NE(r.find("  call 23 glEnd (draw 2, fixed-function vertex, fixed-function fragment): written: fragment "
                   "(1.000, 0.000, 0.000, 0.500), pixel (0.000, 0.000, 0.000, 1.000) -> (0.502, 0.000, 0.000, 0.749)\n"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("debugging call 23 glEnd (draw 2)\n"), std::string::npos) << r;
  // info draw: the call, and the state the draw ran with.
  EXPECT_NE(r.find("(vgpu) info draw\ncall 23 glEnd in frame 0: draw 2,"), std::string::npos) << r;
  EXPECT_NE(r.find("\n  primitive: GL_QUADS, 4 vertices\n"), std::string::npos) << r;
  EXPECT_NE(r.find("\n  program: 0 (fixed function)\n"), std::string::npos) << r;
  EXPECT_NE(r.find("\n  framebuffer: 0 (window system), 8x8\n"), std::string::npos) << r;
  EXPECT_NE(r.find("\n  enabled: GL_BLEND GL_DITHER"), std::string::npos) << r;  // dithering is on by default
  EXPECT_NE(r.find("\n  scissor test: off\n"), std::string::npos) << r;
  EXPECT_NE(r.find("\n  blend: on, GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA, alpha GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA, "
                   "equation GL_FUNC_ADD GL_FUNC_ADD"),
            std::string::npos)
      << r;
  // `history` shows the history again.
  size_t again = r.find("(vgpu) history\nhistory of pixel (6, 2) in frame 0: 2 draws cover it\n");
  EXPECT_NE(again, std::string::npos) << r;
  std::filesystem::remove_all(dir);
}

TEST(TraceDebug, HistoryAndInfoDrawInJson) {
  DebugOptions o = gears(0, 60, 100);
  o.json = true;
  std::istringstream in("info draw\nhistory\n");
  std::ostringstream out, log;
  ASSERT_EQ(debugTrace(o, in, out, log, false), 0) << out.str() << log.str();
  std::vector<Json> events;
  std::istringstream lines(out.str());
  for (std::string l; std::getline(lines, l);) {
    Json e;
    std::string err;
    ASSERT_TRUE(Json::parse(l, &e, &err)) << err << ": " << l;
    events.push_back(e);
  }
  int histories = 0;
  bool info = false;
  for (const Json& e : events) {
    if (e["event"].asString() == "history") ++histories;
    if (e["event"].asString() == "info" && e["what"].asString() == "draw") {
      info = true;
      EXPECT_EQ(e["origin"].asString(), "call 1357 glCallList in frame 0");
      EXPECT_EQ(e["state"]["depth test"].asString(), "on, GL_LESS, writes depth");
      // glxgears enables these (apitrace dump: calls 10-13 and 1341).
      const std::string enabled = e["state"]["enabled"].asString();
      for (const char* cap : {"GL_CULL_FACE", "GL_DEPTH_TEST", "GL_LIGHTING", "GL_LIGHT0 ", "GL_NORMALIZE"})
        EXPECT_NE(enabled.find(cap), std::string::npos) << cap << " in " << enabled;
      EXPECT_EQ(enabled.find("GL_BLEND"), std::string::npos) << enabled;
    }
  }
  EXPECT_EQ(histories, 2) << out.str();  // before the session, and the command's
  EXPECT_TRUE(info) << out.str();
}

TEST(TraceDebug, HistoryIsForATracesPixel) {
  // A session on a vertex of a call has no pixel, so no history.
  DebugOptions o = gears(0, 0, 0);
  o.tracePixel = false;
  o.call = 1357;
  o.target.kind = DebugTarget::Kind::Vertex;
  std::istringstream in("history\n");
  std::ostringstream out, log;
  Session r;
  r.status = debugTrace(o, in, out, log, false);
  r.out = out.str();
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("error: no pixel history: it is kept for a trace's pixel"), std::string::npos) << r.out;
}

std::string runCommand(const std::string& cmd, int* status) {
  FILE* p = popen((cmd + " 2>&1 </dev/null").c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while (p && (n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  *status = p ? pclose(p) : -1;
  return out;
}

TEST(TraceDebug, TheCommandLineExitsNonZeroOnBadTargets) {
  int status = 0;
  std::string exe = VGPU_EXE, out;
  out = runCommand(exe + " debug " + kGears + " --frame 9 --pixel 60,100", &status);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << status << out;
  EXPECT_NE(out.find("not frame 9"), std::string::npos) << out;
  out = runCommand(exe + " debug " + kGears + " --frame 0 --pixel 2,297", &status);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << status << out;
  EXPECT_NE(out.find("no draw of frame 0 covers pixel (2, 297)"), std::string::npos) << out;
  // A trace needs its frame; --draw is a shader_test's.
  out = runCommand(exe + " debug " + kGears + " --pixel 60,100", &status);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << status << out;
  out = runCommand(exe + " debug " + kGears + " --frame 0 --pixel 60,100 --draw 2", &status);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << status << out;
  // A script runs: the exit status is 0 and the session printed the light.
  std::string script = ::testing::TempDir() + "/trace_debug_script";
  std::ofstream(script) << "print gl_LightSource[0].position\n";
  out = runCommand(exe + " debug " + kGears + " --frame 0 --pixel 60,100 --vertex 0 --script " + script, &status);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status << out;
  EXPECT_NE(out.find("gl_LightSource[0].position = vec4(5, 5, 10, 0)"), std::string::npos) << out;
}

}  // namespace
}  // namespace vgpu
