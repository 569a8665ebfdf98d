// Internal representation shared by the loader, the handlers and the executor.
#pragma once

#include <algorithm>
#include <bit>
#include <type_traits>
#include <cstdint>
#include <cstring>
#include <functional>
#include <map>
#include <tuple>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <xmmintrin.h>

#include "handlers.h"
#include "vgpu/vm.h"

namespace vgpu::vm {

constexpr uint32_t W = kLanes;
constexpr uint32_t kNone = ~0u;

// One decoded instruction. d/a/b/c are register word offsets (slot * W) unless
// its handler's row in handlers.def says otherwise; n is the component count the
// handler loops over.
struct Insn {
  Handler fn = nullptr;  // kDispatch[op]; null: a call (executed by the interpreter loop itself)
  uint32_t d = 0, a = 0, b = 0, c = 0;
  uint32_t n = 0;
  uint32_t aux = 0;      // index into Module::aux for operand lists
  uint32_t src = 0;      // index into Module::srcs
  HandlerId op = HandlerId::None;
};

// Denormal floats are flushed to zero while shaders run, as GPUs and Mesa's
// llvmpipe do (GLSL allows it; piglit's underflow tests expect it). The
// caller's floating-point mode is restored afterwards.
class FlushDenormals {
 public:
  FlushDenormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040); }  // FTZ | DAZ
  ~FlushDenormals() { _mm_setcsr(saved_); }
  FlushDenormals(const FlushDenormals&) = delete;
  FlushDenormals& operator=(const FlushDenormals&) = delete;

 private:
  unsigned saved_;
};

// Debug information of a decoded instruction.
struct SrcInfo {
  uint32_t opcode = 0;
  uint32_t result = 0;
  uint32_t loc = 0;  // index into Module::locs (0 = unknown)
};

struct Loc {
  uint32_t file = 0;  // index into Module::files
  uint32_t line = 0, column = 0;
};

// A CFG edge: lanes move to `target` after the phi copies [copyBegin, copyEnd).
struct Edge {
  uint32_t target = 0;
  uint32_t copyBegin = 0, copyEnd = 0;
  bool viaTemp = false;  // parallel-copy semantics needed (a phi reads another phi of the block)
};

struct PhiCopy {
  uint32_t dst, src, n;
};

enum class Term : uint8_t { Branch, Cond, Switch, Return, ReturnValue, Kill, Unreachable };

// The most an executor holds for a batch of lanes (registers and variables), in 32-bit words:
// 512 MiB. Larger modules are refused at load (their offsets would not fit the instructions).
constexpr uint64_t kMaxStateWords = uint64_t(1) << 27;

struct Block {
  uint32_t id = 0;
  uint32_t first = 0, count = 0;  // insns
  uint64_t cost = 0;              // budget units per lane: one per instruction and per 64 scalars it moves
  Term term = Term::Unreachable;
  uint32_t cond = 0;              // Cond: bool register; Switch: selector register; ReturnValue: value register
  uint32_t edges[2] = {0, 0};     // Branch: [0]; Cond: true, false; Switch: default=[0]
  uint32_t caseBegin = 0, caseEnd = 0;  // Switch: into Module::cases
  uint32_t src = 0;               // terminator's SrcInfo
  uint32_t fastFirst = 0, fastCount = 0;  // into Module::fastCode: the block without its unread stores
};

struct Case {
  uint32_t value;
  uint32_t edge;
};

struct LocalInit {
  uint32_t var, init;  // variable index, initializer register
};

struct Function {
  uint32_t id = 0;
  uint32_t blockBegin = 0, blockEnd = 0;  // into Module::blocks; entry first
  uint32_t pendBase = 0;                  // into State::pending (one mask per block)
  uint32_t bitsBase = 0, bitWords = 0;    // into State::pendBits
  uint32_t retReg = kNone, retN = 0;
  std::vector<uint32_t> params;           // parameter ids
  std::vector<LocalInit> inits;           // Function variables with initializers
  std::vector<uint32_t> locals;           // Function variable indices
  // The straight-line trace of the function's lane-uniform start (trace.cpp), for a run without
  // a debug hook: Module::traceCode [traceFirst, traceFirst + traceCount) stands for the first
  // traceBlocks blocks the scheduler would run, which cost traceCost; the terminator of block
  // traceExit (function-relative), the last of them, follows it. traceBlocks 0: no trace.
  uint32_t traceFirst = 0, traceCount = 0, traceBlocks = 0, traceExit = 0;
  uint64_t traceCost = 0;
};

// Where a pointer id points, resolved at load.
struct Ptr {
  enum Kind : uint8_t { Static, Dynamic, Param } kind = Static;
  int32_t var = -1;      // Static/Dynamic: variable index; Param: parameter slot
  uint32_t off = 0;      // Static: scalar offset inside the variable
  uint32_t offReg = 0;   // Dynamic/Param: per-lane int scalar offsets register
  uint32_t pointee = 0;  // type index
  bool uniform = false;  // lane-uniform storage (known for Static/Dynamic)
};

// A call: argument binding and result.
struct CallInfo {
  uint32_t function;   // index into Module::funcs
  uint32_t result;     // register of the result, kNone for void
  uint32_t resultN;
  struct Arg {
    bool pointer;
    uint32_t src, n;        // value: register and components
    uint32_t ptr;           // pointer: id of the argument pointer
    uint32_t paramSlot;     // pointer: callee's parameter slot
    uint32_t paramReg;      // value: callee's parameter register; pointer: its offset register
  };
  std::vector<Arg> args;
};

// Program::Impl.
struct Module {
  Stage stage = Stage::Fragment;
  std::vector<TypeInfo> types;
  std::vector<Variable> vars;
  std::vector<FunctionInfo> funcInfo;
  std::vector<Function> funcs;
  std::vector<Block> blocks;
  std::vector<Edge> edges;
  std::vector<PhiCopy> phiCopies;
  std::vector<Case> cases;
  std::vector<Insn> code;
  // The code a run without a debug hook executes: `code` without the stores to Function
  // variables that nothing reads back (no load names the variable and no call takes its
  // address). Only a debugger could see those values, and with a hook the full code runs.
  std::vector<Insn> fastCode;
  std::vector<Insn> traceCode;        // the entry function's trace (Function::traceFirst)
  std::vector<Insn> initCode;         // spec-constant ops, run once per executor
  std::vector<uint32_t> aux;
  std::vector<SrcInfo> srcs;
  std::vector<Loc> locs;
  std::vector<std::string> files;
  std::vector<CallInfo> calls;
  std::vector<Ptr> ptrs;              // indexed by id (kind Static var -1 = not a pointer)
  std::vector<uint32_t> regOf;        // id -> register word offset (kNone: none)
  std::vector<uint32_t> typeOfId;     // id -> type index (kNone)
  std::vector<uint32_t> typeIndexOfId;// type id -> type index (kNone)
  std::vector<std::string> names;     // id -> OpName
  std::vector<uint32_t> varOfId;      // id -> variable index (kNone)
  std::vector<int32_t> funcOfId;      // id -> function index, -1
  struct ConstInit { uint32_t reg; std::vector<uint32_t> words; };
  std::vector<ConstInit> consts;      // broadcast into registers at executor creation
  std::vector<uint32_t> varInit;      // var -> initializer register (kNone)
  uint64_t regWords = 0;              // register file size in words (<= kMaxStateWords once loaded)
  std::unordered_set<uint32_t> shadowTexel;  // ids of depth comparisons whose register holds a vec4 texel
  uint32_t paramSlots = 0;            // pointer parameter slots
  uint32_t pendWords = 0, bitWords = 0;
  int entry = 0;
  bool writesDepth = false, usesDiscard = false;
  Isa isa = Isa::Baseline;
  uint32_t bound = 0;
  std::string empty;
};

// The words variable v takes in a batch: one per scalar, times the lanes unless it is a uniform.
inline uint64_t varWords(const Variable& v) {
  return uint64_t(std::max(1u, v.scalars)) * (v.storage == Storage::Uniform ? 1 : W);
}
// What one batch of lanes holds: registers and variables (an executor allocates it whole; a
// module needing more than kMaxStateWords is refused).
inline uint64_t batchWords(const Module& m) {
  uint64_t words = m.regWords;
  for (const Variable& v : m.vars) words += varWords(v);
  return words;
}

struct Program::Impl : Module {};

struct DebugCtx;

// Executor::State: everything one batch needs, allocated once.
struct State {
  const Module* m = nullptr;
  const Program* prog = nullptr;
  uint32_t* regs = nullptr;           // register file (64-byte aligned)
  std::vector<uint32_t> regStore;
  std::vector<uint32_t*> varMem;      // per-lane variables: storage (scalars * W words)
  std::vector<const uint32_t*> uniMem;  // uniform variables: flat words
  std::vector<uint32_t> memStore;     // internal storage of Private/Function/unbound variables
  std::vector<std::vector<uint32_t>> uniPad;  // zero-padded copies of short uniform bindings
  std::vector<uint32_t*> ownMem;      // the internal storage of each variable
  std::vector<int32_t> paramVar;      // pointer parameter slot -> variable index
  std::vector<uint64_t> pending;
  std::vector<uint64_t> pendBits;
  std::vector<int> callStack;
  Environment* env = nullptr;
  LaneMask mask = 0;                  // active lanes of the current block
  LaneMask alive = 0;                 // not killed
  LaneMask killed = 0;
  LaneMask helper = 0;
  bool full = false;                  // mask == all lanes
  bool abort = false;
  std::string error;
  uint64_t budget = ~uint64_t(0), used = 0;
  DebugCtx* dbg = nullptr;
  alignas(64) int32_t lm[W];          // mask as 0 / -1 per lane
  alignas(64) uint32_t tmp[4 * W * 8];
};

// The helpers the handlers inline live in a namespace of each handler build (see
// handlers.h), so that the AVX2 or AVX-512 build's copies never stand in for the baseline's.
#ifdef VGPU_HANDLERS_ONLY
#define VGPU_BUILD_NAMESPACE2(isa) build_##isa
#define VGPU_BUILD_NAMESPACE1(isa) VGPU_BUILD_NAMESPACE2(isa)
#define VGPU_BUILD_NAMESPACE VGPU_BUILD_NAMESPACE1(VGPU_HANDLERS_ISA)
#else
#define VGPU_BUILD_NAMESPACE build_baseline
#endif
inline namespace VGPU_BUILD_NAMESPACE {

inline void setMask(State& s, LaneMask m) {
  s.mask = m;
  s.full = m == kAllLanes;
  if (!s.full)
    for (uint32_t l = 0; l < W; l++) s.lm[l] = (m >> l & 1) ? -1 : 0;
}

template <class T>
inline T* R(State& s, uint32_t off) {
  return reinterpret_cast<T*>(s.regs + off);
}

// Applies f to n*W elements of d with the current mask: f(k) with k = c*W + l, or
// f(k, l) when the handler needs the lane (the loop nest makes l a plain induction
// variable, so per-lane operands vectorize).
template <class T, class F>
inline T call(F& f, size_t k, size_t l) {
  if constexpr (std::is_invocable_v<F&, size_t, size_t>) return f(k, l);
  else return f(k);
}

// The loops index with size_t: 32-bit unsigned indices may wrap, which keeps the
// compiler from treating lanes as contiguous (it then emits one lane at a time).
template <class T, class F>
inline void apply(State& s, T* __restrict d, uint32_t n, F f) {
  if (s.full) {
    for (size_t c = 0; c < n; c++)
      for (size_t l = 0; l < W; l++) d[c * W + l] = call<T>(f, c * W + l, l);
  } else {
    for (size_t c = 0; c < n; c++)
      for (size_t l = 0; l < W; l++) {
        size_t k = c * W + l;
        T r = call<T>(f, k, l);
        d[k] = s.lm[l] ? r : d[k];
      }
  }
}

// Element-wise handlers: d = Op::f(a[k]), Op::f(a[k], b[k]), Op::f(a[k], b[k], c[k]).
template <class D, class A, class Op>
void unary(State& s, const Insn& i) {
  const A* __restrict a = R<A>(s, i.a);
  apply(s, R<D>(s, i.d), i.n, [&](size_t k) { return Op::f(a[k]); });
}

template <class D, class A, class B, class Op>
void binary(State& s, const Insn& i) {
  const A* __restrict a = R<A>(s, i.a);
  const B* __restrict b = R<B>(s, i.b);
  apply(s, R<D>(s, i.d), i.n, [&](size_t k) { return Op::f(a[k], b[k]); });
}

template <class T, class Op>
void ternary(State& s, const Insn& i) {
  const T* __restrict a = R<T>(s, i.a);
  const T* __restrict b = R<T>(s, i.b);
  const T* __restrict c = R<T>(s, i.c);
  apply(s, R<T>(s, i.d), i.n, [&](size_t k) { return Op::f(a[k], b[k], c[k]); });
}

// Writes lane-uniform words u[0..n) to every lane of d's n components.
inline void broadcastMasked(State& s, uint32_t* __restrict d, const uint32_t* __restrict u, uint32_t n) {
  for (uint32_t c = 0; c < n; c++) {
    uint32_t v = u[c];
    uint32_t* __restrict dc = d + c * W;
    if (s.full)
      for (uint32_t l = 0; l < W; l++) dc[l] = v;
    else
      for (uint32_t l = 0; l < W; l++) dc[l] = s.lm[l] ? v : dc[l];
  }
}

}  // inline namespace VGPU_BUILD_NAMESPACE

// Lowering interface the per-family files use.
struct SpvInst {
  uint32_t op;
  const uint32_t* w;  // w[0] = count<<16|op, operands follow
  uint32_t n;         // word count
};

const char* opName(uint32_t op);
Isa resolveIsa(Isa requested);
const char* capabilityName(uint32_t cap);
std::string glslName(uint32_t inst);

struct Lowerer {
  Module& m;
  std::vector<Insn>* out;
  const Handler* dispatch = kDispatch;  // the handler build the program runs
  uint32_t curSrc = 0;
  // The instruction being decoded or lowered and its source location (Module::locs),
  // which every error names.
  uint32_t curOp = 0;
  uint32_t curLoc = 0;
  uint32_t glslSet = kNone;   // GLSL.std.450 import id
  std::vector<std::string> errors;
  std::vector<std::string> unsupported;
  std::unordered_map<uint32_t, std::vector<uint32_t>> constWords;  // id -> flat constant words
  // Load forwarding inside one block: (variable, offset, count) -> the register that
  // holds its current contents (a stored value or an earlier load). Loads of ids used
  // only in their own block then reuse that register instead of copying.
  std::map<std::tuple<int32_t, uint32_t, uint32_t>, uint32_t> fwd;
  bool forwardLoads = true;  // LoadOptions::forwardLoads
  // Load forwarding across the blocks of one function, from its entry block (which runs once
  // per call, before every other block): (variable, offset, count) -> the register that holds
  // the value for the rest of the call. Filled while the entry block is lowered, by the loads
  // of read-only variables (inputs, uniforms) and by the one store of a variable that has no
  // other store and no other use than loads (storedOnce).
  // A load of part of such a value reads that part of its register.
  struct EntryValue {
    uint32_t off, n, reg;
  };
  std::unordered_map<int32_t, std::vector<EntryValue>> entryFwd;
  std::vector<uint8_t> storedOnce;  // variable index -> 1 (this function's such variables)
  bool inEntry = false;             // the entry block is being lowered
  // The register holding scalars [off, off + n) of var for the rest of the call, or kNone.
  uint32_t entryValue(int32_t var, uint32_t off, uint32_t n) const {
    auto it = entryFwd.find(var);
    if (it == entryFwd.end()) return kNone;
    for (const EntryValue& e : it->second)
      if (off >= e.off && off + n <= e.off + e.n) return e.reg + (off - e.off) * W;
    return kNone;
  }
  std::vector<uint8_t> blockLocal;  // id -> used only inside its defining block
  // id -> how many operands of this function's instructions name it, and the last of them
  // (opcode << 16 | word index). Literals that equal an id count too: a use is never missed.
  std::vector<uint32_t> useCount, lastUse;
  // A vector of one scalar repeated whose only use is as the divisor of an OpFDiv: its id -> the
  // scalar's register. The vector is not built; the division is VectorDivScalar.
  std::unordered_map<uint32_t, uint32_t> splatOf;
  void forgetVar(int32_t var) {
    for (auto it = fwd.begin(); it != fwd.end();) it = std::get<0>(it->first) == var ? fwd.erase(it) : std::next(it);
  }

  uint32_t reg(uint32_t id) const { return id < m.regOf.size() ? m.regOf[id] : kNone; }
  const TypeInfo& type(uint32_t typeIndex) const { return m.types[typeIndex]; }
  uint32_t typeIdx(uint32_t typeId) const { return m.typeIndexOfId[typeId]; }
  const TypeInfo& typeOfId(uint32_t id) const {
    static const TypeInfo none;
    return id < m.typeOfId.size() && m.typeOfId[id] != kNone ? m.types[m.typeOfId[id]] : none;
  }
  // The register of an id that must have a value (an error otherwise).
  uint32_t r(uint32_t id) {
    uint32_t x = reg(id);
    if (x != kNone) return x;
    error("id " + std::to_string(id) + " is used as a value but has none");
    return 0;
  }
  // Scalar kind of a scalar/vector/matrix type.
  ScalarKind scalarKind(uint32_t typeIndex) const;
  uint32_t components(uint32_t typeIndex) const { return m.types[typeIndex].scalars; }
  // Whether value `id` has `want` components (an error naming it `what` otherwise): a lowering
  // whose handler moves `want` components of a value refuses one of another size, which an
  // unvalidated module may give it.
  bool hasComponents(uint32_t id, uint32_t want, const std::string& what) {
    const uint32_t got = typeOfId(id).scalars;
    if (got == want) return true;
    error(what + " has " + std::to_string(got) + " components, not " + std::to_string(want));
    return false;
  }
  // Whether a value of `scalars` components fits the pointee of p exactly (an error naming the
  // value `what` otherwise): a load, store or copy moves the pointee's components, so a value of
  // another size would be read or written past its registers.
  bool fitsPointee(const Ptr& p, uint32_t scalars, const std::string& what) {
    const uint32_t n = m.types[p.pointee].scalars;
    if (n == scalars) return true;
    error(what + " has " + std::to_string(scalars) + " components, the pointer's type " + std::to_string(n));
    return false;
  }
  // Whether value `id` is a matrix (an error naming it `what` otherwise).
  bool isMatrix(uint32_t id, const std::string& what) {
    const TypeInfo& t = typeOfId(id);
    if (t.kind == TypeInfo::Kind::Matrix && t.count) return true;
    error(what + " is not a matrix");
    return false;
  }
  bool constU32(uint32_t id, uint32_t& v) const;
  void emit(HandlerId h, uint32_t d, uint32_t a = 0, uint32_t b = 0, uint32_t c = 0, uint32_t n = 0, uint32_t aux = 0) {
    Insn i;
    i.op = h;
    i.fn = dispatch[uint32_t(h)];
    i.d = d; i.a = a; i.b = b; i.c = c; i.n = n; i.aux = aux; i.src = curSrc;
    out->push_back(i);
  }
  uint32_t auxPush(std::initializer_list<uint32_t> v) {
    uint32_t at = uint32_t(m.aux.size());
    m.aux.insert(m.aux.end(), v);
    return at;
  }
  // A fresh register of n scalars for temporaries.
  uint32_t newReg(uint32_t n) {
    uint32_t r = m.regWords;
    m.regWords += n * W;
    return r;
  }
  // Records "file:line: error: OpName: msg" (the location when known, the opcode when
  // an instruction is being decoded).
  void error(const std::string& msg);
  void unsupportedOp(const std::string& what);
};

// The lowered module's last check (verify.cpp): every instruction's registers, variable
// accesses, operand lists and scratch space lie inside what an executor allocates. False
// (an error recorded) when one does not.
bool verifyCode(Lowerer& L);

// The registers instruction i reads and writes, as verifyCode checks them: f(register word
// offset, components, written) for each operand (a result is written, the rest are read).
void registerOperands(const Module& m, const Insn& i, const std::function<void(uint32_t r, uint64_t n, bool written)>& f);

// Builds the entry function's trace (Function::traceFirst) of a verified module (trace.cpp).
void buildTrace(Module& m);

// Emits a load / store of n scalars through pointer id `ptr` (used by families
// whose instructions take pointer operands: Modf, Frexp, InterpolateAt*).
bool emitLoad(Lowerer& L, uint32_t ptr, uint32_t dst);
bool emitStore(Lowerer& L, uint32_t ptr, uint32_t value);

inline namespace VGPU_BUILD_NAMESPACE {

// One component's W words, as straight-line vector moves (8 words each; two SSE2 moves
// in the baseline build). Written without a loop so that the compiler does not turn it
// into a memcpy call.
inline void copyComponent(uint32_t* __restrict d, const uint32_t* __restrict a) {
  typedef uint32_t Words __attribute__((vector_size(32), aligned(4), may_alias));
  static_assert(W == 64, "copyComponent copies 64 words");
  const Words* from = reinterpret_cast<const Words*>(a);
  Words* to = reinterpret_cast<Words*>(d);
  const Words w0 = from[0], w1 = from[1], w2 = from[2], w3 = from[3];
  const Words w4 = from[4], w5 = from[5], w6 = from[6], w7 = from[7];
  to[0] = w0; to[1] = w1; to[2] = w2; to[3] = w3;
  to[4] = w4; to[5] = w5; to[6] = w6; to[7] = w7;
}

// Copies n components (n*W words) under the current mask. Inline: the common
// sizes (1-4 components) are a few vector moves, cheaper than a memcpy call.
inline void copyMasked(State& s, uint32_t* __restrict d, const uint32_t* __restrict a, uint32_t n) {
  if (s.full) {
    switch (n) {
      case 4: copyComponent(d + 3 * W, a + 3 * W); [[fallthrough]];
      case 3: copyComponent(d + 2 * W, a + 2 * W); [[fallthrough]];
      case 2: copyComponent(d + W, a + W); [[fallthrough]];
      case 1: copyComponent(d, a); [[fallthrough]];
      case 0: return;
      default: std::memcpy(d, a, size_t(n) * W * 4); return;
    }
  }
  apply(s, d, n, [&](size_t k) { return a[k]; });
}

}  // inline namespace VGPU_BUILD_NAMESPACE

}  // namespace vgpu::vm
