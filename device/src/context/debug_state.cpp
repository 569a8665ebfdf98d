// The GL state of a draw as the debugger shows it (`info draw`), taken when the draw starts.
#include <algorithm>

#include "context.h"

namespace vgpu::ctx {

namespace {

// GL 2.1's capabilities that affect a draw (not the client arrays), in the order `info draw`
// lists the enabled ones.
constexpr GLenum kCapabilities[] = {
    GL_ALPHA_TEST, GL_BLEND, GL_COLOR_LOGIC_OP, GL_CULL_FACE, GL_DEPTH_TEST, GL_DEPTH_CLAMP, GL_STENCIL_TEST,
    GL_SCISSOR_TEST, GL_DITHER, GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE,
    GL_SAMPLE_COVERAGE, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT, GL_POLYGON_SMOOTH,
    GL_POLYGON_STIPPLE, GL_LINE_SMOOTH, GL_LINE_STIPPLE, GL_POINT_SMOOTH, GL_POINT_SPRITE,
    GL_VERTEX_PROGRAM_POINT_SIZE, GL_VERTEX_PROGRAM_TWO_SIDE, GL_LIGHTING, GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3,
    GL_LIGHT4, GL_LIGHT5, GL_LIGHT6, GL_LIGHT7, GL_COLOR_MATERIAL, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_FOG,
    GL_COLOR_SUM, GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2, GL_CLIP_PLANE3, GL_CLIP_PLANE4, GL_CLIP_PLANE5,
    GL_TEXTURE_CUBE_MAP_SEAMLESS, GL_AUTO_NORMAL,
};

GLenum targetOfSampler(frontend::BaseType b) {
  using B = frontend::BaseType;
  switch (b) {
    case B::Sampler1D: case B::Sampler1DShadow: case B::ISampler1D: case B::USampler1D: return GL_TEXTURE_1D;
    case B::Sampler2D: case B::Sampler2DShadow: case B::ISampler2D: case B::USampler2D: return GL_TEXTURE_2D;
    case B::Sampler3D: case B::ISampler3D: case B::USampler3D: return GL_TEXTURE_3D;
    case B::SamplerCube: case B::SamplerCubeShadow: case B::ISamplerCube: case B::USamplerCube:
      return GL_TEXTURE_CUBE_MAP;
    default: return 0;
  }
}

}  // namespace

DebugDrawState Context::debugDrawState(GLenum mode, int count, bool indexed, const raster::DrawState& s,
                                       const raster::Framebuffer& target, const ProgramObject* p) {
  DebugDrawState d;
  d.mode = mode;
  d.count = count;
  d.indexed = indexed;
  d.program = p ? current_ : 0;
  d.drawFramebuffer = drawFbo_;
  d.width = target.width();
  d.height = target.height();
  for (GLenum cap : kCapabilities) {
    bool on = false;
    if (capability(cap, &on) && on) d.enabled.push_back(cap);
  }
  auto texture = [&](int unit, GLenum t, std::string sampler) {
    DebugDrawState::Texture x;
    x.unit = unit;
    x.target = t;
    x.name = textureName(unit, t);
    x.sampler = std::move(sampler);
    if (const builtins::Texture* tex = boundTexture(unit, t)) {
      x.complete = tex->complete();
      const builtins::SamplerState& ss = tex->sampler();
      const builtins::TextureLevel& base = tex->level(0, std::clamp(ss.baseLevel, 0, 31));
      x.width = base.width;
      x.height = base.height;
      x.depth = base.depth;
      x.internalFormat = base.format.sized;
      x.minFilter = ss.minFilter;
      x.magFilter = ss.magFilter;
      x.wrapS = ss.wrapS;
      x.wrapT = ss.wrapT;
      x.compareMode = ss.compareMode;
    }
    d.textures.push_back(std::move(x));
  };
  if (p && p->stage[1]) {
    // The units the program's samplers name (their values are the units).
    for (const UniformSlot& slot : p->slots) {
      const GLenum t = targetOfSampler(slot.type.base);
      if (!t) continue;
      for (const UniformSlot::Target& st : slot.targets) {
        const uint32_t* storage = p->stage[st.stage] ? p->stage[st.stage]->storage(st.id) : nullptr;
        if (!storage) continue;
        texture(int32_t(storage[st.offset]), t, slot.name);
        break;
      }
    }
  } else {
    // The fixed function samples each unit's enabled target of highest precedence.
    for (int u = 0; u < builtins::kMaxTextureUnits; ++u) {
      const builtins::TextureUnit& tu = ff_.unit(u);
      GLenum t = tu.enabledCube ? GL_TEXTURE_CUBE_MAP : tu.enabled3D ? GL_TEXTURE_3D : tu.enabled2D ? GL_TEXTURE_2D
                 : tu.enabled1D ? GL_TEXTURE_1D : 0;
      if (t) texture(u, t, "");
    }
  }
  d.viewport[0] = s.viewport.x, d.viewport[1] = s.viewport.y;
  d.viewport[2] = s.viewport.width, d.viewport[3] = s.viewport.height;
  d.scissor[0] = s.scissor.x, d.scissor[1] = s.scissor.y;
  d.scissor[2] = s.scissor.width, d.scissor[3] = s.scissor.height;
  d.depthRange[0] = s.depthNear, d.depthRange[1] = s.depthFar;
  d.depthFunc = GLenum(s.depthFunc);
  d.depthMask = s.depthWrite;
  d.blendSrcRGB = GLenum(s.blend.srcRGB), d.blendDstRGB = GLenum(s.blend.dstRGB);
  d.blendSrcAlpha = GLenum(s.blend.srcAlpha), d.blendDstAlpha = GLenum(s.blend.dstAlpha);
  d.blendEquationRGB = GLenum(s.blend.eqRGB), d.blendEquationAlpha = GLenum(s.blend.eqAlpha);
  std::copy(s.blendColor.begin(), s.blendColor.end(), d.blendColor);
  d.alphaFunc = GLenum(s.alphaFunc);
  d.alphaRef = s.alphaRef;
  const raster::StencilFace* faces[2] = {&s.stencilFront, &s.stencilBack};
  for (int f = 0; f < 2; ++f) {
    DebugDrawState::Stencil& o = d.stencil[f];
    o.func = GLenum(faces[f]->func);
    o.ref = faces[f]->ref;
    o.valueMask = faces[f]->valueMask;
    o.writeMask = faces[f]->writeMask;
    o.fail = GLenum(faces[f]->sfail);
    o.depthFail = GLenum(faces[f]->dpfail);
    o.pass = GLenum(faces[f]->dppass);
  }
  for (int c = 0; c < 4; ++c) d.colorMask[c] = s.colorMask[0][size_t(c)];
  d.colorWrites = s.colorWrites;
  d.logicOp = GLenum(s.logicOp);
  d.cullFace = GLenum(s.cullFace);
  d.frontFace = GLenum(s.frontFace);
  d.polygonMode[0] = GLenum(s.polygonModeFront);
  d.polygonMode[1] = GLenum(s.polygonModeBack);
  d.shadeModel = ff_.shadeModel();
  d.lineWidth = s.lineWidth;
  d.pointSize = s.pointSize;
  d.polygonOffset[0] = s.offsetFactor;
  d.polygonOffset[1] = s.offsetUnits;
  return d;
}

}  // namespace vgpu::ctx
