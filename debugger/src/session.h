// A debugging session over one invocation of one draw of a shader_test: the test runs on vgpu's
// device with the target invocation recorded (vm::TraceRecorder), and every debugger motion
// (step, next, finish, continue, the reverse ones, watch) is navigation over the recorded steps.
#pragma once

#include <memory>
#include <unordered_map>
#include <optional>
#include <string>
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

// Records the invocation's lines (vm::TraceRecorder) and, since a trace step holds the state
// before its line, the state when main returns or discards: what the last line did.
class InvocationRecorder : public vm::DebugHook {
 public:
  bool onInstruction(const vm::DebugView& view) override;
  vm::TraceRecorder trace;
  struct Final {
    vm::LaneMask lanes = 0;
    std::vector<vm::TraceStep::Value> values;
  };
  std::vector<Final> finals;  // in execution order
};

struct Breakpoint {
  int id = 0;
  enum class Kind { Line, Function } kind = Kind::Line;
  bool otherStage = false;  // names the stage this session does not debug (never hits)
  int line = 0;
  std::string function;
  std::string spec;  // as the user wrote it
  bool reached = true;  // the recorded invocation runs code there
};

struct Watch {
  int id = 0;
  std::string expr;
};

// The result of evaluating an expression at a step.
struct Evaluated {
  std::string error;     // non-empty: the expression does not evaluate
  uint32_t type = ~0u;   // vm::Program type index of the value (for a swizzle: its component type)
  int swizzle = 0;       // > 0: a vector of this many components of `type`
  std::vector<uint32_t> scalars;  // flattened scalar indices into the source value
  std::vector<uint32_t> words;  // a copy of the whole source value
  uint32_t stride = 0;
  bool ok() const { return error.empty(); }
  uint32_t word(size_t i, int lane) const { return stride ? words[scalars[i] * stride + uint32_t(lane)] : words[scalars[i]]; }
};

class Session {
 public:
  // Runs the test with the target recorded. On failure returns null with a message in *error.
  static std::unique_ptr<Session> open(const std::string& path, const DebugTarget& target, int draw,
                                       std::string* error);

  // --- what was debugged ---
  const DebugTarget& target() const { return target_; }
  bool fragment() const { return target_.kind == DebugTarget::Kind::Pixel; }
  const char* stageName() const { return fragment() ? "fragment" : "vertex"; }
  const DebugOutcome& outcome() const { return outcome_; }
  int draw() const { return outcome_.draw; }
  int lane() const { return lane_; }
  const vm::Program& program() const { return *stage_.program; }
  const DebugStage& stage() const { return stage_; }
  const std::string& path() const { return path_; }
  std::string summary() const;  // one line: which draw, invocation and what it wrote
  bool truncated() const { return truncated_; }

  // --- position ---
  size_t stepCount() const { return steps_.size(); }
  size_t position() const { return pos_; }
  bool started() const { return started_; }
  bool finished() const { return finished_; }  // ran past the last step
  const vm::TraceStep& step(size_t i) const { return *steps_[i]; }
  UserLocation location(size_t i) const;
  int depth(size_t i) const { return int(steps_[i]->callStack.size()); }
  std::string functionName(int fn) const;
  bool hasFunction(const std::string& name) const;

  // --- motion; each returns why it stopped ("breakpoint 1", "watch 2", "end") ---
  void restart() { pos_ = 0; started_ = true; finished_ = false; }
  std::string stepInto(int count = 1);
  std::string stepOver(int count = 1);
  std::string stepOut();
  std::string reverseStep(int count = 1);
  std::string reverseNext(int count = 1);
  std::string continueForward();
  std::string continueBackward();
  // Old and new values of the watch that stopped the last motion.
  const std::string& watchOld() const { return watchOld_; }
  const std::string& watchNew() const { return watchNew_; }

  // --- breakpoints and watches ---
  // Parses LINE, STAGE:LINE or FUNCTION; returns the new breakpoint or an error.
  std::optional<Breakpoint> addBreakpoint(const std::string& spec, std::string* error);
  bool deleteBreakpoint(int id);
  void clearBreakpoints() { breakpoints_.clear(); }
  const std::vector<Breakpoint>& breakpoints() const { return breakpoints_; }
  std::optional<Watch> addWatch(const std::string& expr, std::string* error);
  bool deleteWatch(int id);
  const std::vector<Watch>& watches() const { return watches_; }

  // --- values ---
  Evaluated evaluate(const std::string& expr, size_t step) const;
  std::string format(const Evaluated& v, int lane) const;
  // The named values of a step: the current function's parameters, its locals, and globals by storage.
  enum class Scope { Args, Locals, Uniforms, Inputs, Outputs, Globals };
  std::vector<const vm::TraceStep::Value*> scope(size_t step, Scope scope) const;
  std::string formatValue(const vm::TraceStep::Value& v, int lane) const;
  // Every named value in scope at step i (parameters, locals, then globals), valid until the next
  // call; i == stepCount() is the state at the end, when hasFinalState().
  bool hasFinalState() const { return !final_.empty(); }
  std::vector<const vm::TraceStep::Value*> values(size_t i) const;
  void setPrecision(int digits) { precision_ = digits; }

  // --- sources ---
  // Source lines around `line` of the file that step `i` is in; [first, last] clamped.
  std::vector<std::pair<int, std::string>> sourceLines(const std::string& file, int first, int last) const;

 private:
  Session() = default;
  bool lineHit(size_t i) const;  // a breakpoint stops at step i
  bool watchHit(size_t i);       // a watch changes between step i-1 and i
  std::string stopReason(size_t i);
  template <class Pred>
  std::string forward(Pred stop, bool honourBreakpoints);
  int mapLine(const std::string& opFile, int opLine, std::string* file) const;

  std::string path_;
  std::vector<std::string> fileLines_;  // the shader_test's lines
  DebugTarget target_;
  DebugStage stage_;
  DebugOutcome outcome_;
  std::shared_ptr<InvocationRecorder> recorder_;
  std::vector<vm::TraceStep::Value> final_;  // the target lane's state at the end (empty: unknown)
  std::vector<const vm::TraceStep*> steps_;  // recorder steps where the target lane is active
  bool truncated_ = false;
  int lane_ = 0;
  size_t pos_ = 0;
  bool started_ = false, finished_ = false;
  std::vector<Breakpoint> breakpoints_;
  std::vector<Watch> watches_;
  int nextBreakpoint_ = 1, nextWatch_ = 1, lastWatch_ = 0;
  std::string watchOld_, watchNew_;
  int precision_ = 6;
  // OpLine file name -> (display file, line offset into it); built at open.
  struct Unit {
    std::string opFile, display;
    int offset = 0;
    std::vector<std::string> lines;  // generated sources only
  };
  std::vector<Unit> units_;
  struct Section {
    bool vertex = false;
    int first = 0, last = 0;  // file lines of the section's source
  };
  std::vector<Section> sections_;
  // The recorder keeps what changed per step; the state at a step is rebuilt forward from the
  // last one asked for (motions mostly go forward), from the start otherwise.
  std::vector<size_t> recIndex_;  // steps_[i] is recorder step recIndex_[i]
  mutable size_t stateAt_ = ~size_t(0);
  mutable std::vector<vm::TraceStep::Value> state_;
  mutable std::unordered_map<uint32_t, size_t> stateIndex_;
};

}  // namespace vgpu::debugger
