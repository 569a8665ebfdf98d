// vgpu dap: the Debug Adapter Protocol over Content-Length framed JSON. Threads are the lanes of
// the debugged quad; frames the recorded call stack; motions navigate the recorded trace.
#include <istream>
#include <memory>
#include <ostream>
#include <sstream>

#include "vgpu/json.h"
#include "session.h"
#include "vgpu/debugger.h"

namespace vgpu::debugger {

namespace {

// Reads one framed message; false at end of input or on broken framing (*error says which).
bool readMessage(std::istream& in, std::string* body, std::string* error) {
  long length = -1;
  std::string line;
  for (;;) {
    if (!std::getline(in, line)) {
      if (length >= 0 || !line.empty()) *error = "the input ended inside a message header";
      return false;
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) {
      if (length < 0) continue;  // blank lines between messages
      break;
    }
    const std::string key = "Content-Length:";
    if (line.compare(0, key.size(), key) == 0) {
      length = std::strtol(line.c_str() + key.size(), nullptr, 10);
      if (length < 0 || length > (64 << 20)) {
        *error = "bad Content-Length '" + line + "'";
        return false;
      }
    }
  }
  body->assign(size_t(length), '\0');
  in.read(body->data(), length);
  if (in.gcount() != length) {
    *error = "the input ended inside a message body";
    return false;
  }
  return true;
}

class Server {
 public:
  Server(std::istream& in, std::ostream& out) : in_(in), out_(out) {}
  int run();

 private:
  void send(Json message) {
    message.set("seq", seq_++);
    std::string text = message.dump();
    out_ << "Content-Length: " << text.size() << "\r\n\r\n" << text;
    out_.flush();
  }
  void respond(const Json& req, Json body = Json::object()) {
    send(Json::object().set("type", "response").set("request_seq", req["seq"]).set("success", true)
             .set("command", req["command"]).set("body", std::move(body)));
  }
  void fail(const Json& req, const std::string& message) {
    send(Json::object().set("type", "response").set("request_seq", req["seq"]).set("success", false)
             .set("command", req["command"]).set("message", message)
             .set("body", Json::object().set("error", Json::object().set("id", 1).set("format", message))));
  }
  void event(const std::string& name, Json body = Json::object()) {
    send(Json::object().set("type", "event").set("event", name).set("body", std::move(body)));
  }
  void output(const std::string& text) {
    event("output", Json::object().set("category", "console").set("output", text + "\n"));
  }

  void launch(const Json& req);
  void setBreakpoints(const Json& req);
  void applyBreakpoints();
  void stopped(const std::string& reason);
  void stackTrace(const Json& req);
  void scopes(const Json& req);
  void variables(const Json& req);
  void evaluate(const Json& req);
  Json threads();
  int laneOf(const Json& threadId) const;
  size_t frameStep(int frame) const;  // the step a frame (0 = innermost) shows
  Json variable(const std::string& name, const std::string& expr, int lane, size_t step);
  int reference(const std::string& expr, int lane, size_t step, int scope = -1);

  std::istream& in_;
  std::ostream& out_;
  long seq_ = 1;
  std::unique_ptr<Session> session_;
  bool stopOnEntry_ = false, configured_ = false, launched_ = false, running_ = false;
  std::vector<int> lines_;              // requested line breakpoints
  std::vector<std::string> functions_;  // requested function breakpoints
  // variablesReference -> what it expands; rebuilt at each stop.
  struct Ref {
    std::string expr;
    int lane = 0;
    size_t step = 0;
    int scope = -1;  // >= 0: a Session::Scope (or 100 for built-ins)
  };
  std::vector<Ref> refs_;
};

int Server::laneOf(const Json& threadId) const {
  int base = session_->lane() & ~3;
  int t = int(threadId.asNumber(0));
  return t >= 1 && t <= 4 ? base + t - 1 : session_->lane();
}

Json Server::threads() {
  Json list = Json::array();
  int base = session_->lane() & ~3;
  for (int l = base; l < base + 4; ++l) {
    std::string name;
    if (session_->fragment()) {
      int x = (session_->target().x & ~1) + (l & 1), y = (session_->target().y & ~1) + ((l >> 1) & 1);
      name = "lane " + std::to_string(l) + " pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")";
    } else {
      name = "lane " + std::to_string(l) + " vertex " + std::to_string(session_->target().vertex - session_->lane() + l);
    }
    if (l == session_->lane()) name += " (debugged)";
    list.push(Json::object().set("id", l - base + 1).set("name", name));
  }
  return list;
}

void Server::launch(const Json& req) {
  const Json& a = req["arguments"];
  if (!a["program"].isString()) return fail(req, "launch needs \"program\": the shader_test path");
  DebugTarget target;
  if (a["pixel"].isArray() && a["pixel"].items().size() == 2 && a["pixel"].items()[0].isNumber() &&
      a["pixel"].items()[1].isNumber()) {
    target.kind = DebugTarget::Kind::Pixel;
    target.x = int(a["pixel"].items()[0].asNumber());
    target.y = int(a["pixel"].items()[1].asNumber());
  } else if (a["vertex"].isNumber()) {
    target.kind = DebugTarget::Kind::Vertex;
    target.vertex = int(a["vertex"].asNumber());
  } else {
    return fail(req, "launch needs \"pixel\": [x, y] or \"vertex\": N");
  }
  int draw = a["draw"].isNumber() ? int(a["draw"].asNumber()) : 0;
  stopOnEntry_ = a["stopOnEntry"].asBool(false);
  std::string error;
  session_ = Session::open(a["program"].asString(), target, draw, &error);
  if (!session_) return fail(req, error);
  launched_ = true;
  applyBreakpoints();
  respond(req);
  output("vgpu: " + session_->path() + ", " + session_->summary());
  if (configured_) stopped("");
}

void Server::applyBreakpoints() {
  if (!session_) return;
  session_->clearBreakpoints();
  std::string err;
  for (int l : lines_) session_->addBreakpoint(std::to_string(l), &err);
  for (const auto& f : functions_) session_->addBreakpoint(f, &err);
}

void Server::setBreakpoints(const Json& req) {
  const Json& a = req["arguments"];
  bool functions = req["command"].asString() == "setFunctionBreakpoints";
  if (functions) functions_.clear();
  else lines_.clear();
  Json result = Json::array();
  for (const Json& b : a["breakpoints"].items()) {
    Json r = Json::object();
    if (functions) {
      std::string name = b["name"].asString();
      functions_.push_back(name);
      bool ok = true;
      if (session_) {
        ok = session_->hasFunction(name);
        if (!ok) r.set("message", "no function '" + name + "' in the " + session_->stageName() + " shader");
      }
      r.set("verified", ok);
    } else {
      int line = int(b["line"].asNumber(0));
      lines_.push_back(line);
      bool ok = true;
      if (session_) {
        ok = false;
        for (size_t i = 0; i < session_->stepCount() && !ok; ++i) ok = session_->location(i).line == line;
        if (!ok) r.set("message", "this invocation executes no code on line " + std::to_string(line));
      }
      r.set("verified", ok).set("line", line);
    }
    result.push(r);
  }
  applyBreakpoints();
  respond(req, Json::object().set("breakpoints", result));
}

void Server::stopped(const std::string& reasonIn) {
  refs_.clear();
  std::string reason = reasonIn;
  if (reason.empty()) {
    // configurationDone after launch: begin.
    if (stopOnEntry_) {
      session_->restart();
      reason = "entry";
    } else {
      reason = session_->continueForward();
    }
  }
  if (reason == "end") {
    output(std::string("[the ") + session_->stageName() + " shader finished] " + session_->summary());
    event("terminated");
    running_ = false;
    return;
  }
  running_ = true;
  std::string r = reason.rfind("breakpoint", 0) == 0 ? "breakpoint" : reason.rfind("watch", 0) == 0 ? "data breakpoint" : reason == "entry" ? "entry" : "step";
  event("stopped", Json::object().set("reason", r).set("threadId", session_->lane() % 4 + 1).set("allThreadsStopped", true));
}

size_t Server::frameStep(int frame) const {
  size_t p = session_->position();
  int depth = session_->depth(p) - frame;
  size_t j = p;
  while (j > 0 && session_->depth(j) != depth) --j;
  return j;
}

void Server::stackTrace(const Json& req) {
  if (!running_) return respond(req, Json::object().set("stackFrames", Json::array()).set("totalFrames", 0));
  int lane = laneOf(req["arguments"]["threadId"]);
  Json frames = Json::array();
  size_t p = session_->position();
  int depth = session_->depth(p);
  for (int f = 0; f < depth; ++f) {
    size_t j = frameStep(f);
    UserLocation loc = session_->location(j);
    const vm::TraceStep& st = session_->step(j);
    int fn = st.callStack.empty() ? session_->program().entryFunction() : st.callStack.back();
    std::string file = loc.file;
    size_t slash = file.rfind('/');
    Json source = Json::object().set("name", slash == std::string::npos ? file : file.substr(slash + 1));
    if (file == session_->path()) source.set("path", file);
    frames.push(Json::object().set("id", (lane & 3) * 1000 + f + 1).set("name", session_->functionName(fn))
                    .set("source", source).set("line", loc.line).set("column", 1));
  }
  respond(req, Json::object().set("stackFrames", frames).set("totalFrames", depth));
}

int Server::reference(const std::string& expr, int lane, size_t step, int scope) {
  refs_.push_back({expr, lane, step, scope});
  return int(refs_.size());
}

void Server::scopes(const Json& req) {
  if (!running_) return fail(req, "not stopped");
  int frameId = int(req["arguments"]["frameId"].asNumber(1));
  int lane = (session_->lane() & ~3) + (frameId / 1000) % 4;
  size_t step = frameStep(std::max(0, frameId % 1000 - 1));
  Json list = Json::array();
  auto add = [&](const char* name, int scope, bool expensive) {
    list.push(Json::object().set("name", name).set("variablesReference", reference("", lane, step, scope))
                  .set("expensive", expensive));
  };
  add("Locals", int(Session::Scope::Locals), false);
  add("Arguments", int(Session::Scope::Args), false);
  add("Uniforms", int(Session::Scope::Uniforms), false);
  add(session_->fragment() ? "Varyings" : "Attributes", int(Session::Scope::Inputs), false);
  add("Outputs", int(Session::Scope::Outputs), false);
  add("Built-ins", 100, false);
  respond(req, Json::object().set("scopes", list));
}

Json Server::variable(const std::string& name, const std::string& expr, int lane, size_t step) {
  Evaluated v = session_->evaluate(expr, step);
  std::string value = session_->format(v, lane);
  int ref = 0;
  if (v.ok()) {
    using K = vm::TypeInfo::Kind;
    K k = session_->program().types()[v.type].kind;
    if (v.swizzle == 0 && (k == K::Vector || k == K::Matrix || k == K::Array || k == K::Struct))
      ref = reference(expr, lane, step);
  }
  return Json::object().set("name", name).set("value", value).set("evaluateName", expr).set("variablesReference", ref);
}

void Server::variables(const Json& req) {
  int id = int(req["arguments"]["variablesReference"].asNumber(0));
  if (id < 1 || size_t(id) > refs_.size()) return fail(req, "unknown variablesReference " + std::to_string(id));
  Ref ref = refs_[size_t(id - 1)];
  Json list = Json::array();
  if (ref.scope >= 0) {
    auto pick = [&](Session::Scope s, bool builtins) {
      for (const auto* v : session_->scope(ref.step, s)) {
        bool gl = v->name.rfind("gl_", 0) == 0;
        if (s == Session::Scope::Locals && compilerTemporary(v->name)) continue;
        if (gl == builtins) list.push(variable(v->name, v->name, ref.lane, ref.step));
      }
    };
    if (ref.scope == 100) {
      pick(Session::Scope::Inputs, true);
      pick(Session::Scope::Outputs, true);
      pick(Session::Scope::Uniforms, true);
    } else {
      pick(Session::Scope(ref.scope), false);
      if (ref.scope == int(Session::Scope::Locals)) pick(Session::Scope::Globals, false);
    }
  } else {
    Evaluated v = session_->evaluate(ref.expr, ref.step);
    using K = vm::TypeInfo::Kind;
    const vm::TypeInfo& t = session_->program().types()[v.type];
    if (t.kind == K::Struct) {
      for (const std::string& m : t.memberNames) list.push(variable(m, ref.expr + "." + m, ref.lane, ref.step));
    } else if (t.kind == K::Vector) {
      for (uint32_t c = 0; c < t.count && c < 4; ++c) {
        std::string comp(1, "xyzw"[c]);
        list.push(variable(comp, ref.expr + "." + comp, ref.lane, ref.step));
      }
    } else {
      for (uint32_t i = 0; i < t.count; ++i)
        list.push(variable("[" + std::to_string(i) + "]", ref.expr + "[" + std::to_string(i) + "]", ref.lane, ref.step));
    }
  }
  respond(req, Json::object().set("variables", list));
}

void Server::evaluate(const Json& req) {
  if (!session_) return fail(req, "no session: launch first");
  const Json& a = req["arguments"];
  std::string expr = a["expression"].asString();
  int lane = session_->lane();
  size_t step = session_->started() ? session_->position() : 0;
  if (a["frameId"].isNumber()) {
    int frameId = int(a["frameId"].asNumber());
    lane = (session_->lane() & ~3) + (frameId / 1000) % 4;
    if (running_) step = frameStep(std::max(0, frameId % 1000 - 1));
  }
  Evaluated v = session_->evaluate(expr, step);
  if (!v.ok()) return fail(req, v.error);
  Json var = variable(expr, expr, lane, step);
  respond(req, Json::object().set("result", var["value"]).set("variablesReference", var["variablesReference"]));
}

int Server::run() {
  std::string body, error;
  while (readMessage(in_, &body, &error)) {
    Json req;
    if (!Json::parse(body, &req, &error) || !req.isObject()) {
      output("vgpu dap: bad message: " + (error.empty() ? std::string("not a JSON object") : error));
      error.clear();
      continue;
    }
    if (req["type"].asString() != "request") continue;
    const std::string cmd = req["command"].asString();
    if (cmd == "initialize") {
      respond(req, Json::object().set("supportsConfigurationDoneRequest", true).set("supportsStepBack", true)
                       .set("supportsFunctionBreakpoints", true).set("supportsEvaluateForHovers", true)
                       .set("supportsSingleThreadExecutionRequests", false));
      event("initialized");
    } else if (cmd == "launch") {
      launch(req);
    } else if (cmd == "setBreakpoints" || cmd == "setFunctionBreakpoints") {
      setBreakpoints(req);
    } else if (cmd == "setExceptionBreakpoints") {
      respond(req, Json::object().set("breakpoints", Json::array()));
    } else if (cmd == "configurationDone") {
      respond(req);
      configured_ = true;
      if (launched_) stopped("");
    } else if (cmd == "threads") {
      respond(req, Json::object().set("threads", session_ ? threads() : Json::array()));
    } else if (cmd == "disconnect" || cmd == "terminate") {
      respond(req);
      if (cmd == "terminate") event("terminated");
      return 0;
    } else if (!session_) {
      fail(req, "no session: '" + cmd + "' needs a successful launch first");
    } else if (cmd == "stackTrace") {
      stackTrace(req);
    } else if (cmd == "scopes") {
      scopes(req);
    } else if (cmd == "variables") {
      variables(req);
    } else if (cmd == "evaluate") {
      evaluate(req);
    } else if (cmd == "next" || cmd == "stepIn" || cmd == "stepOut" || cmd == "stepBack" || cmd == "continue" ||
               cmd == "reverseContinue") {
      if (!running_) {
        fail(req, "the invocation is not stopped");
        continue;
      }
      respond(req, cmd == "continue" ? Json::object().set("allThreadsContinued", true) : Json::object());
      std::string r = cmd == "next" ? session_->stepOver() : cmd == "stepIn" ? session_->stepInto()
                      : cmd == "stepOut" ? session_->stepOut() : cmd == "continue" ? session_->continueForward()
                      : cmd == "stepBack" ? session_->reverseStep() : session_->continueBackward();
      if (r == "start") r = "step";
      stopped(r);
    } else if (cmd == "pause") {
      respond(req);
    } else {
      fail(req, "unsupported request '" + cmd + "'");
    }
  }
  if (!error.empty()) output("vgpu dap: " + error);
  return 1;
}

}  // namespace

}  // namespace vgpu::debugger

namespace vgpu {

int serveDebugAdapter(std::istream& in, std::ostream& out) {
  debugger::Server server(in, out);
  return server.run();
}

}  // namespace vgpu
