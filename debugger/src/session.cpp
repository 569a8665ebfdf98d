// Opening a session (running the test with the target invocation recorded) and mapping the
// recorded steps back to the lines of the shader_test file.
#include "session.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_map>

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
// pixel, so the frame costs almost nothing) and keeps the trace of the draw being debugged, with
// (a pixel) the vertex invocations of the fragment's primitive.
class DrawRecorder : public DebugObserver {
 public:
  DrawRecorder(const DebugTarget& target, int wantDraw, const std::vector<Patch>& patches)
      : target_(target), want_(wantDraw), patches_(patches) {}

  vm::DebugHook* beginDraw(int draw, const DebugStage& vertex, const DebugStage& fragment) override {
    current_.reset();
    currentVertices_.clear();
    if (want_ && draw != want_) return nullptr;
    const DebugStage& s = target_.kind == DebugTarget::Kind::Pixel ? fragment : vertex;
    if (!s.program) return nullptr;
    current_ = std::make_shared<InvocationRecorder>(patches_);
    currentStage_ = s;
    currentVertexStage_ = vertex;
    return current_.get();
  }

  vm::DebugHook* beginPrimitiveVertex(int, const DebugOutcome::PrimitiveVertex&) override {
    if (!current_ || !currentVertexStage_.program) return nullptr;
    currentVertices_.push_back(std::make_shared<InvocationRecorder>());
    return currentVertices_.back().get();
  }

  void endDraw(const DebugOutcome& o) override {
    ++draws_;
    bool hit = target_.kind == DebugTarget::Kind::Pixel ? o.covered : o.vertexLane >= 0;  // (a position of the draw's sequence)
    if (hit) ++hits_;
    if (hit && current_ && (!want_ || o.draw == want_)) {
      best_ = current_;
      stage_ = currentStage_;
      vertexStage_ = currentVertexStage_;
      vertices_ = currentVertices_;
      outcome_ = o;
    }
    if (o.draw == want_) wantSeen_ = true, wantHit_ = hit;
    current_.reset();
    currentVertices_.clear();
  }

  DebugTarget target_;
  int want_ = 0;
  std::vector<Patch> patches_;
  int draws_ = 0, hits_ = 0;
  bool wantSeen_ = false, wantHit_ = false;
  std::shared_ptr<InvocationRecorder> current_, best_;
  std::vector<std::shared_ptr<InvocationRecorder>> currentVertices_, vertices_;  // per corner
  DebugStage currentStage_, stage_, currentVertexStage_, vertexStage_;
  DebugOutcome outcome_;
};

// The lines of a SPIR-V module's OpLine instructions inside function bodies (what runs), by
// OpString name.
std::set<std::pair<std::string, int>> opLines(const std::vector<uint32_t>& spirv) {
  std::set<std::pair<std::string, int>> out;
  std::unordered_map<uint32_t, std::string> strings;
  bool inBody = false;
  for (size_t i = 5; i < spirv.size();) {
    const uint32_t n = spirv[i] >> 16, op = spirv[i] & 0xFFFF;
    if (n == 0 || i + n > spirv.size()) break;
    if (op == 248 /*OpLabel*/) inBody = true;
    if (op == 56 /*OpFunctionEnd*/) inBody = false;
    if (op == 7 /*OpString*/ && n >= 3) {
      const char* c = reinterpret_cast<const char*>(&spirv[i + 2]);
      strings[spirv[i + 1]] = std::string(c, strnlen(c, size_t(n - 2) * 4));
    } else if (op == 8 /*OpLine*/ && n >= 4 && inBody) {
      out.emplace(strings[spirv[i + 1]], int(spirv[i + 2]));
    }
    i += n;
  }
  return out;
}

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
  outcome_ = rec.outcome_;

  // Source sections of the file.
  sections_.clear();
  for (const auto& sec : source_.sections)
    if (!sec.passthrough) sections_.push_back({sec.vertex, sec.firstLine + 1, sec.firstLine + countLines(sec.source)});

  // The threads: the primitive's vertices (a pixel), then the debugged invocation.
  threads_.clear();
  auto add = [&](bool vertex, const DebugStage& stage, std::shared_ptr<InvocationRecorder> recorder, int lane) {
    auto inv = std::make_unique<Invocation>();
    inv->vertex = vertex;
    inv->stage = stage;
    inv->recorder = std::move(recorder);
    inv->lane = lane;
    inv->truncated = inv->recorder->trace.truncated();
    for (const auto& f : inv->recorder->finals)
      if (f.lanes >> lane & 1) inv->final = f.values;
    mapSources(*inv);
    // The steps the lane takes part in, one per arrival at a line.
    const auto& recorded = inv->recorder->trace.steps();
    for (size_t k = 0; k < recorded.size(); ++k) {
      const vm::TraceStep& st = recorded[k];
      if (!(st.active >> lane & 1)) continue;
      if (!inv->steps.empty()) {
        const vm::TraceStep& last = *inv->steps.back();
        if (last.location.line == st.location.line && last.location.file == st.location.file &&
            last.callStack == st.callStack)
          continue;
      }
      inv->steps.push_back(&st);
      inv->recIndex.push_back(k);
    }
    threads_.push_back(std::move(inv));
    return threads_.back().get();
  };
  if (target.kind == DebugTarget::Kind::Pixel && rec.vertices_.size() == outcome_.primitive.size())
    for (size_t c = 0; c < rec.vertices_.size(); ++c) {
      Invocation* inv = add(true, rec.vertexStage_, rec.vertices_[c], outcome_.primitive[c].lane);
      inv->corner = int(c);
      inv->primitiveVertex = outcome_.primitive[c];
    }
  // A vertex's lane is its slot among the vertices the draw shades (an indexed draw shades each
  // index once), which the device reports.
  int lane = target.kind == DebugTarget::Kind::Pixel ? (target.y & 1) * 2 + (target.x & 1)
             : outcome_.vertexLane >= 0               ? outcome_.vertexLane
                                                      : target.vertex % vm::kLanes;
  add(target.kind == DebugTarget::Kind::Vertex, rec.stage_, rec.best_, lane);
  run_ = int(threads_.size()) - 1;
  select(run_);
  return true;
}

void Session::mapSources(Invocation& inv) {
  // Source units: what the device compiled for this stage, matched to the file's sections.
  const std::string& path = source_.path;
  std::vector<const SourceSection*> sections;
  for (const auto& sec : source_.sections)
    if (sec.vertex == inv.vertex) sections.push_back(&sec);
  if (inv.stage.fixedFunction || !inv.stage.shader) {
    SourceUnit u;
    u.display = std::string("fixed-function ") + (inv.vertex ? "vertex" : "fragment") + " shader";
    u.lines = splitLines(inv.stage.generatedSource);
    inv.units.push_back(u);
  } else {
    const auto& sources = inv.stage.shader->sources;
    for (size_t i = 0; i < sources.size(); ++i) {
      SourceUnit u;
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
      inv.units.push_back(u);
    }
  }
  if (inv.stage.shader)
    for (const auto& [file, line] : opLines(inv.stage.shader->spirv)) {
      std::string display;
      int l = mapLine(inv, file, line, &display);
      inv.codeLines.emplace(display, l);
    }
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
  if (i == t_->steps.size() && !t_->final.empty()) {
    for (const auto& v : t_->final) out.push_back(&v);
    return out;
  }
  if (i >= t_->steps.size()) return out;
  size_t target = t_->recIndex[i];
  const auto& rec = t_->recorder->trace.steps();
  size_t from = 0;
  if (t_->stateAt != ~size_t(0) && t_->stateAt <= target) {
    from = t_->stateAt + 1;
  } else {
    t_->state.clear();
    t_->stateIndex.clear();
  }
  for (size_t k = from; k <= target; ++k) {
    for (const vm::TraceStep::Value& v : recordedValues(rec[k])) {
      auto it = t_->stateIndex.find(v.id);
      if (it == t_->stateIndex.end()) {
        t_->stateIndex[v.id] = t_->state.size();
        t_->state.push_back(v);
      } else {
        t_->state[it->second] = v;
      }
    }
    // A patch was written after its step was recorded: the step shows the new value.
    for (const Patch& patch : patches_) {
      if (t_ != threads_.back().get()) break;  // (patches are the debugged thread's)
      auto it = t_->stateIndex.find(patch.id);
      if (patch.step != k || it == t_->stateIndex.end()) continue;
      vm::TraceStep::Value& v = t_->state[it->second];
      for (size_t c = 0; c < patch.words.size(); ++c) {
        size_t at = v.stride ? c * v.stride + size_t(patch.lane) : c;
        if (at < v.words.size()) v.words[at] = patch.words[c];
      }
    }
  }
  t_->stateAt = target;
  // In scope: the current function's parameters and locals, then module-scope values.
  const vm::Program& p = program();
  const vm::TraceStep& st = *t_->steps[i];
  int fn = st.callStack.empty() ? p.entryFunction() : st.callStack.back();
  const auto& params = p.functions()[size_t(fn)].parameters;
  std::vector<const vm::TraceStep::Value*> locals, globals;
  for (const auto& v : t_->state) {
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

int Session::mapLine(const Invocation& inv, const std::string& opFile, int opLine, std::string* file) const {
  const SourceUnit* u = nullptr;
  for (const SourceUnit& c : inv.units)
    if (c.opFile == opFile) u = &c;
  if (!u && !inv.units.empty()) {
    // A generated source, or a name the compiler rewrote: the first unit stands for the stage.
    u = &inv.units[0];
    for (const SourceUnit& c : inv.units)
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

UserLocation Session::location(const Invocation& inv, size_t i) const {
  UserLocation loc;
  if (i >= inv.steps.size()) return loc;
  const vm::SourceLocation& sl = inv.steps[i]->location;
  loc.line = mapLine(inv, sl.file, int(sl.line), &loc.file);
  auto lines = sourceLines(loc.file, loc.line, loc.line);
  if (!lines.empty()) loc.text = lines[0].second;
  return loc;
}

std::vector<std::pair<int, std::string>> Session::sourceLines(const std::string& file, int first, int last) const {
  const std::vector<std::string>* lines = nullptr;
  if (file == path()) lines = &fileLines_;
  for (const auto& inv : threads_)
    for (const SourceUnit& u : inv->units)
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
  if (i >= t_->steps.size() || t_->steps[i]->callStack.empty()) return program().entryFunction();
  return t_->steps[i]->callStack.back();
}

bool Session::lineRuns(int line) const {
  for (size_t i = 0; i < t_->steps.size(); ++i)
    if (location(i).line == line) return true;
  return false;
}

bool Session::enterNextThread() {
  if (run_ + 1 >= threadCount()) return false;
  Invocation& done = *threads_[size_t(run_)];
  done.started = true;
  done.finished = true;
  select(++run_);
  t_->started = false;
  t_->finished = false;
  t_->pos = 0;
  return true;
}

bool Session::enterPreviousThread() {
  if (run_ == 0) return false;
  Invocation& left = *threads_[size_t(run_)];
  left.started = false;
  left.finished = false;
  left.pos = 0;
  select(--run_);
  t_->started = true;
  t_->finished = t_->steps.empty();
  t_->pos = t_->steps.empty() ? 0 : t_->steps.size() - 1;
  return true;
}

int Session::frameCount() const {
  if (!t_->started || t_->finished || t_->steps.empty()) return 0;
  return depth(t_->pos);
}

size_t Session::frameStep(int frame) const {
  // The frame at depth d is where the latest step at that depth was (for a caller: the call).
  size_t p = t_->pos;
  int d = depth(p) - frame;
  size_t j = p;
  while (j > 0 && depth(j) != d) --j;
  return j;
}

bool Session::selectFrame(int frame) {
  if (frame < 0 || frame >= frameCount()) return false;
  t_->frameSel = frame;
  return true;
}

size_t Session::here() const {
  // Once the invocation has finished, values are those it ended with.
  if (t_->finished && hasFinalState()) return t_->steps.size();
  if (!t_->started || t_->finished) return t_->pos;
  return frameStep(t_->frameSel);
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

std::string Session::threadName(int t) const {
  const Invocation& inv = *threads_[size_t(t)];
  if (inv.corner >= 0) {
    static const char* kinds[] = {"", "point", "line", "triangle", "quad"};
    size_t n = outcome_.primitive.size();
    return "vertex " + std::to_string(inv.primitiveVertex.vertex) + " (index " + std::to_string(inv.primitiveVertex.index) +
           ") of the " + (n < 5 ? kinds[n] : "primitive");
  }
  if (!inv.vertex) return "fragment at pixel (" + std::to_string(target_.x) + ", " + std::to_string(target_.y) + ")";
  return "vertex " + std::to_string(target_.vertex);
}

std::string Session::laneVertex(int lane) const {
  if (t_->corner >= 0)
    return lane == t_->lane ? "vertex " + std::to_string(t_->primitiveVertex.vertex) + " (index " +
                                  std::to_string(t_->primitiveVertex.index) + ")"
                            : "";
  for (const DebugOutcome::PrimitiveVertex& v : outcome_.batch)
    if (v.lane == lane) {
      const int position = lane == t_->lane ? target_.vertex : v.vertex;
      return "vertex " + std::to_string(position) +
             (outcome_.state.indexed ? " (index " + std::to_string(v.index) + ")" : "");
    }
  return "";
}

bool Session::selectThread(int t) {
  if (t < 0 || t >= threadCount()) return false;
  select(t);
  return true;
}

bool Session::hasStage(bool vertex) const {
  for (const auto& inv : threads_)
    if (inv->vertex == vertex) return true;
  return false;
}

std::string Session::summary() const {
  std::ostringstream o;
  if (t_->corner >= 0) {
    const DebugOutcome::PrimitiveVertex& v = t_->primitiveVertex;
    o << "draw " << outcome_.draw << ", vertex shader for vertex " << v.vertex << " (index " << v.index << ", lane "
      << t_->lane << "), thread " << sel_ + 1 << " of the " << outcome_.primitive.size()
      << " vertices of the primitive that made pixel (" << target_.x << ", " << target_.y
      << "): gl_Position = " << rgba(v.position);
  } else if (fragment()) {
    o << "draw " << outcome_.draw << ", fragment shader at pixel (" << target_.x << ", " << target_.y << "), lane "
      << t_->lane << " of its quad: ";
    if (outcome_.scissored) o << "outside the scissor rectangle (shader output " << rgba(outcome_.fragmentColor) << ", nothing written)";
    else if (outcome_.discarded) o << "discarded";
    else if (outcome_.alphaFailed) o << "failed the alpha test (alpha " << outcome_.fragmentColor[3] << ")";
    else if (outcome_.stencilFailed) o << "failed the stencil test";
    else if (outcome_.depthFailed) o << "failed the depth test (depth " << outcome_.fragmentDepth << ")";
    else o << "wrote " << rgba(outcome_.after) << " (shader output " << rgba(outcome_.fragmentColor) << ")";
  } else {
    o << "draw " << outcome_.draw << ", vertex shader for vertex " << target_.vertex << " (lane " << t_->lane << ")";
    if (outcome_.vertexPosition.size() == 4) o << ": gl_Position = " << rgba(outcome_.vertexPosition.data());
  }
  return o.str();
}

}  // namespace vgpu::debugger
