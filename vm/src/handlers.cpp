// The tables expanded from handlers.def, the one switch from SPIR-V opcode to
// family and handler, and the generic lowerings (Un, Bin, Tern, UnOver, BinOver).
#include <spirv/unified1/GLSL.std.450.h>
#include <spirv/unified1/spirv.hpp>

#include "internal.h"

namespace vgpu::vm {

const HandlerInfo kHandlerInfo[] = {
#define VGPU_HANDLER(name, family, operands, meaning) {#name, Family::family, operands, meaning},
#include "handlers.def"
};

const Handler kDispatch[] = {
#define VGPU_HANDLER(name, family, operands, meaning) run_##name,
#include "handlers.def"
};

const Handler kDispatchAvx2[] = {
#define VGPU_HANDLER(name, family, operands, meaning) isa_avx2::run_##name,
#include "handlers.def"
};

const Handler kDispatchAvx512[] = {
#define VGPU_HANDLER(name, family, operands, meaning) isa_avx512::run_##name,
#include "handlers.def"
};

const Handler* dispatchFor(Isa isa) {
  return isa == Isa::Avx512 ? kDispatchAvx512 : isa == Isa::Avx2 ? kDispatchAvx2 : kDispatch;
}

static_assert(sizeof kHandlerInfo / sizeof kHandlerInfo[0] == size_t(HandlerId::Count));

const char* familyName(Family f) {
  switch (f) {
    case Family::Arith: return "Arith";
    case Family::Composite: return "Composite";
    case Family::Memory: return "Memory";
    case Family::Glsl: return "Glsl";
    case Family::Derivative: return "Derivative";
    case Family::Image: return "Image";
    case Family::Cfg: return "Cfg";
    case Family::None: break;
  }
  return "None";
}

Route spirvRoute(uint32_t opcode) {
  switch (spv::Op(opcode)) {
#define VGPU_SPIRV(op, family, handler, lowering) \
  case spv::op: return {Family::family, HandlerId::handler, Lowering::lowering};
#include "handlers.def"
    default: return {};
  }
}

Route glslRoute(uint32_t instruction) {
  switch (instruction) {
#define VGPU_GLSL(inst, handler, lowering) \
  case GLSLstd450##inst: return {Family::Glsl, HandlerId::handler, Lowering::lowering};
#include "handlers.def"
    default: return {};
  }
}

bool lowerRouted(Lowerer& L, const SpvInst& in, const Route& r) {
  // Value operands start after the result (w[3]); an extended instruction's after the
  // set and the instruction number (w[5]).
  const uint32_t first = in.op == spv::OpExtInst ? 5 : 3;
  auto operand = [&](uint32_t k) -> uint32_t {
    if (first + k >= in.n) {
      L.error("missing operand " + std::to_string(k + 1));
      return 0;
    }
    return L.r(in.w[first + k]);
  };
  auto emit = [&](uint32_t values, uint32_t n) {
    uint32_t a = operand(0), b = values > 1 ? operand(1) : 0, c = values > 2 ? operand(2) : 0;
    L.emit(r.handler, L.r(in.w[2]), a, b, c, n);
    return true;
  };
  auto resultN = [&]() { return L.typeOfId(in.w[2]).scalars; };
  auto scalars = [&](uint32_t k) { return first + k < in.n ? L.typeOfId(in.w[first + k]).scalars : 0u; };
  // The handlers read n scalars of each value operand (one of a scalar one) and write what their
  // result holds: a module whose operands are smaller is refused, so none reads or writes past
  // a register (an unvalidated module may give an OpFAdd a float and a vec4).
  auto sized = [&](uint32_t values, uint32_t n, uint32_t writes) {
    if (resultN() < writes) {
      L.error("the result type has " + std::to_string(resultN()) + " components, not the " +
              std::to_string(writes) + " the instruction writes");
      return true;  // refused (the error), not unsupported
    }
    for (uint32_t k = 0; k < values; k++) {
      const bool scalar = ((r.handler == HandlerId::VectorTimesScalar || r.handler == HandlerId::ExtractDynamic) && k == 1) ||
                          (r.handler == HandlerId::Refract && k == 2) ||
                          ((r.handler == HandlerId::BitFieldSExtract || r.handler == HandlerId::BitFieldUExtract) && k > 0);
      // (An operand without a value is L.r's error.)
      if (scalars(k) && scalars(k) < (scalar ? 1 : n)) {
        L.error("operand " + std::to_string(k + 1) + " has " + std::to_string(scalars(k)) + " components, not " +
                std::to_string(scalar ? 1 : n));
        return true;
      }
    }
    return emit(values, n);
  };
  const bool extended = r.handler == HandlerId::IAddCarry || r.handler == HandlerId::ISubBorrow ||
                        r.handler == HandlerId::UMulExtended || r.handler == HandlerId::SMulExtended;
  if (r.handler == HandlerId::Cross && resultN() != 3) {  // (the handler moves 3 components whatever n is)
    L.error("the result type has " + std::to_string(resultN()) + " components, not the 3 of a cross product");
    return true;
  }
  switch (r.lowering) {
    case Lowering::None: return false;
    case Lowering::Un: return sized(1, resultN(), resultN());
    case Lowering::Bin: return sized(2, resultN(), resultN());
    case Lowering::Tern: return sized(3, resultN(), resultN());
    case Lowering::UnOver: return sized(1, scalars(0), 1);  // Any, All, Length
    case Lowering::BinOver: return sized(2, scalars(0), extended ? 2 * scalars(0) : 1);
#define VGPU_LOWERING(name, family) \
  case Lowering::name: return lower##name(L, in, r.handler);
#include "handlers.def"
  }
  return false;
}

uint32_t evalScalar(HandlerId h, const uint32_t* args, uint32_t count) {
  struct Scratch {
    State s;
    alignas(64) uint32_t regs[4 * W];
  };
  auto scratch = std::make_unique<Scratch>();
  State& s = scratch->s;
  s.regs = scratch->regs;
  for (uint32_t k = 0; k < 3; k++)
    for (uint32_t l = 0; l < W; l++) s.regs[k * W + l] = k < count ? args[k] : 0;
  setMask(s, kAllLanes);
  Insn i;
  i.op = h;
  i.fn = kDispatch[uint32_t(h)];
  i.a = 0;
  i.b = W;
  i.c = 2 * W;
  i.d = 3 * W;
  i.n = 1;
  FlushDenormals ftz;
  i.fn(s, i);
  return s.regs[3 * W];
}

}  // namespace vgpu::vm
