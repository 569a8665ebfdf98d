#include "texture_environment.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace vgpu::ctx {

namespace {

constexpr int W = vm::kLanes;

GLenum targetOf(vm::ImageDim dim) {
  switch (dim) {
    case vm::ImageDim::Dim1D: return GL_TEXTURE_1D;
    case vm::ImageDim::Dim2D: return GL_TEXTURE_2D;
    case vm::ImageDim::Dim3D: return GL_TEXTURE_3D;
    case vm::ImageDim::Cube: return GL_TEXTURE_CUBE_MAP;
    default: return 0;
  }
}

void fill(const vm::TextureRequest& r, const uint8_t* lanes, float r0, float g, float b, float a) {
  const float v[4] = {r0, g, b, a};
  for (int c = 0; c < 4; ++c)
    for (int l = 0; l < W; ++l)
      if (lanes[l]) std::memcpy(&r.result[c * W + l], &v[c], 4);
}

}  // namespace

void TextureEnvironment::texture(const vm::TextureRequest& r) {
  // Lanes may name different units (dynamically indexed sampler arrays): serve each unit once.
  for (vm::LaneMask left = r.mask; left;) {
    const int unit = r.unit ? r.unit[std::countr_zero(left)] : 0;
    // Usually every lane names the same unit (a uniform sampler): one group.
    int32_t differ = 0;
    if (r.unit)
      for (int l = 0; l < W; ++l) differ |= r.unit[l] ^ unit;
    vm::LaneMask group = left;
    if (differ) {
      group = 0;
      for (int l = 0; l < W; ++l) group |= vm::LaneMask(r.unit[l] == unit) << l;
      group &= left;
    }
    left &= ~group;
    uint8_t lanes[W];
    if (group == vm::kAllLanes) std::memset(lanes, 1, W);
    else
      for (int l = 0; l < W; ++l) lanes[l] = uint8_t(group >> l & 1);
    const GLenum target = targetOf(r.dim);
    const builtins::Texture* tex = target ? bound(unit, target) : nullptr;
    if (r.op == vm::TexOp::QuerySize || r.op == vm::TexOp::QueryLevels) {
      for (int l = 0; l < W; ++l) {
        if (!lanes[l]) continue;
        int w = 0, h = 0, d = 0;
        if (tex) tex->size(r.ilod ? r.ilod[l] : 0, &w, &h, &d);
        int32_t v[4] = {w, h, d, 0};
        if (r.op == vm::TexOp::QueryLevels) v[0] = tex && tex->complete() ? 1 : 0;
        for (int c = 0; c < 4; ++c) std::memcpy(&r.result[c * W + l], &v[c], 4);
      }
      continue;
    }
    if (!tex) {
      fill(r, lanes, 0, 0, 0, 1);
      continue;
    }
    builtins::SampleOutput out;
    for (int c = 0; c < 4; ++c) out.rgba[c] = reinterpret_cast<float*>(r.result + c * W);
    if (r.op == vm::TexOp::Fetch) {
      builtins::FetchInput in;
      in.count = W;
      for (int c = 0; c < std::min(r.coordComponents, 3); ++c) in.coord[c] = r.icoord + c * W;
      in.lod = r.ilod;
      in.active = lanes;
      tex->fetch(in, out);
      continue;
    }
    builtins::SampleInput in;
    in.count = W;
    for (int c = 0; c < std::min(r.coordComponents, 3); ++c) in.coord[c] = r.coord + c * W;
    in.dref = r.shadow ? r.dref : nullptr;
    in.active = group == vm::kAllLanes ? nullptr : lanes;
    if (unit >= 0 && unit < builtins::kMaxTextureUnits) in.unitLodBias = lodBias(unit);
    switch (r.op) {
      case vm::TexOp::SampleLod: in.lod = r.lod; break;
      case vm::TexOp::SampleBias: in.bias = r.lod; [[fallthrough]];
      case vm::TexOp::Sample:
      case vm::TexOp::SampleGrad:
      case vm::TexOp::QueryLod:
        for (int c = 0; c < std::min(r.derivComponents, 3); ++c) {
          in.dPdx[c] = r.dPdx ? r.dPdx + c * W : nullptr;
          in.dPdy[c] = r.dPdy ? r.dPdy + c * W : nullptr;
        }
        in.quadDerivatives = r.quadDerivatives;
        break;
      default: break;
    }
    tex->sample(in, out);
  }
}

}  // namespace vgpu::ctx
