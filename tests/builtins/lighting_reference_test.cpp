// Checks the hand-computed lighting cases against an independent C++
// evaluation of GL 2.1 equation 2.5 on the same GLState. The generated
// vertex shader is checked against the same cases in ff_lighting_vm_test.cpp.
#include <algorithm>
#include <cmath>

#include "lighting_reference.h"
#include "test_util.h"

namespace vgpu::builtins {
namespace {

struct Result {
  glm::vec4 primary, secondary;
};

float power(float x, float e) { return x > 0 ? std::pow(x, e) : (e == 0 ? 1.0f : 0.0f); }

// Equation 2.5 for one face, written from the spec independently of the generator.
Result lightFace(const GLState& s, glm::vec4 v, glm::vec3 objNormal, glm::vec4 color, bool back) {
  glm::vec4 ve = s.modelView() * v;
  glm::vec3 V = glm::vec3(ve) / ve.w;
  glm::vec3 n = s.normalMatrix() * objNormal;
  if (s.normalize()) n = glm::normalize(n);
  if (back) n = -n;
  Material m = s.material(back ? 1 : 0);
  if (s.colorMaterial()) {
    GLenum f = s.colorMaterialFace();
    if (f == GL_FRONT_AND_BACK || f == (back ? GLenum(GL_BACK) : GLenum(GL_FRONT))) {
      GLenum mode = s.colorMaterialMode();
      if (mode == GL_AMBIENT || mode == GL_AMBIENT_AND_DIFFUSE) m.ambient = color;
      if (mode == GL_DIFFUSE || mode == GL_AMBIENT_AND_DIFFUSE) m.diffuse = color;
      if (mode == GL_SPECULAR) m.specular = color;
      if (mode == GL_EMISSION) m.emission = color;
    }
  }
  const LightModel& lm = s.lightModel();
  glm::vec3 c = glm::vec3(m.emission) + glm::vec3(m.ambient) * glm::vec3(lm.ambient);
  glm::vec3 spec(0);
  for (int i = 0; i < kMaxLights; ++i) {
    const Light& l = s.light(i);
    if (!l.enabled) continue;
    glm::vec3 VP;
    float att = 1, spot = 1;
    if (l.position.w != 0) {
      glm::vec3 P = glm::vec3(l.position) / l.position.w;
      VP = P - V;
      float d = glm::length(VP);
      VP /= d;
      att = 1.0f / (l.constantAttenuation + l.linearAttenuation * d + l.quadraticAttenuation * d * d);
      if (l.spotCutoff != 180) {
        float sd = glm::dot(-VP, glm::normalize(l.spotDirection));
        spot = sd >= std::cos(glm::radians(l.spotCutoff)) ? power(std::max(sd, 0.0f), l.spotExponent) : 0.0f;
      }
    } else {
      VP = glm::normalize(glm::vec3(l.position));
    }
    float nVP = std::max(glm::dot(n, VP), 0.0f);
    glm::vec3 eye = lm.localViewer ? -glm::normalize(V) : glm::vec3(0, 0, 1);
    glm::vec3 h = glm::normalize(VP + eye);
    float fi = nVP != 0 ? 1.0f : 0.0f;
    c += att * spot * (glm::vec3(m.ambient) * glm::vec3(l.ambient) + nVP * glm::vec3(m.diffuse) * glm::vec3(l.diffuse));
    spec += att * spot * fi * power(std::max(glm::dot(n, h), 0.0f), m.shininess) * glm::vec3(m.specular) *
            glm::vec3(l.specular);
  }
  Result r;
  if (lm.colorControl == GL_SEPARATE_SPECULAR_COLOR) {
    r.primary = glm::vec4(c, m.diffuse.a);
    r.secondary = glm::vec4(spec, 0);
  } else {
    r.primary = glm::vec4(c + spec, m.diffuse.a);
    r.secondary = glm::vec4(0);
  }
  r.primary = glm::clamp(r.primary, 0.0f, 1.0f);
  r.secondary = glm::clamp(r.secondary, 0.0f, 1.0f);
  return r;
}

TEST(LightingReference, HandValuesMatchEquation25) {
  auto cases = test::lightingCases();
  ASSERT_GE(cases.size(), 15u);
  for (const auto& lc : cases) {
    SCOPED_TRACE(lc.name);
    GLState s;
    lc.setup(s);
    s.Color4f(lc.color.r, lc.color.g, lc.color.b, lc.color.a);
    Result f = lightFace(s, lc.vertex, lc.normal, lc.color, false);
    test::expectNear(f.primary, lc.front, 1e-5f);
    test::expectNear(f.secondary, lc.frontSecondary, 1e-5f);
    if (lc.checkBack) {
      Result b = lightFace(s, lc.vertex, lc.normal, lc.color, true);
      test::expectNear(b.primary, lc.back, 1e-5f);
    }
  }
}

TEST(LightingReference, CasesCoverEveryLightingFeature) {
  auto cases = test::lightingCases();
  bool twoSide = false, local = false, spot = false, point = false, separate = false, colorMaterial = false;
  for (const auto& lc : cases) {
    GLState s;
    lc.setup(s);
    VertexKey k = makeVertexKey(s, 0);
    EXPECT_TRUE(k.lighting) << lc.name;
    twoSide |= k.twoSide;
    local |= k.localViewer;
    spot |= k.spotMask != 0;
    point |= (k.positionalMask & ~k.spotMask) != 0;
    separate |= k.separateSpecular;
    colorMaterial |= k.colorMaterial;
  }
  EXPECT_TRUE(twoSide && local && spot && point && separate && colorMaterial);
}

}  // namespace
}  // namespace vgpu::builtins
