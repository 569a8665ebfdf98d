// The flattened layout agrees with the frontend's reflection (Uniform::scalarOffset):
// built-in state structs, arrays of structs, dynamic indices into them, gl_TexCoord[].
#include <cmath>

#include "vm_test_util.h"

using namespace vmtest;

namespace {

const vgpu::frontend::Uniform* leaf(const vgpu::frontend::Shader& sh, const std::string& name) {
  for (const auto& u : sh.iface.uniforms)
    if (u.name == name) return &u;
  return nullptr;
}

}  // namespace

TEST(VmLayout, BuiltinStateAndStructArraysMatchReflection) {
  const char* src = R"(
struct Light { vec3 pos; float k; };
uniform Light lights[3];
uniform int count;
varying vec4 col;
void main() {
  vec4 c = vec4(0.0);
  for (int i = 0; i < count; i++)
    c += gl_LightSource[i].diffuse * lights[i].k + vec4(lights[i].pos, 0.0);
  col = c + gl_FrontMaterial.ambient;
  gl_TexCoord[1] = gl_MultiTexCoord0 * 2.0;
  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
})";
  auto c = vgpu::frontend::compile(vgpu::frontend::Stage::Vertex, {{"layout.vert", src}});
  ASSERT_TRUE(c.ok()) << c.log();
  const auto& sh = *c.shader;
  auto r = vgpu::vm::Program::load(sh.spirv);
  ASSERT_TRUE(r.ok()) << r.error;
  const auto& p = *r.program;
  Runner run(r.program);
  // Fill each uniform variable through the reflection's offsets.
  std::map<uint32_t, std::vector<uint32_t>> store;
  auto set = [&](const std::string& name, int element, const std::vector<float>& v) {
    const auto* u = leaf(sh, name);
    ASSERT_TRUE(u) << name;
    int var = p.variableById(u->variableId);
    ASSERT_GE(var, 0) << name;
    auto& words = store[u->variableId];
    words.resize(p.variables()[var].scalars);
    for (size_t i = 0; i < v.size(); i++) words.at(u->scalarOffset + element * u->elementStride + i) = bits(v[i]);
  };
  for (int i = 0; i < 3; i++) {
    set("gl_LightSource[" + std::to_string(i) + "].diffuse", 0, {float(i) + 1, 2, 3, 4});
    set("lights[" + std::to_string(i) + "].pos", 0, {float(i * 10), 0, 1});
    set("lights[" + std::to_string(i) + "].k", 0, {0.5f * float(i + 1)});
  }
  set("gl_FrontMaterial.ambient", 0, {0.25f, 0.5f, 0.75f, 1});
  std::vector<float> mvp(16);
  for (int i = 0; i < 16; i++) mvp[i] = float(i % 5) - 1.0f;
  set("gl_ModelViewProjectionMatrix", 0, mvp);
  {
    const auto* u = leaf(sh, "count");
    ASSERT_TRUE(u);
    store[u->variableId] = {3u};
  }
  for (auto& [id, words] : store) run.exec().bindUniform(p.variableById(id), words.data(), uint32_t(words.size()));
  for (int l = 0; l < kLanes; l++)
    for (int k = 0; k < 4; k++) {
      run.input("gl_Vertex", k, l, float(l + k));
      run.input("gl_MultiTexCoord0", k, l, float(l) * 0.5f + float(k));
    }
  auto res = run.run();
  ASSERT_TRUE(res.ok) << res.error;
  int tc = p.findVariable("gl_TexCoord", vgpu::vm::Storage::Output);
  ASSERT_GE(tc, 0);
  auto tcv = run.exec().variableValue(tc);
  int pos = p.findBuiltIn(vgpu::vm::BuiltIn::Position);
  ASSERT_GE(pos, 0);
  auto pv = run.exec().variableValue(pos);
  for (int l = 0; l < kLanes; l++) {
    float diffuse[4] = {0, 2, 3, 4};
    for (int comp = 0; comp < 4; comp++) {
      float e = 0;
      for (int i = 0; i < 3; i++) {
        float d = comp == 0 ? float(i) + 1 : diffuse[comp];
        float posv = comp == 0 ? float(i * 10) : comp == 2 ? 1.0f : 0.0f;
        e += d * 0.5f * float(i + 1) + posv;
      }
      e += (comp == 0 ? 0.25f : comp == 1 ? 0.5f : comp == 2 ? 0.75f : 1.0f);
      EXPECT_FLOAT_EQ(run.out("col", comp, l), e) << comp;
      EXPECT_FLOAT_EQ(flt(tcv.at(4 + comp, l)), (float(l) * 0.5f + float(comp)) * 2.0f);
      float pe = 0;
      for (int k = 0; k < 4; k++) pe += mvp[k * 4 + comp] * float(l + k);
      EXPECT_FLOAT_EQ(flt(pv.at(comp, l)), pe);
    }
  }
}
