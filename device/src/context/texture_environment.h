// The VM's texture interface served by builtins' texture objects, through the
// context's texture-unit bindings.
#pragma once

#include "context.h"

namespace vgpu::ctx {

class TextureEnvironment final : public vm::Environment {
 public:
  explicit TextureEnvironment(const Context& context) : context_(context) {}
  void texture(const vm::TextureRequest& request) override;

 private:
  const Context& context_;
};

}  // namespace vgpu::ctx
