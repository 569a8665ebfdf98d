// A debugging session over one invocation of one draw: the draws run on vgpu's device with the
// target invocation recorded (vm::TraceRecorder), and every debugger motion (step, next, finish,
// continue, the reverse ones, watch) is navigation over the recorded steps. Expressions are GLSL,
// compiled by the frontend and run on the VM (expression.cpp).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "vgpu/device.h"

namespace vgpu::debugger {

// Variables the compilers made, not the user: glslang's argument copies ("param",
// "tempArg", "tempReturn") and the frontend's own ("__vgpu...", a name GLSL reserves).
// Views of locals skip them.
inline bool compilerTemporary(const std::string& name) {
  return name == "param" || name == "tempArg" || name == "tempReturn" || name.rfind("__vgpu", 0) == 0;
}

// Where a recorded step is, as the user reads it: the shader_test file and its line.
struct UserLocation {
  std::string file;  // the shader_test path, or the name of a generated (fixed-function) source
  int line = 0;      // line in `file` (0: unknown)
  std::string text;  // that source line ("" when unknown)
};

// A change `set var` makes: before recorder step `step` (the first step of the line the session
// stands on), lane `lane`'s value `id` becomes `words`.
struct Patch {
  size_t step = 0;
  uint32_t id = 0;
  int lane = 0;
  std::vector<uint32_t> words;  // flattened scalars of the value
};

// Records the invocation's lines (vm::TraceRecorder) and, since a trace step holds the state
// before its line, the state when main returns or discards: what the last line did. Applies the
// session's patches as the recording reaches them.
class InvocationRecorder : public vm::DebugHook {
 public:
  explicit InvocationRecorder(std::vector<Patch> patches = {}) : patches_(std::move(patches)) {}
  bool onInstruction(const vm::DebugView& view) override;
  vm::TraceRecorder trace;
  struct Final {
    vm::LaneMask lanes = 0;
    std::vector<vm::TraceStep::Value> values;
  };
  std::vector<Final> finals;  // in execution order
  bool patchFailed = false;

 private:
  std::vector<Patch> patches_;
};

// A source section of what the session replays (a shader_test's [vertex shader] ...).
struct SourceSection {
  bool vertex = false;
  bool passthrough = false;  // [vertex shader passthrough]: generated, no lines in the file
  int firstLine = 0;         // file line of the section header (its source starts on the next line)
  std::string source;        // the section's text
};

// What a replay of a source's draws leaves.
struct Replayed {
  int width = 0, height = 0;   // the window's size
  std::string log;             // what the run printed
  std::vector<uint8_t> frame;  // when asked for: the window's image, RGBA8, top row first
  std::string origin;          // where the debugged draws come from ("call 1357 glCallList in frame 0"), or ""
};

// What a session debugs: a file to list and set breakpoints in, and a replay that runs its draws
// on vgpu's device with the debug observer attached. A shader_test is one (one device); a trace
// of GL calls is another (traceSource: a device per GL context, the observer on the context of
// the debugged call).
struct DrawSource {
  std::string path;                     // what listings and breakpoints name
  std::string text;                     // that file's text ("" when it has none)
  std::vector<SourceSection> sections;  // its shader sources (none: each source is listed on its own)
  std::string drawer = "the test";      // what makes the draws, in messages ("call 1357")
  // Runs the draws with `observer` (null: none) attached for `target` to the device(s) that make
  // the draws to debug; fills *out (the frame when `wantFrame`). Returns false with *error when
  // they cannot run.
  std::function<bool(DebugObserver* observer, const DebugTarget& target, bool wantFrame, Replayed* out,
                     std::string* error)>
      replay;
};

// Why a motion stopped.
struct Stop {
  enum class Reason {
    Step,        // the motion's own end (a step, next or finish completed)
    Entry,       // `start`: before the first line
    Breakpoint,  // a line breakpoint (id)
    Function,    // a function breakpoint (id)
    Watch,       // a watchpoint's value changed (id, oldValue, newValue)
    History,     // a reverse motion reached the first step: no more history
    End,         // the invocation ran past its last line
  };
  Reason reason = Reason::Step;
  int id = 0;
  std::string oldValue, newValue;
  bool breakpoint() const { return reason == Reason::Breakpoint || reason == Reason::Function; }
};

// A logpoint's message: text with GLSL expressions in it.
struct LogMessage {
  struct Piece {
    bool expression = false;
    std::string text;  // literal text, or the expression
  };
  std::vector<Piece> pieces;
  std::string spec;  // as written
  // DAP's "x is {x}" form.
  static LogMessage braces(const std::string& text);
  // gdb's dprintf form: "FORMAT",EXPR,... (every % conversion prints the next value in GLSL notation).
  static std::optional<LogMessage> printf(const std::string& text, std::string* error);
};

struct Breakpoint {
  int id = 0;
  enum class Kind { Line, Function } kind = Kind::Line;
  bool vertexStage = false; // the stage it stops in
  bool otherStage = false;  // names a stage this session has no invocation of (never hits)
  int line = 0;
  std::string file;         // a line's: the file, or the listing of a stage with no lines in it
  std::string function;
  std::string spec;         // as the user wrote it
  bool reached = true;      // the recorded invocation runs code there
  std::string condition;    // a GLSL bool expression ("": always)
  int ignore = 0;           // crossings still to pass (gdb's ignore count)
  std::string hitCondition; // DAP's: "N" (the Nth hit), ">= N", "> N", "== N", "% N"
  int hits = 0;             // crossings where the condition held
  bool temporary = false;   // tbreak: deleted when it stops
  std::optional<LogMessage> log;  // dprintf / logpoint: prints and does not stop
};

struct Watch {
  int id = 0;
  std::string expr;
};

// A value computed for one lane: flattened 32-bit scalars of a type of `program`.
struct Evaluated {
  std::string error;                         // non-empty: the expression does not evaluate
  std::shared_ptr<const vm::Program> program;  // whose types() `type` indexes
  uint32_t type = ~0u;
  std::vector<uint32_t> words;
  bool ok() const { return error.empty(); }
  uint32_t word(size_t i) const { return words[i]; }
};

class ExpressionCache;

// A source the steps of a stage map to: a file's section (display is the file, offset the
// section's place in it) or a listing of its own (a generated source, a trace's glShaderSource).
struct SourceUnit {
  std::string opFile, display;
  int offset = 0;
  std::vector<std::string> lines;  // listings of their own only
};

// One recorded invocation, a thread of the session: the debugged fragment or vertex, or (a pixel
// session) a vertex of the primitive that made the pixel's fragment, recorded before it.
struct Invocation {
  bool vertex = false;           // a vertex shader invocation
  int corner = -1;               // a vertex of the pixel's primitive: its place in it (else -1)
  DebugOutcome::PrimitiveVertex primitiveVertex;  // corner >= 0: which vertex
  DebugStage stage;
  std::shared_ptr<InvocationRecorder> recorder;
  std::vector<vm::TraceStep::Value> final;  // the lane's state at the end (empty: unknown)
  std::vector<const vm::TraceStep*> steps;  // recorder steps where the lane is active
  std::vector<size_t> recIndex;             // steps[i] is recorder step recIndex[i]
  std::vector<SourceUnit> units;            // OpLine file name -> where the user reads it
  std::set<std::pair<std::string, int>> codeLines;  // (file, line) pairs any instruction maps to
  bool truncated = false;
  int lane = 0;
  // Where the thread stands: before its first step (not started), at step pos, or past the end.
  size_t pos = 0;
  bool started = false, finished = false;
  int frameSel = 0;
  // The recorder keeps what changed per step; the state at a step is rebuilt forward from the
  // last one asked for (motions mostly go forward), from the start otherwise.
  mutable size_t stateAt = ~size_t(0);
  mutable std::vector<vm::TraceStep::Value> state;
  mutable std::unordered_map<uint32_t, size_t> stateIndex;
};

class Session {
 public:
  // Runs the draws with the target recorded. On failure returns null with a message in *error.
  static std::unique_ptr<Session> open(DrawSource source, const DebugTarget& target, int draw, std::string* error);
  // A shader_test file.
  static std::unique_ptr<Session> open(const std::string& path, const DebugTarget& target, int draw,
                                       std::string* error);
  ~Session();

  // --- what was debugged ---
  const DebugTarget& target() const { return target_; }
  bool pixelSession() const { return target_.kind == DebugTarget::Kind::Pixel; }
  // The selected thread's stage (below, "the invocation" is the selected thread's).
  bool fragment() const { return !t_->vertex; }
  const char* stageName() const { return fragment() ? "fragment" : "vertex"; }
  const DebugOutcome& outcome() const { return outcome_; }
  int draw() const { return outcome_.draw; }
  int lane() const { return t_->lane; }
  const vm::Program& program() const { return *t_->stage.program; }
  const DebugStage& stage() const { return t_->stage; }
  const std::string& path() const { return source_.path; }
  // What a plain line number names: the file, or (a source with no text of its own, as a trace)
  // the debugged stage's listing.
  const std::string& lineFile() const {
    return source_.text.empty() && !t_->units.empty() ? t_->units[0].display : path();
  }
  std::string summary() const;  // one line: which draw, invocation and what it wrote
  const std::string& origin() const { return origin_; }  // see Replayed::origin
  bool truncated() const { return t_->truncated; }

  // --- threads: in a pixel session, the vertices of the fragment's primitive (recorded first, in
  // their order in it), then the fragment; else the one invocation. Motions run them in that
  // order, one after the other; the thread a motion stops in becomes the selected one. ---
  int threadCount() const { return int(threads_.size()); }
  int thread() const { return sel_; }          // the selected thread (0-based)
  int runningThread() const { return run_; }   // the one the session stands in
  const Invocation& threadAt(int t) const { return *threads_[size_t(t)]; }
  std::string threadName(int t) const;         // "vertex 2 (index 5) of the triangle", "fragment at pixel (x, y)"
  // What lane `lane` of the current vertex thread shades: "vertex 7", "vertex 7 (index 3)" in an
  // indexed draw (the first position that fetches it), "" when the session does not know it (the
  // other lanes of a primitive's vertex) or the lane holds no vertex.
  std::string laneVertex(int lane) const;
  // Selects a thread to inspect (print, list, frames); motions go on from the running one.
  bool selectThread(int t);
  // Whether a thread of that stage was recorded.
  bool hasStage(bool vertex) const;
  // The quad's lanes (fragment sessions): lane l of the quad is a helper (not covered).
  bool helperLane(int lane) const { return fragment() && !(outcome_.quadCovered >> (lane & 3) & 1); }
  // The frame the draws render (replayed without the debugger: a debugged draw shades only the
  // pixel's quad), RGBA8, top row first; empty with *error when it cannot be rendered.
  std::vector<uint8_t> renderFrame(std::string* error) const;
  int width() const { return width_; }
  int height() const { return height_; }

  // --- position ---
  size_t stepCount() const { return t_->steps.size(); }
  size_t position() const { return t_->pos; }
  bool started() const { return t_->started; }
  bool finished() const { return t_->finished; }  // ran past the last step
  bool ended() const { return run_ + 1 == threadCount() && threads_.back()->finished; }  // the last thread ran past its end
  const vm::TraceStep& step(size_t i) const { return *t_->steps[i]; }
  UserLocation location(size_t i) const { return location(*t_, i); }
  int depth(size_t i) const { return int(t_->steps[i]->callStack.size()); }
  int functionAt(size_t i) const;  // function index of step i's innermost frame
  std::string functionName(int fn) const;
  bool hasFunction(const std::string& name) const;
  // Where the step at `line` first runs (for a breakpoint's verification), -1 when never.
  bool lineRuns(int line) const;

  // --- frames of the current stop (0 = innermost) ---
  int frameCount() const;
  size_t frameStep(int frame) const;  // the step the frame stands at (a caller: its call)
  int selectedFrame() const { return t_->frameSel; }
  bool selectFrame(int frame);  // false when out of range
  // The step whose values print shows: the selected frame's, or the end state once finished.
  size_t here() const;

  // --- motion; each returns why it stopped ---
  Stop run();    // from the start to the first breakpoint (which may be on the first line)
  Stop start();  // to the first line, stopping there
  Stop stepInto(int count = 1);
  Stop stepOver(int count = 1);
  Stop stepOut();
  Stop reverseStep(int count = 1);
  Stop reverseNext(int count = 1);
  Stop continueForward();
  Stop continueBackward();
  // Logpoints that fire during a motion print through this.
  std::function<void(const std::string&)> onLog;

  // --- breakpoints and watches ---
  // Parses LINE, STAGE:LINE, FILE:LINE or FUNCTION; returns the new breakpoint or an error.
  std::optional<Breakpoint> addBreakpoint(const std::string& spec, std::string* error);
  Breakpoint* breakpoint(int id);
  bool deleteBreakpoint(int id);
  // Takes back the breakpoint just added (its number is given again).
  void cancelBreakpoint(int id) {
    if (deleteBreakpoint(id) && id == nextBreakpoint_ - 1) --nextBreakpoint_;
  }
  void clearBreakpoints() { breakpoints_.clear(); }
  const std::vector<Breakpoint>& breakpoints() const { return breakpoints_; }
  // Checks a condition (a GLSL bool expression) where the session stands; "" when it compiles.
  std::string checkCondition(const std::string& expr) const;
  // ... for a breakpoint of that stage.
  std::string checkCondition(const std::string& expr, bool vertexStage) const;
  std::optional<Watch> addWatch(const std::string& expr, std::string* error);
  bool deleteWatch(int id);
  const std::vector<Watch>& watches() const { return watches_; }

  // --- values ---
  // A GLSL expression over what is in scope at `step`, for one lane of the quad / batch.
  Evaluated evaluate(const std::string& expr, size_t step, int lane) const;
  Evaluated evaluate(const std::string& expr, size_t step) const { return evaluate(expr, step, lane()); }
  std::string format(const Evaluated& v) const;
  std::string typeName(const Evaluated& v) const;
  // The named values of a step: the current function's parameters, its locals, and globals by storage.
  enum class Scope { Args, Locals, Uniforms, Inputs, Outputs, Globals };
  std::vector<const vm::TraceStep::Value*> scope(size_t step, Scope scope) const;
  std::string formatValue(const vm::TraceStep::Value& v, int lane) const;
  std::string typeName(uint32_t type) const;
  // Every named value in scope at step i (parameters, locals, then globals), valid until the next
  // call; i == stepCount() is the state at the end, when hasFinalState().
  bool hasFinalState() const { return !t_->final.empty(); }
  std::vector<const vm::TraceStep::Value*> values(size_t i) const;
  void setPrecision(int digits) { precision_ = digits; }
  // `set var NAME = EXPR`: the named value in the selected frame becomes EXPR (converted to its
  // type) for the debugged lane from the current line on; the draws are replayed with it, and the
  // session stays at the same step with the new trace. Returns "" or an error.
  std::string setVariable(const std::string& name, const std::string& expr);
  const std::vector<Patch>& patches() const { return patches_; }

  // --- sources ---
  // Source lines of `file` in [first, last] clamped.
  std::vector<std::pair<int, std::string>> sourceLines(const std::string& file, int first, int last) const;

 private:
  Session();
  bool load(std::string* error);  // (re)runs the replay and records the target
  void mapSources(Invocation& inv);  // units and codeLines
  UserLocation location(const Invocation& inv, size_t i) const;
  int mapLine(const Invocation& inv, const std::string& opFile, int opLine, std::string* file) const;
  // Motions across threads: the next one's start / the previous one's last step (false: none).
  bool enterNextThread();
  bool enterPreviousThread();
  void select(int t) { sel_ = t, t_ = threads_[size_t(t)].get(); }
  void resume() { select(run_); }  // a motion goes on from the running thread
  bool lineMatches(size_t i, const Breakpoint& b) const;
  std::string checkHere(const std::string& expr) const;
  // The first breakpoint that stops at step i (conditions, counts and logpoints applied).
  const Breakpoint* breakpointAt(size_t i, bool count);
  // Which crossing of b step i is (1 for the first step at its line where its condition holds).
  int crossing(size_t i, const Breakpoint& b) const;
  bool watchHit(size_t i, Stop* stop);
  std::optional<Stop> stopAt(size_t i);
  template <class Pred>
  Stop forward(Pred stop, bool honourBreakpoints, int first, bool threadStops);
  void restartAt(int first);
  Stop stopped(Stop s);  // selects frame 0, removes a temporary breakpoint that stopped
  std::string logText(const LogMessage& m, size_t step) const;

  DrawSource source_;
  std::vector<std::string> fileLines_;  // the source file's lines
  DebugTarget target_;
  int wantDraw_ = 0;
  DebugOutcome outcome_;
  int width_ = 0, height_ = 0;
  std::string origin_;
  std::vector<std::unique_ptr<Invocation>> threads_;
  Invocation* t_ = nullptr;  // the selected thread
  int sel_ = 0, run_ = 0;
  std::vector<Breakpoint> breakpoints_;
  std::vector<Watch> watches_;
  int nextBreakpoint_ = 1;
  int precision_ = 6;
  std::vector<Patch> patches_;  // the debugged (last) thread's
  std::unique_ptr<ExpressionCache> expressions_;
  struct Section {
    bool vertex = false;
    int first = 0, last = 0;  // file lines of the section's source
  };
  std::vector<Section> sections_;
};

}  // namespace vgpu::debugger
