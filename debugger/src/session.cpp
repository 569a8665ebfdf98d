// Opening a session (running the test with the target invocation recorded) and mapping the
// recorded steps back to the lines of the shader_test file.
#include "session.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "expression.h"
#include "vgpu/shader_test.h"

namespace vgpu::debugger {

namespace {

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string cur;
  for (char c : text) {
    if (c == '\n') {
      lines.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  if (!cur.empty()) lines.push_back(cur);
  return lines;
}

int countLines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// Records the target invocation of every draw (a hooked fragment draw shades only the quad of the
// pixel, so the frame costs almost nothing) and keeps the trace of the draw being debugged.
class DrawRecorder : public DebugObserver {
 public:
  DrawRecorder(const DebugTarget& target, int wantDraw, const std::vector<Patch>& patches)
      : target_(target), want_(wantDraw), patches_(patches) {}

  vm::DebugHook* beginDraw(int draw, const DebugStage& vertex, const DebugStage& fragment) override {
    if (want_ && draw != want_) return nullptr;
    const DebugStage& s = target_.kind == DebugTarget::Kind::Pixel ? fragment : vertex;
    current_.reset();
    if (!s.program) return nullptr;
    current_ = std::make_shared<InvocationRecorder>(patches_);
    currentStage_ = s;
    return current_.get();
  }

  void endDraw(const DebugOutcome& o) override {
    ++draws_;
    bool hit = target_.kind == DebugTarget::Kind::Pixel ? o.covered : target_.vertex < o.vertexCount;
    if (hit) ++hits_;
    if (hit && current_ && (!want_ || o.draw == want_)) {
      best_ = current_;
      stage_ = currentStage_;
      outcome_ = o;
    }
    if (o.draw == want_) wantSeen_ = true, wantHit_ = hit;
    current_.reset();
  }

  DebugTarget target_;
  int want_ = 0;
  std::vector<Patch> patches_;
  int draws_ = 0, hits_ = 0;
  bool wantSeen_ = false, wantHit_ = false;
  std::shared_ptr<InvocationRecorder> current_, best_;
  DebugStage currentStage_, stage_;
  DebugOutcome outcome_;
};

}  // namespace

Session::Session() : expressions_(std::make_unique<ExpressionCache>()) {}
Session::~Session() = default;

std::unique_ptr<Session> Session::open(const std::string& path, const DebugTarget& target, int draw,
                                       std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": error: cannot read the file";
    return nullptr;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  auto script = std::make_shared<shader_test::Script>();
  if (!shader_test::parseScript(path, ss.str(), script.get(), error)) return nullptr;
  if (!script->unsupported.empty()) {
    *error = path + ": error: " + script->unsupported;
    return nullptr;
  }
  DrawSource src;
  src.path = path;
  src.text = ss.str();
  for (const auto& sec : script->shaders)
    src.sections.push_back({sec.stage == 0x8B31 /*GL_VERTEX_SHADER*/, sec.passthrough, sec.firstLine, sec.source});
  src.replay = [script](DebugObserver* observer, const DebugTarget& target, bool wantFrame, Replayed* out,
                         std::string* error) {
    std::unique_ptr<GLApi> gl = createContext();
    if (!gl) {
      *error = "error: vgpu's device is not available in this build";
      return false;
    }
    if (observer && !setDebugObserver(*gl, observer, target)) {
      *error = "error: this device cannot be debugged";
      return false;
    }
    std::ostringstream log;
    shader_test::Execution exec = shader_test::execute(*script, *gl, log);
    if (observer) setDebugObserver(*gl, nullptr, target);
    out->width = exec.width;
    out->height = exec.height;
    out->log = log.str();
    if (wantFrame) out->frame = readFramebuffer(*gl, exec.width, exec.height);
    return true;
  };
  return open(std::move(src), target, draw, error);
}

std::unique_ptr<Session> Session::open(DrawSource source, const DebugTarget& target, int draw, std::string* error) {
  if (target.kind == DebugTarget::Kind::Vertex && target.vertex < 0) {
    *error = "error: vertex " + std::to_string(target.vertex) + " is not a vertex index (0 is the first vertex drawn)";
    return nullptr;
  }
  if (draw < 0) {
    *error = "error: --draw " + std::to_string(draw) + ": draws are numbered from 1";
    return nullptr;
  }
  std::unique_ptr<Session> s(new Session);
  s->source_ = std::move(source);
  s->fileLines_ = splitLines(s->source_.text);
  s->target_ = target;
  s->wantDraw_ = draw;
  s->lane_ = target.kind == DebugTarget::Kind::Pixel ? (target.y & 1) * 2 + (target.x & 1) : target.vertex % vm::kLanes;
  if (!s->load(error)) return nullptr;
  return s;
}

bool Session::load(std::string* error) {
  const DebugTarget& target = target_;
  const std::string& path = source_.path;
  DrawRecorder rec(target, wantDraw_, patches_);
  Replayed run;
  if (!source_.replay(&rec, target, false, &run, error)) return false;
  const std::string& log = run.log;
  int width = run.width, height = run.height;

  std::string where = path + ": error: ";
  if (target.kind == DebugTarget::Kind::Pixel &&
      (target.x < 0 || target.y < 0 || target.x >= width || target.y >= height)) {
    *error = where + "pixel (" + std::to_string(target.x) + ", " + std::to_string(target.y) + ") is outside the " +
             std::to_string(width) + "x" + std::to_string(height) + " window";
    return false;
  }
  std::string what = target.kind == DebugTarget::Kind::Pixel
                         ? "covers pixel (" + std::to_string(target.x) + ", " + std::to_string(target.y) + ")"
                         : "has a vertex " + std::to_string(target.vertex);
  int draw = wantDraw_;
  if (!rec.best_) {
    if (rec.draws_ == 0) {
      *error = where + source_.drawer + " made no draw" + (log.empty() ? std::string() : ":\n" + log);
    } else if (draw && !rec.wantSeen_) {
      *error = where + "there is no draw " + std::to_string(draw) + " (" + source_.drawer + " made " + std::to_string(rec.draws_) +
               (rec.draws_ == 1 ? " draw)" : " draws)");
    } else if (draw && !rec.wantHit_) {
      *error = where + "draw " + std::to_string(draw) + " does not " + (target.kind == DebugTarget::Kind::Pixel ? "cover pixel (" + std::to_string(target.x) + ", " + std::to_string(target.y) + ")" : "have a vertex " + std::to_string(target.vertex));
    } else {
      *error = where + "no draw " + what + " (" + source_.drawer + " made " + std::to_string(rec.draws_) +
               (rec.draws_ == 1 ? " draw)" : " draws)");
    }
    return false;
  }
  if (rec.best_->patchFailed) {
    *error = "error: the new value could not be stored in the replayed invocation";
    return false;
  }

  width_ = width;
  height_ = height;
  origin_ = run.origin;
  stage_ = rec.stage_;
  outcome_ = rec.outcome_;
  recorder_ = rec.best_;
  truncated_ = rec.best_->trace.truncated();
  final_.clear();
  for (const auto& f : rec.best_->finals)
    if (f.lanes >> lane_ & 1) final_ = f.values;
  stateAt_ = ~size_t(0);
  state_.clear();
  stateIndex_.clear();

  // Source units: what the device compiled for this stage, matched to the file's sections.
  sections_.clear();
  units_.clear();
  for (const auto& sec : source_.sections)
    if (!sec.passthrough) sections_.push_back({sec.vertex, sec.firstLine + 1, sec.firstLine + countLines(sec.source)});
  std::vector<const SourceSection*> sections;
  for (const auto& sec : source_.sections)
    if (sec.vertex == !fragment()) sections.push_back(&sec);
  if (stage_.fixedFunction || !stage_.shader) {
    Unit u;
    u.display = std::string("fixed-function ") + stageName() + " shader";
    u.lines = splitLines(stage_.generatedSource);
    units_.push_back(u);
  } else {
    const auto& sources = stage_.shader->sources;
    for (size_t i = 0; i < sources.size(); ++i) {
      Unit u;
      u.opFile = sources[i].name;
      const SourceSection* sec = i < sections.size() ? sections[i] : nullptr;
      const std::string& t = sources[i].text;
      if (sec && !sec->passthrough && t.size() >= sec->source.size() &&
          t.compare(t.size() - sec->source.size(), sec->source.size(), sec->source) == 0) {
        u.display = path;
        u.offset = sec->firstLine - countLines(t.substr(0, t.size() - sec->source.size()));
      } else {
        u.display = sec && sec->passthrough ? "vertex shader passthrough" : sources[i].name;
        u.lines = splitLines(t);
      }
      units_.push_back(u);
    }
  }

  // The steps the target lane takes part in, one per arrival at a line.
  steps_.clear();
  recIndex_.clear();
  const auto& recorded = rec.best_->trace.steps();
  for (size_t k = 0; k < recorded.size(); ++k) {
    const vm::TraceStep& st = recorded[k];
    if (!(st.active >> lane_ & 1)) continue;
    if (!steps_.empty()) {
      const vm::TraceStep& last = *steps_.back();
      if (last.location.line == st.location.line && last.location.file == st.location.file &&
          last.callStack == st.callStack)
        continue;
    }
    steps_.push_back(&st);
    recIndex_.push_back(k);
  }
  return true;
}

bool InvocationRecorder::onInstruction(const vm::DebugView& view) {
  // A patch applies when the recording reaches its step: after the step's state is recorded (the
  // session shows the new value through its own copy of the patch), before its line runs.
  size_t before = trace.steps().size();
  bool go = trace.onInstruction(view);
  if (trace.steps().size() != before)
    for (const Patch& p : patches_)
      if (p.step == trace.steps().size() - 1 && !view.write(p.id, p.lane, p.words)) patchFailed = true;
  uint32_t op = view.opcode();
  // OpReturn / OpReturnValue in main, OpKill, OpTerminateInvocation: the lanes end here.
  bool end = (op == 253 || op == 254) && view.callStack().size() <= 1;
  if (end || op == 252 || op == 4416) {
    Final f;
    f.lanes = view.activeMask();
    for (const vm::NamedValue& nv : view.visible()) {
      // main's own scope: module-scope values and main's locals.
      int var = view.program().variableById(nv.id);
      if (var < 0) continue;
      const vm::Variable& vd = view.program().variables()[size_t(var)];
      if (vd.function >= 0 && vd.function != view.program().entryFunction()) continue;
      vm::TraceStep::Value v;
      v.name = nv.name;
      v.id = nv.id;
      v.type = nv.value.type;
      v.stride = nv.value.stride;
      size_t n = size_t(nv.value.scalars) * (nv.value.stride ? nv.value.stride : 1);
      v.words.assign(nv.value.words, nv.value.words + n);
      f.values.push_back(std::move(v));
    }
    finals.push_back(std::move(f));
  }
  return go;
}

namespace {
// What a recorder step holds: the values that changed (or, from a recorder that copies the whole
// state at every step, all of them; replaying either gives the state).
template <class Step>
const std::vector<vm::TraceStep::Value>& recordedValues(const Step& st) {
  if constexpr (requires { st.changed; }) return st.changed;
  else return st.values;
}
}  // namespace

std::vector<const vm::TraceStep::Value*> Session::values(size_t i) const {
  std::vector<const vm::TraceStep::Value*> out;
  if (i == steps_.size() && !final_.empty()) {
    for (const auto& v : final_) out.push_back(&v);
    return out;
  }
  if (i >= steps_.size()) return out;
  size_t target = recIndex_[i];
  const auto& rec = recorder_->trace.steps();
  size_t from = 0;
  if (stateAt_ != ~size_t(0) && stateAt_ <= target) {
    from = stateAt_ + 1;
  } else {
    state_.clear();
    stateIndex_.clear();
  }
  for (size_t k = from; k <= target; ++k) {
    for (const vm::TraceStep::Value& v : recordedValues(rec[k])) {
      auto it = stateIndex_.find(v.id);
      if (it == stateIndex_.end()) {
        stateIndex_[v.id] = state_.size();
        state_.push_back(v);
      } else {
        state_[it->second] = v;
      }
    }
    // A patch was written after its step was recorded: the step shows the new value.
    for (const Patch& patch : patches_) {
      auto it = stateIndex_.find(patch.id);
      if (patch.step != k || it == stateIndex_.end()) continue;
      vm::TraceStep::Value& v = state_[it->second];
      for (size_t c = 0; c < patch.words.size(); ++c) {
        size_t at = v.stride ? c * v.stride + size_t(patch.lane) : c;
        if (at < v.words.size()) v.words[at] = patch.words[c];
      }
    }
  }
  stateAt_ = target;
  // In scope: the current function's parameters and locals, then module-scope values.
  const vm::Program& p = program();
  const vm::TraceStep& st = *steps_[i];
  int fn = st.callStack.empty() ? p.entryFunction() : st.callStack.back();
  const auto& params = p.functions()[size_t(fn)].parameters;
  std::vector<const vm::TraceStep::Value*> locals, globals;
  for (const auto& v : state_) {
    bool param = std::find(params.begin(), params.end(), v.id) != params.end();
    int var = p.variableById(v.id);
    if (param) out.push_back(&v);
    else if (var >= 0 && p.variables()[size_t(var)].function == fn) locals.push_back(&v);
    else if (var >= 0 && p.variables()[size_t(var)].function < 0) globals.push_back(&v);
  }
  out.insert(out.end(), locals.begin(), locals.end());
  out.insert(out.end(), globals.begin(), globals.end());
  return out;
}

int Session::mapLine(const std::string& opFile, int opLine, std::string* file) const {
  const Unit* u = nullptr;
  for (const Unit& c : units_)
    if (c.opFile == opFile) u = &c;
  if (!u && !units_.empty()) {
    // A generated source, or a name the compiler rewrote: the first unit stands for the stage.
    u = &units_[0];
    for (const Unit& c : units_)
      if (!c.opFile.empty() && opFile.find(c.opFile) != std::string::npos) u = &c;
  }
  if (!u) {
    *file = opFile;
    return opLine;
  }
  *file = u->display;
  int line = opLine + u->offset;
  return line > 0 ? line : 0;
}

UserLocation Session::location(size_t i) const {
  UserLocation loc;
  if (i >= steps_.size()) return loc;
  const vm::SourceLocation& sl = steps_[i]->location;
  loc.line = mapLine(sl.file, int(sl.line), &loc.file);
  auto lines = sourceLines(loc.file, loc.line, loc.line);
  if (!lines.empty()) loc.text = lines[0].second;
  return loc;
}

std::vector<std::pair<int, std::string>> Session::sourceLines(const std::string& file, int first, int last) const {
  const std::vector<std::string>* lines = nullptr;
  if (file == path()) lines = &fileLines_;
  for (const Unit& u : units_)
    if (u.display == file && !u.lines.empty()) lines = &u.lines;
  std::vector<std::pair<int, std::string>> out;
  if (!lines) return out;
  if (first < 1) first = 1;
  if (last > int(lines->size())) last = int(lines->size());
  for (int l = first; l <= last; ++l) out.emplace_back(l, (*lines)[size_t(l - 1)]);
  return out;
}

std::vector<uint8_t> Session::renderFrame(std::string* error) const {
  Replayed run;
  if (!source_.replay(nullptr, target_, true, &run, error)) return {};
  return std::move(run.frame);
}

int Session::functionAt(size_t i) const {
  if (i >= steps_.size() || steps_[i]->callStack.empty()) return program().entryFunction();
  return steps_[i]->callStack.back();
}

bool Session::lineRuns(int line) const {
  for (size_t i = 0; i < steps_.size(); ++i)
    if (location(i).line == line) return true;
  return false;
}

int Session::frameCount() const {
  if (!started_ || finished_ || steps_.empty()) return 0;
  return depth(pos_);
}

size_t Session::frameStep(int frame) const {
  // The frame at depth d is where the latest step at that depth was (for a caller: the call).
  size_t p = pos_;
  int d = depth(p) - frame;
  size_t j = p;
  while (j > 0 && depth(j) != d) --j;
  return j;
}

bool Session::selectFrame(int frame) {
  if (frame < 0 || frame >= frameCount()) return false;
  frame_sel_ = frame;
  return true;
}

size_t Session::here() const {
  // Once the invocation has finished, values are those it ended with.
  if (finished_ && hasFinalState()) return steps_.size();
  if (!started_ || finished_) return pos_;
  return frameStep(frame_sel_);
}

std::string Session::functionName(int fn) const {
  const auto& fns = program().functions();
  if (fn < 0 || size_t(fn) >= fns.size()) return "??";
  return fns[size_t(fn)].name.empty() ? "function" + std::to_string(fn) : fns[size_t(fn)].name;
}

bool Session::hasFunction(const std::string& name) const {
  for (size_t f = 0; f < program().functions().size(); ++f)
    if (functionName(int(f)) == name) return true;
  return false;
}

static std::string rgba(const float* c) {
  std::ostringstream o;
  o << "vec4(" << c[0] << ", " << c[1] << ", " << c[2] << ", " << c[3] << ")";
  return o.str();
}

std::string Session::summary() const {
  std::ostringstream o;
  if (fragment()) {
    o << "draw " << outcome_.draw << ", fragment shader at pixel (" << target_.x << ", " << target_.y << "), lane "
      << lane_ << " of its quad: ";
    if (outcome_.scissored) o << "outside the scissor rectangle (shader output " << rgba(outcome_.fragmentColor) << ", nothing written)";
    else if (outcome_.discarded) o << "discarded";
    else if (outcome_.alphaFailed) o << "failed the alpha test (alpha " << outcome_.fragmentColor[3] << ")";
    else if (outcome_.stencilFailed) o << "failed the stencil test";
    else if (outcome_.depthFailed) o << "failed the depth test (depth " << outcome_.fragmentDepth << ")";
    else o << "wrote " << rgba(outcome_.after) << " (shader output " << rgba(outcome_.fragmentColor) << ")";
  } else {
    o << "draw " << outcome_.draw << ", vertex shader for vertex " << target_.vertex << " (lane " << lane_ << ")";
    if (outcome_.vertexPosition.size() == 4) o << ": gl_Position = " << rgba(outcome_.vertexPosition.data());
  }
  return o.str();
}

}  // namespace vgpu::debugger
