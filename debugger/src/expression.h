// GLSL expressions at a stop, done as SHADERed does: the expression becomes a small shader of the
// debugged stage in which every name in scope is a uniform of its type, glslang type-checks it
// (and gives its type), the frontend compiles it, and the VM runs it with the stopped lane's
// values bound. No GLSL semantics are written here.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "vgpu/vm.h"

namespace vgpu::debugger {

// One compiled expression shader, reused while the names in scope keep their types.
struct CompiledExpression {
  std::string error;                           // the expression does not compile here
  std::shared_ptr<const vm::Program> program;  // its module; result is a Private variable
  int result = -1;                             // variables() index of the result
  std::string type;                            // the expression's GLSL type ("vec3", "float[3]")
};

class ExpressionCache {
 public:
  // `declarations` declares the names in scope; `target` is the variable an assignment stores to
  // (with `assignTo` its GLSL type), or "" to evaluate `expr` into a result of its own type.
  const CompiledExpression& compile(vm::Stage stage, const std::string& header, const std::string& declarations,
                                    const std::string& expr, const std::string& assignTo = "");

 private:
  std::map<std::string, CompiledExpression> cache_;
};

}  // namespace vgpu::debugger
