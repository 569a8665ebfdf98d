// The Image family (handlers.def): sampling, fetch and query instructions; operands are gathered SoA,
// projected for Proj variants, implicit-LOD derivatives are taken inside each
// quad, and the Environment computes the texels.
#include <spirv/unified1/spirv.hpp>

#include <cmath>

#include "internal.h"

namespace vgpu::vm {

namespace {

using u32 = uint32_t;
using i32 = int32_t;

// Layout of the aux descriptor of one image instruction.
enum AuxField : u32 {
  kOp, kDim, kArrayed, kShadow, kKind, kCoordN, kProj, kCoord, kDref, kLod, kGradX, kGradY,
  kOffset, kOffsetN, kResultN, kImplicit, kFields
};

u32 dimCoords(ImageDim d) {
  switch (d) {
    case ImageDim::Dim1D: case ImageDim::Buffer: return 1;
    case ImageDim::Dim2D: case ImageDim::Rect: return 2;
    default: return 3;
  }
}

// Zeroes four components (4 * W words) with straight-line vector stores (a memset of this
// size is a rep stos, slow to start).
void zeroFour(u32* d) {
  typedef uint32_t Words __attribute__((vector_size(32), aligned(4), may_alias));
  static_assert(W == 64, "zeroFour zeroes 4 * 64 words");
  Words* to = reinterpret_cast<Words*>(d);
  const Words z = {0, 0, 0, 0, 0, 0, 0, 0};
  to[0] = z; to[1] = z; to[2] = z; to[3] = z; to[4] = z; to[5] = z; to[6] = z; to[7] = z;
  to[8] = z; to[9] = z; to[10] = z; to[11] = z; to[12] = z; to[13] = z; to[14] = z; to[15] = z;
  to[16] = z; to[17] = z; to[18] = z; to[19] = z; to[20] = z; to[21] = z; to[22] = z; to[23] = z;
  to[24] = z; to[25] = z; to[26] = z; to[27] = z; to[28] = z; to[29] = z; to[30] = z; to[31] = z;
}

void hImage(State& s, const Insn& i) {
  const u32* a = &s.m->aux[i.aux];
  TextureRequest q;
  q.op = TexOp(a[kOp]);
  q.dim = ImageDim(a[kDim]);
  q.arrayed = a[kArrayed];
  q.shadow = a[kShadow];
  q.resultKind = ScalarKind(a[kKind]);
  q.mask = s.mask;
  q.unit = R<i32>(s, i.a);
  u32 dc = dimCoords(q.dim);
  u32 nc = dc + (q.arrayed ? 1 : 0);
  // Scratch: [0,4) coords, [4,8) dPdx, [8,12) dPdy, [12] dref, [13] lod, [16,20) result.
  float* t = reinterpret_cast<float*>(s.tmp);
  float* coord = t;
  float* ddx = t + 4 * W;
  float* ddy = t + 8 * W;
  float* dref = t + 12 * W;
  float* lod = t + 13 * W;
  // The result goes straight to the destination register when every lane is active, it
  // has four components and the environment reads no register it overlaps (an implicit
  // LOD's coordinates and derivatives are in the scratch, the unit must not overlap);
  // otherwise to the scratch, copied to the destination under the mask.
  const bool direct = s.full && a[kResultN] == 4 && q.op == TexOp::Sample && a[kLod] == kNone &&
                      a[kGradX] == kNone && a[kOffset] == kNone && (i.a + W <= i.d || i.d + 4 * W <= i.a);
  u32* result = direct ? R<u32>(s, i.d) : s.tmp + 16 * W;
  if (a[kCoord] != kNone && q.op != TexOp::QuerySize && q.op != TexOp::QueryLevels) {
    u32 have = a[kCoordN];
    q.coordComponents = int(nc);
    if (q.op == TexOp::Fetch) {
      q.icoord = R<i32>(s, a[kCoord]);
      q.coordComponents = int(std::min(nc, have));
    } else {
      const float* c = R<float>(s, a[kCoord]);
      for (size_t k = 0; k < nc; k++) std::memcpy(coord + k * W, c + std::min(u32(k), have - 1) * W, W * 4);
      if (a[kProj]) {
        const float* qq = c + std::min(nc, have - 1) * W;
        for (size_t k = 0; k < nc; k++)
          for (size_t l = 0; l < W; l++) coord[k * W + l] /= qq[l];
      }
      q.coord = coord;
      if (a[kDref] != kNone) {
        std::memcpy(dref, R<float>(s, a[kDref]), W * 4);
        if (a[kProj]) {
          const float* qq = c + std::min(nc, have - 1) * W;
          for (size_t l = 0; l < W; l++) dref[l] /= qq[l];
        }
        q.dref = dref;
      }
    }
  }
  q.derivComponents = int(dc);
  if (a[kImplicit]) {
    // Coarse derivatives of the (projected) coordinates inside each quad.
    for (size_t b = 0; b < dc * W; b += 4) {
      const float x = coord[b + 1] - coord[b], y = coord[b + 2] - coord[b];
      for (size_t l = 0; l < 4; l++) {
        ddx[b + l] = x;
        ddy[b + l] = y;
      }
    }
    q.dPdx = ddx;
    q.dPdy = ddy;
    q.quadDerivatives = true;
  } else if (a[kGradX] != kNone) {
    q.dPdx = R<float>(s, a[kGradX]);
    q.dPdy = R<float>(s, a[kGradY]);
  }
  if (a[kLod] != kNone) {
    if (q.op == TexOp::Fetch || q.op == TexOp::QuerySize) q.ilod = R<i32>(s, a[kLod]);
    else q.lod = R<float>(s, a[kLod]);
  } else if (q.op == TexOp::SampleLod) {
    std::memset(lod, 0, W * 4);  // vertex-stage implicit LOD: the base level
    q.lod = lod;
  }
  if (a[kOffset] != kNone) {
    q.offset = R<i32>(s, a[kOffset]);
    q.offsetComponents = int(a[kOffsetN]);
  }
  q.result = result;
  zeroFour(result);
  if (s.env) s.env->texture(q);
  if (!direct) copyMasked(s, R<u32>(s, i.d), result, a[kResultN]);
}

}  // namespace

VGPU_RUN(Image, hImage)

#ifndef VGPU_HANDLERS_ONLY  // the lowering is compiled once (handlers.h)

bool lowerImage(Lowerer& L, const SpvInst& in, HandlerId h) {
  using namespace spv;
  const uint32_t* w = in.w;
  Op op = Op(in.op);
  const TypeInfo& img = L.typeOfId(w[3]);
  if (img.kind != TypeInfo::Kind::Image && img.kind != TypeInfo::Kind::SampledImage) {
    L.error("the image operand is not an image");
    return true;
  }
  std::vector<u32> a(kFields, kNone);
  a[kDim] = u32(img.dim);
  a[kArrayed] = img.arrayed;
  a[kShadow] = 0;
  a[kKind] = u32(img.sampled);
  a[kProj] = 0;
  a[kImplicit] = 0;
  a[kResultN] = L.m.shadowTexel.count(w[2]) ? 4 : L.typeOfId(w[2]).scalars;
  a[kCoordN] = 0;
  a[kOffsetN] = 0;
  bool dref = op == OpImageSampleDrefImplicitLod || op == OpImageSampleDrefExplicitLod ||
              op == OpImageSampleProjDrefImplicitLod || op == OpImageSampleProjDrefExplicitLod;
  bool proj = op == OpImageSampleProjImplicitLod || op == OpImageSampleProjExplicitLod ||
              op == OpImageSampleProjDrefImplicitLod || op == OpImageSampleProjDrefExplicitLod;
  bool implicit = op == OpImageSampleImplicitLod || op == OpImageSampleDrefImplicitLod ||
                  op == OpImageSampleProjImplicitLod || op == OpImageSampleProjDrefImplicitLod;
  bool frag = L.m.stage == Stage::Fragment;
  uint32_t next = 4;  // first operand after the coordinate (or after the image for queries)
  if (op == OpImageQuerySize || op == OpImageQueryLevels) {
    a[kOp] = u32(op == OpImageQuerySize ? TexOp::QuerySize : TexOp::QueryLevels);
    next = 4;
  } else if (op == OpImageQuerySizeLod) {
    a[kOp] = u32(TexOp::QuerySize);
    a[kLod] = L.r(w[4]);
    next = 5;
  } else {
    a[kCoord] = L.r(w[4]);
    a[kCoordN] = L.typeOfId(w[4]).scalars;
    if (a[kCoordN] == 0 || a[kCoordN] > 4) {
      L.error("the coordinate has " + std::to_string(a[kCoordN]) + " components, not 1 to 4");
      return true;
    }
    next = 5;
    if (dref) {
      a[kShadow] = 1;
      a[kDref] = L.r(w[5]);
      if (!L.hasComponents(w[5], 1, "the depth reference")) return true;
      next = 6;
    }
    a[kProj] = proj;
    if (op == OpImageFetch) a[kOp] = u32(TexOp::Fetch);
    else if (op == OpImageQueryLod) { a[kOp] = u32(TexOp::QueryLod); a[kImplicit] = frag; }
    else if (implicit && frag) { a[kOp] = u32(TexOp::Sample); a[kImplicit] = 1; }
    else a[kOp] = u32(TexOp::SampleLod);  // explicit; or vertex-stage implicit (base level)
  }
  if (next < in.n) {
    uint32_t mask = w[next++];
    auto operand = [&]() -> uint32_t {
      if (next >= in.n) {
        L.error("missing image operand");
        return 0;
      }
      return L.r(w[next++]);
    };
    if (mask & ImageOperandsBiasMask) {
      a[kLod] = operand();
      if (a[kOp] == u32(TexOp::Sample)) a[kOp] = u32(TexOp::SampleBias);
      else a[kLod] = kNone;  // no bias outside fragment shaders: base level
    }
    if (mask & ImageOperandsLodMask) {
      a[kLod] = operand();
      if (a[kOp] == u32(TexOp::Sample)) { a[kOp] = u32(TexOp::SampleLod); a[kImplicit] = 0; }
    }
    if (mask & ImageOperandsGradMask) {
      a[kGradX] = operand();
      a[kGradY] = operand();
      a[kOp] = u32(TexOp::SampleGrad);
      a[kImplicit] = 0;
    }
    if (mask & (ImageOperandsConstOffsetMask | ImageOperandsOffsetMask)) {
      uint32_t id = next < in.n ? w[next] : 0;
      a[kOffset] = operand();
      a[kOffsetN] = L.typeOfId(id).scalars;
    }
    if (mask & ImageOperandsConstOffsetsMask) L.unsupportedOp("image operand ConstOffsets");
    if (mask & ImageOperandsSampleMask) L.unsupportedOp("image operand Sample");
    if (mask & ImageOperandsMinLodMask) operand();  // the Environment clamps to the texture's own range
    if (mask & ~u32(0xff)) L.unsupportedOp("image operands " + std::to_string(mask));
  }
  if (a[kResultN] > 4) {
    L.error("result wider than vec4");
    return true;
  }
  uint32_t at = uint32_t(L.m.aux.size());
  L.m.aux.insert(L.m.aux.end(), a.begin(), a.end());
  L.emit(h, L.r(w[2]), L.r(w[3]), 0, 0, 0, at);
  return true;
}

#endif  // VGPU_HANDLERS_ONLY

}  // namespace vgpu::vm
