// Debugger motions over the recorded steps, breakpoints and watches. A step's values are the
// state before its line runs, so stopping at step i is stopping "at" line i as gdb does.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>

#include "session.h"

namespace vgpu::debugger {

bool Session::lineMatches(size_t i, const Breakpoint& b) const {
  if (b.otherStage) return false;
  const vm::TraceStep& st = *steps_[i];
  // Coming back to the caller's line after a call is not arriving at it.
  if (i > 0 && steps_[i - 1]->callStack.size() > st.callStack.size()) return false;
  if (b.kind == Breakpoint::Kind::Line) return b.line == location(i).line;
  bool entered = i == 0 || steps_[i - 1]->callStack.size() < st.callStack.size();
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

std::string Session::checkCondition(const std::string& expr) const {
  if (steps_.empty()) return "";
  Evaluated v = evaluate(expr, started_ && !finished_ ? here() : 0);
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
  int n = 0;
  for (size_t j = 0; j <= i && j < steps_.size(); ++j) {
    if (!lineMatches(j, b)) continue;
    if (!b.condition.empty()) {
      Evaluated v = evaluate(b.condition, j);
      if (v.ok() && v.words.size() == 1 && v.words[0] == 0) continue;
    }
    ++n;
  }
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
  frame_sel_ = 0;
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

// Moves forward to the first step after pos_ accepted by `stop` or a breakpoint/watch.
template <class Pred>
Stop Session::forward(Pred stop, bool honourBreakpoints) {
  if (steps_.empty()) {
    finished_ = true;
    started_ = true;
    return stopped(reason(Stop::Reason::End));
  }
  if (!started_ || finished_) {
    pos_ = 0;
    started_ = true;
    finished_ = false;
    if (stop(size_t(0))) return stopped(reason(Stop::Reason::Step));
    if (honourBreakpoints)
      if (auto r = stopAt(0)) return stopped(*r);
  }
  for (size_t i = pos_ + 1; i < steps_.size(); ++i) {
    if (honourBreakpoints)
      if (auto r = stopAt(i)) {
        pos_ = i;
        return stopped(*r);
      }
    if (stop(i)) {
      pos_ = i;
      return stopped(reason(Stop::Reason::Step));
    }
  }
  finished_ = true;
  return stopped(reason(Stop::Reason::End));
}

Stop Session::run() {
  started_ = false;
  finished_ = false;
  return forward([](size_t) { return false; }, true);
}

Stop Session::start() {
  pos_ = 0;
  started_ = true;
  finished_ = steps_.empty();
  return stopped(reason(steps_.empty() ? Stop::Reason::End : Stop::Reason::Entry));
}

Stop Session::stepInto(int count) {
  Stop r;
  for (int k = 0; k < count; ++k) {
    bool fresh = !started_ || finished_;
    r = forward([&](size_t) { return true; }, !fresh);
    if (r.reason != Stop::Reason::Step) break;
  }
  return r;
}

Stop Session::stepOver(int count) {
  Stop r;
  for (int k = 0; k < count; ++k) {
    // `next` in a selected outer frame steps over the calls that frame makes.
    int d = started_ && !finished_ ? depth(pos_) - frame_sel_ : 1 << 30;
    r = forward([&](size_t i) { return depth(i) <= d; }, true);
    if (r.reason != Stop::Reason::Step) break;
  }
  return r;
}

Stop Session::stepOut() {
  if (!started_ || finished_) return stepInto();
  int d = depth(pos_) - frame_sel_;
  return forward([&](size_t i) { return depth(i) < d; }, true);
}

Stop Session::continueForward() {
  return forward([](size_t) { return false; }, true);
}

Stop Session::reverseStep(int count) {
  if (steps_.empty()) return stopped(reason(Stop::Reason::End));
  for (int k = 0; k < count; ++k) {
    if (!started_) return stopped(reason(Stop::Reason::History));
    if (finished_) {
      finished_ = false;
      pos_ = steps_.size() - 1;
      continue;
    }
    if (pos_ == 0) return stopped(reason(Stop::Reason::History));
    --pos_;
  }
  return stopped(reason(Stop::Reason::Step));
}

Stop Session::reverseNext(int count) {
  if (steps_.empty()) return stopped(reason(Stop::Reason::End));
  for (int k = 0; k < count; ++k) {
    if (!started_) return stopped(reason(Stop::Reason::History));
    if (finished_) {
      finished_ = false;
      pos_ = steps_.size() - 1;
      continue;
    }
    int d = depth(pos_);
    size_t i = pos_;
    while (i > 0) {
      --i;
      if (depth(i) <= d) break;
    }
    if (i == pos_) return stopped(reason(Stop::Reason::History));
    pos_ = i;
  }
  return stopped(reason(Stop::Reason::Step));
}

Stop Session::continueBackward() {
  if (steps_.empty() || !started_) return stopped(reason(Stop::Reason::History));
  size_t i = finished_ ? steps_.size() : pos_;
  finished_ = false;
  while (i > 0) {
    --i;
    // Going backwards, conditions hold or not as going forwards, and a hit condition holds at the
    // crossings it names; nothing is counted (hits and ignore counts are forward motions').
    if (const Breakpoint* b = breakpointAt(i, false)) {
      pos_ = i;
      Stop s;
      s.reason = b->kind == Breakpoint::Kind::Function ? Stop::Reason::Function : Stop::Reason::Breakpoint;
      s.id = b->id;
      return stopped(s);
    }
  }
  pos_ = 0;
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
  b.otherStage = !stage.empty() && stage != stageName();
  bool digits = true;
  for (char c : spec) digits = digits && std::isdigit(static_cast<unsigned char>(c));
  if (digits) {
    if (spec.size() > 9) {
      *error = "error: line " + spec + " is out of range";
      return std::nullopt;
    }
    b.kind = Breakpoint::Kind::Line;
    b.line = std::stoi(spec);
    // A line of the other stage's section names that stage.
    if (stage.empty())
      for (const Section& sec : sections_)
        if (b.line >= sec.first && b.line <= sec.last && sec.vertex == fragment() && !stage_.fixedFunction)
          b.otherStage = true;
    if (!b.otherStage) {
      // A line no instruction of this stage maps to never stops: say so, as gdb does.
      bool any = lineRuns(b.line);
      b.reached = any;
      if (!any) {
        auto lines = sourceLines(location(0).file, b.line, b.line);
        if (lines.empty() && !steps_.empty()) {
          *error = "error: line " + spec + " is outside " + location(0).file;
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
      for (size_t f = 0; f < program().functions().size(); ++f) found = found || functionName(int(f)) == spec;
      if (!found) {
        *error = "error: no function '" + spec + "' in the " + std::string(stageName()) + " shader";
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
  Evaluated v = evaluate(expr, started_ && !finished_ ? here() : 0);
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
