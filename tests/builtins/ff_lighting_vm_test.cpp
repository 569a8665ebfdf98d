// Runs the generated fixed-function vertex shader on the VM for every
// hand-computed lighting case (lighting_reference.h): the built-in uniforms come
// from the case's GLState through BuiltinUniformTable, as a draw binds them, and
// gl_FrontColor, gl_FrontSecondaryColor and gl_BackColor must be the values
// worked out by hand from GL 2.1 equation 2.5.
#include <cstring>
#include <map>

#include "lighting_reference.h"
#include "test_util.h"
#include "vgpu/frontend.h"
#include "vgpu/vm.h"

namespace vgpu::builtins {
namespace {

struct Outputs {
  glm::vec4 front, frontSecondary, back;
};

// Lights one vertex (on every lane) with the stage generated for the case's state.
bool runCase(const test::LightingCase& lc, Outputs* o, std::string* error) {
  GLState s;
  lc.setup(s);
  s.Color4f(lc.color.r, lc.color.g, lc.color.b, lc.color.a);
  const std::string source = generateVertexShader(makeVertexKey(s, 0));
  auto compiled = frontend::compile(frontend::Stage::Vertex, {{"fixed-function.vert", source}});
  if (!compiled.ok()) {
    *error = compiled.log() + "\n" + source;
    return false;
  }
  auto loaded = vm::Program::load(compiled.shader->spirv);
  if (!loaded.ok()) {
    *error = loaded.error;
    return false;
  }
  const vm::Program& p = *loaded.program;
  vm::Executor ex(loaded.program);
  std::map<uint32_t, std::vector<uint32_t>> uniforms;  // by SPIR-V id
  std::map<std::string, std::vector<uint32_t>> io;
  for (size_t i = 0; i < p.variables().size(); ++i) {
    const auto& v = p.variables()[i];
    if (v.storage == vm::Storage::Uniform) uniforms[v.id].assign(v.scalars, 0);
    if (v.storage == vm::Storage::Input || v.storage == vm::Storage::Output)
      io[v.name].assign(size_t(v.scalars) * vm::kLanes, 0);
  }
  BuiltinUniformTable table;
  if (!table.build(compiled.shader->iface.uniforms, error)) return false;
  table.update(s, [&](uint32_t id) { return uniforms[id].data(); });
  auto setInput = [&](const char* name, const float* v, int n) {
    auto it = io.find(name);
    if (it == io.end()) return;
    for (int c = 0; c < n; ++c)
      for (int l = 0; l < vm::kLanes; ++l) std::memcpy(&it->second[size_t(c) * vm::kLanes + l], &v[c], 4);
  };
  setInput("gl_Vertex", &lc.vertex[0], 4);
  setInput("gl_Normal", &lc.normal[0], 3);
  setInput("gl_Color", &lc.color[0], 4);
  for (size_t i = 0; i < p.variables().size(); ++i) {
    const auto& v = p.variables()[i];
    if (v.storage == vm::Storage::Uniform) ex.bindUniform(int(i), uniforms[v.id].data(), uint32_t(uniforms[v.id].size()));
    if (v.storage == vm::Storage::Input) ex.bindInput(int(i), io[v.name].data());
    if (v.storage == vm::Storage::Output) ex.bindOutput(int(i), io[v.name].data());
  }
  vm::RunResult r = ex.run(vm::kAllLanes, 0, nullptr);
  if (!r.ok) {
    *error = r.error;
    return false;
  }
  auto read = [&](const char* name) {
    glm::vec4 out(-1);
    auto it = io.find(name);
    if (it == io.end()) return out;
    for (int c = 0; c < 4; ++c) std::memcpy(&out[c], &it->second[size_t(c) * vm::kLanes + 5], 4);
    return out;
  };
  o->front = read("gl_FrontColor");
  o->frontSecondary = read("gl_FrontSecondaryColor");
  o->back = read("gl_BackColor");
  return true;
}

TEST(FixedFunctionLightingOnVm, GeneratedVertexShaderGivesTheHandComputedColours) {
  auto cases = test::lightingCases();
  ASSERT_GE(cases.size(), 15u);
  for (const auto& lc : cases) {
    SCOPED_TRACE(lc.name);
    Outputs o;
    std::string error;
    ASSERT_TRUE(runCase(lc, &o, &error)) << error;
    test::expectNear(o.front, lc.front, 2e-5f);
    test::expectNear(o.frontSecondary, lc.frontSecondary, 2e-5f);
    if (lc.checkBack) test::expectNear(o.back, lc.back, 2e-5f);
  }
}

}  // namespace
}  // namespace vgpu::builtins
