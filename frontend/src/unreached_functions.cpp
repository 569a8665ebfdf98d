// A function that is declared, called only from a branch a constant condition
// rules out (`if (false) f();`, `else if (sqrt(1.0) != 1.0) f();`) and
// defined nowhere is no error for Mesa, which folds such branches away before
// linking; piglit's glsl-const-folding-01 relies on it. glslang keeps the call
// in its call graph and fails the link. The prototype of such a function is
// therefore made a definition with an empty body, on its own line: the body
// can never run. A call that can run still fails to link, as in GL.
#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <cctype>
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

size_t skipBlank(const std::string& s, size_t i) {
  while (i < s.size()) {
    if (std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    else if (s.compare(i, 2, "//") == 0) i = s.find('\n', i) == std::string::npos ? s.size() : s.find('\n', i);
    else if (s.compare(i, 2, "/*") == 0) i = s.find("*/", i + 2) == std::string::npos ? s.size() : s.find("*/", i + 2) + 2;
    else break;
  }
  return i;
}

// Offset of the `;` ending a prototype of `name` at global scope, or npos.
size_t prototypeEnd(const std::string& s, const std::string& name) {
  int depth = 0;
  for (size_t i = 0; i < s.size();) {
    const size_t next = skipBlank(s, i);
    if (next != i) {
      i = next;
      continue;
    }
    const char c = s[i];
    if (c == '{') ++depth;
    if (c == '}') --depth;
    if (!(std::isalpha(static_cast<unsigned char>(c)) || c == '_')) {
      ++i;
      continue;
    }
    size_t end = i;
    while (end < s.size() && (std::isalnum(static_cast<unsigned char>(s[end])) || s[end] == '_')) ++end;
    if (depth == 0 && s.compare(i, end - i, name) == 0 && (i == 0 || !std::isalnum(static_cast<unsigned char>(s[i - 1])))) {
      size_t p = skipBlank(s, end);
      if (p < s.size() && s[p] == '(') {
        const size_t close = s.find(')', p);
        const size_t after = close == std::string::npos ? close : skipBlank(s, close + 1);
        if (after < s.size() && s[after] == ';') return after;
      }
    }
    i = end;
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
