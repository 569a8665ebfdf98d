// GLSL's intrastage rule for shared globals (GLSL 1.10 section 4.3, and what
// Mesa's linker enforces): a global that several compilation units of one
// stage initialize must be given the same constant value by each; two
// initializers of which one is not a constant expression are a link error.
// glslang's linker merges the units and runs every initializer, so the check
// is made here on each unit's tree before linking.
#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <map>
#include <string>

#include "passes.h"

namespace vgpu::frontend {

namespace {

struct Initializer {
  const glslang::TIntermTyped* value = nullptr;  // constant union, or any expression
  std::string file;
  int line = 0;
};

// Collects `global = value` assignments made at global scope (not inside functions).
class GlobalInitializers : public glslang::TIntermTraverser {
 public:
  std::map<std::string, Initializer> found;

  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
    return node->getOp() != glslang::EOpFunction && node->getOp() != glslang::EOpLinkerObjects;
  }
  bool visitBinary(glslang::TVisit, glslang::TIntermBinary* node) override {
    if (node->getOp() != glslang::EOpAssign) return false;
    const glslang::TIntermSymbol* sym = node->getLeft()->getAsSymbolNode();
    if (!sym || sym->getQualifier().storage != glslang::EvqGlobal) return false;
    Initializer init;
    init.value = node->getRight();
    init.file = node->getLoc().getFilenameStr();
    init.line = node->getLoc().line;
    found.emplace(sym->getName().c_str(), init);
    return false;
  }
};

std::string where(const Initializer& i) { return i.file + ":" + std::to_string(i.line); }

}  // namespace

bool checkGlobalInitializers(const std::vector<const glslang::TIntermediate*>& units,
                             std::vector<Diagnostic>* diagnostics) {
  if (units.size() < 2) return true;
  std::map<std::string, Initializer> first;
  bool ok = true;
  for (const glslang::TIntermediate* unit : units) {
    if (!unit || !unit->getTreeRoot()) continue;
    GlobalInitializers g;
    unit->getTreeRoot()->traverse(&g);
    for (const auto& [name, init] : g.found) {
      auto [it, added] = first.emplace(name, init);
      if (added) continue;
      const Initializer& prev = it->second;
      const glslang::TIntermConstantUnion* a = prev.value->getAsConstantUnion();
      const glslang::TIntermConstantUnion* b = init.value->getAsConstantUnion();
      std::string message;
      if (!a || !b)
        message = "global '" + name + "' has a non-constant initializer and is initialized in more than one "
                  "compilation unit (also at " + where(prev) + ")";
      else if (!(a->getConstArray() == b->getConstArray()))
        message = "global '" + name + "' is initialized to different values in different compilation units "
                  "(also at " + where(prev) + ")";
      if (message.empty()) continue;
      diagnostics->push_back({Diagnostic::Kind::Error, init.file, init.line, message});
      ok = false;
    }
  }
  return ok;
}

}  // namespace vgpu::frontend
