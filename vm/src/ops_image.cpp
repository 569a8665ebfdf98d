// Derivatives (differences inside each 2x2 quad) and the image instructions,
// which gather their operands SoA and call the Environment.
#include <spirv/unified1/spirv.hpp>

#include <cmath>

#include "internal.h"

namespace vgpu::vm {

namespace {

using u32 = uint32_t;

// Lane l of quad q: x = l&1, y = l>>1. Fine: per row / column; coarse: from the quad's first lane.
template <bool X, bool Fine>
void hDeriv(State& s, const Insn& i) {
  const float* a = R<float>(s, i.a);
  apply(s, R<float>(s, i.d), i.n, [&](u32 k, u32 l) {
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
  apply(s, R<float>(s, i.d), i.n, [&](u32 k, u32 l) {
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

bool lowerImage(Lowerer& L, const SpvInst& in) {
  using namespace spv;
  const uint32_t* w = in.w;
  bool frag = L.m.stage == Stage::Fragment;
  auto der = [&](Handler h) {
    // Outside fragment shaders there are no quads: derivatives are 0.
    L.emit(frag ? h : hZero, L.r(w[2]), L.r(w[3]), 0, 0, L.typeOfId(w[2]).scalars);
    return true;
  };
  switch (Op(in.op)) {
    // Plain dFdx/dFdy/fwidth are fine, per row and column, as llvmpipe computes
    // them (piglit's fs-dfdx-accuracy expects an exact dFdx(x*y) == y).
    case OpDPdxCoarse: return der(hDeriv<true, false>);
    case OpDPdyCoarse: return der(hDeriv<false, false>);
    case OpDPdx: case OpDPdxFine: return der(hDeriv<true, true>);
    case OpDPdy: case OpDPdyFine: return der(hDeriv<false, true>);
    case OpFwidthCoarse: return der(hFwidth<false>);
    case OpFwidth: case OpFwidthFine: return der(hFwidth<true>);
    default: return lowerImageOps(L, in);
  }
}

}  // namespace vgpu::vm
