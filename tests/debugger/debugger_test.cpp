// The shader debugger: scripted sessions against golden transcripts (tests/debugger/transcripts/*.cmds
// with *.expected next to them; VGPU_UPDATE_GOLDEN=1 rewrites them), a whole DAP session, the
// written value against an undebugged run, and bad input.
#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <fstream>
#include <sstream>

#include "vgpu/json.h"
#include "session.h"  // the debugger's internal session API
#include "vgpu/shader_test.h"
#include "vgpu/debugger.h"

namespace vgpu {
namespace {

const std::string kDir = std::string(VGPU_TEST_SOURCE_DIR) + "/tests/debugger/transcripts/";

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs a .cmds file: its first line "# vgpu debug FILE ARGS..." gives the session's arguments.
std::string runScript(const std::string& name) {
  std::string cmds = readFile(kDir + name + ".cmds");
  std::istringstream in(cmds);
  std::string header;
  std::getline(in, header);
  std::istringstream args(header);
  std::string word;
  args >> word >> word >> word;  // "#", "vgpu", "debug"
  DebugOptions o;
  args >> o.path;
  o.path = kDir + o.path;
  while (args >> word) {
    std::string v;
    if (word == "--json") o.json = true;
    else if (word == "--trace") o.trace = true;
    else if (args >> v, word == "--pixel") {
      o.target.kind = DebugTarget::Kind::Pixel;
      std::sscanf(v.c_str(), "%d,%d", &o.target.x, &o.target.y);
    } else if (word == "--vertex") {
      o.target.kind = DebugTarget::Kind::Vertex;
      o.target.vertex = std::atoi(v.c_str());
    } else if (word == "--draw") {
      o.draw = std::atoi(v.c_str());
    }
  }
  std::ostringstream out;
  int status = debugShaderTest(o, in, out, false);
  std::string text = out.str() + "[exit " + std::to_string(status) + "]\n";
  // Transcripts name the test by its file name, wherever the checkout is.
  for (size_t p; (p = text.find(kDir)) != std::string::npos;) text.erase(p, kDir.size());
  return text;
}

void expectGolden(const std::string& name) {
  std::string got = runScript(name);
  std::string path = kDir + name + ".expected";
  if (std::getenv("VGPU_UPDATE_GOLDEN")) {
    std::ofstream(path, std::ios::binary) << got;
    return;
  }
  EXPECT_EQ(got, readFile(path)) << "transcript of " << name << ".cmds differs from " << path;
}

class DebuggerGolden : public testing::TestWithParam<const char*> {};

TEST_P(DebuggerGolden, MatchesTranscript) {
  expectGolden(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Sessions, DebuggerGolden,
                         testing::Values("break_step_print", "watch_reverse_finish", "quad_info_list", "discard",
                                         "vertex", "trace", "json", "errors", "expressions", "breakpoints", "pixel_outside", "no_such_draw", "not_covered", "passthrough", "fixed_function",
                                         "vertex_stage", "vertex_fixed_function", "vertex_stage_json", "textures_functions",
                                         "fixed_fragment_set_var"));

// --- the written value equals what an undebugged run leaves in the framebuffer ---

TEST(Debugger, WrittenValueMatchesReadPixels) {
  for (std::string test : {"lighting.shader_test", "discard.shader_test"}) {
    std::unique_ptr<GLApi> gl = createContext();
    std::ostringstream log;
    shader_test::executeFile(kDir + test, *gl, log);
    for (auto [x, y] : {std::pair{3, 5}, {32, 32}, {100, 180}, {249, 0}, {31, 200}}) {
      DebugTarget t;
      t.x = x;
      t.y = y;
      std::string error;
      auto s = debugger::Session::open(kDir + test, t, 0, &error);
      ASSERT_TRUE(s) << error;
      float px[4];
      gl->ReadPixels(x, y, 1, 1, 0x1908 /*GL_RGBA*/, 0x1406 /*GL_FLOAT*/, px);
      for (int c = 0; c < 4; ++c) EXPECT_EQ(s->outcome().after[c], px[c]) << test << " (" << x << "," << y << ")[" << c << "]";
      if (!s->outcome().discarded) {
        // The colour the shader computed, read from the recorded trace, is what was written (RGBA8).
        ASSERT_TRUE(s->hasFinalState());
        debugger::Evaluated v = s->evaluate("gl_FragColor", s->stepCount());
        ASSERT_TRUE(v.ok()) << v.error;
        for (int c = 0; c < 4; ++c) {
          float f;
          uint32_t w = v.word(size_t(c));
          std::memcpy(&f, &w, 4);
          EXPECT_NEAR(std::clamp(f, 0.f, 1.f), px[c], 0.5 / 255 + 1e-6) << test << " (" << x << "," << y << ")";
        }
      }
    }
  }
}

// --- --png: the frame with the debugged quad outlined ---

std::vector<uint8_t> readPng(const std::string& path, int* w, int* h) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  std::vector<uint8_t> px;
  if (!png_image_begin_read_from_file(&img, path.c_str())) return px;
  img.format = PNG_FORMAT_RGBA;
  px.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, px.data(), 0, nullptr)) px.clear();
  *w = int(img.width);
  *h = int(img.height);
  return px;
}

TEST(Debugger, PngMarksThePixelsQuad) {
  DebugOptions o;
  o.path = kDir + "expressions.shader_test";
  o.target.x = 124;
  o.target.y = 124;
  o.png = testing::TempDir() + "debug_frame.png";
  std::istringstream in("");
  std::ostringstream out;
  ASSERT_EQ(debugShaderTest(o, in, out, false), 0) << out.str();
  int w = 0, h = 0;
  std::vector<uint8_t> px = readPng(o.png, &w, &h);
  ASSERT_EQ(w, 250);
  ASSERT_EQ(h, 250);
  auto at = [&](int x, int y) {  // GL window coordinates: rows of the file go down
    const uint8_t* p = &px[(size_t(h - 1 - y) * size_t(w) + size_t(x)) * 4];
    return std::vector<int>{p[0], p[1], p[2], p[3]};
  };
  // The ring around the quad (124..125, 124..125): yellow, cyan beside the debugged pixel.
  EXPECT_EQ(at(123, 126), (std::vector<int>{255, 255, 0, 255}));
  EXPECT_EQ(at(126, 123), (std::vector<int>{255, 255, 0, 255}));
  EXPECT_EQ(at(123, 124), (std::vector<int>{0, 255, 255, 255}));
  EXPECT_EQ(at(124, 123), (std::vector<int>{0, 255, 255, 255}));
  // The debugged pixel keeps its colour: color.rgb * k, alpha sum / 6 (k = 0.797587 by hand:
  // dot(normalize(-0.004, -0.004, 1), (0, 0.6, 0.8))), as RGBA8.
  EXPECT_EQ(at(124, 124), (std::vector<int>{203, 102, 51, 203}));
  // Outside the ring, the frame as drawn: the triangle's lower-left half is lit, the rest clear.
  EXPECT_EQ(at(10, 10)[3] > 0, true);
  EXPECT_EQ(at(240, 240), (std::vector<int>{0, 0, 0, 0}));
  o.png = "/nonexistent-dir/frame.png";
  std::ostringstream out2;
  EXPECT_EQ(debugShaderTest(o, in, out2, false), 1);
  EXPECT_NE(out2.str().find("frame.png"), std::string::npos) << out2.str();
}

// --- a whole DAP session ---

std::string frame(const std::string& json) { return "Content-Length: " + std::to_string(json.size()) + "\r\n\r\n" + json; }

std::vector<Json> parseFrames(const std::string& stream) {
  std::vector<Json> out;
  size_t p = 0;
  while ((p = stream.find("Content-Length: ", p)) != std::string::npos) {
    size_t n = std::stoul(stream.substr(p + 16));
    size_t body = stream.find("\r\n\r\n", p) + 4;
    Json j;
    std::string error;
    EXPECT_TRUE(Json::parse(stream.substr(body, n), &j, &error)) << error;
    out.push_back(j);
    p = body + n;
  }
  return out;
}

TEST(Debugger, DapSession) {
  std::string program = kDir + "lighting.shader_test";
  const char* requests[] = {
      R"({"seq":1,"type":"request","command":"initialize","arguments":{"adapterID":"vgpu"}})",
      R"({"seq":2,"type":"request","command":"launch","arguments":{"program":"PROGRAM","pixel":[100,150]}})",
      R"({"seq":3,"type":"request","command":"setBreakpoints","arguments":{"source":{"path":"PROGRAM"},"breakpoints":[{"line":41},{"line":2}]}})",
      R"({"seq":4,"type":"request","command":"configurationDone"})",
      R"({"seq":5,"type":"request","command":"threads"})",
      R"({"seq":6,"type":"request","command":"stackTrace","arguments":{"threadId":1}})",
      R"({"seq":7,"type":"request","command":"scopes","arguments":{"frameId":1}})",
      R"({"seq":8,"type":"request","command":"variables","arguments":{"variablesReference":1}})",
      R"({"seq":9,"type":"request","command":"stepIn","arguments":{"threadId":1}})",
      R"({"seq":10,"type":"request","command":"stackTrace","arguments":{"threadId":1}})",
      R"({"seq":11,"type":"request","command":"stepOut","arguments":{"threadId":1}})",
      R"({"seq":12,"type":"request","command":"next","arguments":{"threadId":1}})",
      R"({"seq":13,"type":"request","command":"evaluate","arguments":{"expression":"k","frameId":1}})",
      R"({"seq":14,"type":"request","command":"stepBack","arguments":{"threadId":1}})",
      R"({"seq":15,"type":"request","command":"evaluate","arguments":{"expression":"nosuch","frameId":1}})",
      R"({"seq":16,"type":"request","command":"continue","arguments":{"threadId":1}})",
      R"({"seq":17,"type":"request","command":"disconnect"})",
  };
  std::string input;
  for (std::string r : requests) {
    for (size_t p; (p = r.find("PROGRAM")) != std::string::npos;) r.replace(p, 7, program);
    input += frame(r);
  }
  std::istringstream in(input);
  std::ostringstream out;
  EXPECT_EQ(serveDebugAdapter(in, out), 0);
  std::vector<Json> msgs = parseFrames(out.str());

  auto response = [&](int seq) -> const Json& {
    for (const auto& m : msgs)
      if (m["type"].asString() == "response" && int(m["request_seq"].asNumber()) == seq) return m;
    static Json none;
    ADD_FAILURE() << "no response to request " << seq;
    return none;
  };
  auto eventsAfter = [&](int seq, const std::string& name) {
    // Events that follow the response to `seq`, before the next response.
    std::vector<Json> found;
    bool after = false;
    for (const auto& m : msgs) {
      if (m["type"].asString() == "response") {
        if (after) break;
        after = int(m["request_seq"].asNumber()) == seq;
      } else if (after && m["event"].asString() == name) {
        found.push_back(m);
      }
    }
    return found;
  };

  EXPECT_TRUE(response(1)["success"].asBool());
  EXPECT_TRUE(response(1)["body"]["supportsStepBack"].asBool());
  EXPECT_EQ(eventsAfter(1, "initialized").size(), 1u);
  EXPECT_TRUE(response(2)["success"].asBool()) << response(2).dump();
  const auto& bps = response(3)["body"]["breakpoints"].items();
  ASSERT_EQ(bps.size(), 2u);
  EXPECT_TRUE(bps[0]["verified"].asBool());
  EXPECT_FALSE(bps[1]["verified"].asBool());  // line 2 is [require]
  auto stop = eventsAfter(4, "stopped");
  ASSERT_EQ(stop.size(), 1u);
  EXPECT_EQ(stop[0]["body"]["reason"].asString(), "breakpoint");
  EXPECT_EQ(response(5)["body"]["threads"].items().size(), 4u);
  const auto& frames = response(6)["body"]["stackFrames"].items();
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0]["name"].asString(), "main");
  EXPECT_EQ(int(frames[0]["line"].asNumber()), 41);
  EXPECT_EQ(frames[0]["source"]["path"].asString(), program);
  const auto& scopes = response(7)["body"]["scopes"].items();
  ASSERT_GE(scopes.size(), 3u);
  EXPECT_EQ(scopes[0]["name"].asString(), "Locals");
  bool sawS = false;
  for (const auto& v : response(8)["body"]["variables"].items())
    if (v["name"].asString() == "s") {
      sawS = true;
      EXPECT_GT(v["variablesReference"].asNumber(), 0);  // a struct expands
      EXPECT_NE(v["value"].asString().find("shine = 0.25"), std::string::npos) << v["value"].asString();
    }
  EXPECT_TRUE(sawS);
  // stepIn enters diffuse(), stepOut returns to main.
  ASSERT_EQ(eventsAfter(9, "stopped").size(), 1u);
  const auto& inner = response(10)["body"]["stackFrames"].items();
  ASSERT_EQ(inner.size(), 2u);
  EXPECT_EQ(inner[0]["name"].asString(), "diffuse");
  EXPECT_EQ(inner[1]["name"].asString(), "main");
  EXPECT_EQ(eventsAfter(11, "stopped").size(), 1u);
  EXPECT_EQ(eventsAfter(12, "stopped").size(), 1u);
  EXPECT_TRUE(response(13)["success"].asBool());
  EXPECT_FALSE(response(13)["body"]["result"].asString().empty());
  EXPECT_EQ(eventsAfter(14, "stopped").size(), 1u);
  EXPECT_FALSE(response(15)["success"].asBool());
  EXPECT_NE(response(15)["message"].asString().find("nosuch"), std::string::npos);
  EXPECT_EQ(eventsAfter(16, "terminated").size(), 1u);
  EXPECT_TRUE(response(17)["success"].asBool());
}

TEST(Debugger, DapBadInput) {
  std::istringstream in(frame("{not json") + frame(R"({"seq":1,"type":"request","command":"stackTrace"})") +
                        frame(R"({"seq":2,"type":"request","command":"launch","arguments":{}})") +
                        "Content-Length: 999\r\n\r\n{}");
  std::ostringstream out;
  EXPECT_EQ(serveDebugAdapter(in, out), 1);  // the input ends inside a message
  auto msgs = parseFrames(out.str());
  int failures = 0;
  for (const auto& m : msgs)
    if (m["type"].asString() == "response") failures += !m["success"].asBool();
  EXPECT_EQ(failures, 2);
}

TEST(Debugger, JsonRoundTrip) {
  Json j;
  std::string error;
  ASSERT_TRUE(Json::parse(R"({"a":[1,2.5,-3e2,true,null],"s":"x\"\u00e9\n","o":{}})", &j, &error)) << error;
  EXPECT_EQ(j.dump(), "{\"a\":[1,2.5,-300,true,null],\"s\":\"x\\\"\xc3\xa9\\n\",\"o\":{}}");
  EXPECT_FALSE(Json::parse("[1,", &j, &error));
  EXPECT_NE(error.find("offset 3"), std::string::npos) << error;
  EXPECT_FALSE(Json::parse(std::string(1000, '['), &j, &error));
}

}  // namespace
}  // namespace vgpu
