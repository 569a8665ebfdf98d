// A function that is declared, called only from a branch a constant condition
// rules out (`if (false) f();`, `else if (sqrt(1.0) != 1.0) f();`) and
// defined nowhere is no error for Mesa, which folds such branches away before
// linking; piglit's glsl-const-folding-01 relies on it. glslang keeps the call
// in its call graph and fails the link. The prototype of such a function is
// therefore made a definition with an empty body, on its own line: the body
// can never run. A call that can run still fails to link, as in GL.
#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <map>
#include <set>
#include <string>

#include "passes.h"

namespace vgpu::frontend {

namespace {

struct Calls : glslang::TIntermTraverser {
  std::set<std::string> defined;
  std::map<std::string, const glslang::TIntermAggregate*> live, dead;  // mangled name -> a call
  bool inDead = false;

  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
    const std::string name = node->getName().c_str();
    if (node->getOp() == glslang::EOpFunction) defined.insert(name);
    if (node->getOp() == glslang::EOpFunctionCall) (inDead ? dead : live).emplace(name, node);
    return true;
  }
  bool visitSelection(glslang::TVisit, glslang::TIntermSelection* node) override {
    node->getCondition()->traverse(this);
    const glslang::TIntermConstantUnion* c = node->getCondition()->getAsConstantUnion();
    const bool known = c && c->getType().getBasicType() == glslang::EbtBool && c->getConstArray().size() == 1;
    const bool value = known && c->getConstArray()[0].getBConst();
    const bool saved = inDead;
    if (node->getTrueBlock()) {
      inDead = saved || (known && !value);
      node->getTrueBlock()->traverse(this);
    }
    if (node->getFalseBlock()) {
      inDead = saved || (known && value);
      node->getFalseBlock()->traverse(this);
    }
    inDead = saved;
    return false;
  }
};

// GLSL spelling of a function's return type, or empty for one this does not spell.
std::string glslType(const glslang::TType& t) {
  if (t.isArray()) return {};
  const char* prefix = "";
  switch (t.getBasicType()) {
    case glslang::EbtVoid: return "void";
    case glslang::EbtFloat: break;
    case glslang::EbtInt: prefix = "i"; break;
    case glslang::EbtBool: prefix = "b"; break;
    case glslang::EbtStruct: return t.getTypeName().c_str();
    default: return {};
  }
  if (t.isMatrix()) {
    if (t.getBasicType() != glslang::EbtFloat) return {};
    const int c = t.getMatrixCols(), r = t.getMatrixRows();
    return "mat" + std::to_string(c) + (c == r ? "" : "x" + std::to_string(r));
  }
  if (t.isVector()) return std::string(prefix) + "vec" + std::to_string(t.getVectorSize());
  return t.getBasicType() == glslang::EbtFloat ? "float" : t.getBasicType() == glslang::EbtInt ? "int" : "bool";
}

// Offset of the `;` ending a prototype of `name` at global scope, or npos.
size_t prototypeEnd(const std::string& s, const std::string& name) {
  std::vector<SourceToken> toks;
  for (const SourceToken& t : lexSource(s))
    if (t.kind != SourceToken::Blank) toks.push_back(t);
  auto is = [&](size_t k, char c) {
    return k < toks.size() && toks[k].kind == SourceToken::Punct && s[toks[k].begin] == c;
  };
  int depth = 0;
  for (size_t k = 0; k < toks.size(); ++k) {
    if (is(k, '{')) ++depth;
    if (is(k, '}')) --depth;
    if (depth != 0 || toks[k].kind != SourceToken::Ident || s.compare(toks[k].begin, toks[k].end - toks[k].begin, name) ||
        !is(k + 1, '('))
      continue;
    size_t close = k + 2;
    for (int parens = 1; close < toks.size(); ++close) {
      if (is(close, '(')) ++parens;
      if (is(close, ')') && --parens == 0) break;
    }
    if (is(close + 1, ';')) return toks[close + 1].begin;
  }
  return std::string::npos;
}

}  // namespace

std::vector<size_t> defineUnreachedFunctions(const std::vector<const glslang::TIntermediate*>& units,
                                             std::vector<std::string>* texts) {
  Calls all;
  for (const glslang::TIntermediate* unit : units)
    if (unit && unit->getTreeRoot()) unit->getTreeRoot()->traverse(&all);
  std::vector<size_t> changed;
  for (const auto& [mangled, call] : all.dead) {
    if (all.defined.count(mangled) || all.live.count(mangled)) continue;
    const std::string type = glslType(call->getType());
    if (type.empty()) continue;
    const std::string name = mangled.substr(0, mangled.find('('));
    const std::string body = type == "void" ? " {}" : " { " + type + " vgpu_unreached; return vgpu_unreached; }";
    for (size_t i = 0; i < texts->size(); ++i) {
      const size_t end = prototypeEnd((*texts)[i], name);
      if (end == std::string::npos) continue;
      (*texts)[i].replace(end, 1, body);
      if (changed.empty() || changed.back() != i) changed.push_back(i);
      break;
    }
  }
  return changed;
}

}  // namespace vgpu::frontend
