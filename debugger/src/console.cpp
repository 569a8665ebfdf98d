// gdb's commands and short forms over the recorded invocation.
#include "console.h"

#include "draw_state.h"

#include <cctype>
#include <map>
#include <sstream>

namespace vgpu::debugger {

namespace {

std::string trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

// A positive whole number ("step 3"); -1 when the argument is not one.
int number(const std::string& arg) {
  if (arg.empty()) return -1;
  int n = 0;
  for (char c : arg) {
    if (!std::isdigit(static_cast<unsigned char>(c)) || n > 1000000) return -1;
    n = n * 10 + (c - '0');
  }
  return n;
}

// Splits "WORD REST" at the first blank.
std::pair<std::string, std::string> firstWord(const std::string& s) {
  size_t sp = s.find_first_of(" \t");
  if (sp == std::string::npos) return {s, ""};
  return {s.substr(0, sp), trim(s.substr(sp))};
}

}  // namespace

const std::vector<Command>& Console::commands() {
  static const std::vector<Command> table = {
      {"break", {"b", "br"}, "LINE | STAGE:LINE | FUNCTION [if EXPR]", "stop there (when the GLSL condition holds)", false, &Console::cmdBreak},
      {"tbreak", {}, "LINE | FUNCTION [if EXPR]", "a breakpoint deleted when it stops", false, &Console::cmdTbreak},
      {"dprintf", {}, "LINE,\"FORMAT\",EXPR...", "print (each % takes the next value) when the line runs, without stopping", false, &Console::cmdDprintf},
      {"condition", {}, "N [EXPR]", "breakpoint N stops only when EXPR holds (no EXPR: always)", false, &Console::cmdCondition},
      {"ignore", {}, "N COUNT", "breakpoint N passes its next COUNT hits", false, &Console::cmdIgnore},
      {"delete", {"d"}, "[N]", "delete breakpoint, watchpoint or dprintf N (all without N)", false, &Console::cmdDelete},
      {"watch", {}, "EXPR", "stop when the value of EXPR changes", false, &Console::cmdWatch},
      {"display", {}, "[EXPR]", "print EXPR at every stop (no EXPR: print them now)", false, &Console::cmdDisplay},
      {"undisplay", {}, "[N]", "stop displaying N (all without N)", false, &Console::cmdUndisplay},
      {"run", {"r"}, "", "run from the start to the first breakpoint", false, &Console::cmdRun},
      {"start", {}, "", "stop before the first line", false, &Console::cmdStart},
      {"continue", {"c", "cont"}, "[N]", "run to the next breakpoint (the Nth)", true, &Console::cmdContinue},
      {"step", {"s", "stepi", "si"}, "[N]", "the next line, into calls", true, &Console::cmdStep},
      {"next", {"n", "nexti", "ni"}, "[N]", "the next line, over calls", true, &Console::cmdNext},
      {"finish", {"fin"}, "", "run until the selected frame returns", true, &Console::cmdFinish},
      {"reverse-step", {"rs", "reverse-stepi"}, "[N]", "the previous line, into calls", false, &Console::cmdReverseStep},
      {"reverse-next", {"rn", "reverse-nexti"}, "[N]", "the previous line, over calls", false, &Console::cmdReverseNext},
      {"reverse-continue", {"rc"}, "", "back to the previous breakpoint", false, &Console::cmdReverseContinue},
      {"up", {}, "[N]", "select the caller's frame", false, &Console::cmdUp},
      {"down", {}, "[N]", "select the callee's frame", false, &Console::cmdDown},
      {"frame", {"f"}, "[N]", "select frame N (show the selected one)", false, &Console::cmdFrame},
      {"print", {"p", "inspect", "output"}, "EXPR", "a GLSL expression over the names in scope", false, &Console::cmdPrint},
      {"quad", {}, "EXPR", "EXPR in the four lanes of the quad (helpers marked)", false, &Console::cmdQuad},
      {"set", {}, "var NAME = EXPR | precision N", "change a value and recompute the invocation | digits printed", false, &Console::cmdSet},
      {"info", {"i"}, "locals | args | uniforms | varyings | inputs | outputs | globals | frame | breakpoints | display | program | draw | threads", "what is in scope, the frame, breakpoints, threads", false, &Console::cmdInfo},
      {"backtrace", {"bt", "where"}, "", "the call stack", false, &Console::cmdBacktrace},
      {"list", {"l"}, "[LINE | FUNCTION]", "source lines", false, &Console::cmdList},
      {"thread", {}, "[N]", "select thread N to look at (a pixel's primitive's vertices, then its fragment)", false, &Console::cmdThread},
      {"history", {}, "", "the draws of the frame that covered the pixel, and what became of each fragment", false, &Console::cmdHistory},
      {"help", {"h"}, "[COMMAND]", "this list, or one command", false, &Console::cmdHelp},
      {"quit", {"q", "exit"}, "", "end the session", false, &Console::cmdQuit},
  };
  return table;
}

const Command* Console::find(const std::string& name) {
  for (const Command& c : commands()) {
    if (name == c.name) return &c;
    for (const char* a : c.aliases)
      if (name == a) return &c;
  }
  return nullptr;
}

Console::Console(Session& session, std::ostream& out, bool json) : s_(session), out_(out), json_(json) {
  s_.onLog = [this](const std::string& line) {
    if (json_) emit(Json::object().set("event", "log").set("text", line));
    else out_ << line << "\n";
  };
}

void Console::emit(Json event) { out_ << event.dump() << "\n"; }

void Console::text(const std::string& line) {
  if (json_) emit(Json::object().set("event", "output").set("text", line));
  else out_ << line << "\n";
}

void Console::error(const std::string& message) {
  if (json_) emit(Json::object().set("event", "error").set("message", message));
  else out_ << message << "\n";
}

std::string Console::frameName(size_t step) const { return s_.functionName(s_.functionAt(step)); }

bool Console::stopped(const char* what) {
  if (s_.started() && !s_.finished()) return true;
  error(std::string("error: ") + what + ": the invocation is not stopped at a line (try 'start')");
  return false;
}

int Console::repeat(const std::string& arg) {
  if (arg.empty()) return 1;
  int n = number(arg);
  if (n <= 0) error("error: '" + arg + "' is not a repeat count");
  return n > 0 ? n : -1;
}

void Console::banner() {
  if (json_) {
    Json e = Json::object().set("event", "start").set("file", s_.path()).set("stage", s_.stageName());
    e.set("draw", s_.draw()).set("lane", s_.lane()).set("steps", int(s_.stepCount())).set("summary", s_.summary());
    if (!s_.origin().empty()) e.set("origin", s_.origin());
    emit(e);
    return;
  }
  text("vgpu debug: " + s_.path() + ", " + s_.summary());
  text(std::to_string(s_.stepCount()) + " source lines executed by this invocation" +
       (s_.truncated() ? " (trace truncated at its step limit)" : ""));
}

void Console::printFrameLine(size_t step) {
  UserLocation loc = s_.location(step);
  text(std::to_string(loc.line) + "\t" + loc.text);
}

void Console::showDisplays() {
  for (const Display& d : displays_) {
    Evaluated v = s_.evaluate(d.expr, s_.here());
    std::string value = v.ok() ? s_.format(v) : v.error;
    if (json_) emit(Json::object().set("event", "display").set("id", d.id).set("expr", d.expr).set("value", value));
    else text(std::to_string(d.id) + ": " + d.expr + " = " + value);
  }
}

void Console::reportStop(const Stop& stop) {
  if (stop.reason == Stop::Reason::End) {
    std::string msg = std::string("[the ") + s_.stageName() + " shader finished] " + s_.summary();
    if (json_) emit(Json::object().set("event", "exited").set("summary", s_.summary()));
    else text(msg);
    return;
  }
  if (stop.reason == Stop::Reason::History) text("No more reverse-execution history.");
  // gdb's notice when the stop is in another thread than the last one.
  int last = lastThread_ < 0 ? s_.threadCount() - 1 : lastThread_;
  lastThread_ = s_.thread();
  if (last != s_.thread() && !json_) text("[Switching to thread " + threadLabel(s_.thread()) + "]");
  size_t p = s_.position();
  UserLocation loc = s_.location(p);
  std::string fn = frameName(p);
  if (json_) {
    static const char* names[] = {"step", "entry", "breakpoint", "function breakpoint", "watch", "history", "end"};
    Json e = Json::object().set("event", "stopped").set("reason", names[int(stop.reason)]).set("file", loc.file);
    e.set("line", loc.line).set("function", fn).set("source", loc.text).set("step", int(p));
    e.set("thread", s_.thread() + 1).set("stage", s_.stageName());
    if (stop.id) e.set("id", stop.id);
    if (stop.reason == Stop::Reason::Watch) e.set("old", stop.oldValue).set("new", stop.newValue);
    emit(e);
  } else {
    if (stop.reason == Stop::Reason::Watch) {
      for (const Watch& w : s_.watches())
        if (w.id == stop.id) text("Watchpoint " + std::to_string(stop.id) + ": " + w.expr);
      text("Old value = " + stop.oldValue);
      text("New value = " + stop.newValue);
    }
    std::string head = stop.breakpoint() ? "Breakpoint " + std::to_string(stop.id) + ", " : "";
    text(head + fn + " () at " + loc.file + ":" + std::to_string(loc.line));
    printFrameLine(p);
  }
  listFile_ = loc.file;
  listNext_ = 0;
  showDisplays();
}

// --- breakpoints ---

void Console::addBreakpoint(const std::string& argIn, bool temporary) {
  std::string arg = argIn, condition;
  // "SPEC if EXPR"
  for (size_t p = arg.find("if"); p != std::string::npos; p = arg.find("if", p + 1)) {
    bool before = p > 0 && std::isspace(static_cast<unsigned char>(arg[p - 1]));
    bool after = p + 2 == arg.size() || std::isspace(static_cast<unsigned char>(arg[p + 2])) || arg[p + 2] == '(';
    if (before && after) {
      condition = trim(arg.substr(p + 2));
      arg = trim(arg.substr(0, p));
      if (condition.empty()) return error("error: 'if' needs a condition");
      break;
    }
  }
  if (arg.empty()) return error(std::string("error: ") + cmd_ + " needs a line, STAGE:LINE or a function");
  std::string err;
  auto b = s_.addBreakpoint(arg, &err);
  if (!b) return error(err);
  if (!condition.empty()) {
    std::string bad = s_.checkCondition(condition, b->vertexStage);
    if (!bad.empty()) {
      s_.cancelBreakpoint(b->id);
      return error(bad);
    }
  }
  Breakpoint* made = s_.breakpoint(b->id);
  made->condition = condition;
  made->temporary = temporary;
  std::string where = b->kind == Breakpoint::Kind::Line ? (b->file.empty() ? s_.lineFile() : b->file) + ", line " + std::to_string(b->line)
                                                         : "function " + b->function;
  // A line of the file in a pixel session: say which stage it stops in.
  if (s_.pixelSession() && b->vertexStage && !b->otherStage && (b->kind == Breakpoint::Kind::Function || b->file == s_.path()))
    where += " (vertex shader)";
  if (json_) {
    emit(Json::object().set("event", "breakpoint").set("id", b->id).set("spec", b->spec).set("otherStage", b->otherStage)
             .set("condition", condition).set("temporary", temporary));
    return;
  }
  text(std::string(temporary ? "Temporary breakpoint " : "Breakpoint ") + std::to_string(b->id) + " at " + where +
       (b->otherStage ? std::string(" (in the ") + (s_.pixelSession() ? "vertex" : "fragment") +
                            " shader, which this session does not debug: debug it with " +
                            (s_.pixelSession() ? "--vertex N" : "--pixel X,Y") + ")"
        : !b->reached ? " (this invocation runs no code on that line)"
                      : ""));
}

void Console::cmdBreak(const std::string& arg) { addBreakpoint(arg, false); }
void Console::cmdTbreak(const std::string& arg) { addBreakpoint(arg, true); }

void Console::cmdDprintf(const std::string& arg) {
  size_t comma = arg.find(',');
  if (comma == std::string::npos) return error("error: dprintf needs LINE,\"FORMAT\",EXPR...");
  std::string err;
  auto msg = LogMessage::printf(trim(arg.substr(comma + 1)), &err);
  if (!msg) return error(err);
  auto b = s_.addBreakpoint(trim(arg.substr(0, comma)), &err);
  if (!b) return error(err);
  s_.breakpoint(b->id)->log = *msg;
  if (json_) emit(Json::object().set("event", "dprintf").set("id", b->id).set("spec", b->spec).set("format", msg->spec));
  else text("Dprintf " + std::to_string(b->id) + " at " + (b->file.empty() ? s_.lineFile() : b->file) + ", line " + std::to_string(b->line));
}

void Console::cmdCondition(const std::string& arg) {
  auto [n, expr] = firstWord(arg);
  Breakpoint* b = s_.breakpoint(number(n));
  if (!b) return error("error: no breakpoint number " + (n.empty() ? std::string("given") : n));
  if (!expr.empty()) {
    std::string err = s_.checkCondition(expr, b->vertexStage);
    if (!err.empty()) return error(err);
  }
  b->condition = expr;
  if (expr.empty()) text("Breakpoint " + n + " now unconditional.");
}

void Console::cmdIgnore(const std::string& arg) {
  auto [n, count] = firstWord(arg);
  Breakpoint* b = s_.breakpoint(number(n));
  if (!b) return error("error: no breakpoint number " + (n.empty() ? std::string("given") : n));
  int c = number(count);
  if (c < 0) return error("error: ignore needs a count: ignore N COUNT");
  b->ignore = c;
  if (c == 0) text("Will stop next time breakpoint " + n + " is reached.");
  else if (c == 1) text("Will ignore next crossing of breakpoint " + n + ".");
  else text("Will ignore next " + count + " crossings of breakpoint " + n + ".");
}

void Console::cmdDelete(const std::string& arg) {
  if (arg.empty()) {
    s_.clearBreakpoints();
    while (!s_.watches().empty()) s_.deleteWatch(s_.watches().front().id);
    return text("Deleted all breakpoints and watchpoints.");
  }
  int id = number(arg);
  if (id < 0 || !(s_.deleteBreakpoint(id) || s_.deleteWatch(id))) error("error: no breakpoint number " + arg);
}

void Console::cmdWatch(const std::string& arg) {
  if (arg.empty()) return error("error: watch needs an expression");
  std::string err;
  auto w = s_.addWatch(arg, &err);
  if (!w) return error(err);
  if (json_) emit(Json::object().set("event", "watchpoint").set("id", w->id).set("expr", w->expr));
  else text("Watchpoint " + std::to_string(w->id) + ": " + w->expr);
}

void Console::cmdDisplay(const std::string& arg) {
  if (arg.empty()) return showDisplays();
  Evaluated v = s_.evaluate(arg, s_.here());
  if (!v.ok() && s_.started()) return error(v.error);
  displays_.push_back({nextDisplay_++, arg});
  if (s_.started() && !s_.finished()) {
    Display d = displays_.back();
    if (json_) emit(Json::object().set("event", "display").set("id", d.id).set("expr", d.expr).set("value", s_.format(v)));
    else text(std::to_string(d.id) + ": " + d.expr + " = " + s_.format(v));
  }
}

void Console::cmdUndisplay(const std::string& arg) {
  if (arg.empty()) return displays_.clear();
  int id = number(arg);
  size_t before = displays_.size();
  std::erase_if(displays_, [&](const Display& d) { return d.id == id; });
  if (displays_.size() == before) error("error: no display number " + arg);
}

// --- motion ---

void Console::cmdRun(const std::string&) { reportStop(s_.run()); }
void Console::cmdStart(const std::string&) { reportStop(s_.start()); }

void Console::cmdContinue(const std::string& arg) {
  int n = repeat(arg);
  if (n < 0) return;
  Stop r;
  for (int k = 0; k < n; ++k) {
    r = s_.continueForward();
    if (r.reason == Stop::Reason::End) break;
  }
  reportStop(r);
}

void Console::cmdStep(const std::string& arg) {
  if (int n = repeat(arg); n > 0) reportStop(s_.stepInto(n));
}

void Console::cmdNext(const std::string& arg) {
  if (int n = repeat(arg); n > 0) reportStop(s_.stepOver(n));
}

void Console::cmdFinish(const std::string&) {
  if (s_.started() && !s_.finished()) {
    size_t at = s_.frameStep(s_.selectedFrame());
    if (s_.depth(at) <= 1) text("\"finish\" not meaningful in the outermost frame: running to the end.");
    else text("Run till exit from " + frameName(at) + " ()");
  }
  reportStop(s_.stepOut());
}

void Console::cmdReverseStep(const std::string& arg) {
  int n = repeat(arg);
  if (n < 0) return;
  if (!s_.started()) return error("error: the invocation is not started (try 'start' or 'run')");
  reportStop(s_.reverseStep(n));
}

void Console::cmdReverseNext(const std::string& arg) {
  int n = repeat(arg);
  if (n < 0) return;
  if (!s_.started()) return error("error: the invocation is not started (try 'start' or 'run')");
  reportStop(s_.reverseNext(n));
}

void Console::cmdReverseContinue(const std::string&) {
  if (!s_.started()) return error("error: the invocation is not started (try 'start' or 'run')");
  reportStop(s_.continueBackward());
}

// --- frames ---

void Console::selectFrame(int frame) {
  if (!s_.selectFrame(frame)) {
    return error(frame < 0 ? "error: Bottom (innermost) frame selected; you cannot go down."
                           : "error: Initial frame selected; you cannot go up.");
  }
  size_t at = s_.frameStep(frame);
  UserLocation loc = s_.location(at);
  if (json_) {
    emit(Json::object().set("event", "frame").set("level", frame).set("function", frameName(at)).set("file", loc.file)
             .set("line", loc.line).set("source", loc.text));
    return;
  }
  text("#" + std::to_string(frame) + "  " + frameName(at) + " () at " + loc.file + ":" + std::to_string(loc.line));
  printFrameLine(at);
}

void Console::cmdUp(const std::string& arg) {
  int n = repeat(arg);
  if (n < 0 || !stopped(cmd_.c_str())) return;
  int target = s_.selectedFrame() + n;
  if (target >= s_.frameCount()) {
    if (s_.selectedFrame() == s_.frameCount() - 1) return error("error: Initial frame selected; you cannot go up.");
    target = s_.frameCount() - 1;
  }
  selectFrame(target);
}

void Console::cmdDown(const std::string& arg) {
  int n = repeat(arg);
  if (n < 0 || !stopped(cmd_.c_str())) return;
  int target = s_.selectedFrame() - n;
  if (target < 0) {
    if (s_.selectedFrame() == 0) return error("error: Bottom (innermost) frame selected; you cannot go down.");
    target = 0;
  }
  selectFrame(target);
}

void Console::cmdFrame(const std::string& arg) {
  if (!stopped("frame")) return;
  if (arg.empty()) return selectFrame(s_.selectedFrame());
  int n = number(arg);
  if (n < 0 || n >= s_.frameCount())
    return error("error: no frame " + arg + " (frames 0.." + std::to_string(s_.frameCount() - 1) + ")");
  selectFrame(n);
}

void Console::infoFrame() {
  if (!stopped("info frame")) return;
  int f = s_.selectedFrame();
  size_t at = s_.frameStep(f);
  UserLocation loc = s_.location(at);
  if (json_) {
    Json e = Json::object().set("event", "frame").set("level", f).set("function", frameName(at)).set("file", loc.file).set("line", loc.line);
    if (f + 1 < s_.frameCount()) e.set("caller", frameName(s_.frameStep(f + 1)));
    if (f > 0) e.set("callee", frameName(s_.frameStep(f - 1)));
    emit(e);
    return;
  }
  text("Stack level " + std::to_string(f) + ", frame of " + frameName(at) + " () at " + loc.file + ":" +
       std::to_string(loc.line) + " (" + s_.stageName() + " shader, lane " + std::to_string(s_.lane()) + ")");
  if (f + 1 < s_.frameCount()) {
    size_t c = s_.frameStep(f + 1);
    text(" called by frame " + std::to_string(f + 1) + ": " + frameName(c) + " () at " + s_.location(c).file + ":" +
         std::to_string(s_.location(c).line));
  }
  if (f > 0) text(" caller of frame " + std::to_string(f - 1) + ": " + frameName(s_.frameStep(f - 1)) + " ()");
  std::string args;
  for (const auto* v : s_.scope(at, Session::Scope::Args)) args += (args.empty() ? "" : ", ") + v->name;
  text(" arguments: " + (args.empty() ? std::string("none") : args));
}

// --- values ---

void Console::cmdPrint(const std::string& arg) {
  if (arg.empty()) return error("error: " + cmd_ + " needs an expression");
  if (arg[0] == '/') return error("error: print formats (/x ...) are not supported; use print EXPR");
  if (s_.stepCount() == 0) return error("error: the invocation executed no source line");
  Evaluated v = s_.evaluate(arg, s_.here());
  if (!v.ok()) return error(v.error);
  std::string value = s_.format(v);
  if (json_) emit(Json::object().set("event", "value").set("expr", arg).set("value", value).set("type", s_.typeName(v)));
  else text(arg + " = " + value);
}

void Console::cmdQuad(const std::string& arg) {
  if (arg.empty()) return error("error: quad needs an expression");
  if (s_.stepCount() == 0) return error("error: the invocation executed no source line");
  size_t at = s_.here();
  const vm::TraceStep& st = s_.step(std::min(at, s_.stepCount() - 1));
  int base = s_.lane() & ~3;
  Json lanes = Json::array();
  for (int l = base; l < base + 4; ++l) {
    Evaluated v = s_.evaluate(arg, at, l);
    if (!v.ok()) return error(v.error);
    std::string who;
    if (s_.fragment()) {
      int x = (s_.target().x & ~1) + (l & 1), y = (s_.target().y & ~1) + ((l >> 1) & 1);
      who = "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
    } else {
      who = s_.laneVertex(l);
      if (who.empty()) who = "(no vertex)";
    }
    bool active = st.active >> l & 1, helper = s_.helperLane(l);
    std::string value = s_.format(v);
    if (json_) {
      lanes.push(Json::object().set("lane", l).set("at", who).set("active", active).set("helper", helper).set("value", value));
    } else {
      text(std::string(l == s_.lane() ? "* " : "  ") + "lane " + std::to_string(l) + " " + who + ": " + arg + " = " +
           value + (helper ? "  (helper: outside the primitive, runs for derivatives)" : "") +
           (active ? "" : "  (inactive here)"));
    }
  }
  if (json_) emit(Json::object().set("event", "quad").set("expr", arg).set("lanes", lanes));
}

void Console::cmdSet(const std::string& arg) {
  auto [what, rest] = firstWord(arg);
  if (what == "precision") {
    int n = number(rest);
    if (n >= 1 && n <= 17) return s_.setPrecision(n);
    return error("error: set precision needs 1..17 significant digits");
  }
  std::string assignment = what == "var" || what == "variable" ? rest : arg;
  size_t eq = assignment.find('=');
  if (eq == std::string::npos || (eq + 1 < assignment.size() && assignment[eq + 1] == '='))
    return error("error: set supports 'set var NAME = EXPR' and 'set precision N'");
  std::string name = trim(assignment.substr(0, eq)), expr = trim(assignment.substr(eq + 1));
  if (expr.empty()) return error("error: set var needs a value after '='");
  std::string err = s_.setVariable(name, expr);
  if (!err.empty()) return error(err);
  Evaluated v = s_.evaluate(name, s_.here());
  if (json_) {
    emit(Json::object().set("event", "set").set("name", name).set("value", s_.format(v)).set("summary", s_.summary()));
    return;
  }
  text(name + " = " + s_.format(v));
  text("Recomputed from line " + std::to_string(s_.location(s_.position()).line) + ": " + s_.summary());
}

void Console::infoBreakpoints() {
  if (s_.breakpoints().empty() && s_.watches().empty()) return text("No breakpoints or watchpoints.");
  for (const Breakpoint& b : s_.breakpoints()) {
    std::string kind = b.log ? "dprintf" : b.temporary ? "tbreak" : "breakpoint";
    text(std::to_string(b.id) + "\t" + kind + "\t" + b.spec + (b.otherStage ? "\t(the other stage: never hit here)" : ""));
    if (!b.condition.empty()) text("\tstop only if " + b.condition);
    if (b.log) text("\tprintf " + b.log->spec);
    if (b.hits) text("\tbreakpoint already hit " + std::to_string(b.hits) + (b.hits == 1 ? " time" : " times"));
    if (b.ignore) text("\tWill ignore next " + std::to_string(b.ignore) + " crossings of breakpoint.");
  }
  for (const Watch& w : s_.watches()) text(std::to_string(w.id) + "\twatchpoint\t" + w.expr);
}

std::string Console::threadLabel(int t) const { return std::to_string(t + 1) + " (" + s_.threadName(t) + ")"; }

void Console::infoThreads() {
  // As gdb: the selected thread starred, each with where it stands.
  Json list = Json::array();
  std::vector<std::string> lines;
  for (int t = 0; t < s_.threadCount(); ++t) {
    const Invocation& inv = s_.threadAt(t);
    std::string frame;
    if (inv.started && !inv.finished && inv.pos < inv.steps.size()) {
      int sel = s_.thread();
      s_.selectThread(t);
      UserLocation loc = s_.location(inv.pos);
      frame = frameName(inv.pos) + " () at " + loc.file + ":" + std::to_string(loc.line);
      s_.selectThread(sel);
    } else {
      frame = inv.finished ? "(finished)" : "(not started)";
    }
    std::string target = s_.threadName(t) + ", " + (inv.vertex ? "vertex" : "fragment") + " shader lane " + std::to_string(inv.lane);
    if (json_) {
      list.push(Json::object().set("id", t + 1).set("target", s_.threadName(t)).set("stage", inv.vertex ? "vertex" : "fragment")
                    .set("lane", inv.lane).set("frame", frame).set("selected", t == s_.thread()));
      continue;
    }
    lines.push_back(std::string(t == s_.thread() ? "* " : "  ") + std::to_string(t + 1) + "    " + target + "    " + frame);
  }
  if (json_) return emit(Json::object().set("event", "threads").set("threads", list));
  text("  Id   Target    Frame");
  for (const std::string& l : lines) text(l);
}

void Console::cmdThread(const std::string& arg) {
  if (arg.empty()) return text("[Current thread is " + threadLabel(s_.thread()) + "]");
  int n = number(arg);
  if (n < 1 || !s_.selectThread(n - 1))
    return error("error: no thread " + arg + " (threads 1.." + std::to_string(s_.threadCount()) + ": 'info threads' lists them)");
  lastThread_ = s_.thread();
  if (json_) return emit(Json::object().set("event", "thread").set("id", n).set("target", s_.threadName(n - 1)));
  text("[Switching to thread " + threadLabel(n - 1) + "]");
  if (s_.started() && !s_.finished()) {
    size_t p = s_.position();
    UserLocation loc = s_.location(p);
    text("#0  " + frameName(p) + " () at " + loc.file + ":" + std::to_string(loc.line));
    printFrameLine(p);
  } else {
    text(s_.finished() ? "(the thread has finished)" : "(the thread has not started)");
  }
}

void Console::cmdHistory(const std::string&) {
  if (historyLines_.empty())
    return error("error: no pixel history: it is kept for a trace's pixel (vgpu debug FILE.trace --frame F --pixel X,Y)");
  if (json_) return emit(historyJson_);
  for (const std::string& l : historyLines_) text(l);
}

void Console::infoDraw() {
  if (s_.draw() == 0) return error("error: no draw was debugged yet (try 'run')");
  const DebugDrawState& d = s_.outcome().state;
  if (json_) {
    Json j = Json::object().set("event", "info").set("what", "draw").set("draw", s_.draw()).set("summary", s_.summary());
    if (!s_.origin().empty()) j.set("origin", s_.origin());
    return emit(j.set("state", drawStateJson(d)));
  }
  text(s_.origin().empty() ? s_.summary() : s_.origin() + ": " + s_.summary());
  for (const StateField& f : drawStateFields(d)) text("  " + f.name + ": " + f.value);
}

void Console::cmdInfo(const std::string& what) {
  if (what.empty()) return error("error: info needs a subject (locals, args, uniforms, varyings, frame, breakpoints ...)");
  if (what == "breakpoints" || what == "break" || what == "b" || what == "watchpoints") return infoBreakpoints();
  if (what == "program") return text(s_.origin().empty() ? s_.summary() : s_.origin() + ": " + s_.summary());
  if (what == "draw") return infoDraw();
  if (what == "frame" || what == "f") return infoFrame();
  if (what == "threads" || what == "thread") return infoThreads();
  if (what == "display") {
    if (displays_.empty()) return text("There are no auto-display expressions now.");
    for (const Display& d : displays_) text(std::to_string(d.id) + ":   " + d.expr);
    return;
  }
  Session::Scope scope;
  const char* none;
  if (what == "locals") scope = Session::Scope::Locals, none = "No locals.";
  else if (what == "args") scope = Session::Scope::Args, none = "No arguments.";
  else if (what == "uniforms") scope = Session::Scope::Uniforms, none = "No uniforms.";
  else if (what == "inputs") scope = Session::Scope::Inputs, none = "No inputs.";
  else if (what == "outputs") scope = Session::Scope::Outputs, none = "No outputs.";
  else if (what == "varyings") scope = s_.fragment() ? Session::Scope::Inputs : Session::Scope::Outputs, none = "No varyings.";
  else if (what == "globals") scope = Session::Scope::Globals, none = "No globals.";
  else
    return error("error: unknown info command '" + what +
                 "' (try: locals, args, uniforms, varyings, inputs, outputs, globals, frame, breakpoints, display, program)");
  if (s_.stepCount() == 0) return text(none);
  auto values = s_.scope(s_.here(), scope);
  Json list = Json::array();
  int shown = 0;
  for (const auto* v : values) {
    // glslang's copies of call arguments, not variables the user wrote.
    if (scope == Session::Scope::Locals && compilerTemporary(v->name)) continue;
    ++shown;
    std::string value = s_.formatValue(*v, s_.lane());
    if (json_) list.push(Json::object().set("name", v->name).set("value", value).set("type", s_.typeName(v->type)));
    else text(v->name + " = " + value);
  }
  if (!shown && !json_) return text(none);
  if (json_) emit(Json::object().set("event", "info").set("what", what).set("values", list));
}

void Console::cmdBacktrace(const std::string&) {
  if (!s_.started() || s_.finished()) return error("error: no frames: the invocation is not stopped (try 'start')");
  Json frames = Json::array();
  for (int f = 0; f < s_.frameCount(); ++f) {
    size_t j = s_.frameStep(f);
    UserLocation loc = s_.location(j);
    std::string fn = frameName(j);
    if (json_) frames.push(Json::object().set("function", fn).set("file", loc.file).set("line", loc.line));
    else text("#" + std::to_string(f) + "  " + fn + " () at " + loc.file + ":" + std::to_string(loc.line));
  }
  if (json_) emit(Json::object().set("event", "backtrace").set("frames", frames));
}

void Console::cmdList(const std::string& arg) {
  std::string file = listFile_;
  int center = 0;
  if (file.empty() && s_.stepCount()) file = s_.location(s_.started() ? s_.position() : 0).file;
  if (!arg.empty()) {
    int n = number(arg);
    if (n > 0) {
      center = n;
    } else {
      // A function: where its first step is.
      bool found = false;
      for (size_t i = 0; i < s_.stepCount() && !found; ++i)
        if (frameName(i) == arg) center = s_.location(i).line, found = true;
      if (!found) return error("error: no function '" + arg + "' was executed (or no line " + arg + ")");
    }
  } else if (listNext_ > 0) {
    center = listNext_ + 5;
  } else if (s_.stepCount()) {
    center = s_.location(s_.started() && !s_.finished() ? s_.frameStep(s_.selectedFrame()) : 0).line;
  }
  auto lines = s_.sourceLines(file, center - 5, center + 4);
  if (lines.empty()) return error("error: line " + std::to_string(center) + " is outside " + file);
  for (const auto& [n, t] : lines) text(std::to_string(n) + "\t" + t);
  listNext_ = lines.back().first + 1;
  listFile_ = file;
}

void Console::cmdHelp(const std::string& arg) {
  if (!arg.empty()) {
    const Command* c = find(arg);
    if (!c) return error("error: no command '" + arg + "' (try 'help')");
    std::string aliases;
    for (const char* a : c->aliases) aliases += std::string(aliases.empty() ? " (" : ", ") + a;
    if (!aliases.empty()) aliases += ")";
    text(std::string(c->name) + aliases + " " + c->usage);
    text(std::string("  ") + c->help);
    return;
  }
  for (const Command& c : commands()) {
    std::string head = c.name;
    for (const char* a : c.aliases) head += std::string(", ") + a;
    std::string usage = c.usage;
    text(head + (usage.empty() ? "" : " " + usage) + "\n    " + c.help);
  }
  text("Expressions are GLSL over the names in scope (locals, arguments, globals, uniforms, varyings, gl_*).");
}

void Console::cmdQuit(const std::string&) { quit_ = true; }

bool Console::execute(const std::string& lineIn) {
  std::string line = trim(lineIn);
  if (line.empty() || line[0] == '#') return true;
  size_t sp = line.find_first_of(" \t/");
  std::string name = line.substr(0, sp), arg = sp == std::string::npos ? "" : trim(line.substr(sp));
  const Command* c = find(name);
  if (!c) {
    error("error: unknown command '" + name + "' (try 'help')");
    return true;
  }
  if (c->forward && s_.ended()) {
    error(std::string("error: the ") + s_.stageName() +
          " shader has finished ('run' or 'start' restarts it, 'reverse-step' goes back)");
    return true;
  }
  cmd_ = name;
  (this->*(c->run))(arg);
  return !quit_;
}

void Console::trace() {
  std::map<uint32_t, std::string> shown;  // id -> value as last printed
  if (s_.stepCount())
    for (const auto* v : s_.values(0)) shown[v->id] = s_.formatValue(*v, s_.lane());
  for (size_t i = 0; i < s_.stepCount(); ++i) {
    UserLocation loc = s_.location(i);
    Json changes = Json::array();
    std::vector<std::string> changed;
    if (i + 1 < s_.stepCount() || (i + 1 == s_.stepCount() && s_.hasFinalState())) {
      // Values that come into scope in a callee are not changes the line made.
      bool call = i + 1 < s_.stepCount() && s_.depth(i + 1) > s_.depth(i);
      std::map<uint32_t, std::string> next;
      for (const auto* v : s_.values(i + 1)) next[v->id] = s_.formatValue(*v, s_.lane());
      for (const auto* v : s_.values(i + 1)) {
        if (compilerTemporary(v->name)) continue;
        auto before = shown.find(v->id);
        const std::string& nv = next[v->id];
        if (before == shown.end() ? !call : before->second != nv) {
          changed.push_back(v->name + " = " + nv);
          changes.push(Json::object().set("name", v->name).set("value", nv));
        }
      }
      for (auto& [id, text] : next) shown[id] = text;
    }
    if (json_) {
      emit(Json::object().set("event", "line").set("file", loc.file).set("line", loc.line).set("source", loc.text)
               .set("function", frameName(i)).set("changed", changes));
    } else {
      text(loc.file + ":" + std::to_string(loc.line) + "\t" + loc.text);
      for (const auto& c : changed) text("    " + c);
    }
  }
  Stop end;
  end.reason = Stop::Reason::End;
  reportStop(end);
}

}  // namespace vgpu::debugger
