// Image sampling, fetch and query instructions through the Environment.
#include <spirv/unified1/spirv.hpp>

#include "internal.h"

namespace vgpu::vm {

bool lowerImageOps(Lowerer&, const SpvInst&) { return false; }

}  // namespace vgpu::vm
