// Fixed-function state keys: the enables and modes that select a generated
// shader. Numeric state is read from gl_* uniforms and is not part of a key.
#include <sstream>

#include "gl_enums.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {

namespace {

// Texture target a unit uses: the highest-priority enabled target (GL 2.1 3.8.15).
GLenum unitTarget(const TextureUnit& u) {
  if (u.enabledCube) return GL_TEXTURE_CUBE_MAP;
  if (u.enabled3D) return GL_TEXTURE_3D;
  if (u.enabled2D) return GL_TEXTURE_2D;
  if (u.enabled1D) return GL_TEXTURE_1D;
  return 0;
}

const char* name(GLenum e) {
  switch (e) {
    case GL_OBJECT_LINEAR: return "object-linear";
    case GL_EYE_LINEAR: return "eye-linear";
    case GL_SPHERE_MAP: return "sphere-map";
    case GL_NORMAL_MAP: return "normal-map";
    case GL_REFLECTION_MAP: return "reflection-map";
    case GL_AMBIENT: return "ambient";
    case GL_DIFFUSE: return "diffuse";
    case GL_SPECULAR: return "specular";
    case GL_EMISSION: return "emission";
    case GL_AMBIENT_AND_DIFFUSE: return "ambient-and-diffuse";
    case GL_TEXTURE_1D: return "1D";
    case GL_TEXTURE_2D: return "2D";
    case GL_TEXTURE_3D: return "3D";
    case GL_TEXTURE_CUBE_MAP: return "cube";
    case GL_MODULATE: return "modulate";
    case GL_REPLACE: return "replace";
    case GL_DECAL: return "decal";
    case GL_BLEND: return "blend";
    case GL_ADD: return "add";
    case GL_COMBINE: return "combine";
    case GL_ADD_SIGNED: return "add-signed";
    case GL_INTERPOLATE: return "interpolate";
    case GL_SUBTRACT: return "subtract";
    case GL_DOT3_RGB: return "dot3-rgb";
    case GL_DOT3_RGBA: return "dot3-rgba";
    case GL_ALPHA: return "alpha";
    case GL_LUMINANCE: return "luminance";
    case GL_LUMINANCE_ALPHA: return "luminance-alpha";
    case GL_INTENSITY: return "intensity";
    case GL_RGB: return "rgb";
    case GL_RGBA: return "rgba";
    case GL_LINEAR: return "linear";
    case GL_EXP: return "exp";
    case GL_EXP2: return "exp2";
    default: return "?";
  }
}

struct Hasher {
  size_t h = 1469598103934665603ull;
  void add(uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= (v >> (i * 8)) & 0xff;
      h *= 1099511628211ull;
    }
  }
  void add(float f) {
    uint32_t bits;
    static_assert(sizeof bits == sizeof f);
    __builtin_memcpy(&bits, &f, 4);
    add(uint64_t(bits));
  }
};

}  // namespace

VertexKey makeVertexKey(const GLState& s, uint32_t texCoordsNeeded) {
  VertexKey k;
  k.lighting = s.lighting();
  if (k.lighting) {
    const LightModel& lm = s.lightModel();
    k.twoSide = lm.twoSide;
    k.localViewer = lm.localViewer;
    k.separateSpecular = lm.colorControl == GL_SEPARATE_SPECULAR_COLOR;
    for (int i = 0; i < kMaxLights; ++i) {
      const Light& l = s.light(i);
      if (!l.enabled) continue;
      k.lightMask |= uint8_t(1u << i);
      if (l.position.w != 0) {
        k.positionalMask |= uint8_t(1u << i);
        // Mesa applies spot cones (and attenuation) to positional lights only.
        if (l.spotCutoff != 180) k.spotMask |= uint8_t(1u << i);
      }
    }
    k.colorMaterial = s.colorMaterial();
    if (k.colorMaterial) {
      GLenum f = s.colorMaterialFace();
      k.colorMaterialFaces = uint8_t((f != GL_BACK ? 1 : 0) | (f != GL_FRONT ? 2 : 0));
      k.colorMaterialMode = s.colorMaterialMode();
    }
  }
  uint32_t mask = texCoordsNeeded;
  for (int u = 0; u < kMaxTextureUnits; ++u)
    if (unitTarget(s.unit(u))) mask |= 1u << u;
  k.texCoordMask = uint8_t(mask & ((1u << kMaxTextureUnits) - 1));
  bool needNormal = k.lighting;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!(k.texCoordMask & (1u << u))) continue;
    for (int c = 0; c < 4; ++c) {
      const TexGen& g = s.unit(u).gen[c];
      if (!g.enabled) continue;
      k.texGen[u][c] = g.mode;
      if (g.mode == GL_SPHERE_MAP || g.mode == GL_NORMAL_MAP || g.mode == GL_REFLECTION_MAP) needNormal = true;
    }
  }
  if (needNormal) {
    k.normalize = s.normalize();
    k.rescaleNormal = s.rescaleNormal();
  }
  k.fogCoordSource = s.fog().coordSource == GL_FOG_COORD;
  k.pointAttenuation = s.point().distanceAttenuation != glm::vec3(1, 0, 0);
  for (int i = 0; i < kMaxClipPlanes; ++i)
    if (s.clipPlane(i).enabled) k.clipVertex = true;
  return k;
}

FragmentKey makeFragmentKey(const GLState& s, const TextureLookup& textures, bool userVertexShader) {
  FragmentKey k;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    GLenum target = unitTarget(s.unit(u));
    if (!target) continue;
    const Texture* tex = textures ? textures(u, target) : nullptr;
    // GL 2.1 3.8.10: an incomplete texture disables texturing on its unit.
    if (!tex || !tex->complete()) continue;
    FragmentUnitKey& uk = k.units[u];
    const TexEnv& env = s.unit(u).env;
    uk.target = target;
    uk.baseFormat = tex->baseFormat();
    uk.shadow = tex->isDepth() && tex->sampler().compareMode == GL_COMPARE_R_TO_TEXTURE &&
                target != GL_TEXTURE_CUBE_MAP && target != GL_TEXTURE_3D;
    uk.mode = env.mode;
    if (env.mode == GL_COMBINE) {
      uk.combineRgb = env.combineRgb;
      uk.combineAlpha = env.combineAlpha;
      uk.srcRgb = env.srcRgb;
      uk.srcAlpha = env.srcAlpha;
      uk.operandRgb = env.operandRgb;
      uk.operandAlpha = env.operandAlpha;
      uk.rgbScale = env.rgbScale != 1;
      uk.alphaScale = env.alphaScale != 1;
      uk.rgbScaleValue = env.rgbScale;
      uk.alphaScaleValue = env.alphaScale;
    }
  }
  // Crossbar sources (GL_TEXTUREn) on a unit without a usable texture: the
  // referencing unit passes its input through, as if its texturing were off.
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    FragmentUnitKey& uk = k.units[u];
    if (uk.mode != GL_COMBINE) continue;
    for (int a = 0; a < 3; ++a)
      for (GLenum src : {uk.srcRgb[a], uk.srcAlpha[a]})
        if (src >= GL_TEXTURE0 && src < GL_TEXTURE0 + kMaxTextureUnits && !k.units[src - GL_TEXTURE0].target)
          uk = FragmentUnitKey{};
  }
  bool separate = s.lightModel().colorControl == GL_SEPARATE_SPECULAR_COLOR;
  // Section 3.9: with fixed-function lighting colour sum always applies; with
  // SINGLE_COLOR the secondary colour is zero, so only the separate case matters.
  k.colorSum = s.colorSum() || (!userVertexShader && s.lighting() && separate);
  k.fogMode = s.fogEnabled() ? s.fog().mode : 0;
  return k;
}

std::string describe(const VertexKey& k) {
  std::ostringstream o;
  o << "vertex:";
  if (k.lighting) {
    o << " lighting(";
    bool first = true;
    for (int i = 0; i < kMaxLights; ++i) {
      if (!(k.lightMask & (1u << i))) continue;
      o << (first ? "" : " ") << "light" << i << "="
        << ((k.spotMask >> i) & 1 ? "spot" : (k.positionalMask >> i) & 1 ? "point" : "directional");
      first = false;
    }
    o << ")";
    if (k.twoSide) o << " two-side";
    if (k.localViewer) o << " local-viewer";
    if (k.separateSpecular) o << " separate-specular";
    if (k.colorMaterial)
      o << " color-material(" << ((k.colorMaterialFaces & 1) ? "front" : "") << ((k.colorMaterialFaces == 3) ? "+" : "")
        << ((k.colorMaterialFaces & 2) ? "back" : "") << " " << name(k.colorMaterialMode) << ")";
  }
  if (k.normalize) o << " normalize";
  if (k.rescaleNormal) o << " rescale-normal";
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!(k.texCoordMask & (1u << u))) continue;
    o << " texcoord" << u;
    bool any = false;
    for (int c = 0; c < 4; ++c) {
      if (!k.texGen[u][c]) continue;
      o << (any ? "," : "(") << "STRQ"[c] << "=" << name(k.texGen[u][c]);
      any = true;
    }
    if (any) o << ")";
  }
  o << " fog-source=" << (k.fogCoordSource ? "coord" : "depth");
  if (k.pointAttenuation) o << " point-attenuation";
  if (k.clipVertex) o << " clip-vertex";
  return o.str();
}

std::string describe(const FragmentKey& k) {
  std::ostringstream o;
  o << "fragment:";
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const FragmentUnitKey& uk = k.units[u];
    if (!uk.target) continue;
    o << " unit" << u << "(" << name(uk.target) << (uk.shadow ? " shadow" : "") << " " << name(uk.baseFormat) << " "
      << name(uk.mode);
    if (uk.mode == GL_COMBINE) o << " rgb=" << name(uk.combineRgb) << " alpha=" << name(uk.combineAlpha);
    o << ")";
  }
  if (k.colorSum) o << " color-sum";
  if (k.fogMode) o << " fog=" << name(k.fogMode);
  return o.str();
}

size_t hashKey(const VertexKey& k) {
  Hasher h;
  h.add(uint64_t(k.lighting) | uint64_t(k.twoSide) << 1 | uint64_t(k.localViewer) << 2 |
        uint64_t(k.separateSpecular) << 3 | uint64_t(k.normalize) << 4 | uint64_t(k.rescaleNormal) << 5 |
        uint64_t(k.colorMaterial) << 6 | uint64_t(k.fogCoordSource) << 7 | uint64_t(k.pointAttenuation) << 8 |
        uint64_t(k.clipVertex) << 9);
  h.add(uint64_t(k.colorMaterialFaces) | uint64_t(k.lightMask) << 8 | uint64_t(k.positionalMask) << 16 |
        uint64_t(k.spotMask) << 24 | uint64_t(k.texCoordMask) << 32);
  h.add(uint64_t(k.colorMaterialMode));
  for (const auto& u : k.texGen)
    for (GLenum m : u) h.add(uint64_t(m));
  return h.h;
}

size_t hashKey(const FragmentKey& k) {
  Hasher h;
  for (const FragmentUnitKey& u : k.units) {
    h.add(uint64_t(u.target) | uint64_t(u.baseFormat) << 32);
    h.add(uint64_t(u.mode) | uint64_t(u.shadow) << 32 | uint64_t(u.rgbScale) << 33 | uint64_t(u.alphaScale) << 34);
    if (u.mode != GL_COMBINE) continue;
    h.add(uint64_t(u.combineRgb) | uint64_t(u.combineAlpha) << 32);
    for (int a = 0; a < 3; ++a) {
      h.add(uint64_t(u.srcRgb[a]) | uint64_t(u.srcAlpha[a]) << 32);
      h.add(uint64_t(u.operandRgb[a]) | uint64_t(u.operandAlpha[a]) << 32);
    }
    h.add(u.rgbScaleValue);
    h.add(u.alphaScaleValue);
  }
  h.add(uint64_t(k.colorSum) | uint64_t(k.fogMode) << 8);
  return h.h;
}

}  // namespace vgpu::builtins
