// Debugger motions over the recorded steps, breakpoints and watches. A step's values are the
// state before its line runs, so stopping at step i is stopping "at" line i as gdb does.
#include <algorithm>
#include <cctype>

#include "session.h"

namespace vgpu::debugger {

namespace {
const char* kEnd = "end";
}

bool Session::lineHit(size_t i) const {
  const vm::TraceStep& st = *steps_[i];
  // Coming back to the caller's line after a call is not arriving at it.
  if (i > 0 && steps_[i - 1]->callStack.size() > st.callStack.size()) return false;
  int line = location(i).line;
  bool entered = i == 0 || steps_[i - 1]->callStack.size() < st.callStack.size();
  for (const Breakpoint& b : breakpoints_) {
    if (b.otherStage) continue;
    if (b.kind == Breakpoint::Kind::Line && b.line == line) return true;
    if (b.kind == Breakpoint::Kind::Function && entered) {
      int fn = st.callStack.empty() ? program().entryFunction() : st.callStack.back();
      if (functionName(fn) == b.function) return true;
    }
  }
  return false;
}

bool Session::watchHit(size_t i) {
  if (i == 0) return false;
  for (const Watch& w : watches_) {
    Evaluated a = evaluate(w.expr, i - 1), b = evaluate(w.expr, i);
    if (!a.ok() || !b.ok()) continue;
    std::string va = format(a, lane_), vb = format(b, lane_);
    if (va != vb) {
      watchOld_ = va;
      watchNew_ = vb;
      lastWatch_ = w.id;
      return true;
    }
  }
  return false;
}

std::string Session::stopReason(size_t i) {
  if (watchHit(i)) return "watch " + std::to_string(lastWatch_);
  if (lineHit(i)) {
    for (const Breakpoint& b : breakpoints_) {
      if (b.otherStage) continue;
      int line = location(i).line;
      if (b.kind == Breakpoint::Kind::Line && b.line == line) return "breakpoint " + std::to_string(b.id);
      if (b.kind == Breakpoint::Kind::Function) return "breakpoint " + std::to_string(b.id);
    }
  }
  return "";
}

// Moves forward to the first step after pos_ accepted by `stop` or a breakpoint/watch.
template <class Pred>
std::string Session::forward(Pred stop, bool honourBreakpoints) {
  if (steps_.empty()) {
    finished_ = true;
    started_ = true;
    return kEnd;
  }
  if (!started_ || finished_) {
    restart();
    if (stop(size_t(0))) return "step";
    std::string r = honourBreakpoints ? stopReason(0) : "";
    if (!r.empty()) return r;
  }
  for (size_t i = pos_ + 1; i < steps_.size(); ++i) {
    std::string r = honourBreakpoints ? stopReason(i) : "";
    if (!r.empty()) {
      pos_ = i;
      return r;
    }
    if (stop(i)) {
      pos_ = i;
      return "step";
    }
  }
  finished_ = true;
  return kEnd;
}

std::string Session::stepInto(int count) {
  std::string r;
  for (int k = 0; k < count; ++k) {
    bool fresh = !started_ || finished_;
    r = forward([&](size_t) { return true; }, !fresh);
    if (r != "step") break;
  }
  return r;
}

std::string Session::stepOver(int count) {
  std::string r;
  for (int k = 0; k < count; ++k) {
    int d = started_ && !finished_ ? depth(pos_) : 1 << 30;
    r = forward([&](size_t i) { return depth(i) <= d; }, true);
    if (r != "step") break;
  }
  return r;
}

std::string Session::stepOut() {
  if (!started_ || finished_) return stepInto();
  int d = depth(pos_);
  return forward([&](size_t i) { return depth(i) < d; }, true);
}

std::string Session::continueForward() {
  return forward([](size_t) { return false; }, true);
}

std::string Session::reverseStep(int count) {
  if (steps_.empty()) return kEnd;
  for (int k = 0; k < count; ++k) {
    if (!started_) return "start";
    if (finished_) {
      finished_ = false;
      pos_ = steps_.size() - 1;
      continue;
    }
    if (pos_ == 0) return "start";
    --pos_;
  }
  return "step";
}

std::string Session::reverseNext(int count) {
  if (steps_.empty()) return kEnd;
  for (int k = 0; k < count; ++k) {
    if (!started_) return "start";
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
    if (i == pos_) return "start";
    pos_ = i;
  }
  return "step";
}

std::string Session::continueBackward() {
  if (steps_.empty() || !started_) return "start";
  size_t i = finished_ ? steps_.size() : pos_;
  finished_ = false;
  while (i > 0) {
    --i;
    if (lineHit(i)) {
      pos_ = i;
      std::string r = stopReason(i);
      return r.empty() ? "step" : r;
    }
  }
  pos_ = 0;
  return "start";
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
      if (stage != path_ && !(path_.size() > stage.size() && path_.compare(path_.size() - stage.size(), stage.size(), stage) == 0) &&
          !(stage.size() > path_.size() && stage.compare(stage.size() - path_.size(), path_.size(), path_) == 0)) {
        *error = "error: no source file named '" + stage + "' (this session debugs " + path_ + ")";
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
      bool any = false;
      for (size_t i = 0; i < steps_.size() && !any; ++i) any = location(i).line == b.line;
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

std::optional<Watch> Session::addWatch(const std::string& expr, std::string* error) {
  Evaluated v = evaluate(expr, started_ && !finished_ ? pos_ : 0);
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
