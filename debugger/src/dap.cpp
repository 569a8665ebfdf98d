// vgpu dap: the Debug Adapter Protocol over Content-Length framed JSON. Threads are the lanes of
// the debugged quad (or batch); frames the recorded call stack; motions navigate the recorded
// trace. Every id a client sends (thread, frame, variablesReference, sourceReference) is checked.
#include <filesystem>
#include <istream>
#include <memory>
#include <ostream>
#include <sstream>

#include "draw_state.h"
#include "console.h"
#include "session.h"
#include "trace_source.h"
#include "vgpu/debugger.h"
#include "vgpu/json.h"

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

std::string absolute(const std::string& path) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  return ec ? path : p.string();
}

// A request the client made that cannot be answered: the message goes back as the error response.
struct RequestError {
  std::string message;
};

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
             .set("body", Json::object().set("error", Json::object().set("id", 1).set("format", message)
                                                           .set("showUser", false))));
  }
  void event(const std::string& name, Json body = Json::object()) {
    send(Json::object().set("type", "event").set("event", name).set("body", std::move(body)));
  }
  void output(const std::string& text, const char* category = "console") {
    event("output", Json::object().set("category", category).set("output", text + "\n"));
  }

  void handle(const Json& req);
  void initialize(const Json& req);
  void launch(const Json& req);
  bool openSession(std::string* error);
  bool startSession();  // the console, breakpoints and references of a session just opened
  void setBreakpoints(const Json& req);
  void setFunctionBreakpoints(const Json& req);
  void dataBreakpointInfo(const Json& req);
  void setDataBreakpoints(const Json& req);
  void applyBreakpoints();
  void begin();  // after configurationDone or restart: stop on entry, at a breakpoint, or finish
  void stopped(const Stop& stop);
  void finished();
  void motion(const Json& req, const std::string& cmd);
  void stackTrace(const Json& req);
  void scopes(const Json& req);
  void variables(const Json& req);
  void setVariable(const Json& req);
  void evaluate(const Json& req);
  void source(const Json& req);
  Json threads();

  // Checked ids. DAP threads 1 to 4 are the lanes of the debugged invocation's quad; in a pixel
  // session, 5 and on are the vertices of the pixel's primitive (the session's threads before it).
  struct Who {
    int thread = 0;  // the session's thread
    int lane = 0;    // the lane in it
  };
  Who whoOf(const Json& threadId) const;
  int dapThread(int thread, int lane) const {
    return thread == session_->threadCount() - 1 ? lane % 4 + 1 : 5 + thread;
  }
  struct Frame {
    int thread = 0;
    int lane = 0;
    int index = 0;  // 0 = innermost
    size_t step = 0;
  };
  Frame frameOf(const Json& frameId) const;
  int frameId(const Who& w, int index) const { return (dapThread(w.thread, w.lane) - 1) * 1000 + index + 1; }
  int lineOut(int line) const { return linesStartAt1_ ? line : line - 1; }
  int lineIn(int line) const { return linesStartAt1_ ? line : line + 1; }
  Json sourceOf(const std::string& file);

  Json variable(const std::string& name, const std::string& expr, int lane, size_t step);
  int reference(const std::string& expr, int lane, size_t step, int frame, int scope = -1);
  // Selects a session thread for the duration of a request (the selection is put back).
  struct On {
    Session& s;
    int prev;
    On(Session& session, int thread) : s(session), prev(session.thread()) { s.selectThread(thread); }
    ~On() { s.selectThread(prev); }
  };

  std::istream& in_;
  std::ostream& out_;
  long seq_ = 1;
  std::unique_ptr<Session> session_;
  std::unique_ptr<std::ostringstream> consoleOut_;
  std::unique_ptr<Console> console_;
  Json launchArgs_;
  std::string program_;  // absolute path of the launched file
  bool stopOnEntry_ = false, noDebug_ = false, configured_ = false, launched_ = false, running_ = false;
  bool linesStartAt1_ = true;
  struct LineRequest {
    int line = 0;
    std::string condition, hitCondition, logMessage;
  };
  std::map<std::string, std::vector<LineRequest>> lines_;  // by absolute source path
  struct FunctionRequest {
    std::string name, condition, hitCondition;
  };
  std::vector<FunctionRequest> functions_;
  std::vector<std::string> dataBreakpoints_;  // expressions watched
  // variablesReference -> what it expands; rebuilt at each stop.
  struct Ref {
    std::string expr;
    int thread = 0;
    int lane = 0;
    size_t step = 0;
    int frame = 0;
    int scope = -1;  // >= 0: a Session::Scope (or kBuiltins)
  };
  static constexpr int kBuiltins = 100;
  static constexpr int kGLState = 101;  // the draw's GL state (info draw)
  std::vector<Ref> refs_;
  std::vector<std::string> generated_;  // sourceReference - 1 -> the name of a generated source
};

// The file a launch names: the trace, else the shader_test.
std::string launched(const Json& args) {
  return args["trace"].isString() ? args["trace"].asString() : args["program"].asString();
}

Server::Who Server::whoOf(const Json& threadId) const {
  if (!threadId.isNumber()) throw RequestError{"a threadId is required"};
  int t = int(threadId.asNumber());
  const int last = session_->threadCount() - 1;
  if (double(t) != threadId.asNumber() || t < 1 || t > 4 + last)
    throw RequestError{"unknown threadId " + threadId.dump() + " (threads are 1 to 4, the lanes of the quad" +
                       (last ? ", and 5 to " + std::to_string(4 + last) + ", the vertices of the pixel's primitive)" : ")")};
  if (t >= 5) return {t - 5, session_->threadAt(t - 5).lane};
  return {last, (session_->threadAt(last).lane & ~3) + t - 1};
}

Server::Frame Server::frameOf(const Json& id) const {
  if (!id.isNumber()) throw RequestError{"a frameId is required"};
  int f = int(id.asNumber());
  auto bad = [&] { return RequestError{"unknown frameId " + id.dump() + (running_ ? "" : " (the invocation is not stopped)")}; };
  if (!running_ || double(f) != id.asNumber() || f < 1 || f / 1000 + 1 > 4 + session_->threadCount() - 1) throw bad();
  Who w = whoOf(Json(double(f / 1000 + 1)));
  Frame fr;
  fr.thread = w.thread;
  fr.lane = w.lane;
  fr.index = f % 1000 - 1;
  On on(*session_, w.thread);
  if (fr.index < 0 || fr.index >= session_->frameCount()) throw bad();
  fr.step = session_->frameStep(fr.index);
  return fr;
}

Json Server::threads() {
  Json list = Json::array();
  const int run = session_->runningThread();
  if (session_->threadAt(run).corner >= 0) {
    // Stopped in the vertex stage of a pixel session: the primitive's vertices.
    for (int t = 0; t < session_->threadCount(); ++t)
      if (session_->threadAt(t).corner >= 0)
        list.push(Json::object().set("id", dapThread(t, 0)).set("name", session_->threadName(t) + ", lane " +
                                                                         std::to_string(session_->threadAt(t).lane)));
    return list;
  }
  const Invocation& inv = session_->threadAt(session_->threadCount() - 1);
  int base = inv.lane & ~3;
  for (int l = base; l < base + 4; ++l) {
    std::string name;
    if (!inv.vertex) {
      int x = (session_->target().x & ~1) + (l & 1), y = (session_->target().y & ~1) + ((l >> 1) & 1);
      name = "lane " + std::to_string(l) + " pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")";
      if (!(session_->outcome().quadCovered >> (l & 3) & 1)) name += " helper";
    } else {
      const std::string v = session_->laneVertex(l);
      name = "lane " + std::to_string(l) + (v.empty() ? "" : " " + v);
    }
    if (l == inv.lane) name += " (debugged)";
    list.push(Json::object().set("id", l - base + 1).set("name", name));
  }
  return list;
}

void Server::initialize(const Json& req) {
  linesStartAt1_ = req["arguments"]["linesStartAt1"].asBool(true);
  respond(req, Json::object()
                   .set("supportsConfigurationDoneRequest", true)
                   .set("supportsStepBack", true)
                   .set("supportsFunctionBreakpoints", true)
                   .set("supportsConditionalBreakpoints", true)
                   .set("supportsHitConditionalBreakpoints", true)
                   .set("supportsLogPoints", true)
                   .set("supportsDataBreakpoints", true)
                   .set("supportsSetVariable", true)
                   .set("supportsRestartRequest", true)
                   .set("supportsTerminateRequest", true)
                   .set("supportsEvaluateForHovers", true)
                   .set("supportsSingleThreadExecutionRequests", false));
  event("initialized");
}

bool Server::openSession(std::string* error) {
  const Json& a = launchArgs_;
  DebugTarget target;
  const bool pixel = a["pixel"].isArray() && a["pixel"].items().size() == 2 && a["pixel"].items()[0].isNumber() &&
                     a["pixel"].items()[1].isNumber();
  if (pixel) {
    target.x = int(a["pixel"].items()[0].asNumber());
    target.y = int(a["pixel"].items()[1].asNumber());
  }
  const bool trace = a["trace"].isString();
  // A trace's pixel selects the draw; "vertex" then debugs a vertex of it.
  if (a["vertex"].isNumber() && (trace || !pixel)) {
    target.kind = DebugTarget::Kind::Vertex;
    target.vertex = int(a["vertex"].asNumber());
  } else if (!pixel || (trace && a.has("vertex"))) {
    *error = trace ? "launch on a trace needs \"pixel\": [x, y] (the draw that covers it), or \"call\": C with "
                     "\"vertex\": V"
                   : "launch needs \"pixel\": [x, y] or \"vertex\": N";
    return false;
  }
  if (trace) {
    if (a.has("call") && (!a["call"].isNumber() || a["call"].asNumber() < 0)) {
      *error = "\"call\" is a call number of the trace";
      return false;
    }
    int call = a["call"].isNumber() ? int(a["call"].asNumber()) : -1;
    if (!a["frame"].isNumber() || a["frame"].asNumber() < 0 || (!pixel && call < 0)) {
      *error = "launch on a trace needs \"frame\": F and \"pixel\": [x, y] (or \"call\": C with \"vertex\": V)";
      return false;
    }
    int frame = int(a["frame"].asNumber());
    if (!pixel) {
      // A vertex of the call's draws: no pixel, no history.
      session_ = Session::open(traceSource(program_, frame, unsigned(call)), target, 0, error);
      return session_ && startSession();
    }
    TraceSelection selection;
    std::ostringstream log;
    bool selected = selectTraceDraw(program_, frame, target.x, target.y, call, &selection, error, log);
    if (!log.str().empty()) output(log.str(), "stderr");
    if (selection.read)
      for (const std::string& line : historyLines(selection)) output(line);
    if (!selected) return false;
    session_ = Session::open(traceSource(program_, frame, selection.draw().call), target, selection.draw().draw, error);
    if (session_ && startSession()) {
      console_->setHistory(historyLines(selection), historyJson(selection));
      return true;
    }
    return false;
  } else {
    int draw = a["draw"].isNumber() ? int(a["draw"].asNumber()) : 0;
    session_ = Session::open(program_, target, draw, error);
  }
  return session_ && startSession();
}

bool Server::startSession() {
  consoleOut_ = std::make_unique<std::ostringstream>();
  console_ = std::make_unique<Console>(*session_, *consoleOut_, false);
  session_->onLog = [this](const std::string& line) { output(line); };
  refs_.clear();
  generated_.clear();
  running_ = false;
  applyBreakpoints();
  return true;
}

void Server::launch(const Json& req) {
  const Json& a = req["arguments"];
  if (!a["program"].isString() && !a["trace"].isString())
    return fail(req, "launch needs \"program\": the shader_test path, or \"trace\": an apitrace trace");
  launchArgs_ = a;
  program_ = absolute(launched(a));
  stopOnEntry_ = a["stopOnEntry"].asBool(false);
  noDebug_ = a["noDebug"].asBool(false);
  std::string error;
  if (!openSession(&error)) return fail(req, error);
  launched_ = true;
  respond(req);
  output("vgpu: " + session_->path() + ", " + session_->summary());
  if (configured_) begin();
}

void Server::applyBreakpoints() {
  if (!session_) return;
  session_->clearBreakpoints();
  while (!session_->watches().empty()) session_->deleteWatch(session_->watches().front().id);
  if (noDebug_) return;
  std::string err;
  auto it = lines_.find(program_);
  if (it != lines_.end())
    for (const LineRequest& l : it->second) {
      auto b = session_->addBreakpoint(std::to_string(l.line), &err);
      if (!b) continue;
      Breakpoint* made = session_->breakpoint(b->id);
      made->condition = l.condition;
      made->hitCondition = l.hitCondition;
      if (!l.logMessage.empty()) made->log = LogMessage::braces(l.logMessage);
    }
  for (const auto& f : functions_) {
    auto b = session_->addBreakpoint(f.name, &err);
    if (!b) continue;
    session_->breakpoint(b->id)->condition = f.condition;
    session_->breakpoint(b->id)->hitCondition = f.hitCondition;
  }
  for (const std::string& e : dataBreakpoints_) session_->addWatch(e, &err);
}

void Server::setBreakpoints(const Json& req) {
  const Json& a = req["arguments"];
  int ref = int(a["source"]["sourceReference"].asNumber(0));
  std::string path;
  if (ref > 0 && session_) {
    // A listing the adapter gave by reference: the debugged stage's, when the file has no text of
    // its own (a trace), is what plain line numbers name.
    if (size_t(ref) > generated_.size()) return fail(req, "unknown sourceReference " + std::to_string(ref));
    if (generated_[size_t(ref - 1)] != session_->lineFile() || session_->lineFile() == session_->path())
      return fail(req, "breakpoints cannot be set in " + generated_[size_t(ref - 1)] + " (it is generated for " +
                           session_->path() + ")");
    path = program_;
  } else if (a["source"]["path"].isString()) {
    path = absolute(a["source"]["path"].asString());
  } else {
    return fail(req, "setBreakpoints needs source.path or source.sourceReference");
  }
  bool ours = !launched_ || path == program_;
  std::vector<LineRequest>& list = lines_[path];
  list.clear();
  Json result = Json::array();
  for (const Json& b : a["breakpoints"].items()) {
    LineRequest l;
    l.line = lineIn(int(b["line"].asNumber(0)));
    l.condition = b["condition"].asString();
    l.hitCondition = b["hitCondition"].asString();
    l.logMessage = b["logMessage"].asString();
    list.push_back(l);
    Json r = Json::object().set("line", lineOut(l.line));
    bool ok = true;
    if (session_ && !ours) {
      ok = false;
      r.set("message", "this session debugs " + program_ + ", not this file");
    } else if (session_) {
      // Verified as the console's break verifies it, in the stage whose section holds the line.
      std::string err;
      auto made = session_->addBreakpoint(std::to_string(l.line), &err);
      ok = made && made->reached && !made->otherStage;
      if (!made) r.set("message", err.rfind("error: ", 0) == 0 ? err.substr(7) : err);
      else if (!ok) r.set("message", "this invocation executes no code on line " + std::to_string(l.line));
      if (made) session_->cancelBreakpoint(made->id);
      if (ok && !l.condition.empty()) {
        std::string bad = session_->checkCondition(l.condition, made->vertexStage);
        if (!bad.empty()) ok = false, r.set("message", bad);
      }
    }
    result.push(r.set("verified", ok));
  }
  applyBreakpoints();
  respond(req, Json::object().set("breakpoints", result));
}

void Server::setFunctionBreakpoints(const Json& req) {
  functions_.clear();
  Json result = Json::array();
  for (const Json& b : req["arguments"]["breakpoints"].items()) {
    FunctionRequest f{b["name"].asString(), b["condition"].asString(), b["hitCondition"].asString()};
    functions_.push_back(f);
    Json r = Json::object();
    bool ok = true;
    if (session_) {
      ok = session_->hasFunction(f.name);
      if (!ok) r.set("message", "no function '" + f.name + "' in the " + session_->stageName() + " shader");
    }
    result.push(r.set("verified", ok));
  }
  applyBreakpoints();
  respond(req, Json::object().set("breakpoints", result));
}

void Server::dataBreakpointInfo(const Json& req) {
  const Json& a = req["arguments"];
  std::string name = a["name"].asString();
  std::string expr = name;
  if (a["variablesReference"].isNumber() && a["variablesReference"].asNumber() != 0) {
    int id = int(a["variablesReference"].asNumber());
    if (id < 1 || size_t(id) > refs_.size()) return fail(req, "unknown variablesReference " + std::to_string(id));
    const Ref& ref = refs_[size_t(id - 1)];
    if (ref.scope < 0) {
      bool index = !name.empty() && name[0] == '[';
      expr = ref.expr + (index ? "" : ".") + name;
    }
  }
  Evaluated v = session_->evaluate(expr, session_->here());
  if (!v.ok()) {
    return respond(req, Json::object().set("dataId", nullptr).set("description", v.error));
  }
  respond(req, Json::object().set("dataId", expr).set("description", "when " + expr + " changes")
                   .set("accessTypes", Json::array().push("write")).set("canPersist", true));
}

void Server::setDataBreakpoints(const Json& req) {
  dataBreakpoints_.clear();
  Json result = Json::array();
  for (const Json& b : req["arguments"]["breakpoints"].items()) {
    std::string expr = b["dataId"].asString();
    std::string err;
    Evaluated v = session_->evaluate(expr, session_->here());
    if (v.ok()) dataBreakpoints_.push_back(expr);
    Json r = Json::object().set("verified", v.ok());
    if (!v.ok()) r.set("message", v.error);
    result.push(r);
  }
  applyBreakpoints();
  respond(req, Json::object().set("breakpoints", result));
}

void Server::begin() {
  if (noDebug_) {
    // Run without stopping: the invocation's result, then the end.
    return finished();
  }
  stopped(stopOnEntry_ ? session_->start() : session_->run());
}

void Server::finished() {
  running_ = false;
  output(std::string("[the ") + session_->stageName() + " shader finished] " + session_->summary());
  event("exited", Json::object().set("exitCode", 0));
  event("terminated");
}

void Server::stopped(const Stop& stop) {
  refs_.clear();
  if (stop.reason == Stop::Reason::End) return finished();
  running_ = true;
  const char* reason = "step";
  switch (stop.reason) {
    case Stop::Reason::Entry: reason = "entry"; break;
    case Stop::Reason::Breakpoint: reason = "breakpoint"; break;
    case Stop::Reason::Function: reason = "function breakpoint"; break;
    case Stop::Reason::Watch: reason = "data breakpoint"; break;
    default: break;
  }
  Json body = Json::object().set("reason", reason).set("threadId", dapThread(session_->thread(), session_->lane()))
                  .set("allThreadsStopped", true);
  if (stop.breakpoint()) body.set("hitBreakpointIds", Json::array().push(stop.id));
  if (stop.reason == Stop::Reason::Watch) body.set("description", stop.oldValue + " -> " + stop.newValue);
  if (stop.reason == Stop::Reason::History) body.set("description", "no more reverse-execution history");
  event("stopped", body);
}

void Server::motion(const Json& req, const std::string& cmd) {
  whoOf(req["arguments"]["threadId"]);
  if (!running_) throw RequestError{"the invocation is not stopped"};
  respond(req, cmd == "continue" ? Json::object().set("allThreadsContinued", true) : Json::object());
  Stop r = cmd == "next" ? session_->stepOver() : cmd == "stepIn" ? session_->stepInto()
           : cmd == "stepOut" ? session_->stepOut() : cmd == "continue" ? session_->continueForward()
           : cmd == "stepBack" ? session_->reverseStep() : session_->continueBackward();
  stopped(r);
}

Json Server::sourceOf(const std::string& file) {
  size_t slash = file.rfind('/');
  Json source = Json::object().set("name", slash == std::string::npos ? file : file.substr(slash + 1));
  if (file == session_->path()) return source.set("path", program_);
  // A generated source (fixed function, passthrough): the client asks for it by reference.
  size_t ref = 0;
  while (ref < generated_.size() && generated_[ref] != file) ++ref;
  if (ref == generated_.size()) generated_.push_back(file);
  return source.set("sourceReference", int(ref + 1)).set("presentationHint", "deemphasize");
}

void Server::stackTrace(const Json& req) {
  const Json& a = req["arguments"];
  Who w = whoOf(a["threadId"]);
  On on(*session_, w.thread);
  if (!running_ || !session_->started() || session_->finished())
    return respond(req, Json::object().set("stackFrames", Json::array()).set("totalFrames", 0));
  int total = session_->frameCount();
  int first = std::max(0, int(a["startFrame"].asNumber(0)));
  int levels = int(a["levels"].asNumber(0));
  int last = levels > 0 ? std::min(total, first + levels) : total;
  Json frames = Json::array();
  for (int f = first; f < last; ++f) {
    size_t j = session_->frameStep(f);
    UserLocation loc = session_->location(j);
    frames.push(Json::object().set("id", frameId(w, f)).set("name", session_->functionName(session_->functionAt(j)))
                    .set("source", sourceOf(loc.file)).set("line", lineOut(loc.line)).set("column", linesStartAt1_ ? 1 : 0));
  }
  respond(req, Json::object().set("stackFrames", frames).set("totalFrames", total));
}

void Server::source(const Json& req) {
  const Json& a = req["arguments"];
  int ref = int(a["sourceReference"].asNumber(a["source"]["sourceReference"].asNumber(0)));
  std::string file;
  if (ref > 0) {
    if (size_t(ref) > generated_.size()) throw RequestError{"unknown sourceReference " + std::to_string(ref)};
    file = generated_[size_t(ref - 1)];
  } else if (a["source"]["path"].isString() && absolute(a["source"]["path"].asString()) == program_) {
    file = session_->path();
  } else {
    throw RequestError{"no such source in this session"};
  }
  std::string content;
  for (const auto& [n, line] : session_->sourceLines(file, 1, 1 << 30)) content += line + "\n";
  respond(req, Json::object().set("content", content).set("mimeType", "text/x-glsl"));
}

int Server::reference(const std::string& expr, int lane, size_t step, int frame, int scope) {
  refs_.push_back({expr, session_->thread(), lane, step, frame, scope});
  return int(refs_.size());
}

void Server::scopes(const Json& req) {
  Frame f = frameOf(req["arguments"]["frameId"]);
  On on(*session_, f.thread);
  Json list = Json::array();
  auto add = [&](const char* name, int scope, const char* hint) {
    Json s = Json::object().set("name", name).set("variablesReference", reference("", f.lane, f.step, f.index, scope))
                 .set("expensive", false);
    if (hint) s.set("presentationHint", hint);
    list.push(s);
  };
  add("Locals", int(Session::Scope::Locals), "locals");
  add("Arguments", int(Session::Scope::Args), "arguments");
  add("Uniforms", int(Session::Scope::Uniforms), nullptr);
  add(session_->fragment() ? "Varyings" : "Attributes", int(Session::Scope::Inputs), nullptr);
  add("Outputs", int(Session::Scope::Outputs), nullptr);
  add("Built-ins", kBuiltins, nullptr);
  if (session_->draw()) add("GL state", kGLState, nullptr);
  respond(req, Json::object().set("scopes", list));
}

Json Server::variable(const std::string& name, const std::string& expr, int lane, size_t step) {
  Evaluated v = session_->evaluate(expr, step, lane);
  std::string value = session_->format(v);
  int ref = 0;
  std::string type;
  if (v.ok()) {
    using K = vm::TypeInfo::Kind;
    K k = v.program->types()[v.type].kind;
    type = session_->typeName(v);
    if (k == K::Vector || k == K::Matrix || k == K::Array || k == K::Struct) ref = reference(expr, lane, step, 0);
  }
  return Json::object().set("name", name).set("value", value).set("type", type).set("evaluateName", expr)
      .set("variablesReference", ref);
}

void Server::variables(const Json& req) {
  const Json& idJson = req["arguments"]["variablesReference"];
  int id = int(idJson.asNumber(0));
  if (id < 1 || size_t(id) > refs_.size()) throw RequestError{"unknown variablesReference " + idJson.dump()};
  Ref ref = refs_[size_t(id - 1)];
  On on(*session_, ref.thread);
  Json list = Json::array();
  if (ref.scope >= 0) {
    auto pick = [&](Session::Scope s, bool builtins) {
      for (const auto* v : session_->scope(ref.step, s)) {
        bool gl = v->name.rfind("gl_", 0) == 0;
        if (s == Session::Scope::Locals && compilerTemporary(v->name)) continue;
        if (gl == builtins) list.push(variable(v->name, v->name, ref.lane, ref.step));
      }
    };
    if (ref.scope == kGLState) {
      for (const StateField& f : drawStateFields(session_->outcome().state))
        list.push(Json::object().set("name", f.name).set("value", f.value).set("type", "GL state")
                      .set("variablesReference", 0).set("presentationHint", Json::object().set("attributes",
                      Json::array().push("readOnly"))));
    } else if (ref.scope == kBuiltins) {
      pick(Session::Scope::Inputs, true);
      pick(Session::Scope::Outputs, true);
      pick(Session::Scope::Uniforms, true);
      if (session_->fragment()) {
        // Known for the pixel whether or not the shader reads them.
        for (const char* b : {"gl_FragCoord", "gl_FrontFacing", "gl_PointCoord"}) {
          bool listed = false;
          for (const Json& v : list.items()) listed = listed || v["name"].asString() == b;
          if (!listed) list.push(variable(b, b, ref.lane, ref.step));
        }
      }
    } else {
      pick(Session::Scope(ref.scope), false);
      if (ref.scope == int(Session::Scope::Locals)) pick(Session::Scope::Globals, false);
    }
  } else {
    Evaluated v = session_->evaluate(ref.expr, ref.step, ref.lane);
    using K = vm::TypeInfo::Kind;
    const vm::TypeInfo& t = v.program->types()[v.type];
    std::string base = "(" + ref.expr + ")";
    if (t.kind == K::Struct) {
      for (const std::string& m : t.memberNames) list.push(variable(m, base + "." + m, ref.lane, ref.step));
    } else if (t.kind == K::Vector) {
      for (uint32_t c = 0; c < t.count && c < 4; ++c) {
        std::string comp(1, "xyzw"[c]);
        list.push(variable(comp, base + "." + comp, ref.lane, ref.step));
      }
    } else {
      for (uint32_t i = 0; i < t.count; ++i)
        list.push(variable("[" + std::to_string(i) + "]", base + "[" + std::to_string(i) + "]", ref.lane, ref.step));
    }
  }
  respond(req, Json::object().set("variables", list));
}

void Server::setVariable(const Json& req) {
  const Json& a = req["arguments"];
  int id = int(a["variablesReference"].asNumber(0));
  if (id < 1 || size_t(id) > refs_.size()) throw RequestError{"unknown variablesReference " + a["variablesReference"].dump()};
  Ref ref = refs_[size_t(id - 1)];
  std::string name = a["name"].asString();
  if (ref.scope < 0) name = ref.expr + (name.rfind('[', 0) == 0 ? "" : ".") + name;
  const int last = session_->threadCount() - 1;
  if (ref.thread != last || ref.lane != session_->threadAt(last).lane)
    throw RequestError{"values change in the debugged lane only (thread " + std::to_string(session_->threadAt(last).lane % 4 + 1) +
                       ")"};
  On on(*session_, last);
  if (ref.scope < 0 || name.find_first_of(".[") != std::string::npos)
    throw RequestError{"set a whole variable ('" + name + "' is part of one): its new value is a GLSL expression"};
  session_->selectFrame(ref.frame);
  std::string err = session_->setVariable(name, a["value"].asString());
  if (!err.empty()) throw RequestError{err};
  // The references of this stop stay valid: they name steps, which the new trace keeps.
  Evaluated v = session_->evaluate(name, session_->here());
  respond(req, Json::object().set("value", session_->format(v)).set("type", session_->typeName(v)).set("variablesReference", 0));
  output("vgpu: " + name + " = " + session_->format(v) + "; recomputed from here: " + session_->summary());
}

void Server::evaluate(const Json& req) {
  const Json& a = req["arguments"];
  std::string expr = a["expression"].asString();
  int lane = session_->lane();
  size_t step = session_->here();
  int thread = session_->thread();
  if (a.has("frameId")) {
    Frame f = frameOf(a["frameId"]);
    lane = f.lane;
    step = f.step;
    thread = f.thread;
  }
  // In the debug console a line that starts with a console command runs it (break 41 if k > 0.5,
  // info locals, quad c, set var k = 1.0, next ...); anything else is a GLSL expression.
  if (a["context"].asString() == "repl") {
    size_t sp = expr.find_first_of(" \t");
    std::string word = expr.substr(0, sp);
    if (const Command* c = Console::find(word); c && std::string(c->name) != "print") {
      size_t before = session_->position();
      bool wasRunning = running_ && !session_->finished();
      consoleOut_->str("");
      console_->execute(expr);
      std::string text = consoleOut_->str();
      if (!text.empty() && text.back() == '\n') text.pop_back();
      respond(req, Json::object().set("result", text).set("variablesReference", 0));
      if (session_->finished() && wasRunning) finished();
      else if (session_->started() && !session_->finished() && (session_->position() != before || !wasRunning)) {
        Stop s;
        stopped(s);
      }
      return;
    }
    if (const Command* c = Console::find(word); c) expr = sp == std::string::npos ? "" : expr.substr(sp + 1);
  }
  On on(*session_, thread);
  Evaluated v = session_->evaluate(expr, step, lane);
  if (!v.ok()) throw RequestError{v.error};
  Json var = variable(expr, expr, lane, step);
  respond(req, Json::object().set("result", var["value"]).set("type", var["type"]).set("variablesReference", var["variablesReference"]));
}

void Server::handle(const Json& req) {
  const std::string cmd = req["command"].asString();
  if (cmd == "initialize") return initialize(req);
  if (cmd == "launch") return launch(req);
  if (cmd == "setBreakpoints") return setBreakpoints(req);
  if (cmd == "setFunctionBreakpoints") return setFunctionBreakpoints(req);
  if (cmd == "setExceptionBreakpoints") return respond(req, Json::object().set("breakpoints", Json::array()));
  if (cmd == "configurationDone") {
    respond(req);
    configured_ = true;
    if (launched_) begin();
    return;
  }
  if (cmd == "threads") return respond(req, Json::object().set("threads", session_ ? threads() : Json::array()));
  if (cmd == "disconnect" || cmd == "terminate") {
    respond(req);
    if (cmd == "terminate") event("terminated");
    return;
  }
  if (!session_) return fail(req, "no session: '" + cmd + "' needs a successful launch first");
  if (cmd == "restart") {
    // New arguments may come with it (DAP 1.47); the breakpoints stay.
    if (req["arguments"]["arguments"].isObject()) {
      launchArgs_ = req["arguments"]["arguments"];
      if (launchArgs_["program"].isString() || launchArgs_["trace"].isString()) program_ = absolute(launched(launchArgs_));
    }
    std::string error;
    if (!openSession(&error)) return fail(req, error);
    respond(req);
    output("vgpu: restarted: " + session_->path() + ", " + session_->summary());
    return begin();
  }
  if (cmd == "stackTrace") return stackTrace(req);
  if (cmd == "scopes") return scopes(req);
  if (cmd == "variables") return variables(req);
  if (cmd == "setVariable") return setVariable(req);
  if (cmd == "evaluate") return evaluate(req);
  if (cmd == "source") return source(req);
  if (cmd == "dataBreakpointInfo") return dataBreakpointInfo(req);
  if (cmd == "setDataBreakpoints") return setDataBreakpoints(req);
  if (cmd == "next" || cmd == "stepIn" || cmd == "stepOut" || cmd == "stepBack" || cmd == "continue" ||
      cmd == "reverseContinue")
    return motion(req, cmd);
  if (cmd == "pause") return respond(req);  // a recorded invocation never runs on its own
  fail(req, "unsupported request '" + cmd + "'");
}

int Server::run() {
  std::string body, error;
  while (readMessage(in_, &body, &error)) {
    Json req;
    if (!Json::parse(body, &req, &error) || !req.isObject()) {
      output("vgpu dap: bad message: " + (error.empty() ? std::string("not a JSON object") : error), "stderr");
      error.clear();
      continue;
    }
    if (req["type"].asString() != "request") continue;
    try {
      handle(req);
    } catch (const RequestError& e) {
      fail(req, e.message);
    }
    const std::string cmd = req["command"].asString();
    if (cmd == "disconnect" || cmd == "terminate") return 0;
  }
  if (!error.empty()) output("vgpu dap: " + error, "stderr");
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
