#include "vm_test_util.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

namespace vmtest {

std::shared_ptr<const vgpu::vm::Program> load(vgpu::frontend::Stage stage, const std::string& source,
                                              std::string* error, int version) {
  vgpu::frontend::Options opt;
  opt.defaultVersion = version;
  auto c = vgpu::frontend::compile(stage, {{"test.glsl", source}}, opt);
  if (!c.ok()) {
    *error = "compile: " + c.log();
    return nullptr;
  }
  auto r = vgpu::vm::Program::load(c.shader->spirv);
  if (!r.ok()) {
    *error = "load: " + r.error;
    return nullptr;
  }
  return r.program;
}

bool validatorSpirv(const std::string& source, const std::string& flags, const std::string& name,
                    std::vector<uint32_t>* words) {
  const std::string dir = ::testing::TempDir();
  const std::string frag = dir + "/" + name + ".frag", spv = dir + "/" + name + ".spv";
  std::ofstream(frag) << source;
  const std::string cmd = "glslangValidator " + flags + " -o " + spv + " " + frag + " > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return false;
  std::ifstream in(spv, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  words->assign(bytes.size() / 4, 0);
  std::memcpy(words->data(), bytes.data(), words->size() * 4);
  return !words->empty();
}

Runner::Runner(std::shared_ptr<const vgpu::vm::Program> p) : prog_(p), ex_(p) {
  // Bind every named input and output up front: outputs must be bound before run().
  for (const auto& v : prog_->variables())
    if ((v.storage == vgpu::vm::Storage::Input || v.storage == vgpu::vm::Storage::Output) && !v.name.empty())
      buffer(v.name, v.storage);
}

std::vector<uint32_t>& Runner::buffer(const std::string& name, vgpu::vm::Storage st) {
  int v = prog_->findVariable(name, st);
  if (v < 0) {
    ADD_FAILURE() << "no variable " << name;
    static std::vector<uint32_t> dummy(64 * kLanes);
    return dummy;
  }
  std::string key = std::to_string(int(st)) + name;
  auto it = bufs_.find(key);
  if (it != bufs_.end()) return it->second;
  uint32_t n = prog_->variables()[v].scalars;
  auto& b = bufs_[key];
  b.assign(size_t(n) * (st == vgpu::vm::Storage::Uniform ? 1 : kLanes), 0);
  if (st == vgpu::vm::Storage::Input) ex_.bindInput(v, b.data());
  else if (st == vgpu::vm::Storage::Output) ex_.bindOutput(v, b.data());
  return b;
}

void Runner::input(const std::string& name, uint32_t s, int lane, float v) {
  buffer(name, vgpu::vm::Storage::Input).at(s * kLanes + lane) = bits(v);
}
void Runner::inputI(const std::string& name, uint32_t s, int lane, int32_t v) {
  buffer(name, vgpu::vm::Storage::Input).at(s * kLanes + lane) = uint32_t(v);
}
void Runner::uniform(const std::string& name, const std::vector<float>& v) {
  auto& b = buffer(name, vgpu::vm::Storage::Uniform);
  for (size_t i = 0; i < v.size() && i < b.size(); i++) b[i] = bits(v[i]);
  ex_.bindUniform(prog_->findVariable(name, vgpu::vm::Storage::Uniform), b.data(), uint32_t(b.size()));
}
void Runner::uniformI(const std::string& name, const std::vector<int32_t>& v) {
  auto& b = buffer(name, vgpu::vm::Storage::Uniform);
  for (size_t i = 0; i < v.size() && i < b.size(); i++) b[i] = uint32_t(v[i]);
  ex_.bindUniform(prog_->findVariable(name, vgpu::vm::Storage::Uniform), b.data(), uint32_t(b.size()));
}
float Runner::out(const std::string& name, uint32_t s, int lane) {
  return flt(buffer(name, vgpu::vm::Storage::Output).at(s * kLanes + lane));
}
int32_t Runner::outI(const std::string& name, uint32_t s, int lane) {
  return int32_t(buffer(name, vgpu::vm::Storage::Output).at(s * kLanes + lane));
}
vgpu::vm::RunResult Runner::run(vgpu::vm::LaneMask active, vgpu::vm::LaneMask helper, vgpu::vm::DebugHook* hook) {
  return ex_.run(active, helper, hook);
}

}  // namespace vmtest
