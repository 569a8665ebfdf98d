// The VM's texture interface served by builtins' texture objects, through the
// context's texture-unit bindings.
#pragma once

#include "context.h"

namespace vgpu::ctx {

// Copies of the textures a draw samples, taken when it ran: what the debugger's expressions
// sample after the draw (the context's textures may change since).
struct TextureSnapshot {
  struct Entry {
    int unit = 0;
    GLenum target = 0;
    std::shared_ptr<const builtins::Texture> texture;
  };
  std::vector<Entry> textures;
  std::array<float, builtins::kMaxTextureUnits> lodBias{};  // the texture environments' GL_TEXTURE_LOD_BIAS
  const builtins::Texture* find(int unit, GLenum target) const {
    for (const Entry& e : textures)
      if (e.unit == unit && e.target == target) return e.texture.get();
    return nullptr;
  }
};

class TextureEnvironment final : public vm::Environment {
 public:
  // The context's textures, through its texture-unit bindings.
  explicit TextureEnvironment(const Context& context) : context_(&context) {}
  // A snapshot's.
  explicit TextureEnvironment(std::shared_ptr<const TextureSnapshot> snapshot) : snapshot_(std::move(snapshot)) {}
  void texture(const vm::TextureRequest& request) override;

 private:
  const builtins::Texture* bound(int unit, GLenum target) const {
    return snapshot_ ? snapshot_->find(unit, target) : context_->boundTexture(unit, target);
  }
  float lodBias(int unit) const {
    return snapshot_ ? snapshot_->lodBias[size_t(unit)] : context_->fixedFunctionState().unit(unit).env.lodBias;
  }
  const Context* context_ = nullptr;
  std::shared_ptr<const TextureSnapshot> snapshot_;
};

}  // namespace vgpu::ctx
