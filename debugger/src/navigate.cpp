// Debugger motions over the recorded steps, breakpoints and watches. A step's values are the
// state before its line runs, so stopping at step i is stopping "at" line i as gdb does.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>

#include "session.h"

namespace vgpu::debugger {

bool Session::lineMatches(size_t i, const Breakpoint& b) const {
  if (b.otherStage || b.vertexStage != t_->vertex) return false;
  const vm::TraceStep& st = *t_->steps[i];
  // Coming back to the caller's line after a call is not arriving at it.
  if (i > 0 && t_->steps[i - 1]->callStack.size() > st.callStack.size()) return false;
  if (b.kind == Breakpoint::Kind::Line) return b.line == location(i).line;
  bool entered = i == 0 || t_->steps[i - 1]->callStack.size() < st.callStack.size();
  return entered && functionName(functionAt(i)) == b.function;
}

namespace {

// DAP's hit conditions: "N" (the Nth hit), "== N", ">= N", "> N", "< N", "<= N", "% N".
bool hitConditionHolds(const std::string& cond, int hits) {
  size_t i = 0;
  while (i < cond.size() && std::isspace(static_cast<unsigned char>(cond[i]))) ++i;
  std::string op;
  while (i < cond.size() && std::strchr("=<>%!", cond[i])) op += cond[i++];
  long n = std::strtol(cond.c_str() + i, nullptr, 10);
  if (op.empty() || op == "==" || op == "=") return hits == n;
  if (op == ">=") return hits >= n;
  if (op == ">") return hits > n;
  if (op == "<") return hits < n;
  if (op == "<=") return hits <= n;
  if (op == "!=") return hits != n;
  if (op == "%") return n > 0 && hits % n == 0;
  return false;
}

}  // namespace

std::string Session::checkCondition(const std::string& expr) const { return checkCondition(expr, t_->vertex); }

std::string Session::checkCondition(const std::string& expr, bool vertexStage) const {
  // In the selected thread when it is of that stage, else at the start of the stage's first one.
  Session& self = const_cast<Session&>(*this);  // (puts the selection back)
  const int sel = sel_;
  if (t_->vertex != vertexStage)
    for (int t = 0; t < threadCount(); ++t)
      if (threads_[size_t(t)]->vertex == vertexStage) {
        self.select(t);
        break;
      }
  std::string r = t_->vertex == vertexStage ? checkHere(expr) : "";
  self.select(sel);
  return r;
}

std::string Session::checkHere(const std::string& expr) const {
  if (t_->steps.empty()) return "";
  Evaluated v = evaluate(expr, t_->started && !t_->finished ? here() : 0);
  if (!v.ok()) return v.error;
  // As GLSL's `if`: a condition is a bool.
  if (v.program->types()[v.type].kind != vm::TypeInfo::Kind::Bool)
    return "error: the condition '" + expr + "' is a " + typeName(v) + ", not a bool";
  return "";
}

const Breakpoint* Session::breakpointAt(size_t i, bool count) {
  const Breakpoint* stop = nullptr;
  for (Breakpoint& b : breakpoints_) {
    if (!lineMatches(i, b)) continue;
    if (!b.condition.empty()) {
      // The condition is GLSL, for the debugged lane; one that cannot be evaluated here stops, as
      // gdb does, so that the user sees why.
      Evaluated v = evaluate(b.condition, i);
      if (v.ok() && v.words.size() == 1 && v.words[0] == 0) continue;
    }
    if (!count) {
      // Going backwards nothing is counted, but a hit condition still names crossings: the
      // recording says which crossing step i is (the ones before it that held the condition).
      if (!b.hitCondition.empty() && !hitConditionHolds(b.hitCondition, crossing(i, b))) continue;
      if (!b.log && !stop) stop = &b;
      continue;
    }
    ++b.hits;
    if (b.ignore > 0) {
      --b.ignore;
      continue;
    }
    // The hit condition names crossings of the recording, so that it holds at the same steps
    // whichever way the session came (hits also counts the crossings passed again after a
    // reverse motion).
    if (!b.hitCondition.empty() && !hitConditionHolds(b.hitCondition, crossing(i, b))) continue;
    if (b.log) {
      if (onLog) onLog(logText(*b.log, i));
      continue;
    }
    if (!stop) stop = &b;
  }
  return stop;
}

int Session::crossing(size_t i, const Breakpoint& b) const {
  // Crossings in the threads run before this one, then in this one up to step i.
  Session& self = const_cast<Session&>(*this);  // (looks at other threads; puts the selection back)
  const int sel = sel_;
  int n = 0;
  for (int t = 0; t <= sel; ++t) {
    self.select(t);
    size_t last = t == sel ? i : t_->steps.size();
    for (size_t j = 0; j <= last && j < t_->steps.size(); ++j) {
      if (!lineMatches(j, b)) continue;
      if (!b.condition.empty()) {
        Evaluated v = evaluate(b.condition, j);
        if (v.ok() && v.words.size() == 1 && v.words[0] == 0) continue;
      }
      ++n;
    }
  }
  self.select(sel);
  return n;
}

std::string Session::logText(const LogMessage& m, size_t step) const {
  std::string out;
  for (const auto& piece : m.pieces) {
    if (!piece.expression) {
      out += piece.text;
      continue;
    }
    Evaluated v = evaluate(piece.text, step);
    out += v.ok() ? format(v) : "<" + v.error + ">";
  }
  return out;
}

bool Session::watchHit(size_t i, Stop* stop) {
  if (i == 0) return false;
  for (const Watch& w : watches_) {
    Evaluated a = evaluate(w.expr, i - 1), b = evaluate(w.expr, i);
    if (!a.ok() || !b.ok()) continue;
    std::string va = format(a), vb = format(b);
    if (va != vb) {
      stop->reason = Stop::Reason::Watch;
      stop->id = w.id;
      stop->oldValue = va;
      stop->newValue = vb;
      return true;
    }
  }
  return false;
}

std::optional<Stop> Session::stopAt(size_t i) {
  Stop s;
  if (watchHit(i, &s)) return s;
  if (const Breakpoint* b = breakpointAt(i, true)) {
    s.reason = b->kind == Breakpoint::Kind::Function ? Stop::Reason::Function : Stop::Reason::Breakpoint;
    s.id = b->id;
    return s;
  }
  return std::nullopt;
}

Stop Session::stopped(Stop s) {
  t_->frameSel = 0;
  if (s.breakpoint())
    for (const Breakpoint& b : breakpoints_)
      if (b.id == s.id && b.temporary) {
        deleteBreakpoint(s.id);
        break;
      }
  return s;
}

namespace {
Stop reason(Stop::Reason r) {
  Stop s;
  s.reason = r;
  return s;
}
}  // namespace

// Starts the session over at thread `first`: the threads before it have run, the others not.
void Session::restartAt(int first) {
  for (int t = 0; t < threadCount(); ++t) {
    Invocation& inv = *threads_[size_t(t)];
    inv.started = inv.finished = t < first;
    inv.pos = 0;
    inv.frameSel = 0;
  }
  run_ = first;
  select(first);
  t_->started = true;
}

// Moves forward to the first step after the current one accepted by `stop` or a breakpoint/watch,
// through the threads in order. A fresh motion begins at the first line of thread `first`; at
// the end of a thread the next one begins, and a motion that is not a continue (`threadStops`)
// stops at its first line.
template <class Pred>
Stop Session::forward(Pred stop, bool honourBreakpoints, int first, bool threadStops) {
  resume();
  bool fresh = !t_->started || (t_->finished && run_ + 1 == threadCount());
  if (fresh) restartAt(first);
  bool entering = fresh;  // t_ stands before its first step
  for (;;) {
    if (entering && !t_->steps.empty()) {
      t_->pos = 0;
      if (fresh && stop(size_t(0))) return stopped(reason(Stop::Reason::Step));
      if (honourBreakpoints)
        if (auto r = stopAt(0)) return stopped(*r);
      if (!fresh && threadStops) return stopped(reason(Stop::Reason::Step));
    }
    if (!t_->steps.empty())
      for (size_t i = t_->pos + 1; i < t_->steps.size(); ++i) {
        if (honourBreakpoints)
          if (auto r = stopAt(i)) {
            t_->pos = i;
            return stopped(*r);
          }
        if (stop(i)) {
          t_->pos = i;
          return stopped(reason(Stop::Reason::Step));
        }
      }
    if (!enterNextThread()) break;
    t_->started = true;
    entering = true;
    fresh = false;
  }
  t_->finished = true;
  return stopped(reason(Stop::Reason::End));
}

Stop Session::run() {
  resume();
  t_->started = false;
  return forward([](size_t) { return false; }, true, 0, false);
}

Stop Session::start() {
  restartAt(threadCount() - 1);
  t_->pos = 0;
  t_->finished = t_->steps.empty();
  return stopped(reason(t_->steps.empty() ? Stop::Reason::End : Stop::Reason::Entry));
}

Stop Session::stepInto(int count) {
  Stop r;
  for (int k = 0; k < count; ++k) {
    resume();
    bool fresh = !t_->started || (t_->finished && run_ + 1 == threadCount());
    r = forward([&](size_t) { return true; }, !fresh, threadCount() - 1, true);
    if (r.reason != Stop::Reason::Step) break;
  }
  return r;
}

Stop Session::stepOver(int count) {
  Stop r;
  for (int k = 0; k < count; ++k) {
    resume();
    // `next` in a selected outer frame steps over the calls that frame makes.
    int d = t_->started && !t_->finished ? depth(t_->pos) - t_->frameSel : 1 << 30;
    r = forward([&](size_t i) { return depth(i) <= d; }, true, threadCount() - 1, true);
    if (r.reason != Stop::Reason::Step) break;
  }
  return r;
}

Stop Session::stepOut() {
  resume();
  if (!t_->started || t_->finished) return stepInto();
  int d = depth(t_->pos) - t_->frameSel;
  return forward([&](size_t i) { return depth(i) < d; }, true, threadCount() - 1, true);
}

Stop Session::continueForward() {
  return forward([](size_t) { return false; }, true, 0, false);
}

// Going back from the first step of a thread goes to the last step of the one before it.
Stop Session::reverseStep(int count) {
  resume();
  if (t_->steps.empty() && run_ == 0) return stopped(reason(Stop::Reason::End));
  for (int k = 0; k < count; ++k) {
    if (!t_->started) return stopped(reason(Stop::Reason::History));
    if (t_->finished && !t_->steps.empty()) {
      t_->finished = false;
      t_->pos = t_->steps.size() - 1;
      continue;
    }
    if (t_->pos == 0 || t_->steps.empty()) {
      if (!enterPreviousThread()) return stopped(reason(Stop::Reason::History));
      continue;
    }
    --t_->pos;
  }
  return stopped(reason(Stop::Reason::Step));
}

Stop Session::reverseNext(int count) {
  resume();
  if (t_->steps.empty() && run_ == 0) return stopped(reason(Stop::Reason::End));
  for (int k = 0; k < count; ++k) {
    if (!t_->started) return stopped(reason(Stop::Reason::History));
    if (t_->finished && !t_->steps.empty()) {
      t_->finished = false;
      t_->pos = t_->steps.size() - 1;
      continue;
    }
    size_t i = t_->pos;
    if (!t_->steps.empty()) {
      int d = depth(t_->pos);
      while (i > 0) {
        --i;
        if (depth(i) <= d) break;
      }
    }
    if (t_->steps.empty() || i == t_->pos) {
      if (!enterPreviousThread()) return stopped(reason(Stop::Reason::History));
      continue;
    }
    t_->pos = i;
  }
  return stopped(reason(Stop::Reason::Step));
}

Stop Session::continueBackward() {
  resume();
  if (!t_->started) return stopped(reason(Stop::Reason::History));
  size_t i = t_->finished ? t_->steps.size() : t_->pos;
  t_->finished = false;
  for (;;) {
    while (i > 0) {
      --i;
      // Going backwards, conditions hold or not as going forwards, and a hit condition holds at the
      // crossings it names; nothing is counted (hits and ignore counts are forward motions').
      if (const Breakpoint* b = breakpointAt(i, false)) {
        t_->pos = i;
        Stop s;
        s.reason = b->kind == Breakpoint::Kind::Function ? Stop::Reason::Function : Stop::Reason::Breakpoint;
        s.id = b->id;
        return stopped(s);
      }
    }
    if (!enterPreviousThread()) break;
    i = t_->steps.size();
  }
  t_->pos = 0;
  return stopped(reason(Stop::Reason::History));
}

std::optional<Breakpoint> Session::addBreakpoint(const std::string& specIn, std::string* error) {
  std::string spec = specIn;
  Breakpoint b;
  b.spec = specIn;
  std::string stage;
  size_t colon = spec.rfind(':');
  if (colon != std::string::npos) {
    stage = spec.substr(0, colon);
    spec = spec.substr(colon + 1);
    if (stage == "vert" || stage == "vs") stage = "vertex";
    if (stage == "frag" || stage == "fs") stage = "fragment";
    if (stage != "vertex" && stage != "fragment") {
      // FILE:LINE, as editors send it: the file must be the one being debugged.
      if (stage != path() && stage != lineFile() && !(path().size() > stage.size() && path().compare(path().size() - stage.size(), stage.size(), stage) == 0) &&
          !(stage.size() > path().size() && stage.compare(stage.size() - path().size(), path().size(), path()) == 0)) {
        *error = "error: no source file named '" + stage + "' (this session debugs " + path() + ")";
        return std::nullopt;
      }
      stage.clear();
    }
  }
  if (spec.empty()) {
    *error = "error: break needs a line number or a function name";
    return std::nullopt;
  }
  // The stage: as named, else the one whose section holds the line, else the debugged one.
  const Invocation& debugged = *threads_.back();
  b.vertexStage = stage.empty() ? debugged.vertex : stage == "vertex";
  bool digits = true;
  for (char c : spec) digits = digits && std::isdigit(static_cast<unsigned char>(c));
  if (digits && spec.size() > 9) {
    *error = "error: line " + spec + " is out of range";
    return std::nullopt;
  }
  const int line = digits ? std::stoi(spec) : 0;
  if (digits && stage.empty())
    for (const Section& sec : sections_)
      if (line >= sec.first && line <= sec.last) b.vertexStage = sec.vertex;
  b.otherStage = !hasStage(b.vertexStage);
  const char* stageWord = b.vertexStage ? "vertex" : "fragment";
  if (b.otherStage && b.vertexStage) {
    // A vertex session has its vertex; a pixel session records the vertices of its primitive
    // whenever the draw shades the pixel, so this is a draw whose fragment no vertex made.
    *error = std::string("error: ") + stageWord + ":" + spec + ": this session recorded no vertex shader invocation";
    return std::nullopt;
  }
  // The first thread of the stage stands for it (its program, sources, lines).
  const Invocation* of = nullptr;
  for (const auto& inv : threads_)
    if (!of && inv->vertex == b.vertexStage) of = inv.get();
  if (digits) {
    b.kind = Breakpoint::Kind::Line;
    b.line = line;
    if (!b.otherStage) {
      // A line no instruction of the stage maps to can never stop: an error, naming the nearest
      // lines that have code. A line with code this recording does not run is accepted (gdb's
      // breakpoint that is not hit), and so marked.
      // A plain line is the file's, unless the file has no text (a trace) or no source of this stage
      // (a fixed-function or passthrough one): then it is the stage's listing.
      bool inFile = false;
      for (const SourceUnit& u : of->units) inFile = inFile || u.display == path();
      std::string file = (source_.text.empty() || !inFile) && !of->units.empty() ? of->units[0].display : path();
      b.file = file;
      bool code = of->codeLines.count({file, line}) > 0;
      bool runs = false;
      for (const auto& inv : threads_)
        if (inv->vertex == b.vertexStage)
          for (size_t i = 0; i < inv->steps.size() && !runs; ++i) runs = location(*inv, i).line == line;
      b.reached = runs;
      if (!code && !runs) {
        int before = 0, after = 0;
        for (const auto& [f, l] : of->codeLines) {
          if (f != file) continue;
          if (l < line) before = l;
          if (l > line && !after) after = l;
        }
        if (auto lines = sourceLines(file, line, line); lines.empty()) {
          *error = "error: line " + spec + " is outside " + file;
          return std::nullopt;
        }
        if (before || after) {
          std::string near = before && after ? "lines " + std::to_string(before) + " and " + std::to_string(after)
                                             : "line " + std::to_string(before ? before : after);
          *error = "error: line " + spec + " of " + file + " has no code of the " + stageWord +
                   " shader (the nearest with code: " + near + ")";
          return std::nullopt;
        }
      }
    }
  } else {
    bool ident = std::isalpha(static_cast<unsigned char>(spec[0])) || spec[0] == '_';
    for (char c : spec) ident = ident && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    if (!ident) {
      *error = "error: '" + specIn + "' is neither a line number nor a function name";
      return std::nullopt;
    }
    b.kind = Breakpoint::Kind::Function;
    b.function = spec;
    if (!b.otherStage) {
      bool found = false;
      for (const auto& fn : of->stage.program->functions()) found = found || fn.name == spec;
      if (!found) {
        *error = "error: no function '" + spec + "' in the " + std::string(stageWord) + " shader";
        return std::nullopt;
      }
    }
  }
  b.id = nextBreakpoint_++;
  breakpoints_.push_back(b);
  return b;
}

namespace {

// Removes the entry with this id (breakpoints and watches share the numbering).
template <class T>
bool eraseById(std::vector<T>& entries, int id) {
  auto it = std::find_if(entries.begin(), entries.end(), [id](const T& e) { return e.id == id; });
  if (it == entries.end()) return false;
  entries.erase(it);
  return true;
}

}  // namespace

bool Session::deleteBreakpoint(int id) { return eraseById(breakpoints_, id); }

Breakpoint* Session::breakpoint(int id) {
  for (Breakpoint& b : breakpoints_)
    if (b.id == id) return &b;
  return nullptr;
}

std::optional<Watch> Session::addWatch(const std::string& expr, std::string* error) {
  Evaluated v = evaluate(expr, t_->started && !t_->finished ? here() : 0);
  if (!v.ok()) {
    *error = v.error;
    return std::nullopt;
  }
  Watch w{nextBreakpoint_++, expr};
  watches_.push_back(w);
  return w;
}

bool Session::deleteWatch(int id) { return eraseById(watches_, id); }

}  // namespace vgpu::debugger

namespace vgpu::debugger {

LogMessage LogMessage::braces(const std::string& text) {
  LogMessage m;
  m.spec = text;
  std::string lit;
  for (size_t i = 0; i < text.size(); ++i) {
    size_t close = text[i] == '{' ? text.find('}', i) : std::string::npos;
    if (close == std::string::npos) {
      lit += text[i];
      continue;
    }
    if (!lit.empty()) m.pieces.push_back({false, lit});
    lit.clear();
    m.pieces.push_back({true, text.substr(i + 1, close - i - 1)});
    i = close;
  }
  if (!lit.empty()) m.pieces.push_back({false, lit});
  return m;
}

std::optional<LogMessage> LogMessage::printf(const std::string& text, std::string* error) {
  LogMessage m;
  m.spec = text;
  if (text.empty() || text[0] != '"') {
    *error = "error: dprintf's format is a quoted string: dprintf LINE,\"x = %f\\n\",x";
    return std::nullopt;
  }
  std::string format;
  size_t i = 1;
  for (; i < text.size() && text[i] != '"'; ++i) {
    if (text[i] == '\\' && i + 1 < text.size()) {
      char e = text[++i];
      format += e == 'n' ? '\n' : e == 't' ? '\t' : e;
    } else {
      format += text[i];
    }
  }
  if (i >= text.size()) {
    *error = "error: dprintf's format string is not closed";
    return std::nullopt;
  }
  // The arguments: GLSL expressions separated by commas outside brackets.
  std::vector<std::string> args;
  std::string rest = text.substr(i + 1), cur;
  int nest = 0;
  size_t b = rest.find_first_not_of(" \t");
  if (b != std::string::npos && rest[b] != ',') {
    *error = "error: expected ',' after dprintf's format";
    return std::nullopt;
  }
  for (size_t k = b == std::string::npos ? rest.size() : b + 1; k < rest.size(); ++k) {
    char c = rest[k];
    if (c == '(' || c == '[') ++nest;
    if (c == ')' || c == ']') --nest;
    if (c == ',' && nest == 0) {
      args.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (cur.find_first_not_of(" \t") != std::string::npos) args.push_back(cur);
  if (!format.empty() && format.back() == '\n') format.pop_back();  // each message is a line
  size_t next = 0;
  std::string lit;
  for (size_t k = 0; k < format.size(); ++k) {
    if (format[k] != '%') {
      lit += format[k];
      continue;
    }
    if (k + 1 < format.size() && format[k + 1] == '%') {
      lit += '%';
      ++k;
      continue;
    }
    // %[flags][width][.precision][length]conversion: the value prints in GLSL notation.
    size_t e = k + 1;
    while (e < format.size() && std::strchr("-+ #0123456789.lhzjtL", format[e])) ++e;
    if (e >= format.size()) {
      *error = "error: dprintf's format ends inside a conversion";
      return std::nullopt;
    }
    if (next >= args.size()) {
      *error = "error: dprintf's format has more conversions than values";
      return std::nullopt;
    }
    if (!lit.empty()) m.pieces.push_back({false, lit});
    lit.clear();
    m.pieces.push_back({true, args[next++]});
    k = e;
  }
  if (!lit.empty()) m.pieces.push_back({false, lit});
  if (next != args.size()) {
    *error = "error: dprintf has more values than its format's conversions";
    return std::nullopt;
  }
  return m;
}

}  // namespace vgpu::debugger
