// Generated fixed-function stages compiled once per key.
#include "vgpu/builtins.h"

namespace vgpu::builtins {

namespace {

FixedFunctionCache::Entry build(frontend::Stage stage, std::string source, const char* name) {
  FixedFunctionCache::Entry e;
  e.source = std::move(source);
  frontend::CompileResult r = frontend::compile(stage, {frontend::Source{name, e.source, 1}});
  e.shader = r.shader;
  e.log = r.log();
  if (!r.ok() && e.log.empty()) e.log = std::string(name) + ": internal error: compilation failed without a message";
  return e;
}

}  // namespace

const FixedFunctionCache::Entry& FixedFunctionCache::vertex(const VertexKey& key) {
  auto it = vertex_.find(key);
  if (it != vertex_.end()) return it->second;
  return vertex_.emplace(key, build(frontend::Stage::Vertex, generateVertexShader(key), "fixed-function.vert"))
      .first->second;
}

const FixedFunctionCache::Entry& FixedFunctionCache::fragment(const FragmentKey& key) {
  auto it = fragment_.find(key);
  if (it != fragment_.end()) return it->second;
  return fragment_.emplace(key, build(frontend::Stage::Fragment, generateFragmentShader(key), "fixed-function.frag"))
      .first->second;
}

}  // namespace vgpu::builtins
