#include "context.h"

namespace vgpu {

std::unique_ptr<GLApi> createContext(const ContextOptions& options) { return std::make_unique<ctx::Context>(options); }

}  // namespace vgpu

namespace vgpu {

bool setDebugObserver(GLApi& device, DebugObserver* observer, const DebugTarget& target) {
  auto* context = dynamic_cast<ctx::Context*>(&device);
  if (!context) return false;
  context->debugObserver_ = observer;
  context->debugTarget_ = target;
  return true;
}

}  // namespace vgpu
