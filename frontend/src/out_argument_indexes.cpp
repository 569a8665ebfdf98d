// GLSL evaluates every argument when the function is called, an `out`
// argument included: `f(i, value[i])` copies out into the element `i` named
// before the call, even if f changes i (piglit's
// vs-out-conversion-int-to-float-*-index; Mesa does this). When an out
// argument needs a type conversion, glslang rewrites the call as
// `(f(i, tempArg), value[i] = float(tempArg))` and so reads i after the call.
// This pass hoists each variable index of such an l-value into a temporary
// assigned before the call.
#include <glslang/Include/PoolAlloc.h>
#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/SymbolTable.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <string>
#include <vector>

#include "passes.h"

namespace vgpu::frontend {

namespace {

using namespace glslang;

bool isCall(TIntermNode* n) {
  if (TIntermAggregate* a = n->getAsAggregate()) return a->getOp() == EOpFunctionCall;
  if (TIntermBinary* b = n->getAsBinaryNode())
    return b->getOp() == EOpAssign && b->getRight()->getAsAggregate() &&
           b->getRight()->getAsAggregate()->getOp() == EOpFunctionCall;  // tempRet = f(...)
  return false;
}

// glslang's copy-out temporaries are named "tempArg"; the value may pass through a conversion.
bool readsTempArg(TIntermTyped* n) {
  if (TIntermUnary* u = n->getAsUnaryNode()) n = u->getOperand();
  else if (TIntermAggregate* a = n->getAsAggregate(); a && a->getSequence().size() == 1)
    n = a->getSequence()[0]->getAsTyped();
  TIntermSymbol* s = n ? n->getAsSymbolNode() : nullptr;
  return s && s->getName() == "tempArg";
}

class Hoister : public TIntermTraverser {
 public:
  explicit Hoister(TIntermediate& im) : im_(im) {}
  int hoisted = 0;

  bool visitAggregate(TVisit, TIntermAggregate* node) override {
    if (node->getOp() != EOpComma || node->getSequence().size() < 2 || !isCall(node->getSequence()[0])) return true;
    TIntermSequence& seq = node->getSequence();
    std::vector<TIntermNode*> before;
    for (size_t k = 1; k < seq.size(); ++k) {
      TIntermBinary* assign = seq[k]->getAsBinaryNode();
      if (assign && assign->getOp() == EOpAssign && readsTempArg(assign->getRight()))
        hoistIndexes(assign->getLeft(), &before);
    }
    seq.insert(seq.begin(), before.begin(), before.end());
    return true;
  }

 private:
  void hoistIndexes(TIntermTyped* lvalue, std::vector<TIntermNode*>* before) {
    while (TIntermBinary* b = lvalue ? lvalue->getAsBinaryNode() : nullptr) {
      const TOperator op = b->getOp();
      if (op != EOpIndexDirect && op != EOpIndexIndirect && op != EOpIndexDirectStruct && op != EOpVectorSwizzle)
        break;
      if (op == EOpIndexIndirect && !b->getRight()->getAsConstantUnion()) {
        TIntermTyped* index = b->getRight();
        const TSourceLoc loc = index->getLoc();
        TVariable* tmp = new TVariable(NewPoolTString(("__vgpu_index" + std::to_string(hoisted)).c_str()),
                                       TType(index->getBasicType(), EvqTemporary));
        tmp->setUniqueId((1LL << 50) + hoisted++);  // apart from the ids glslang hands out
        before->push_back(im_.addAssign(EOpAssign, im_.addSymbol(*tmp, loc), index, loc));
        b->setRight(im_.addSymbol(*tmp, loc));
      }
      lvalue = b->getLeft();
    }
  }

  TIntermediate& im_;
};

}  // namespace

void hoistOutArgumentIndexes(glslang::TIntermediate& unit, glslang::TPoolAllocator* pool) {
  if (!unit.getTreeRoot()) return;
  // New nodes belong to the unit's own pool, which lives as long as its TShader.
  glslang::TPoolAllocator& previous = glslang::GetThreadPoolAllocator();
  glslang::SetThreadPoolAllocator(pool);
  Hoister h(unit);
  unit.getTreeRoot()->traverse(&h);
  glslang::SetThreadPoolAllocator(&previous);
}

}  // namespace vgpu::frontend
