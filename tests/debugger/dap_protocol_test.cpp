// The Debug Adapter Protocol server request by request: every response answers its request (seq,
// command), each stop says why and where (reason, threadId, the frame's line), values are the
// ones the shader computes (worked out by hand from the test's inputs), and the requests beyond
// stepping: function breakpoints, reverseContinue, stopOnEntry, a vertex target and the lanes
// of the quad other than the debugged one.
#include <gtest/gtest.h>

#include <map>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "vgpu/debugger.h"
#include "vgpu/json.h"

namespace vgpu {
namespace {

const std::string kLighting = std::string(VGPU_TEST_SOURCE_DIR) + "/tests/debugger/transcripts/lighting.shader_test";

std::string frame(const std::string& json) { return "Content-Length: " + std::to_string(json.size()) + "\r\n\r\n" + json; }

// A session: requests are queued with increasing seq, then served in one run.
class Dap {
 public:
  int request(const std::string& command, const std::string& arguments = "") {
    int seq = int(commands_.size()) + 1;
    commands_.push_back(command);
    input_ += frame("{\"seq\":" + std::to_string(seq) + ",\"type\":\"request\",\"command\":\"" + command + "\"" +
                    (arguments.empty() ? "" : ",\"arguments\":" + arguments) + "}");
    return seq;
  }
  void serve() {
    request("disconnect");
    std::istringstream in(input_);
    std::ostringstream out;
    status_ = serveDebugAdapter(in, out);
    const std::string s = out.str();
    size_t p = 0;
    while ((p = s.find("Content-Length: ", p)) != std::string::npos) {
      size_t n = std::stoul(s.substr(p + 16));
      size_t body = s.find("\r\n\r\n", p) + 4;
      Json j;
      std::string error;
      EXPECT_TRUE(Json::parse(s.substr(body, n), &j, &error)) << error;
      messages_.push_back(j);
      p = body + n;
    }
  }
  int status() const { return status_; }
  const std::vector<Json>& messages() const { return messages_; }
  const std::vector<std::string>& commands() const { return commands_; }

  const Json& response(int seq) const {
    for (const Json& m : messages_)
      if (m["type"].asString() == "response" && int(m["request_seq"].asNumber()) == seq) return m;
    static Json none;
    ADD_FAILURE() << "no response to request " << seq;
    return none;
  }
  const Json& body(int seq) const { return response(seq)["body"]; }
  // The events between the response to `seq` and the next response.
  std::vector<Json> events(int seq, const std::string& name) const {
    std::vector<Json> found;
    bool after = false;
    for (const Json& m : messages_) {
      if (m["type"].asString() == "response") {
        if (after) break;
        after = int(m["request_seq"].asNumber()) == seq;
      } else if (after && m["event"].asString() == name) {
        found.push_back(m);
      }
    }
    return found;
  }
  // The one stopped event after `seq`: its reason, and its threadId in *thread.
  std::string stopReason(int seq, int* thread = nullptr) const {
    auto s = events(seq, "stopped");
    if (s.size() != 1) {
      ADD_FAILURE() << s.size() << " stopped events after request " << seq;
      return "";
    }
    if (thread) *thread = int(s[0]["body"]["threadId"].asNumber(-1));
    return s[0]["body"]["reason"].asString();
  }

 private:
  std::string input_;
  std::vector<std::string> commands_;
  std::vector<Json> messages_;
  int status_ = -1;
};

std::string launchPixel(int x, int y, bool stopOnEntry = false) {
  return "{\"program\":\"" + kLighting + "\",\"pixel\":[" + std::to_string(x) + "," + std::to_string(y) + "]" +
         (stopOnEntry ? ",\"stopOnEntry\":true" : "") + "}";
}
std::string thread(int id) { return "{\"threadId\":" + std::to_string(id) + "}"; }

// The top frame of a stackTrace response: "name:line".
std::string top(const Json& body) {
  const auto& f = body["stackFrames"].items();
  if (f.empty()) return "(no frames)";
  return f[0]["name"].asString() + ":" + std::to_string(int(f[0]["line"].asNumber()));
}

// lighting.shader_test's k at a pixel: diffuse(normalize(normal), (0, 0, 1)), with normal the
// interpolated (x, y, 1) of the pixel centre in normalized device coordinates (250x250 window).
double expectedK(int x, int y) {
  double nx = (x + 0.5) / 125.0 - 1.0, ny = (y + 0.5) / 125.0 - 1.0;
  return 1.0 / std::sqrt(nx * nx + ny * ny + 1.0);
}

TEST(DapProtocol, EveryResponseAnswersItsRequest) {
  Dap d;
  d.request("initialize", R"({"adapterID":"vgpu"})");
  d.request("launch", launchPixel(100, 150));
  d.request("setBreakpoints", "{\"source\":{\"path\":\"" + kLighting + "\"},\"breakpoints\":[{\"line\":41}]}");
  d.request("configurationDone");
  d.request("threads");
  d.request("stackTrace", thread(1));
  d.request("next", thread(1));
  d.request("evaluate", R"({"expression":"nosuch"})");
  d.serve();
  EXPECT_EQ(d.status(), 0);
  // Each request has exactly one response, with its seq and command; every message's own seq
  // increases by one from 1.
  for (size_t i = 0; i < d.commands().size(); ++i) {
    int n = 0;
    for (const Json& m : d.messages())
      if (m["type"].asString() == "response" && int(m["request_seq"].asNumber()) == int(i + 1)) {
        ++n;
        EXPECT_EQ(m["command"].asString(), d.commands()[i]) << m.dump();
      }
    EXPECT_EQ(n, 1) << "responses to request " << i + 1 << " (" << d.commands()[i] << ")";
  }
  for (size_t i = 0; i < d.messages().size(); ++i)
    EXPECT_EQ(int(d.messages()[i]["seq"].asNumber()), int(i + 1)) << d.messages()[i].dump();
  EXPECT_FALSE(d.response(8)["success"].asBool());
  EXPECT_TRUE(d.response(7)["success"].asBool());
}

TEST(DapProtocol, StopsSayWhyAndWhere) {
  Dap d;
  d.request("initialize", R"({"adapterID":"vgpu"})");
  d.request("launch", launchPixel(100, 150));
  d.request("setBreakpoints", "{\"source\":{\"path\":\"" + kLighting + "\"},\"breakpoints\":[{\"line\":41}]}");
  int config = d.request("configurationDone");
  int threads = d.request("threads");
  int st0 = d.request("stackTrace", thread(1));
  int over = d.request("next", thread(1));
  int stOver = d.request("stackTrace", thread(1));
  int revCont = d.request("reverseContinue", thread(1));
  int stRev = d.request("stackTrace", thread(1));
  int stepIn = d.request("stepIn", thread(1));
  int st1 = d.request("stackTrace", thread(1));
  int stepOut = d.request("stepOut", thread(1));
  int st2 = d.request("stackTrace", thread(1));
  int next = d.request("next", thread(1));
  int st3 = d.request("stackTrace", thread(1));
  int evalK = d.request("evaluate", R"({"expression":"k","frameId":1})");
  int next2 = d.request("next", thread(1));
  int st4 = d.request("stackTrace", thread(1));
  int back = d.request("stepBack", thread(1));
  int st5 = d.request("stackTrace", thread(1));
  d.serve();

  // The pixel (100, 150) is lane 0 of its quad (x and y even): thread 1, "(debugged)".
  int tid = 0;
  EXPECT_EQ(d.stopReason(config, &tid), "breakpoint");
  EXPECT_EQ(tid, 1);
  const auto& ts = d.body(threads)["threads"].items();
  ASSERT_EQ(ts.size(), 4u);
  EXPECT_EQ(ts[0]["name"].asString(), "lane 0 pixel (100, 150) (debugged)");
  EXPECT_EQ(ts[3]["name"].asString(), "lane 3 pixel (101, 151)");
  EXPECT_EQ(top(d.body(st0)), "main:41");

  // next steps over the call to diffuse() on 41: it stops in main, not inside diffuse().
  EXPECT_EQ(d.stopReason(over, &tid), "step");
  EXPECT_EQ(tid, 1);
  ASSERT_EQ(d.body(stOver)["stackFrames"].items().size(), 1u);
  EXPECT_EQ(d.body(stOver)["stackFrames"].items()[0]["name"].asString(), "main");
  // reverseContinue runs backwards to the breakpoint on 41.
  EXPECT_EQ(d.stopReason(revCont), "breakpoint");
  EXPECT_EQ(top(d.body(stRev)), "main:41");

  EXPECT_EQ(d.stopReason(stepIn, &tid), "step");
  EXPECT_EQ(tid, 1);
  EXPECT_EQ(top(d.body(st1)), "diffuse:32");
  ASSERT_EQ(d.body(st1)["stackFrames"].items().size(), 2u);
  EXPECT_EQ(int(d.body(st1)["stackFrames"].items()[1]["line"].asNumber()), 41);  // the call site

  // stepOut returns to the caller, still on the line of the call (k's assignment remains).
  EXPECT_EQ(d.stopReason(stepOut), "step");
  EXPECT_EQ(top(d.body(st2)), "main:41");
  EXPECT_EQ(d.body(st2)["stackFrames"].items().size(), 1u);

  // next runs the rest of line 41 and stops on 42, in main.
  EXPECT_EQ(d.stopReason(next), "step");
  EXPECT_EQ(top(d.body(st3)), "main:42");
  ASSERT_TRUE(d.response(evalK)["success"].asBool()) << d.response(evalK).dump();
  EXPECT_NEAR(std::stod(d.body(evalK)["result"].asString()), expectedK(100, 150), 1e-5)
      << d.body(evalK)["result"].asString();

  // next again: the loop's first line; stepBack returns to 42.
  EXPECT_EQ(d.stopReason(next2), "step");
  EXPECT_EQ(top(d.body(st4)), "main:43");
  EXPECT_EQ(d.stopReason(back), "step");
  EXPECT_EQ(top(d.body(st5)), "main:42");
}

TEST(DapProtocol, StopOnEntryStopsBeforeTheFirstLine) {
  Dap d;
  d.request("initialize", R"({"adapterID":"vgpu"})");
  d.request("launch", launchPixel(100, 150, true));
  d.request("setBreakpoints", "{\"source\":{\"path\":\"" + kLighting + "\"},\"breakpoints\":[{\"line\":47}]}");
  int config = d.request("configurationDone");
  int st = d.request("stackTrace", thread(1));
  int cont = d.request("continue", thread(1));
  int st2 = d.request("stackTrace", thread(1));
  d.serve();
  EXPECT_EQ(d.stopReason(config), "entry");
  EXPECT_EQ(top(d.body(st)), "main:39");  // main's first statement (38 declares s)
  EXPECT_EQ(d.stopReason(cont), "breakpoint");
  EXPECT_EQ(top(d.body(st2)), "main:47");
}

TEST(DapProtocol, FunctionBreakpointsStopInTheFunction) {
  Dap d;
  d.request("initialize", R"({"adapterID":"vgpu"})");
  d.request("launch", launchPixel(100, 150));
  int fb = d.request("setFunctionBreakpoints", R"({"breakpoints":[{"name":"diffuse"},{"name":"nosuch"}]})");
  int config = d.request("configurationDone");
  int st = d.request("stackTrace", thread(1));
  int evalD = d.request("evaluate", R"({"expression":"n.z","frameId":1})");
  int cont = d.request("continue", thread(1));
  d.serve();
  const auto& bps = d.body(fb)["breakpoints"].items();
  ASSERT_EQ(bps.size(), 2u);
  EXPECT_TRUE(bps[0]["verified"].asBool());
  EXPECT_FALSE(bps[1]["verified"].asBool());
  EXPECT_NE(bps[1]["message"].asString().find("nosuch"), std::string::npos);
  EXPECT_EQ(d.stopReason(config), "function breakpoint");  // DAP's reason for a function breakpoint
  EXPECT_EQ(top(d.body(st)), "diffuse:32");
  // diffuse's n is normalize(normal): its z is k itself.
  ASSERT_TRUE(d.response(evalD)["success"].asBool()) << d.response(evalD).dump();
  EXPECT_NEAR(std::stod(d.body(evalD)["result"].asString()), expectedK(100, 150), 1e-5);
  // diffuse runs once: continuing ends the invocation.
  EXPECT_EQ(d.events(cont, "stopped").size(), 0u);
  EXPECT_EQ(d.events(cont, "terminated").size(), 1u);
}

TEST(DapProtocol, AStructExpandsIntoItsMembers) {
  Dap d;
  d.request("initialize", R"({"adapterID":"vgpu"})");
  d.request("launch", launchPixel(100, 150));
  d.request("setBreakpoints", "{\"source\":{\"path\":\"" + kLighting + "\"},\"breakpoints\":[{\"line\":42}]}");
  d.request("configurationDone");
  int scopes = d.request("scopes", R"({"frameId":1})");
  int locals = d.request("variables", R"({"variablesReference":1})");
  d.serve();
  ASSERT_FALSE(d.body(scopes)["scopes"].items().empty());
  EXPECT_EQ(d.body(scopes)["scopes"].items()[0]["name"].asString(), "Locals");
  int sRef = 0;
  for (const Json& v : d.body(locals)["variables"].items())
    if (v["name"].asString() == "s") sRef = int(v["variablesReference"].asNumber());
  ASSERT_GT(sRef, 0) << d.body(locals).dump();

  // A second session expands s's reference (references live until the next stop).
  Dap e;
  e.request("initialize", R"({"adapterID":"vgpu"})");
  e.request("launch", launchPixel(100, 150));
  e.request("setBreakpoints", "{\"source\":{\"path\":\"" + kLighting + "\"},\"breakpoints\":[{\"line\":42}]}");
  e.request("configurationDone");
  e.request("scopes", R"({"frameId":1})");
  e.request("variables", R"({"variablesReference":1})");
  int members = e.request("variables", "{\"variablesReference\":" + std::to_string(sRef) + "}");
  e.serve();
  const auto& m = e.body(members)["variables"].items();
  ASSERT_EQ(m.size(), 2u) << e.body(members).dump();
  EXPECT_EQ(m[0]["name"].asString(), "n");
  EXPECT_GT(m[0]["variablesReference"].asNumber(), 0);  // a vec3 expands too
  EXPECT_EQ(m[1]["name"].asString(), "shine");
  EXPECT_EQ(m[1]["value"].asString(), "0.25");
}

TEST(DapProtocol, AnotherLaneOfTheQuadHasItsOwnValues) {
  Dap d;
  d.request("initialize", R"({"adapterID":"vgpu"})");
  d.request("launch", launchPixel(100, 150));
  d.request("setBreakpoints", "{\"source\":{\"path\":\"" + kLighting + "\"},\"breakpoints\":[{\"line\":42}]}");
  d.request("configurationDone");
  int st = d.request("stackTrace", thread(4));
  d.serve();
  const auto& f = d.body(st)["stackFrames"].items();
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(int(f[0]["line"].asNumber()), 42);
  const int frameId = int(f[0]["id"].asNumber());

  Dap e;
  e.request("initialize", R"({"adapterID":"vgpu"})");
  e.request("launch", launchPixel(100, 150));
  e.request("setBreakpoints", "{\"source\":{\"path\":\"" + kLighting + "\"},\"breakpoints\":[{\"line\":42}]}");
  e.request("configurationDone");
  e.request("stackTrace", thread(4));
  int k3 = e.request("evaluate", "{\"expression\":\"k\",\"frameId\":" + std::to_string(frameId) + "}");
  int k0 = e.request("evaluate", R"({"expression":"k","frameId":1})");
  e.serve();
  // Thread 4 is lane 3: the pixel (101, 151).
  ASSERT_TRUE(e.response(k3)["success"].asBool()) << e.response(k3).dump();
  EXPECT_NEAR(std::stod(e.body(k3)["result"].asString()), expectedK(101, 151), 1e-5);
  EXPECT_NEAR(std::stod(e.body(k0)["result"].asString()), expectedK(100, 150), 1e-5);
  EXPECT_NE(e.body(k3)["result"].asString(), e.body(k0)["result"].asString());
}

TEST(DapProtocol, AVertexTarget) {
  Dap d;
  d.request("initialize", R"({"adapterID":"vgpu"})");
  d.request("launch", "{\"program\":\"" + kLighting + "\",\"vertex\":2}");
  d.request("setBreakpoints", "{\"source\":{\"path\":\"" + kLighting + "\"},\"breakpoints\":[{\"line\":13}]}");
  int config = d.request("configurationDone");
  int threads = d.request("threads");
  int evalV = d.request("evaluate", R"({"expression":"gl_Vertex"})");
  int next = d.request("next", thread(1));
  int evalN = d.request("evaluate", R"({"expression":"normal"})");
  int next2 = d.request("next", thread(1));
  int next3 = d.request("next", thread(1));
  d.serve();
  // Vertex 2 runs in lane 2 of its group of four: thread 3.
  int tid = 0;
  EXPECT_EQ(d.stopReason(config, &tid), "breakpoint");
  EXPECT_EQ(tid, 3);
  const auto& ts = d.body(threads)["threads"].items();
  ASSERT_EQ(ts.size(), 4u);
  EXPECT_EQ(ts[2]["name"].asString(), "lane 2 vertex 2 (debugged)");
  EXPECT_EQ(ts[0]["name"].asString(), "lane 0 vertex 0");
  // draw rect -1 -1 2 2 is the strip (-1,-1) (1,-1) (-1,1) (1,1): vertex 2 is (-1, 1).
  ASSERT_TRUE(d.response(evalV)["success"].asBool()) << d.response(evalV).dump();
  EXPECT_EQ(d.body(evalV)["result"].asString(), "vec4(-1, 1, 0, 1)");
  EXPECT_EQ(d.stopReason(next, &tid), "step");
  EXPECT_EQ(tid, 3);
  ASSERT_TRUE(d.response(evalN)["success"].asBool()) << d.response(evalN).dump();
  EXPECT_EQ(d.body(evalN)["result"].asString(), "vec3(-1, 1, 1)");
  // Line 14 is the last: the next step ends the invocation, and then there is nothing to run.
  EXPECT_EQ(d.events(next2, "terminated").size(), 1u);
  EXPECT_EQ(d.events(next2, "stopped").size(), 0u);
  EXPECT_FALSE(d.response(next3)["success"].asBool());
}


// A draw of an apitrace trace: glxgears' red gear (call 1357) at pixel (60, 100) of frame 0,
// vertex 0 of it, in the generated fixed-function vertex shader. The light's position is what
// call 9 set with the identity modelview; vertex 0's normal (0, 0, 1), rotated by the gear's
// Rx(20) Ry(30), has z = cos 20 cos 30.
const std::string kGears = std::string(VGPU_TEST_SOURCE_DIR) + "/tests/trace/data/glxgears.trace";

TEST(DapProtocol, ALaunchOnATraceDebugsTheDrawThePixelSelects) {
  Dap d;
  int init = d.request("initialize", R"({"adapterID":"vgpu"})");
  int launch = d.request("launch", "{\"trace\":\"" + kGears +
                                       "\",\"frame\":0,\"pixel\":[60,100],\"vertex\":0,\"stopOnEntry\":true}");
  int config = d.request("configurationDone");
  int st0 = d.request("stackTrace", thread(1));
  int src = d.request("source", R"({"source":{"sourceReference":1},"sourceReference":1})");
  int bp = d.request("setBreakpoints",
                     R"({"source":{"name":"fixed-function vertex shader","sourceReference":1},"breakpoints":[{"line":35},{"line":2}]})");
  int cont = d.request("continue", thread(1));
  int st1 = d.request("stackTrace", thread(1));
  int light = d.request("evaluate", R"({"expression":"gl_LightSource[0].position","frameId":1})");
  int normal = d.request("evaluate", R"({"expression":"normal.z","frameId":1})");
  int back = d.request("stepBack", thread(1));
  int st2 = d.request("stackTrace", thread(1));
  d.serve();
  ASSERT_TRUE(d.response(launch)["success"].asBool()) << d.response(launch).dump();
  // The pixel's history comes as output before the launch's response.
  std::string history;
  for (const Json& e : d.events(init, "output")) history += e["body"]["output"].asString();
  EXPECT_NE(history.find("history of pixel (60, 100) in frame 0: 1 draw covers it\n"), std::string::npos) << history;
  EXPECT_NE(history.find("debugging call 1357 glCallList (draw 1)\n"), std::string::npos) << history;
  EXPECT_EQ(d.stopReason(config), "entry");
  EXPECT_EQ(top(d.body(st0)), "main:14");
  // The generated shader is a source by reference; its text comes from the source request.
  ASSERT_EQ(d.body(st0)["stackFrames"].items().size(), 1u);
  const Json& source = d.body(st0)["stackFrames"].items()[0]["source"];
  EXPECT_EQ(source["name"].asString(), "fixed-function vertex shader");
  EXPECT_EQ(source["sourceReference"].asNumber(), 1);
  EXPECT_FALSE(source.has("path"));
  ASSERT_TRUE(d.response(src)["success"].asBool()) << d.response(src).dump();
  EXPECT_NE(d.body(src)["content"].asString().find("gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;"),
            std::string::npos);
  // A breakpoint in it: line 35 runs, line 2 is a comment.
  const auto& bps = d.body(bp)["breakpoints"].items();
  ASSERT_EQ(bps.size(), 2u) << d.response(bp).dump();
  EXPECT_TRUE(bps[0]["verified"].asBool());
  EXPECT_FALSE(bps[1]["verified"].asBool());
  EXPECT_EQ(d.stopReason(cont), "breakpoint");
  EXPECT_EQ(top(d.body(st1)), "main:35");
  ASSERT_TRUE(d.response(light)["success"].asBool()) << d.response(light).dump();
  EXPECT_EQ(d.body(light)["result"].asString(), "vec4(5, 5, 10, 0)");
  ASSERT_TRUE(d.response(normal)["success"].asBool()) << d.response(normal).dump();
  const double pi = std::acos(-1.0);
  EXPECT_NEAR(std::stod(d.body(normal)["result"].asString()), std::cos(20 * pi / 180) * std::cos(30 * pi / 180), 1e-5);
  EXPECT_EQ(d.stopReason(back), "step");
  EXPECT_EQ(top(d.body(st2)), "main:34");
}

// The draw's GL state is a scope of its own, and the pixel's history a repl command.
TEST(DapProtocol, ATraceDrawHasItsGLStateAndHistory) {
  const std::string launch = "{\"trace\":\"" + kGears + "\",\"frame\":0,\"pixel\":[60,100],\"stopOnEntry\":true}";
  Dap d;
  d.request("initialize", R"({"adapterID":"vgpu"})");
  d.request("launch", launch);
  d.request("configurationDone");
  int scopes = d.request("scopes", R"({"frameId":1})");
  int history = d.request("evaluate", R"({"expression":"history","context":"repl","frameId":1})");
  d.serve();
  int ref = 0;
  for (const Json& s : d.body(scopes)["scopes"].items())
    if (s["name"].asString() == "GL state") ref = int(s["variablesReference"].asNumber());
  ASSERT_GT(ref, 0) << d.body(scopes).dump();
  ASSERT_TRUE(d.response(history)["success"].asBool()) << d.response(history).dump();
  EXPECT_NE(d.body(history)["result"].asString().find("history of pixel (60, 100) in frame 0: 1 draw covers it"),
            std::string::npos)
      << d.body(history).dump();

  // References live until the next stop: a second session expands the scope.
  Dap e;
  e.request("initialize", R"({"adapterID":"vgpu"})");
  e.request("launch", launch);
  e.request("configurationDone");
  e.request("scopes", R"({"frameId":1})");
  int vars = e.request("variables", "{\"variablesReference\":" + std::to_string(ref) + "}");
  e.serve();
  std::map<std::string, std::string> state;
  for (const Json& v : e.body(vars)["variables"].items()) {
    EXPECT_EQ(v["type"].asString(), "GL state");
    EXPECT_EQ(v["variablesReference"].asNumber(), 0);
    state[v["name"].asString()] = v["value"].asString();
  }
  // glxgears: glEnable(GL_DEPTH_TEST) (call 13) with the default GL_LESS; glShadeModel(GL_FLAT)
  // in its display lists; the window is 300x300.
  EXPECT_EQ(state["depth test"], "on, GL_LESS, writes depth") << e.body(vars).dump();
  EXPECT_EQ(state["shade model"], "GL_FLAT");
  EXPECT_EQ(state["framebuffer"], "0 (window system), 300x300");
  EXPECT_EQ(state["program"], "0 (fixed function)");
}

// Without a pixel, "call" and "vertex": the call's last draw that has the vertex (glxgears'
// gear() ends with the inner cylinder, whose first vertex is (1, 0, -0.5) for the red gear).
TEST(DapProtocol, ATraceLaunchOnAVertexOfACall) {
  Dap d;
  d.request("initialize", R"({"adapterID":"vgpu"})");
  int launch = d.request("launch", "{\"trace\":\"" + kGears + "\",\"frame\":0,\"call\":1357,\"vertex\":0,\"stopOnEntry\":true}");
  int config = d.request("configurationDone");
  int threads = d.request("threads");
  int v = d.request("evaluate", R"({"expression":"gl_Vertex","frameId":1})");
  d.serve();
  ASSERT_TRUE(d.response(launch)["success"].asBool()) << d.response(launch).dump();
  EXPECT_EQ(d.stopReason(config), "entry");
  ASSERT_EQ(d.body(threads)["threads"].items().size(), 4u);
  EXPECT_EQ(d.body(threads)["threads"].items()[0]["name"].asString(), "lane 0 vertex 0 (debugged)");
  EXPECT_EQ(d.body(v)["result"].asString(), "vec4(1, 0, -0.5, 1)");
}

TEST(DapProtocol, ATraceLaunchThatCannotStartSaysWhy) {
  Dap d;
  d.request("initialize", R"({"adapterID":"vgpu"})");
  int past = d.request("launch", "{\"trace\":\"" + kGears + "\",\"frame\":5,\"pixel\":[60,100]}");
  int uncovered = d.request("launch", "{\"trace\":\"" + kGears + "\",\"frame\":0,\"pixel\":[2,297]}");
  int noFrame = d.request("launch", "{\"trace\":\"" + kGears + "\",\"pixel\":[60,100]}");
  int noPixel = d.request("launch", "{\"trace\":\"" + kGears + "\",\"frame\":0,\"vertex\":0}");
  int call = d.request("launch", "{\"trace\":\"" + kGears + "\",\"frame\":0,\"pixel\":[60,100],\"call\":1358}");
  int noDraw = d.request("launch", "{\"trace\":\"" + kGears + "\",\"frame\":0,\"call\":1358,\"vertex\":0}");
  int stack = d.request("stackTrace", thread(1));
  d.serve();
  auto message = [&](int seq) {
    EXPECT_FALSE(d.response(seq)["success"].asBool()) << d.response(seq).dump();
    return d.response(seq)["message"].asString();
  };
  EXPECT_EQ(message(past), kGears + ": error: the trace has 5 frames (0 to 4), not frame 5");
  EXPECT_EQ(message(uncovered), kGears + ": error: no draw of frame 0 covers pixel (2, 297)");
  EXPECT_NE(message(noFrame).find("\"frame\""), std::string::npos);
  EXPECT_NE(message(noPixel).find("\"pixel\""), std::string::npos);
  EXPECT_EQ(message(call), kGears + ": error: call 1358 does not draw pixel (60, 100) in frame 0");
  EXPECT_EQ(message(noDraw), kGears + ": error: call 1358 made no draw");
  // No session was opened.
  EXPECT_FALSE(d.response(stack)["success"].asBool());
}

}  // namespace
}  // namespace vgpu
