// GLSL 1.20 makes a built-in function call on constant expressions a constant
// expression (section 5.10), and Mesa folds them all. glslang folds only some
// (not transpose or matrixCompMult, for instance) and refuses the rest as a
// "non-constant initializer". Such a declaration is compiled again without its
// `const`: the value is the same. What `const` guaranteed is then checked here
// on the tree: the initializer is a constant expression, and the variable is
// never written again.
#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <algorithm>
#include <map>
#include <regex>
#include <set>

#include "passes.h"

namespace vgpu::frontend {

namespace {

using glslang::TIntermAggregate;
using glslang::TIntermBinary;
using glslang::TIntermSymbol;
using glslang::TIntermTyped;
using glslang::TIntermUnary;
using glslang::TOperator;

bool isWrite(TOperator op) {
  return (op >= glslang::EOpAssign && op <= glslang::EOpRightShiftAssign) ||
         (op >= glslang::EOpPostIncrement && op <= glslang::EOpPreDecrement);
}

// The symbol an l-value expression stores to (through indexing and swizzles).
const TIntermSymbol* baseOf(const TIntermTyped* node) {
  while (node) {
    if (const TIntermSymbol* s = node->getAsSymbolNode()) return s;
    const TIntermBinary* b = node->getAsBinaryNode();
    if (!b) return nullptr;
    TOperator op = b->getOp();
    if (op != glslang::EOpIndexDirect && op != glslang::EOpIndexIndirect && op != glslang::EOpIndexDirectStruct &&
        op != glslang::EOpVectorSwizzle)
      return nullptr;
    node = b->getLeft();
  }
  return nullptr;
}

bool nonConstantBuiltin(TOperator op) {
  return (op >= glslang::EOpDPdx && op <= glslang::EOpInterpolateAtVertex) || op == glslang::EOpNoise ||
         op == glslang::EOpFtransform;
}

// A constant expression by GLSL 1.20's rules, where the variables that lost their
// `const` count as the constants they were.
bool constantExpression(const TIntermNode* node, const std::set<long long>& constants) {
  if (!node) return false;
  if (node->getAsConstantUnion()) return true;
  if (const TIntermSymbol* s = node->getAsSymbolNode()) return constants.count(s->getId()) != 0;
  if (const TIntermBinary* b = node->getAsBinaryNode())
    return !isWrite(b->getOp()) && constantExpression(b->getLeft(), constants) &&
           constantExpression(b->getRight(), constants);
  if (const TIntermUnary* u = node->getAsUnaryNode())
    return !isWrite(u->getOp()) && !nonConstantBuiltin(u->getOp()) && constantExpression(u->getOperand(), constants);
  if (const glslang::TIntermSelection* sel = node->getAsSelectionNode())
    return sel->getShortCircuit() && constantExpression(sel->getCondition(), constants) &&
           constantExpression(sel->getTrueBlock(), constants) && constantExpression(sel->getFalseBlock(), constants);
  if (const TIntermAggregate* a = node->getAsAggregate()) {
    TOperator op = a->getOp();
    if (op == glslang::EOpFunctionCall || op == glslang::EOpNull || op == glslang::EOpSequence || a->isTexture() ||
        nonConstantBuiltin(op))
      return false;
    return std::all_of(a->getSequence().begin(), a->getSequence().end(),
                       [&](const TIntermNode* n) { return constantExpression(n, constants); });
  }
  return false;
}

struct Writes : glslang::TIntermTraverser {
  const std::set<int>& lines;
  std::map<long long, const TIntermBinary*> declarations;  // symbol id -> its initializing assignment
  std::vector<std::pair<const TIntermSymbol*, int>> writes;  // (symbol, line) of every write

  explicit Writes(const std::set<int>& l) : lines(l) {}
  bool visitBinary(glslang::TVisit, TIntermBinary* node) override {
    if (!isWrite(node->getOp())) return true;
    const TIntermSymbol* s = baseOf(node->getLeft());
    if (!s) return true;
    if (node->getOp() == glslang::EOpAssign && node->getLeft() == s && lines.count(node->getLoc().line) &&
        !declarations.count(s->getId()))
      declarations[s->getId()] = node;
    else
      writes.push_back({s, node->getLoc().line});
    return true;
  }
  bool visitUnary(glslang::TVisit, TIntermUnary* node) override {
    if (isWrite(node->getOp()))
      if (const TIntermSymbol* s = baseOf(node->getOperand())) writes.push_back({s, node->getLoc().line});
    return true;
  }
};

}  // namespace

bool demoteUnfoldableConst(const std::string& log, std::string* text, int* line) {
  static const std::regex refused(R"(ERROR: [^\n]*?:(\d+): 'non-constant initializer')");
  std::smatch m;
  if (!std::regex_search(log, m, refused)) return false;
  if (m[1].length() > 9) return false;
  *line = std::stoi(m[1]);
  size_t begin = 0;
  for (int l = 1; l < *line && begin != std::string::npos; ++l) {
    begin = text->find('\n', begin);
    if (begin != std::string::npos) ++begin;
  }
  if (begin == std::string::npos) return false;
  const size_t end = std::min(text->find('\n', begin), text->size());
  static const std::regex keyword(R"(\bconst\b\s*)");
  const std::string lineText = text->substr(begin, end - begin);
  const std::string stripped = std::regex_replace(lineText, keyword, "", std::regex_constants::format_first_only);
  if (stripped == lineText) return false;
  text->replace(begin, end - begin, stripped);
  return true;
}

bool checkDemotedConsts(const glslang::TIntermediate& unit, const std::set<int>& lines, const std::string& file,
                        std::vector<Diagnostic>* diagnostics) {
  if (lines.empty() || !unit.getTreeRoot()) return true;
  Writes w(lines);
  unit.getTreeRoot()->traverse(&w);
  std::set<long long> constants;
  bool ok = true;
  // Declarations come in source order; each may use the ones before it.
  std::vector<const TIntermBinary*> ordered;
  for (const auto& [id, decl] : w.declarations) ordered.push_back(decl);
  std::sort(ordered.begin(), ordered.end(),
            [](const TIntermBinary* a, const TIntermBinary* b) { return a->getLoc().line < b->getLoc().line; });
  for (const TIntermBinary* decl : ordered) {
    const TIntermSymbol* s = decl->getLeft()->getAsSymbolNode();
    if (constantExpression(decl->getRight(), constants)) {
      constants.insert(s->getId());
      continue;
    }
    diagnostics->push_back({Diagnostic::Kind::Error, file, decl->getLoc().line,
                            "'" + std::string(s->getName().c_str()) +
                                "': the initializer of a const variable must be a constant expression"});
    ok = false;
  }
  for (const auto& [s, line] : w.writes) {
    if (!w.declarations.count(s->getId())) continue;
    diagnostics->push_back({Diagnostic::Kind::Error, file, line,
                            "'" + std::string(s->getName().c_str()) + "': cannot assign to a const variable"});
    ok = false;
  }
  return ok;
}

}  // namespace vgpu::frontend
