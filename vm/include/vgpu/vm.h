// vgpu VM: a wide SPIR-V interpreter for the vertex and fragment stages.
//
// A Program is decoded once from validated SPIR-V (immutable, shareable across
// threads). An Executor (one per thread) runs batches of kLanes invocations of
// it: one handler call processes all lanes, control flow keeps an active-lane
// mask. Inputs, outputs and uniforms are bound as pointers to flat 32-bit words
// in the flattened layout (see below); textures go through Environment.
//
// Flattened layout (shared with frontend::Uniform::scalarOffset): a variable's
// value is a sequence of 32-bit scalars, arrays element by element, structs
// member by member, matrices column by column, vectors component by component;
// a bool is one scalar 0/1, a sampler one int scalar (its texture unit).
// Per-lane data is component-major: scalar s of lane l is data[s * kLanes + l].
//
// Defined behaviour where GLSL leaves it open:
// - a dynamic index out of range is clamped to the object's last (or first) element,
//   for reads and writes alike, so no access leaves the object;
// - integer x / 0 == 0 and x % 0 == x (signed and unsigned); INT_MIN / -1 == INT_MIN;
// - shift counts are taken modulo 32; float->int conversion saturates, NaN -> 0;
// - lanes that are inactive in a block keep their values (every write is masked).
//
// Errors: nothing here throws, and no input makes a handler fail.
// - Program::load returns a LoadResult: every capability, opcode or feature without a
//   handler is listed in `unsupported` and `error` is "unsupported: OpX[, ...]" (never
//   skipped silently); otherwise the first malformed-input error is
//   "[file:line: ]error: OpName: what is wrong" (the source line when the module has
//   one, the SPIR-V instruction being decoded or lowered).
// - Executor::run returns RunResult{ok = false, error = "file:line: error: ..."} when a
//   batch is aborted (the instruction budget, or "stopped by the debugger"); the
//   lanes' outputs are then unspecified.
// - Out-of-range indices, division by zero and the like are defined behaviour (below),
//   not errors.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "vgpu/types.h"

namespace vgpu::vm {

inline constexpr int kLanes = 64;  // lanes per batch; fragment lanes are whole 2x2 quads
using LaneMask = uint64_t;         // bit l = lane l
inline constexpr LaneMask kAllLanes = ~LaneMask(0);

using Stage = vgpu::Stage;

enum class ScalarKind : uint8_t { Float, Int, UInt, Bool };

enum class ImageDim : uint8_t { Dim1D, Dim2D, Dim3D, Cube, Rect, Buffer };

// SPIR-V BuiltIn enumerants the runtime binds (values are SPIR-V's).
enum class BuiltIn : int32_t {
  None = -1, Position = 0, PointSize = 1, ClipDistance = 3, VertexId = 5, InstanceId = 6,
  FragCoord = 15, PointCoord = 16, FrontFacing = 17, FragDepth = 22, HelperInvocation = 23,
  VertexIndex = 42, InstanceIndex = 43,
};

// A SPIR-V type as the debugger prints it. Indices refer to Program::types().
struct TypeInfo {
  enum class Kind : uint8_t {
    Void, Bool, Int, UInt, Float, Vector, Matrix, Array, Struct, Pointer,
    Image, Sampler, SampledImage, Function,
  };
  Kind kind = Kind::Void;
  uint32_t id = 0;        // SPIR-V result id
  uint32_t element = 0;   // Vector: component type, Matrix: column type, Array: element, Pointer: pointee
  uint32_t count = 0;     // Vector: components, Matrix: columns, Array: length
  std::vector<uint32_t> members;         // Struct member types
  std::vector<std::string> memberNames;  // Struct member names (OpMemberName), "" when absent
  std::string name;                      // OpName (struct names), "" when absent
  uint32_t scalars = 0;                  // flattened 32-bit scalar count
  // Image / SampledImage
  ImageDim dim = ImageDim::Dim2D;
  bool depth = false, arrayed = false, multisampled = false;
  ScalarKind sampled = ScalarKind::Float;
};

enum class Storage : uint8_t { Input, Output, Uniform, Private, Function };

// A module-scope or function-scope variable.
struct Variable {
  std::string name;        // OpName, "" when absent
  uint32_t id = 0;         // SPIR-V result id
  Storage storage = Storage::Private;
  BuiltIn builtIn = BuiltIn::None;  // BuiltIn decoration (raw SPIR-V value if not in the enum)
  int location = -1;       // Location decoration, -1 when absent
  bool flat = false, noPerspective = false, centroid = false;
  uint32_t type = 0;       // the pointee type (index into Program::types())
  uint32_t scalars = 0;    // flattened scalar count
  std::vector<ScalarKind> kinds;  // per flattened scalar
  int function = -1;       // Function storage: index into Program::functions()
};

struct FunctionInfo {
  std::string name;  // OpName with glslang's "(" signature suffix removed, "" when absent
  uint32_t id = 0;
  std::vector<uint32_t> parameters;  // OpFunctionParameter ids
};

struct SourceLocation {
  std::string file;  // from OpLine's OpString ("" when unknown)
  uint32_t line = 0, column = 0;
};

struct LoadResult;

// Which build of the VM's handlers a program runs. Both compute the same bits (the
// differential test in tests/vm checks it over the piglit corpus).
enum class Isa : uint8_t {
  Auto,      // the widest build the CPU runs, unless the environment sets VGPU_ISA=baseline|avx2|avx512
  Baseline,  // x86-64 (SSE2): the reference
  Avx2,      // the same handlers compiled for AVX2 (no FMA); Baseline on CPUs without it
  Avx512,    // ... for AVX-512 (F, VL, BW, DQ) with 512-bit vectors (no FMA); Avx2 on CPUs without it
};

struct LoadOptions {
  // Run SPIRV-Tools' validator (OpenGL 4.5 environment) first; the decoder relies on a
  // valid module. Only skip it for modules validated already (frontend::compile output).
  bool validate = true;
  Isa isa = Isa::Auto;
  // Inside a block, a load of a variable reuses the register of the value last stored to (or
  // loaded from) it. A debugger that writes variables between instructions (DebugView::write)
  // needs every load to read the variable: false.
  bool forwardLoads = true;
  // A run without a debug hook starts the entry function with a straight-line trace of its
  // lane-uniform start: the blocks its loops with constant trip counts and its branches on
  // constants run, one after the other, with their loop counters folded. false: every block
  // goes through the scheduler (the trace computes the same bits; tests compare the two).
  bool traceUniformFlow = true;
};

// A decoded module. Immutable after load; share it between threads freely.
class Program {
 public:
  // Decodes one entry point (the first Vertex or Fragment one). Every opcode and
  // capability without a handler is reported ("unsupported: OpImageGather"), never skipped.
  static LoadResult load(std::span<const uint32_t> spirv, const LoadOptions& options = {});

  Stage stage() const;
  const std::vector<Variable>& variables() const;  // module-scope ones in module order, then Function ones
  const std::vector<TypeInfo>& types() const;
  const std::vector<FunctionInfo>& functions() const;  // [entryFunction()] is main
  int entryFunction() const;
  // Index into variables() of the variable with this OpName / BuiltIn / id, -1 when absent.
  int findVariable(std::string_view name, Storage storage) const;
  int findBuiltIn(BuiltIn b) const;
  int variableById(uint32_t id) const;
  bool writesDepth() const;   // an OpStore to FragDepth exists
  bool usesDiscard() const;   // an OpKill exists
  // Reads no Input variable and no image: every lane of a run computes the same values, and
  // every run with the same uniforms the same ones.
  bool laneInvariant() const;
  Isa isa() const;            // the handler build it runs (never Auto)
  // Name of an id from OpName ("" when absent); the name glslang gives a type, variable, function, or value.
  const std::string& name(uint32_t id) const;
  uint32_t idBound() const;
  // The type (index into types()) of an id's value, or ~0u for ids without one.
  uint32_t typeOf(uint32_t id) const;

  struct Impl;
  const Impl& impl() const { return *impl_; }
  explicit Program(std::unique_ptr<Impl> impl);
  ~Program();

 private:
  std::unique_ptr<Impl> impl_;
};

struct LoadResult {
  std::shared_ptr<const Program> program;  // null on failure
  std::string error;                       // first error, "unsupported: OpX" / "error: ..."
  std::vector<std::string> unsupported;    // every unsupported opcode / capability name, unique
  bool ok() const { return program != nullptr; }
};

// ---- Textures ---------------------------------------------------------------

enum class TexOp : uint8_t {
  Sample,      // implicit LOD: dPdx/dPdy are the coordinate derivatives within each quad
  SampleBias,  // implicit LOD + lod[] as bias
  SampleLod,   // explicit LOD lod[]
  SampleGrad,  // explicit gradients dPdx/dPdy
  Fetch,       // texelFetch: icoord[], ilod[] (null = level 0)
  QuerySize,   // textureSize: ilod[] level; result ints (width, height, depth or layers)
  QueryLod,    // textureQueryLod: dPdx/dPdy given; result.x = level used, .y = computed lambda
  QueryLevels, // textureQueryLevels: result.x int
};

// One texture operation over a batch, all arrays SoA component-major (a[c*kLanes + lane]).
// Proj variants arrive projected: coord[i] /= q for every coordinate component and
// dref /= q; derivatives are then those of the projected coordinates.
// Vertex-stage implicit-LOD sampling arrives as SampleLod with lod 0 (there are no quads).
struct TextureRequest {
  TexOp op = TexOp::Sample;
  ImageDim dim = ImageDim::Dim2D;
  bool arrayed = false;
  bool shadow = false;
  ScalarKind resultKind = ScalarKind::Float;  // Float, Int or UInt texel results
  LaneMask mask = 0;                          // lanes to compute; others may be left alone
  const int32_t* unit = nullptr;              // [kLanes] texture unit (the sampler uniform's value)
  int coordComponents = 0;                    // including the array layer
  const float* coord = nullptr;               // [coordComponents*kLanes] (sampling ops)
  const int32_t* icoord = nullptr;            // [coordComponents*kLanes] (Fetch)
  int derivComponents = 0;                    // components of dPdx/dPdy (no array layer)
  const float* dPdx = nullptr;                // Sample, SampleBias, SampleGrad, QueryLod
  const float* dPdy = nullptr;
  bool quadDerivatives = false;               // dPdx and dPdy are the same in the 4 lanes of each quad
  const float* lod = nullptr;                 // [kLanes] SampleLod: lod; SampleBias: bias
  const int32_t* ilod = nullptr;              // [kLanes] Fetch / QuerySize level, null = 0
  const float* dref = nullptr;                // [kLanes] shadow reference, null unless shadow
  int offsetComponents = 0;
  const int32_t* offset = nullptr;            // [offsetComponents*kLanes] texel offset or null
  uint32_t* result = nullptr;                 // [4*kLanes] words: float bits or ints
};

// What the VM needs from the outside world. builtins/ implements real sampling.
class Environment {
 public:
  virtual ~Environment() = default;
  virtual void texture(const TextureRequest& request) = 0;
};

// ---- Debugging --------------------------------------------------------------

// A value as stored: scalar s of lane l is words[s*stride + l] (per-lane) or words[s] (uniform).
struct ValueRef {
  const uint32_t* words = nullptr;  // null: no value (an id without storage)
  uint32_t stride = 0;              // kLanes for per-lane values, 0 for lane-uniform ones (uniforms)
  uint32_t type = ~0u;              // index into Program::types()
  uint32_t scalars = 0;
  explicit operator bool() const { return words != nullptr; }
  uint32_t at(uint32_t scalar, int lane) const { return stride ? words[scalar * stride + uint32_t(lane)] : words[scalar]; }
};

struct NamedValue {
  std::string name;  // source name
  uint32_t id = 0;   // the variable's or value's SPIR-V id
  ValueRef value;
};

// The state the hook sees; valid only during the callback.
class DebugView {
 public:
  virtual ~DebugView() = default;
  virtual const Program& program() const = 0;
  virtual const SourceLocation& location() const = 0;     // innermost OpLine / DebugLine
  virtual std::span<const int> callStack() const = 0;     // function indices, outermost (main) first
  virtual LaneMask activeMask() const = 0;
  virtual uint32_t opcode() const = 0;                    // SPIR-V opcode about to run
  virtual uint32_t resultId() const = 0;                  // its result id, 0 when none
  virtual ValueRef value(uint32_t id) const = 0;          // SSA value, constant or variable contents
  // Lookup by source name: locals/parameters of the current function first, then globals.
  virtual ValueRef lookup(std::string_view name) const = 0;
  virtual std::vector<NamedValue> visible() const = 0;    // every named value in scope
  // The debugger's `set var`: replaces lane `lane`'s flattened scalars of a per-lane value (a
  // variable, or what a parameter points at) before the instruction runs. False for lane-uniform
  // values (uniforms), ids without storage, or a scalar count that is not the value's.
  virtual bool write(uint32_t id, int lane, std::span<const uint32_t> scalars) const = 0;
};

class DebugHook {
 public:
  virtual ~DebugHook() = default;
  // Called before every instruction (and block terminator) that runs.
  // Return false to abort the batch ("stopped by the debugger").
  virtual bool onInstruction(const DebugView& view) = 0;
};

// ---- Execution --------------------------------------------------------------

struct RunResult {
  bool ok = true;
  std::string error;       // "file:line: error: instruction budget exceeded" ...
  LaneMask killed = 0;     // lanes that executed OpKill (helpers excluded)
};

// Runs a Program over batches. Not thread-safe: one per thread. Bindings persist
// across runs; rebinding is a pointer store.
class Executor {
 public:
  explicit Executor(std::shared_ptr<const Program> program);
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  const Program& program() const;

  // Per-lane data, component-major (data[s*kLanes + lane]) with variables()[var].scalars
  // scalars. An unbound Input reads zeros; an unbound Output is written to scratch.
  void bindInput(int var, const void* data);
  void bindOutput(int var, void* data);
  // Lane-uniform flat words; count scalars are read, missing ones read as 0.
  void bindUniform(int var, const void* words, uint32_t count);
  // Reads an Output's (or any per-lane variable's) current contents (after run()). A run
  // without a debug hook skips the stores to Function variables that the shader never reads
  // back (no load names them, no call takes their address): such a local then keeps what it
  // held before; a run with a hook makes every store.
  ValueRef variableValue(int var) const;

  void setEnvironment(Environment* env);

  // Instruction budget: counts lane-instructions (instructions x kLanes, whatever lanes are
  // active: the work done) across runs until resetBudget(). Exceeding it aborts the batch with
  // an error naming the line.
  void setBudget(uint64_t limit);
  void resetBudget();
  uint64_t budgetUsed() const;
  // Counts `cost` lane-instructions as used, as a run that cost as much would; false, and
  // nothing counted, when that passes the budget (the run itself then reports where).
  bool charge(uint64_t cost);

  // Runs main() on the lanes in `active`; `helper` (a subset) marks lanes that run for
  // derivatives only. Fragment batches must hold whole quads (lanes 4k..4k+3 are
  // (x,y),(x+1,y),(x,y+1),(x+1,y+1)). With a hook, every instruction calls it.
  RunResult run(LaneMask active, LaneMask helper = 0, DebugHook* hook = nullptr);

  struct State;

 private:
  std::unique_ptr<State> state_;
};

// Debugger support: records one step per executed source line change (or call
// depth / active mask change). Each step stores only the named values that changed
// since the previous step; stateAt() rebuilds the full state, which gives the
// debugger step/next/finish and reverse stepping over a finished batch.
struct TraceStep {
  SourceLocation location;
  std::vector<int> callStack;
  LaneMask active = 0;
  struct Value {
    std::string name;
    uint32_t id = 0;
    uint32_t type = ~0u;
    uint32_t stride = 0;          // kLanes (per-lane) or 0 (uniform)
    std::vector<uint32_t> words;  // scalars * (stride ? kLanes : 1)
    ValueRef ref() const { return {words.data(), stride, type, uint32_t(words.size() / (stride ? stride : 1))}; }
  };
  std::vector<Value> changed;  // values that differ from the previous step (all of them at step 0)
};

class TraceRecorder : public DebugHook {
 public:
  explicit TraceRecorder(size_t maxSteps = 100000) : maxSteps_(maxSteps) {}
  bool onInstruction(const DebugView& view) override;
  const std::vector<TraceStep>& steps() const { return steps_; }
  bool truncated() const { return truncated_; }
  // Every value recorded up to and including `step` (latest contents), keyed by id.
  std::vector<TraceStep::Value> stateAt(size_t step) const;

 private:
  size_t maxSteps_;
  bool truncated_ = false;
  std::vector<TraceStep> steps_;
  std::vector<std::vector<uint32_t>> last_;  // by id: words at the last recorded step
};

// The lowered bytecode as text: each function's blocks with one VM instruction per
// line (handler name, operands, source line, the SPIR-V instruction it came from) and
// each block's terminator. Handlers are listed in vm/src/handlers.def.
std::string formatBytecode(const Program& program);
// The entry function's straight-line trace (LoadOptions::traceUniformFlow) as text, in the
// same form: what a run without a debug hook executes before the scheduler takes over.
std::string formatTrace(const Program& program);

// Formats a value of a lane as GLSL-ish text: "vec3(1, 0.5, 0)", "{pos = vec4(...), ...}".
std::string formatValue(const Program& program, const ValueRef& value, int lane);

}  // namespace vgpu::vm
