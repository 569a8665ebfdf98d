// GLSL 1.30 added integer abs, sign, min, max and clamp; Mesa offers them in
// 1.10 and 1.20 as well, and piglit's tests use them there (for instance
// `min(loop_count, 4)`). glslang does not, and in 1.20 it would silently pick
// the float overload instead. For desktop GLSL before 1.30, the families a
// unit calls are declared ahead of its text: defined in the first unit of the
// stage that calls them, prototyped in the others (a definition in each would
// be a duplicate at link time). A unit that defines its own integer overload
// of a family keeps it. The functions are small so that the VM's debugger
// steps over them like built-ins.
//
// Declared functions hide the built-ins of their name from glslang's search
// with implicit conversions (only exact matches still find a built-in), so in
// 1.20 `min(x, 1)` or `clamp(v, 0, 1)` would find no overload. For 1.20 each
// family therefore also gets the mixed float/int signatures, each converting
// its int arguments and calling the float built-in, as GLSL 1.20's implicit
// conversions would. Only called functions reach the SPIR-V.
#include <regex>
#include <string>

#include "passes.h"

namespace vgpu::frontend {

namespace {

struct Family {
  const char* name;
  const char* scalar;  // the int definition's body
  int args;            // genIType arguments
  bool scalarForm;     // also (genIType, int, ...) for vectors
  const char* needs;   // families its definitions call
};

const Family kFamilies[] = {
    {"abs", "{ return a < 0 ? -a : a; }", 1, false, ""},
    {"sign", "{ return a > 0 ? 1 : (a < 0 ? -1 : 0); }", 1, false, ""},
    {"min", "{ return b < a ? b : a; }", 2, true, ""},
    {"max", "{ return a < b ? b : a; }", 2, true, ""},
    {"clamp", "{ return min(max(a, b), c); }", 3, true, "min max"},
};

const char* kArgNames[] = {"a", "b", "c"};

std::string params(const std::string& type, const std::string& rest, int args) {
  std::string p;
  for (int i = 0; i < args; ++i) p += (i ? ", " : "") + (i ? rest : type) + " " + kArgNames[i];
  return p;
}

// Signatures with some arguments of an int type where the float built-in takes a float
// type (`first` for the first argument, `rest` for the others); each argument is of the
// float or the int type. The all-float signature is the built-in, the all-int one is
// the integer overload: both are left out.
void addMixed(const Family& f, const std::string& first, const std::string& firstInt, const std::string& rest,
              const std::string& restInt, bool define, std::string* out) {
  for (int mask = 1; mask + 1 < (1 << f.args); ++mask) {
    std::string sig = first + " " + f.name + "(", call = std::string("{ return ") + f.name + "(";
    for (int i = 0; i < f.args; ++i) {
      const bool isInt = (mask >> i) & 1;
      const std::string& floatType = i ? rest : first;
      sig += std::string(i ? ", " : "") + (isInt ? (i ? restInt : firstInt) : floatType) + " " + kArgNames[i];
      call += std::string(i ? ", " : "") + (isInt ? floatType + "(" + kArgNames[i] + ")" : kArgNames[i]);
    }
    *out += sig + ")" + (define ? " " + call + "); }" : ";") + "\n";
  }
}

// Declarations (or definitions) of every integer overload of one family, and for
// GLSL 1.20 the mixed float/int ones its implicit conversions allow.
std::string familyText(const Family& f, bool define, int version) {
  std::string out;
  auto add = [&](const std::string& type, const std::string& rest, const std::string& body) {
    out += type + " " + f.name + "(" + params(type, rest, f.args) + ")" + (define ? " " + body : ";") + "\n";
  };
  if (version >= 120 && f.args > 1) {
    for (int n = 1; n <= 4; ++n) {
      const std::string v = n == 1 ? "float" : "vec" + std::to_string(n);
      const std::string iv = n == 1 ? "int" : "ivec" + std::to_string(n);
      addMixed(f, v, iv, v, iv, define, &out);
      if (n > 1 && f.scalarForm) addMixed(f, v, iv, "float", "int", define, &out);
    }
  }
  add("int", "int", f.scalar);
  for (int n = 2; n <= 4; ++n) {
    const std::string v = "ivec" + std::to_string(n);
    std::string perComponent = "{ return " + v + "(";
    for (int c = 0; c < n; ++c) {
      perComponent += std::string(c ? ", " : "") + f.name + "(";
      for (int i = 0; i < f.args; ++i) perComponent += std::string(i ? ", " : "") + kArgNames[i] + "." + "xyzw"[c];
      perComponent += ")";
    }
    add(v, v, perComponent + "); }");
    if (f.scalarForm) {
      std::string widened = std::string("{ return ") + f.name + "(a";
      for (int i = 1; i < f.args; ++i) widened += ", " + v + "(" + kArgNames[i] + ")";
      add(v, "int", widened + "); }");
    }
  }
  return out;
}

bool calls(const std::string& text, const std::string& name) {
  return std::regex_search(text, std::regex("\\b" + name + "\\s*\\("));
}

bool definesOwnIntegerOverload(const std::string& text, const std::string& name) {
  return std::regex_search(text, std::regex("\\b(int|ivec[234])\\s+" + name + "\\s*\\("));
}

}  // namespace

std::string integerBuiltinPreamble(const std::string& text, int version, std::set<std::string>* defined) {
  if (version >= 130 || version == 100) return {};
  std::set<std::string> wanted;
  for (const Family& f : kFamilies)
    if (calls(text, f.name) && !definesOwnIntegerOverload(text, f.name)) wanted.insert(f.name);
  if (wanted.empty()) return {};
  // clamp's bodies call min and max: a unit defining clamp needs them declared first.
  std::string out;
  for (const Family& f : kFamilies) {
    bool needed = wanted.count(f.name) != 0;
    for (const Family& g : kFamilies)
      if (wanted.count(g.name) && !defined->count(g.name) && std::string(g.needs).find(f.name) != std::string::npos &&
          !definesOwnIntegerOverload(text, f.name))
        needed = true;
    if (!needed) continue;
    const bool define = defined->insert(f.name).second;
    out += familyText(f, define, version);
  }
  return out;
}

}  // namespace vgpu::frontend

namespace vgpu::frontend {

void stripProvidedFunctionLines(spirv::Module& module, const std::set<std::string>& families) {
  if (families.empty()) return;
  std::vector<spirv::Inst> kept;
  kept.reserve(module.insts.size());
  bool inside = false;
  for (spirv::Inst& in : module.insts) {
    if (in.op == spv::OpFunction) {
      const std::string name = module.name(in.operand(1));
      inside = families.count(name.substr(0, name.find('('))) != 0;
    }
    if (inside && (in.op == spv::OpLine || in.op == spv::OpNoLine)) continue;
    if (in.op == spv::OpFunctionEnd) inside = false;
    kept.push_back(std::move(in));
  }
  module.insts = std::move(kept);
  module.index();
}

}  // namespace vgpu::frontend
