// The Derivative family (handlers.def): differences inside each 2x2 quad of a
// fragment batch (lanes 4q..4q+3 are (x,y), (x+1,y), (x,y+1), (x+1,y+1)).
#include <cmath>

#include "internal.h"

namespace vgpu::vm {

namespace {

using u32 = uint32_t;

// Lane l of quad q: x = l&1, y = l>>1. Fine: per row / column; coarse: from the quad's first lane.
template <bool X, bool Fine>
void hDeriv(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  apply(s, R<float>(s, i.d), i.n, [&](size_t k, size_t l) {
    u32 q = k - (l & 3), x = l & 1, y = (l >> 1) & 1;
    if (X) {
      u32 row = Fine ? (y << 1) : 0;
      return a[q + row + 1] - a[q + row];
    }
    u32 col = Fine ? x : 0;
    return a[q + 2 + col] - a[q + col];
  });
}

template <bool Fine>
void hFwidth(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  apply(s, R<float>(s, i.d), i.n, [&](size_t k, size_t l) {
    u32 q = k - (l & 3), x = l & 1, y = (l >> 1) & 1;
    u32 row = Fine ? (y << 1) : 0, col = Fine ? x : 0;
    float dx = a[q + row + 1] - a[q + row], dy = a[q + 2 + col] - a[q + col];
    return std::fabs(dx) + std::fabs(dy);
  });
}

void hZero(State& s, const Insn& i) {
  apply(s, R<float>(s, i.d), i.n, [&](u32) { return 0.0f; });
}

}  // namespace

// Plain dFdx/dFdy/fwidth are fine, per row and column, as llvmpipe computes them
// (piglit's fs-dfdx-accuracy expects an exact dFdx(x*y) == y): handlers.def routes
// OpDPdx to DPdxFine.
VGPU_RUN(DPdxFine, hDeriv<true, true>)
VGPU_RUN(DPdyFine, hDeriv<false, true>)
VGPU_RUN(DPdxCoarse, hDeriv<true, false>)
VGPU_RUN(DPdyCoarse, hDeriv<false, false>)
VGPU_RUN(FwidthFine, hFwidth<true>)
VGPU_RUN(FwidthCoarse, hFwidth<false>)
VGPU_RUN(DerivativeZero, hZero)

#ifndef VGPU_HANDLERS_ONLY  // the lowering is compiled once (handlers.h)

bool lowerDerivative(Lowerer& L, const SpvInst& in, HandlerId h) {
  // Outside fragment shaders there are no quads: derivatives are 0.
  bool frag = L.m.stage == Stage::Fragment;
  if (!L.hasComponents(in.w[3], L.typeOfId(in.w[2]).scalars, "the operand")) return true;
  L.emit(frag ? h : HandlerId::DerivativeZero, L.r(in.w[2]), L.r(in.w[3]), 0, 0, L.typeOfId(in.w[2]).scalars);
  return true;
}

#endif  // VGPU_HANDLERS_ONLY

}  // namespace vgpu::vm
