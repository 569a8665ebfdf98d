// GL 2.1 lighting (section 2.14.1) reference cases: state set-up through
// GLState, one vertex, and the colours the fixed-function vertex stage must
// produce, worked out by hand from equation 2.5. ff_lighting_vm_test.cpp runs
// the generated vertex shader on the VM for each case and compares
// gl_FrontColor / gl_BackColor / gl_FrontSecondaryColor with these values;
// lighting_reference_test.cpp checks the values against an independent C++
// evaluation of the same equations.
#pragma once

#include <functional>
#include <string>
#include <vector>

#define GL_GLEXT_PROTOTYPES 0
#include <GL/gl.h>
#include <GL/glext.h>

#include <glm/glm.hpp>

#include "vgpu/builtins.h"

namespace vgpu::builtins::test {

struct LightingCase {
  std::string name;
  std::function<void(GLState&)> setup;
  glm::vec4 vertex{0, 0, 0, 1};  // object coordinates (gl_Vertex)
  glm::vec3 normal{0, 0, 1};     // gl_Normal
  glm::vec4 color{1, 1, 1, 1};   // gl_Color
  glm::vec4 front;               // expected gl_FrontColor
  glm::vec4 frontSecondary{0, 0, 0, 0};  // expected gl_FrontSecondaryColor
  bool checkBack = false;
  glm::vec4 back{0};             // expected gl_BackColor (two-sided cases)
};

inline void setLight(GLState& s, int i, GLenum pname, std::initializer_list<float> v) {
  s.Lightfv(GL_LIGHT0 + i, pname, v.begin());
}
inline void setMaterial(GLState& s, GLenum face, GLenum pname, std::initializer_list<float> v) {
  s.Materialfv(face, pname, v.begin());
}
inline void setModel(GLState& s, GLenum pname, std::initializer_list<float> v) { s.LightModelfv(pname, v.begin()); }

// Defaults used by the hand computations: material ambient 0.2, diffuse 0.8,
// specular 0, light-model ambient 0.2, light 0 white diffuse and specular.
// So e + a_cm * a_cs = 0.04 in every channel unless a case says otherwise.
inline std::vector<LightingCase> lightingCases() {
  std::vector<LightingCase> c;
  auto lit = [](std::function<void(GLState&)> more) {
    return [more](GLState& s) {
      s.Enable(GL_LIGHTING);
      s.Enable(GL_LIGHT0);
      more(s);
    };
  };
  // Directional light straight on: 0.04 + 1 * 0.8.
  c.push_back({"directional head-on", lit([](GLState&) {}), {0, 0, 0, 1}, {0, 0, 1}, {1, 1, 1, 1},
               {0.84f, 0.84f, 0.84f, 1}});
  // n . VP = 0.8: 0.04 + 0.8 * 0.8 = 0.68.
  c.push_back({"directional oblique", lit([](GLState&) {}), {0, 0, 0, 1}, {0, 0.6f, 0.8f}, {1, 1, 1, 1},
               {0.68f, 0.68f, 0.68f, 1}});
  // Surface facing away: ambient only.
  c.push_back({"directional facing away", lit([](GLState&) {}), {0, 0, 0, 1}, {0, 0, -1}, {1, 1, 1, 1},
               {0.04f, 0.04f, 0.04f, 1}});
  // Specular: d_cl = 0.5, d_cm = 0.5, s_cm = 0.5, shininess 10, n = (0, .6, .8), h = (0, 0, 1):
  // 0.04 + 0.8 * 0.25 + 0.5 * 0.8^10 = 0.04 + 0.2 + 0.0536871 = 0.2936871.
  auto specular = [](GLState& s) {
    setLight(s, 0, GL_DIFFUSE, {0.5f, 0.5f, 0.5f, 1});
    setMaterial(s, GL_FRONT, GL_DIFFUSE, {0.5f, 0.5f, 0.5f, 1});
    setMaterial(s, GL_FRONT, GL_SPECULAR, {0.5f, 0.5f, 0.5f, 1});
    setMaterial(s, GL_FRONT, GL_SHININESS, {10});
  };
  c.push_back({"directional specular", lit(specular), {0, 0, 0, 1}, {0, 0.6f, 0.8f}, {1, 1, 1, 1},
               {0.2936871f, 0.2936871f, 0.2936871f, 1}});
  // The same with GL_SEPARATE_SPECULAR_COLOR: 0.24 primary, 0.0536871 secondary (alpha 0).
  c.push_back({"separate specular",
               lit([specular](GLState& s) {
                 specular(s);
                 setModel(s, GL_LIGHT_MODEL_COLOR_CONTROL, {float(GL_SEPARATE_SPECULAR_COLOR)});
               }),
               {0, 0, 0, 1}, {0, 0.6f, 0.8f}, {1, 1, 1, 1}, {0.24f, 0.24f, 0.24f, 1},
               {0.0536871f, 0.0536871f, 0.0536871f, 0}});
  // Point light at (0,0,5), vertex (0,0,1): d = 4, k = (1, 0.5, 0.25): att = 1/7.
  // 0.04 + 0.8 / 7 = 0.1542857.
  auto point = [](GLState& s) {
    setLight(s, 0, GL_POSITION, {0, 0, 5, 1});
    setLight(s, 0, GL_LINEAR_ATTENUATION, {0.5f});
    setLight(s, 0, GL_QUADRATIC_ATTENUATION, {0.25f});
  };
  c.push_back({"point attenuation", lit(point), {0, 0, 1, 1}, {0, 0, 1}, {1, 1, 1, 1},
               {0.1542857f, 0.1542857f, 0.1542857f, 1}});
  // Attenuation scales the light's ambient term too: a_cli = 0.7 -> + 0.2 * 0.7 / 7 = 0.02.
  c.push_back({"point attenuated ambient",
               lit([point](GLState& s) {
                 point(s);
                 setLight(s, 0, GL_AMBIENT, {0.7f, 0.7f, 0.7f, 1});
               }),
               {0, 0, 1, 1}, {0, 0, 1}, {1, 1, 1, 1}, {0.1742857f, 0.1742857f, 0.1742857f, 1}});
  // Spot at (0,0,5) looking down -z, cutoff 30, exponent 2; vertex (1,0,1):
  // VP = (-1,0,4)/sqrt(17); spot = (4/sqrt(17))^2 = 16/17; n . VP = 4/sqrt(17) = 0.9701425.
  // 0.04 + 0.8 * 0.9701425 * 16/17 = 0.04 + 0.7304600 = 0.7704600.
  auto spot = [](GLState& s) {
    setLight(s, 0, GL_POSITION, {0, 0, 5, 1});
    setLight(s, 0, GL_SPOT_DIRECTION, {0, 0, -1});
    setLight(s, 0, GL_SPOT_CUTOFF, {30});
    setLight(s, 0, GL_SPOT_EXPONENT, {2});
  };
  c.push_back({"spot inside cone", lit(spot), {1, 0, 1, 1}, {0, 0, 1}, {1, 1, 1, 1},
               {0.7704600f, 0.7704600f, 0.7704600f, 1}});
  // Vertex (5,0,1): cos of the angle = 4/sqrt(41) = 0.625 < cos 30: outside, ambient only.
  c.push_back({"spot outside cone", lit(spot), {5, 0, 1, 1}, {0, 0, 1}, {1, 1, 1, 1}, {0.04f, 0.04f, 0.04f, 1}});
  // Exponent 0 inside the cone: spot = 1: 0.04 + 0.8 * 0.9701425 = 0.8161140.
  c.push_back({"spot exponent zero",
               lit([spot](GLState& s) {
                 spot(s);
                 setLight(s, 0, GL_SPOT_EXPONENT, {0});
               }),
               {1, 0, 1, 1}, {0, 0, 1}, {1, 1, 1, 1}, {0.8161140f, 0.8161140f, 0.8161140f, 1}});
  // Two-sided: the normal faces away from the light; the back face sees it with -n and
  // the back material (diffuse green): back = (0.04, 0.04 + 1, 0.04) clamped.
  c.push_back({"two-sided",
               lit([](GLState& s) {
                 setModel(s, GL_LIGHT_MODEL_TWO_SIDE, {1});
                 setMaterial(s, GL_BACK, GL_DIFFUSE, {0, 1, 0, 0.5f});
               }),
               {0, 0, 0, 1}, {0, 0, -1}, {1, 1, 1, 1}, {0.04f, 0.04f, 0.04f, 1}, {0, 0, 0, 0}, true,
               {0.04f, 1, 0.04f, 0.5f}});
  // Local viewer: only specular (ambient 0, diffuse 0, specular 1, shininess 1), vertex (1,0,-1):
  // infinite viewer h = (0,0,1), n . h = 1; local viewer h = normalize((0,0,1) + (-1,0,1)/sqrt 2)
  // = (-0.3826834, 0, 0.9238795), n . h = 0.9238795.
  auto specOnly = [](GLState& s) {
    setModel(s, GL_LIGHT_MODEL_AMBIENT, {0, 0, 0, 1});
    setMaterial(s, GL_FRONT, GL_DIFFUSE, {0, 0, 0, 1});
    setMaterial(s, GL_FRONT, GL_SPECULAR, {1, 1, 1, 1});
    setMaterial(s, GL_FRONT, GL_SHININESS, {1});
  };
  c.push_back({"infinite viewer", lit(specOnly), {1, 0, -1, 1}, {0, 0, 1}, {1, 1, 1, 1}, {1, 1, 1, 1}});
  c.push_back({"local viewer",
               lit([specOnly](GLState& s) {
                 specOnly(s);
                 setModel(s, GL_LIGHT_MODEL_LOCAL_VIEWER, {1});
               }),
               {1, 0, -1, 1}, {0, 0, 1}, {1, 1, 1, 1}, {0.9238795f, 0.9238795f, 0.9238795f, 1}});
  // Colour material (ambient and diffuse follow gl_Color = (1, 0, 0, 0.5)):
  // 0.2 * (1,0,0) + 1 * (1,0,0) -> (1.2 -> 1, 0, 0), alpha from the colour.
  c.push_back({"color material",
               lit([](GLState& s) {
                 s.Enable(GL_COLOR_MATERIAL);
                 s.Color4f(1, 0, 0, 0.5f);
               }),
               {0, 0, 0, 1}, {0, 0, 1}, {1, 0, 0, 0.5f}, {1, 0, 0, 0.5f}});
  // Emission and a modelview: the normal goes through the normal matrix (a rotation of 90 degrees
  // about x takes (0,1,0) to (0,0,1)) and then faces the light: 0.1 + 0.04 + 0.8.
  c.push_back({"emission and rotated normal",
               lit([](GLState& s) {
                 setMaterial(s, GL_FRONT, GL_EMISSION, {0.1f, 0.1f, 0.1f, 1});
                 s.Rotatef(90, 1, 0, 0);
               }),
               {0, 0, 0, 1}, {0, 1, 0}, {1, 1, 1, 1}, {0.94f, 0.94f, 0.94f, 1}});
  // Two lights add: light 1 directional from +x with diffuse 0.25, n = (0.6, 0, 0.8):
  // 0.04 + 0.8 * 0.8 (light 0) + 0.8 * 0.25 * 0.6 (light 1) = 0.04 + 0.64 + 0.12 = 0.8.
  c.push_back({"two lights",
               lit([](GLState& s) {
                 s.Enable(GL_LIGHT1);
                 setLight(s, 1, GL_POSITION, {1, 0, 0, 0});
                 setLight(s, 1, GL_DIFFUSE, {0.25f, 0.25f, 0.25f, 1});
               }),
               {0, 0, 0, 1}, {0.6f, 0, 0.8f}, {1, 1, 1, 1}, {0.8f, 0.8f, 0.8f, 1}});
  return c;
}

}  // namespace vgpu::builtins::test
