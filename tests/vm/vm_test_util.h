// Test helpers: compile GLSL through the frontend, load it into the VM, bind
// per-lane inputs and uniforms by name, run a batch, read outputs back.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "vgpu/frontend.h"
#include "vgpu/vm.h"

namespace vmtest {

using vgpu::vm::kLanes;

// Compiles one stage and loads it; on failure returns null and fills *error.
std::shared_ptr<const vgpu::vm::Program> load(vgpu::frontend::Stage stage, const std::string& source,
                                              std::string* error, int version = 110);
inline std::shared_ptr<const vgpu::vm::Program> loadFS(const std::string& src, std::string* err, int version = 110) {
  return load(vgpu::frontend::Stage::Fragment, src, err, version);
}
inline std::shared_ptr<const vgpu::vm::Program> loadVS(const std::string& src, std::string* err, int version = 110) {
  return load(vgpu::frontend::Stage::Vertex, src, err, version);
}

// SPIR-V from glslangValidator (for what the frontend's legacy path does not emit, such as
// specialization constants or NonSemantic debug info): `flags` go before -o. False when the
// validator cannot be run or fails; `name` names the temporary files.
bool validatorSpirv(const std::string& source, const std::string& flags, const std::string& name,
                    std::vector<uint32_t>* words);

inline uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }
inline float flt(uint32_t u) { return std::bit_cast<float>(u); }

// Owns the buffers bound to one executor.
class Runner {
 public:
  explicit Runner(std::shared_ptr<const vgpu::vm::Program> p);
  vgpu::vm::Executor& exec() { return ex_; }
  const vgpu::vm::Program& program() const { return *prog_; }
  // Per-lane input: set(name, scalar, lane, value).
  void input(const std::string& name, uint32_t scalar, int lane, float v);
  void inputI(const std::string& name, uint32_t scalar, int lane, int32_t v);
  void uniform(const std::string& name, const std::vector<float>& v);
  void uniformI(const std::string& name, const std::vector<int32_t>& v);
  float out(const std::string& name, uint32_t scalar, int lane);
  int32_t outI(const std::string& name, uint32_t scalar, int lane);
  vgpu::vm::RunResult run(vgpu::vm::LaneMask active = vgpu::vm::kAllLanes, vgpu::vm::LaneMask helper = 0,
                          vgpu::vm::DebugHook* hook = nullptr);

 private:
  std::vector<uint32_t>& buffer(const std::string& name, vgpu::vm::Storage st);
  std::shared_ptr<const vgpu::vm::Program> prog_;
  vgpu::vm::Executor ex_;
  std::map<std::string, std::vector<uint32_t>> bufs_;
};

}  // namespace vmtest
