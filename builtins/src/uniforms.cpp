// The gl_* built-in uniforms of GLSL 1.20 section 7.5, computed from GLState.
// Each leaf name resolves once to a table entry; evaluation is a plain
// function call per element.
#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/type_ptr.hpp>

#include "gl_enums.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {

namespace {

using Fn = void (*)(const GLState&, int, float*);

struct Entry {
  const char* base;    // "gl_LightSource"
  const char* member;  // "position", or "" for non-struct uniforms
  int arrayLength;     // 0: not an array
  int columns, rows;
  uint32_t groups;
  Fn fn;
};

constexpr uint32_t bit(StateGroup g) { return 1u << g; }
constexpr uint32_t kMV = bit(kGroupModelView), kP = bit(kGroupProjection), kTex = bit(kGroupTexMatrix);
constexpr uint32_t kLights = bit(kGroupLights), kMat = bit(kGroupMaterial), kLM = bit(kGroupLightModel);

void put(float* out, const glm::mat4& m) { std::memcpy(out, glm::value_ptr(m), 16 * sizeof(float)); }
void put(float* out, const glm::mat3& m) { std::memcpy(out, glm::value_ptr(m), 9 * sizeof(float)); }
void put(float* out, const glm::vec4& v) { std::memcpy(out, glm::value_ptr(v), 4 * sizeof(float)); }
void put(float* out, const glm::vec3& v) { std::memcpy(out, glm::value_ptr(v), 3 * sizeof(float)); }

const Material& material(const GLState& s, bool back) { return s.material(back ? 1 : 0); }

// halfVector as Mesa derives it for every light: normalize(normalize(P) + (0,0,1)),
// the infinite-viewer half vector, with w = 1.
glm::vec4 halfVector(const Light& l) {
  glm::vec3 p = glm::vec3(l.position);
  float len = glm::length(p);
  if (len > 0) p /= len;
  p += glm::vec3(0, 0, 1);
  len = glm::length(p);
  if (len > 0) p /= len;
  return glm::vec4(p, 1);
}

#define MAT4(NAME, LEN, GROUPS, EXPR)                                                              \
  Entry { NAME, "", LEN, 4, 4, GROUPS, [](const GLState& s, int i, float* o) { (void)i; put(o, EXPR); } }
#define VEC4(BASE, MEMBER, LEN, GROUPS, EXPR)                                                      \
  Entry { BASE, MEMBER, LEN, 1, 4, GROUPS, [](const GLState& s, int i, float* o) { (void)s; (void)i; put(o, EXPR); } }
#define FLOAT(BASE, MEMBER, LEN, GROUPS, EXPR)                                                     \
  Entry { BASE, MEMBER, LEN, 1, 1, GROUPS, [](const GLState& s, int i, float* o) { (void)s; (void)i; o[0] = (EXPR); } }

#define LIGHT_PRODUCT(BASE, BACK)                                                                  \
  VEC4(BASE, "ambient", kMaxLights, kLights | kMat, s.light(i).ambient * material(s, BACK).ambient),  \
  VEC4(BASE, "diffuse", kMaxLights, kLights | kMat, s.light(i).diffuse * material(s, BACK).diffuse),  \
  VEC4(BASE, "specular", kMaxLights, kLights | kMat, s.light(i).specular * material(s, BACK).specular)

#define MATERIAL(BASE, BACK)                                                   \
  VEC4(BASE, "emission", 0, kMat, material(s, BACK).emission),                 \
  VEC4(BASE, "ambient", 0, kMat, material(s, BACK).ambient),                   \
  VEC4(BASE, "diffuse", 0, kMat, material(s, BACK).diffuse),                   \
  VEC4(BASE, "specular", 0, kMat, material(s, BACK).specular),                 \
  FLOAT(BASE, "shininess", 0, kMat, material(s, BACK).shininess)

// e + a * a_cs, with the diffuse alpha (the alpha GL's lighting produces).
glm::vec4 sceneColor(const GLState& s, bool back) {
  const Material& m = material(s, back);
  return glm::vec4(glm::vec3(m.emission) + glm::vec3(m.ambient) * glm::vec3(s.lightModel().ambient), m.diffuse.a);
}

#define PLANE(NAME, C, MEMBER, GROUP) \
  VEC4(NAME, "", kMaxTextureUnits, bit(GROUP), s.unit(i).gen[C].MEMBER)

const Entry kEntries[] = {
    MAT4("gl_ModelViewMatrix", 0, kMV, s.modelView()),
    MAT4("gl_ModelViewMatrixInverse", 0, kMV, s.modelViewInverse()),
    MAT4("gl_ModelViewMatrixTranspose", 0, kMV, glm::transpose(s.modelView())),
    MAT4("gl_ModelViewMatrixInverseTranspose", 0, kMV, glm::transpose(s.modelViewInverse())),
    MAT4("gl_ProjectionMatrix", 0, kP, s.projection()),
    MAT4("gl_ProjectionMatrixInverse", 0, kP, s.projectionInverse()),
    MAT4("gl_ProjectionMatrixTranspose", 0, kP, glm::transpose(s.projection())),
    MAT4("gl_ProjectionMatrixInverseTranspose", 0, kP, glm::transpose(s.projectionInverse())),
    MAT4("gl_ModelViewProjectionMatrix", 0, kMV | kP, s.modelViewProjection()),
    MAT4("gl_ModelViewProjectionMatrixInverse", 0, kMV | kP, s.modelViewProjectionInverse()),
    MAT4("gl_ModelViewProjectionMatrixTranspose", 0, kMV | kP, glm::transpose(s.modelViewProjection())),
    MAT4("gl_ModelViewProjectionMatrixInverseTranspose", 0, kMV | kP,
         glm::transpose(s.modelViewProjectionInverse())),
    MAT4("gl_TextureMatrix", kMaxTextureUnits, kTex, s.textureMatrix(i)),
    MAT4("gl_TextureMatrixInverse", kMaxTextureUnits, kTex, s.textureMatrixInverse(i)),
    MAT4("gl_TextureMatrixTranspose", kMaxTextureUnits, kTex, glm::transpose(s.textureMatrix(i))),
    MAT4("gl_TextureMatrixInverseTranspose", kMaxTextureUnits, kTex, glm::transpose(s.textureMatrixInverse(i))),
    Entry{"gl_NormalMatrix", "", 0, 3, 3, kMV, [](const GLState& s, int, float* o) { put(o, s.normalMatrix()); }},
    FLOAT("gl_NormalScale", "", 0, kMV, s.normalScale()),

    FLOAT("gl_DepthRange", "near", 0, bit(kGroupDepthRange), s.depthNear()),
    FLOAT("gl_DepthRange", "far", 0, bit(kGroupDepthRange), s.depthFar()),
    FLOAT("gl_DepthRange", "diff", 0, bit(kGroupDepthRange), s.depthFar() - s.depthNear()),

    VEC4("gl_ClipPlane", "", kMaxClipPlanes, bit(kGroupClip), s.clipPlane(i).eyePlane),

    FLOAT("gl_Point", "size", 0, bit(kGroupPoint), s.point().size),
    FLOAT("gl_Point", "sizeMin", 0, bit(kGroupPoint), s.point().sizeMin),
    FLOAT("gl_Point", "sizeMax", 0, bit(kGroupPoint), s.point().sizeMax),
    FLOAT("gl_Point", "fadeThresholdSize", 0, bit(kGroupPoint), s.point().fadeThreshold),
    FLOAT("gl_Point", "distanceConstantAttenuation", 0, bit(kGroupPoint), s.point().distanceAttenuation.x),
    FLOAT("gl_Point", "distanceLinearAttenuation", 0, bit(kGroupPoint), s.point().distanceAttenuation.y),
    FLOAT("gl_Point", "distanceQuadraticAttenuation", 0, bit(kGroupPoint), s.point().distanceAttenuation.z),

    MATERIAL("gl_FrontMaterial", false),
    MATERIAL("gl_BackMaterial", true),

    VEC4("gl_LightSource", "ambient", kMaxLights, kLights, s.light(i).ambient),
    VEC4("gl_LightSource", "diffuse", kMaxLights, kLights, s.light(i).diffuse),
    VEC4("gl_LightSource", "specular", kMaxLights, kLights, s.light(i).specular),
    VEC4("gl_LightSource", "position", kMaxLights, kLights, s.light(i).position),
    VEC4("gl_LightSource", "halfVector", kMaxLights, kLights, halfVector(s.light(i))),
    Entry{"gl_LightSource", "spotDirection", kMaxLights, 1, 3, kLights,
          [](const GLState& s, int i, float* o) { put(o, s.light(i).spotDirection); }},
    FLOAT("gl_LightSource", "spotExponent", kMaxLights, kLights, s.light(i).spotExponent),
    FLOAT("gl_LightSource", "spotCutoff", kMaxLights, kLights, s.light(i).spotCutoff),
    // cos(cutoff). GLSL 1.20 says -1 for the 180-degree (non-spot) cutoff; Mesa
    // clamps it to 0 (measured with Mesa 22.3), and results are compared with Mesa.
    FLOAT("gl_LightSource", "spotCosCutoff", kMaxLights, kLights,
          std::max(0.0f, float(std::cos(double(s.light(i).spotCutoff) * M_PI / 180.0)))),
    FLOAT("gl_LightSource", "constantAttenuation", kMaxLights, kLights, s.light(i).constantAttenuation),
    FLOAT("gl_LightSource", "linearAttenuation", kMaxLights, kLights, s.light(i).linearAttenuation),
    FLOAT("gl_LightSource", "quadraticAttenuation", kMaxLights, kLights, s.light(i).quadraticAttenuation),

    VEC4("gl_LightModel", "ambient", 0, kLM, s.lightModel().ambient),
    VEC4("gl_FrontLightModelProduct", "sceneColor", 0, kMat | kLM, sceneColor(s, false)),
    VEC4("gl_BackLightModelProduct", "sceneColor", 0, kMat | kLM, sceneColor(s, true)),
    LIGHT_PRODUCT("gl_FrontLightProduct", false),
    LIGHT_PRODUCT("gl_BackLightProduct", true),

    VEC4("gl_TextureEnvColor", "", kMaxTextureUnits, bit(kGroupTexEnv), s.unit(i).env.color),
    PLANE("gl_EyePlaneS", 0, eyePlane, kGroupTexGen),
    PLANE("gl_EyePlaneT", 1, eyePlane, kGroupTexGen),
    PLANE("gl_EyePlaneR", 2, eyePlane, kGroupTexGen),
    PLANE("gl_EyePlaneQ", 3, eyePlane, kGroupTexGen),
    PLANE("gl_ObjectPlaneS", 0, objectPlane, kGroupTexGen),
    PLANE("gl_ObjectPlaneT", 1, objectPlane, kGroupTexGen),
    PLANE("gl_ObjectPlaneR", 2, objectPlane, kGroupTexGen),
    PLANE("gl_ObjectPlaneQ", 3, objectPlane, kGroupTexGen),

    VEC4("gl_Fog", "color", 0, bit(kGroupFog), s.fog().color),
    FLOAT("gl_Fog", "density", 0, bit(kGroupFog), s.fog().density),
    FLOAT("gl_Fog", "start", 0, bit(kGroupFog), s.fog().start),
    FLOAT("gl_Fog", "end", 0, bit(kGroupFog), s.fog().end),
    // Mesa's guard: equal start and end give scale 1 instead of infinity.
    FLOAT("gl_Fog", "scale", 0, bit(kGroupFog),
          s.fog().end == s.fog().start ? 1.0f : 1.0f / (s.fog().end - s.fog().start)),
};

// Splits "base[index].member"; index -1 when absent.
bool parseName(const std::string& name, std::string* base, int* index, std::string* member) {
  size_t i = 0;
  while (i < name.size() && name[i] != '[' && name[i] != '.') ++i;
  *base = name.substr(0, i);
  *index = -1;
  member->clear();
  if (i < name.size() && name[i] == '[') {
    size_t close = name.find(']', i);
    if (close == std::string::npos || close == i + 1) return false;
    int v = 0;
    for (size_t k = i + 1; k < close; ++k) {
      if (name[k] < '0' || name[k] > '9' || v > 100000) return false;
      v = v * 10 + (name[k] - '0');
    }
    *index = v;
    i = close + 1;
  }
  if (i < name.size()) {
    if (name[i] != '.') return false;
    *member = name.substr(i + 1);
    if (member->empty() || member->find_first_of("[].") != std::string::npos) return false;
  }
  return true;
}

}  // namespace

bool BuiltinUniform::resolve(const std::string& name, int arraySize, BuiltinUniform* out, std::string* error) {
  std::string base, member;
  int index = -1;
  if (!parseName(name, &base, &index, &member)) {
    *error = "malformed built-in uniform name '" + name + "'";
    return false;
  }
  bool baseKnown = false;
  for (const Entry& e : kEntries) {
    if (base != e.base) continue;
    baseKnown = true;
    if (member != e.member) continue;
    int first = index < 0 ? 0 : index;
    int count = arraySize < 1 ? 1 : arraySize;
    // glslang sizes some built-in arrays by other limits than GL does (gl_TextureEnvColor by
    // the image units); elements past GL's array evaluate to zero.
    if (e.arrayLength == 0 ? (index >= 0 || count != 1) : first >= e.arrayLength) {
      *error = "built-in uniform '" + name + "' indexes outside " + base +
               (e.arrayLength ? "[" + std::to_string(e.arrayLength) + "]" : std::string(" (not an array)"));
      return false;
    }
    out->fn_ = e.fn;
    out->length_ = e.arrayLength == 0 ? 1 : e.arrayLength;
    out->first_ = first;
    out->count_ = count;
    out->components_ = e.columns * e.rows;
    out->type_ = frontend::Type{frontend::BaseType::Float, e.columns, e.rows};
    out->groups_ = e.groups;
    return true;
  }
  *error = baseKnown ? "'" + base + "' has no member '" + member + "'"
                     : "unknown built-in uniform '" + name + "'";
  return false;
}

bool BuiltinUniform::resolve(const frontend::Uniform& leaf, BuiltinUniform* out, std::string* error) {
  if (!resolve(leaf.name, leaf.arraySize, out, error)) return false;
  if (leaf.type != out->type_) {
    *error = "built-in uniform '" + leaf.name + "' has an unexpected type (" + std::to_string(leaf.type.columns) +
             "x" + std::to_string(leaf.type.rows) + " components, expected " + std::to_string(out->type_.columns) +
             "x" + std::to_string(out->type_.rows) + ")";
    return false;
  }
  if (leaf.arraySize > 1 && leaf.elementStride != 0 && int(leaf.elementStride) != out->components_) {
    *error = "built-in uniform '" + leaf.name + "' has an unexpected element stride";
    return false;
  }
  return true;
}

void BuiltinUniform::evaluate(const GLState& state, float* out) const {
  for (int k = 0; k < count_; ++k) {
    if (first_ + k < length_) {
      fn_(state, first_ + k, out + k * components_);
    } else {
      std::fill(out + k * components_, out + (k + 1) * components_, 0.0f);
    }
  }
}

bool BuiltinUniformTable::build(const std::vector<frontend::Uniform>& uniforms, std::string* error) {
  leaves_.clear();
  lastGeneration_ = 0;
  for (const frontend::Uniform& u : uniforms) {
    if (!u.builtin && u.name.rfind("gl_", 0) != 0) continue;
    Leaf leaf;
    if (!BuiltinUniform::resolve(u, &leaf.uniform, error)) return false;
    leaf.variableId = u.variableId;
    leaf.scalarOffset = u.scalarOffset;
    leaves_.push_back(leaf);
  }
  return true;
}

int BuiltinUniformTable::update(const GLState& state,
                                const std::function<uint32_t*(uint32_t variableId)>& storageOf) {
  if (lastGeneration_ == state.generation()) return 0;
  bool all = lastGeneration_ == 0;
  uint32_t changed = 0;
  for (int g = 0; g < int(kGroupCount); ++g)
    if (all || state.version(StateGroup(g)) != lastVersions_[g]) changed |= 1u << g;
  int written = 0;
  for (const Leaf& leaf : leaves_) {
    if (!(leaf.uniform.groupMask() & changed)) continue;
    uint32_t* dst = storageOf(leaf.variableId);
    if (!dst) continue;
    scratch_.resize(size_t(leaf.uniform.scalars()));
    leaf.uniform.evaluate(state, scratch_.data());
    std::memcpy(dst + leaf.scalarOffset, scratch_.data(), scratch_.size() * sizeof(float));
    ++written;
  }
  for (int g = 0; g < int(kGroupCount); ++g) lastVersions_[g] = state.version(StateGroup(g));
  lastGeneration_ = state.generation();
  return written;
}

}  // namespace vgpu::builtins
