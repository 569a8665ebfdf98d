// Program's public accessors over the decoded Module.
#include "internal.h"

namespace vgpu::vm {

Program::Program(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Program::~Program() = default;

Stage Program::stage() const { return impl_->stage; }
const std::vector<Variable>& Program::variables() const { return impl_->vars; }
const std::vector<TypeInfo>& Program::types() const { return impl_->types; }
const std::vector<FunctionInfo>& Program::functions() const { return impl_->funcInfo; }
int Program::entryFunction() const { return impl_->entry; }
bool Program::writesDepth() const { return impl_->writesDepth; }
bool Program::usesDiscard() const { return impl_->usesDiscard; }
bool Program::laneInvariant() const {
  for (const Variable& v : impl_->vars)
    if (v.storage == Storage::Input) return false;
  for (const TypeInfo& t : impl_->types)
    if (t.kind == TypeInfo::Kind::Image || t.kind == TypeInfo::Kind::Sampler || t.kind == TypeInfo::Kind::SampledImage)
      return false;
  return true;
}
Isa Program::isa() const { return impl_->isa; }
uint32_t Program::idBound() const { return impl_->bound; }

int Program::findVariable(std::string_view name, Storage storage) const {
  for (size_t i = 0; i < impl_->vars.size(); i++)
    if (impl_->vars[i].storage == storage && impl_->vars[i].name == name) return int(i);
  return -1;
}

int Program::findBuiltIn(BuiltIn b) const {
  for (size_t i = 0; i < impl_->vars.size(); i++)
    if (impl_->vars[i].builtIn == b) return int(i);
  return -1;
}

int Program::variableById(uint32_t id) const {
  if (id >= impl_->varOfId.size() || impl_->varOfId[id] == kNone) return -1;
  return int(impl_->varOfId[id]);
}

const std::string& Program::name(uint32_t id) const {
  return id < impl_->names.size() ? impl_->names[id] : impl_->empty;
}

uint32_t Program::typeOf(uint32_t id) const {
  return id < impl_->typeOfId.size() ? impl_->typeOfId[id] : kNone;
}

}  // namespace vgpu::vm
