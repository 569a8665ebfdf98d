#include "context.h"

namespace vgpu {

std::unique_ptr<GLApi> createContext(const ContextOptions& options) { return std::make_unique<ctx::Context>(options); }

}  // namespace vgpu
