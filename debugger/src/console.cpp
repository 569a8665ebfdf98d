// gdb's commands and short forms over the recorded invocation.
#include "console.h"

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

// A repeat count ("step 3"); -1 when the argument is not a positive count.
int count(const std::string& arg) {
  if (arg.empty()) return 1;
  int n = 0;
  for (char c : arg) {
    if (!std::isdigit(static_cast<unsigned char>(c)) || n > 1000000) return -1;
    n = n * 10 + (c - '0');
  }
  return n > 0 ? n : -1;
}

}  // namespace

void Console::emit(Json event) { out_ << event.dump() << "\n"; }

void Console::text(const std::string& line) {
  if (json_) emit(Json::object().set("event", "output").set("text", line));
  else out_ << line << "\n";
}

void Console::error(const std::string& message) {
  if (json_) emit(Json::object().set("event", "error").set("message", message));
  else out_ << message << "\n";
}

size_t Console::here() const {
  // Once the invocation has finished, values are those it ended with.
  return s_.finished() && s_.hasFinalState() ? s_.stepCount() : s_.position();
}

std::string Console::frameName(size_t step) const {
  const vm::TraceStep& st = s_.step(step);
  int fn = st.callStack.empty() ? s_.program().entryFunction() : st.callStack.back();
  return s_.functionName(fn);
}

void Console::banner() {
  if (json_) {
    Json e = Json::object().set("event", "start").set("file", s_.path()).set("stage", s_.stageName());
    e.set("draw", s_.draw()).set("lane", s_.lane()).set("steps", int(s_.stepCount())).set("summary", s_.summary());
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

void Console::reportStop(const std::string& reason) {
  if (reason == "end") {
    lastFn_ = -2;
    std::string msg = std::string("[the ") + s_.stageName() + " shader finished] " + s_.summary();
    if (json_) emit(Json::object().set("event", "exited").set("summary", s_.summary()));
    else text(msg);
    return;
  }
  size_t p = s_.position();
  UserLocation loc = s_.location(p);
  std::string fn = frameName(p);
  if (json_) {
    Json e = Json::object().set("event", "stopped").set("reason", reason).set("file", loc.file).set("line", loc.line);
    e.set("function", fn).set("source", loc.text).set("step", int(p));
    if (reason.rfind("watch", 0) == 0) e.set("old", s_.watchOld()).set("new", s_.watchNew());
    emit(e);
    return;
  }
  if (reason.rfind("watch ", 0) == 0) {
    int id = std::atoi(reason.c_str() + 6);
    for (const Watch& w : s_.watches())
      if (w.id == id) text("Watchpoint " + std::to_string(id) + ": " + w.expr);
    text("Old value = " + s_.watchOld());
    text("New value = " + s_.watchNew());
  }
  std::string head = reason.rfind("breakpoint ", 0) == 0 ? "Breakpoint " + reason.substr(11) + ", " : "";
  text(head + fn + " () at " + loc.file + ":" + std::to_string(loc.line));
  printFrameLine(p);
  listFile_ = loc.file;
  listNext_ = 0;
}

void Console::printValue(const std::string& expr) {
  if (s_.stepCount() == 0) return error("error: the invocation executed no source line");
  Evaluated v = s_.evaluate(expr, here());
  if (!v.ok()) return error(v.error);
  std::string value = s_.format(v, s_.lane());
  if (json_) emit(Json::object().set("event", "value").set("expr", trim(expr)).set("value", value));
  else text(trim(expr) + " = " + value);
}

void Console::printQuad(const std::string& expr) {
  if (s_.stepCount() == 0) return error("error: the invocation executed no source line");
  Evaluated v = s_.evaluate(expr, here());
  if (!v.ok()) return error(v.error);
  const vm::TraceStep& st = s_.step(s_.position());
  int base = s_.lane() & ~3;
  Json lanes = Json::array();
  for (int l = base; l < base + 4; ++l) {
    std::string who;
    if (s_.fragment()) {
      int x = (s_.target().x & ~1) + (l & 1), y = (s_.target().y & ~1) + ((l >> 1) & 1);
      who = "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
    } else {
      who = "vertex " + std::to_string(s_.target().vertex - s_.lane() + l);
    }
    bool active = st.active >> l & 1;
    std::string value = s_.format(v, l);
    if (json_) {
      lanes.push(Json::object().set("lane", l).set("at", who).set("active", active).set("value", value));
    } else {
      text(std::string(l == s_.lane() ? "* " : "  ") + "lane " + std::to_string(l) + " " + who + ": " + trim(expr) +
           " = " + value + (active ? "" : "  (inactive here)"));
    }
  }
  if (json_) emit(Json::object().set("event", "quad").set("expr", trim(expr)).set("lanes", lanes));
}

void Console::info(const std::string& what) {
  if (what == "breakpoints" || what == "break" || what == "b" || what == "watchpoints") {
    if (s_.breakpoints().empty() && s_.watches().empty()) return text("No breakpoints or watchpoints.");
    for (const Breakpoint& b : s_.breakpoints())
      text(std::to_string(b.id) + "\tbreakpoint\t" + b.spec + (b.otherStage ? "\t(the other stage: never hit here)" : ""));
    for (const Watch& w : s_.watches()) text(std::to_string(w.id) + "\twatchpoint\t" + w.expr);
    return;
  }
  if (what == "program" || what == "draw") return text(s_.summary());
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
                 "' (try: locals, args, uniforms, varyings, inputs, outputs, globals, breakpoints, program)");
  if (s_.stepCount() == 0) return text(none);
  auto values = s_.scope(here(), scope);
  if (values.empty()) return text(none);
  Json list = Json::array();
  for (const auto* v : values) {
    // glslang's copies of call arguments, not variables the user wrote.
    if (scope == Session::Scope::Locals && compilerTemporary(v->name)) continue;
    std::string value = s_.formatValue(*v, s_.lane());
    if (json_) list.push(Json::object().set("name", v->name).set("value", value));
    else text(v->name + " = " + value);
  }
  if (json_) emit(Json::object().set("event", "info").set("what", what).set("values", list));
}

void Console::backtrace() {
  if (!s_.started() || s_.finished()) return error("error: no frames: the invocation is not stopped (try 'start')");
  size_t p = s_.position();
  int d = s_.depth(p);
  Json frames = Json::array();
  int n = 0;
  for (int depth = d; depth >= 1; --depth) {
    // The frame at `depth` is where the latest step at that depth was (for a caller: the call).
    size_t j = p;
    while (j > 0 && s_.depth(j) != depth) --j;
    UserLocation loc = s_.location(j);
    std::string fn = frameName(j);
    if (json_) frames.push(Json::object().set("function", fn).set("file", loc.file).set("line", loc.line));
    else text("#" + std::to_string(n) + "  " + fn + " () at " + loc.file + ":" + std::to_string(loc.line));
    ++n;
  }
  if (json_) emit(Json::object().set("event", "backtrace").set("frames", frames));
}

void Console::list(const std::string& arg) {
  std::string file = listFile_;
  int center = 0;
  if (file.empty() && s_.stepCount()) file = s_.location(s_.started() ? s_.position() : 0).file;
  if (!arg.empty()) {
    int n = count(arg);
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
    center = s_.location(s_.started() && !s_.finished() ? s_.position() : 0).line;
  }
  auto lines = s_.sourceLines(file, center - 5, center + 4);
  if (lines.empty()) return error("error: line " + std::to_string(center) + " is outside " + file);
  for (const auto& [n, t] : lines) text(std::to_string(n) + "\t" + t);
  listNext_ = lines.back().first + 1;
  listFile_ = file;
}

void Console::help() {
  const char* lines[] = {
      "break LINE | break vertex:LINE | break FUNCTION (b)   delete [N] (d)   watch EXPR",
      "run (r) | start | continue (c) | step (s) [N] | next (n) [N] | finish",
      "reverse-step (rs) | reverse-next (rn) | reverse-continue (rc)",
      "print EXPR (p): a variable, swizzle (.xyz/.rgba), element [i] or member; quad EXPR: all four lanes",
      "info locals | args | uniforms | varyings | inputs | outputs | globals | breakpoints | program",
      "backtrace (bt) | list (l) [LINE|FUNCTION] | set precision N | quit (q)",
  };
  for (const char* l : lines) text(l);
}

bool Console::execute(const std::string& lineIn) {
  std::string line = trim(lineIn);
  if (line.empty() || line[0] == '#') return true;
  size_t sp = line.find_first_of(" \t/");
  std::string cmd = line.substr(0, sp), arg = sp == std::string::npos ? "" : trim(line.substr(sp));
  if (sp != std::string::npos && line[sp] == '/') {
    return error("error: print formats (/x ...) are not supported; use print EXPR"), true;
  }
  auto needArg = [&](const char* what) {
    if (!arg.empty()) return true;
    error(std::string("error: ") + cmd + " needs " + what);
    return false;
  };
  auto motion = [&](const std::string& reason) { reportStop(reason); };
  bool forwardMotion = cmd == "continue" || cmd == "c" || cmd == "cont" || cmd == "step" || cmd == "s" ||
                       cmd == "stepi" || cmd == "si" || cmd == "next" || cmd == "n" || cmd == "nexti" || cmd == "ni" ||
                       cmd == "finish" || cmd == "fin";
  if (forwardMotion && s_.finished()) {
    error(std::string("error: the ") + s_.stageName() +
          " shader has finished ('run' or 'start' restarts it, 'reverse-step' goes back)");
    return true;
  }
  auto repeat = [&]() {
    int n = count(arg);
    if (n < 0) error("error: '" + arg + "' is not a repeat count");
    return n;
  };

  if (cmd == "quit" || cmd == "q" || cmd == "exit") return false;
  if (cmd == "help" || cmd == "h") help();
  else if (cmd == "break" || cmd == "b" || cmd == "br" || cmd == "tbreak") {
    if (!needArg("a line, STAGE:LINE or a function")) return true;
    std::string err;
    auto b = s_.addBreakpoint(arg, &err);
    if (!b) return error(err), true;
    std::string where = b->kind == Breakpoint::Kind::Line ? s_.path() + ", line " + std::to_string(b->line)
                                                           : "function " + b->function;
    if (json_) {
      emit(Json::object().set("event", "breakpoint").set("id", b->id).set("spec", b->spec).set("otherStage", b->otherStage));
    } else {
      text("Breakpoint " + std::to_string(b->id) + " at " + where +
           (b->otherStage ? std::string(" (in the ") + (s_.fragment() ? "vertex" : "fragment") +
                                " shader, which this session does not debug: debug it with " +
                                (s_.fragment() ? "--vertex N" : "--pixel X,Y") + ")"
                          : !b->reached ? " (this invocation runs no code on that line)" : ""));
    }
  } else if (cmd == "delete" || cmd == "d") {
    if (arg.empty()) {
      s_.clearBreakpoints();
      while (!s_.watches().empty()) s_.deleteWatch(s_.watches().front().id);
      text("Deleted all breakpoints and watchpoints.");
    } else {
      int id = count(arg);
      if (id < 0 || !(s_.deleteBreakpoint(id) || s_.deleteWatch(id)))
        error("error: no breakpoint number " + arg);
    }
  } else if (cmd == "watch") {
    if (!needArg("an expression")) return true;
    std::string err;
    auto w = s_.addWatch(arg, &err);
    if (!w) return error(err), true;
    if (json_) emit(Json::object().set("event", "watchpoint").set("id", w->id).set("expr", w->expr));
    else text("Watchpoint " + std::to_string(w->id) + ": " + w->expr);
  } else if (cmd == "run" || cmd == "r") {
    s_.restart();
    std::string r = s_.stepCount() ? "" : "end";
    if (r.empty()) {
      // The first line can itself hold a breakpoint.
      bool atFirst = false;
      for (const Breakpoint& b : s_.breakpoints())
        atFirst = atFirst || (!b.otherStage && b.kind == Breakpoint::Kind::Line && b.line == s_.location(0).line) ||
                  (!b.otherStage && b.kind == Breakpoint::Kind::Function && b.function == frameName(0));
      if (atFirst) {
        for (const Breakpoint& b : s_.breakpoints())
          if (!b.otherStage && ((b.kind == Breakpoint::Kind::Line && b.line == s_.location(0).line) ||
                                (b.kind == Breakpoint::Kind::Function && b.function == frameName(0)))) {
            r = "breakpoint " + std::to_string(b.id);
            break;
          }
      } else {
        r = s_.continueForward();
      }
    }
    motion(r);
  } else if (cmd == "start") {
    s_.restart();
    motion(s_.stepCount() ? "start" : "end");
  } else if (cmd == "continue" || cmd == "c" || cmd == "cont") {
    int n = repeat();
    std::string r;
    for (int k = 0; k < n && r != "end"; ++k) r = s_.continueForward();
    if (n > 0) motion(r);
  } else if (cmd == "step" || cmd == "s" || cmd == "stepi" || cmd == "si") {
    if (int n = repeat(); n > 0) motion(s_.stepInto(n));
  } else if (cmd == "next" || cmd == "n" || cmd == "nexti" || cmd == "ni") {
    if (int n = repeat(); n > 0) motion(s_.stepOver(n));
  } else if (cmd == "finish" || cmd == "fin") {
    if (s_.started() && !s_.finished() && s_.depth(s_.position()) <= 1) {
      text("\"finish\" not meaningful in the outermost frame: running to the end.");
    } else if (s_.started() && !s_.finished()) {
      text("Run till exit from " + frameName(s_.position()) + " ()");
    }
    motion(s_.stepOut());
  } else if (cmd == "reverse-step" || cmd == "rs" || cmd == "reverse-stepi") {
    if (int n = repeat(); n > 0) {
      std::string r = s_.reverseStep(n);
      if (r == "start" && !s_.started()) error("error: the invocation is not started (try 'start' or 'run')");
      else {
        if (r == "start") text("No more reverse-execution history.");
        motion(r == "start" ? "step" : r);
      }
    }
  } else if (cmd == "reverse-next" || cmd == "rn" || cmd == "reverse-nexti") {
    if (int n = repeat(); n > 0) {
      std::string r = s_.reverseNext(n);
      if (r == "start" && !s_.started()) error("error: the invocation is not started (try 'start' or 'run')");
      else {
        if (r == "start") text("No more reverse-execution history.");
        motion(r == "start" ? "step" : r);
      }
    }
  } else if (cmd == "reverse-continue" || cmd == "rc") {
    if (!s_.started()) return error("error: the invocation is not started (try 'start' or 'run')"), true;
    std::string r = s_.continueBackward();
    if (r == "start") text("No more reverse-execution history.");
    motion(r == "start" ? "step" : r);
  } else if (cmd == "print" || cmd == "p" || cmd == "inspect" || cmd == "output") {
    if (needArg("an expression")) printValue(arg);
  } else if (cmd == "quad") {
    if (needArg("an expression")) printQuad(arg);
  } else if (cmd == "info" || cmd == "i") {
    if (needArg("a subject (locals, args, uniforms, varyings, breakpoints ...)")) info(arg);
  } else if (cmd == "backtrace" || cmd == "bt" || cmd == "where") {
    backtrace();
  } else if (cmd == "list" || cmd == "l") {
    list(arg);
  } else if (cmd == "set") {
    std::istringstream in(arg);
    std::string what;
    int n = 0;
    if (in >> what && what == "precision" && in >> n && n >= 1 && n <= 17) s_.setPrecision(n);
    else error("error: set supports 'set precision N' (1..17 significant digits)");
  } else {
    error("error: unknown command '" + cmd + "' (try 'help')");
  }
  return true;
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
  reportStop("end");
}

}  // namespace vgpu::debugger
