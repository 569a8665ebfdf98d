// The VM's instruction set, expanded from handlers.def: handler ids, names and
// descriptions, the dispatch table, and the route of every SPIR-V instruction to its
// family, handler and lowering.
#pragma once

#include <cstdint>

namespace vgpu::vm {

struct State;
enum class Isa : uint8_t;  // vgpu/vm.h
struct Insn;
struct Lowerer;
struct SpvInst;
using Handler = void (*)(State&, const Insn&);

enum class HandlerId : uint16_t {
#define VGPU_HANDLER(name, family, operands, meaning) name,
#include "handlers.def"
  Count,
  None = 0xffff,  // no handler: a call (the interpreter loop runs it) or nothing to run
};

enum class Family : uint8_t { None, Arith, Composite, Memory, Glsl, Derivative, Image, Cfg };

enum class Lowering : uint8_t {
  None, Un, Bin, Tern, UnOver, BinOver,
#define VGPU_LOWERING(name, family) name,
#include "handlers.def"
};

struct HandlerInfo {
  const char* name;
  Family family;
  const char* operands;
  const char* meaning;
};

// Indexed by HandlerId.
extern const HandlerInfo kHandlerInfo[];
extern const Handler kDispatch[];

inline const HandlerInfo& handlerInfo(HandlerId h) { return kHandlerInfo[uint32_t(h)]; }
const char* familyName(Family f);

// Where a SPIR-V (or GLSL.std.450) instruction goes. family None: the VM does not run it.
struct Route {
  Family family = Family::None;
  HandlerId handler = HandlerId::None;
  Lowering lowering = Lowering::None;
};
Route spirvRoute(uint32_t opcode);
Route glslRoute(uint32_t instruction);

// Lowers one instruction through its route; false when the route has no lowering.
bool lowerRouted(Lowerer& L, const SpvInst& in, const Route& r);

// Runs handler h on one lane-uniform set of scalar operands (args[k] for a, b, c) and
// returns the first lane of the result: the load-time folder of OpSpecConstantOp uses
// the handlers' own arithmetic through this.
uint32_t evalScalar(HandlerId h, const uint32_t* args, uint32_t count);

// Handler definitions: each family file defines its rows with VGPU_RUN(Name, impl),
// impl being a function (often a template instance) of (State&, const Insn&).
// The family files are compiled three times: once for the x86-64 baseline (SSE2, the
// reference: run_Name, kDispatch) and with VGPU_HANDLERS_ONLY for AVX2
// (isa_avx2::run_Name, kDispatchAvx2) and for AVX-512 (isa_avx512::run_Name,
// kDispatchAvx512, 512-bit vectors); without FMA, and the same operations in the same
// order, so the results are the same bits. VGPU_HANDLERS_ISA names the build
// (vm/CMakeLists.txt generates its files). These builds see their headers before they
// switch the target, so inline functions shared with the rest of the VM stay baseline code.
#define VGPU_HANDLER(name, family, operands, meaning) void run_##name(State& s, const Insn& i);
#include "handlers.def"
namespace isa_avx2 {
#define VGPU_HANDLER(name, family, operands, meaning) void run_##name(State& s, const Insn& i);
#include "handlers.def"
}  // namespace isa_avx2
namespace isa_avx512 {
#define VGPU_HANDLER(name, family, operands, meaning) void run_##name(State& s, const Insn& i);
#include "handlers.def"
}  // namespace isa_avx512
extern const Handler kDispatchAvx2[];
extern const Handler kDispatchAvx512[];
// The dispatch table of a handler build (Baseline for Auto).
const Handler* dispatchFor(Isa isa);
#ifdef VGPU_HANDLERS_ONLY
#define VGPU_RUN_NS2(isa) isa_##isa
#define VGPU_RUN_NS(isa) VGPU_RUN_NS2(isa)
#define VGPU_RUN(name, ...) \
  namespace VGPU_RUN_NS(VGPU_HANDLERS_ISA) {      \
  void run_##name(State& s, const Insn& i) { __VA_ARGS__(s, i); } \
  }
#else
#define VGPU_RUN(name, ...) \
  void run_##name(State& s, const Insn& i) { __VA_ARGS__(s, i); }
#endif

// Lowerings with code of their own (VGPU_LOWERING rows), defined in the family files.
#define VGPU_LOWERING(name, family) bool lower##name(Lowerer& L, const SpvInst& in, HandlerId h);
#include "handlers.def"

}  // namespace vgpu::vm
