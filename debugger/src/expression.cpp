// GLSL expressions over a recorded step: the names in scope become uniforms of an expression
// shader that glslang type-checks and the frontend compiles; the VM runs it for one lane.
#include "expression.h"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <cctype>
#include <cstring>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>

#include "session.h"
#include "vgpu/frontend.h"

namespace vgpu::debugger {

namespace {

using Kind = vm::TypeInfo::Kind;

constexpr const char* kResult = "__vgpu_result";
constexpr const char* kProbe = "__vgpu_probe";

// Finds the expression statement of the probe function and keeps its type.
struct ProbeFinder : glslang::TIntermTraverser {
  const glslang::TType* type = nullptr;
  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
    if (node->getOp() != glslang::EOpFunction || node->getName().compare(0, std::strlen(kProbe) + 1, std::string(kProbe) + "(") != 0)
      return true;
    auto& seq = node->getSequence();
    if (seq.size() < 2 || !seq[1]) return false;
    TIntermNode* body = seq[1];
    if (auto* agg = body->getAsAggregate(); agg && agg->getOp() == glslang::EOpSequence && !agg->getSequence().empty())
      body = agg->getSequence().back();
    if (auto* typed = body->getAsTyped()) type = &typed->getType();
    return false;
  }
};

std::string glslType(const glslang::TType& t, std::string* error) {
  std::string base;
  switch (t.getBasicType()) {
    case glslang::EbtFloat: base = "float"; break;
    case glslang::EbtInt: base = "int"; break;
    case glslang::EbtUint: base = "uint"; break;
    case glslang::EbtBool: base = "bool"; break;
    case glslang::EbtStruct: base = t.getTypeName().c_str(); break;
    case glslang::EbtSampler: *error = "a sampler has no value to compute (print the sampler itself for its unit)"; return "";
    case glslang::EbtVoid: *error = "the expression has no value (it is void)"; return "";
    default: *error = "the expression's type cannot be shown"; return "";
  }
  std::string out = base;
  if (t.isMatrix()) {
    out = "mat" + std::to_string(t.getMatrixCols());
    if (t.getMatrixRows() != t.getMatrixCols()) out += "x" + std::to_string(t.getMatrixRows());
  } else if (t.isVector()) {
    const char* prefix = base == "float" ? "vec" : base == "int" ? "ivec" : base == "uint" ? "uvec" : "bvec";
    out = prefix + std::to_string(t.getVectorSize());
  }
  if (t.isArray()) {
    if (t.getArraySizes()->getNumDims() != 1 || t.getOuterArraySize() <= 0) {
      *error = "the expression's array type cannot be shown";
      return "";
    }
    out += "[" + std::to_string(t.getOuterArraySize()) + "]";
  }
  return out;
}

// Only the limits that size built-in arrays (gl_LightSource[], gl_TexCoord[] ...) change the
// type of an expression; they are the frontend's.
TBuiltInResource resources() {
  TBuiltInResource r = *GetDefaultResources();
  const frontend::Limits& l = frontend::limits();
  r.maxLights = l.maxLights;
  r.maxClipPlanes = l.maxClipPlanes;
  r.maxTextureUnits = l.maxTextureUnits;
  r.maxTextureCoords = l.maxTextureCoords;
  r.maxDrawBuffers = l.maxDrawBuffers;
  return r;
}

// glslang's diagnostics say "ERROR: expression:LINE: 'x' : message"; the user wrote one line.
std::string firstError(const std::string& log, const std::string& expr) {
  static const std::regex located(R"(^ERROR: [^:]*:\d+: (.*)$)");
  static const std::regex undeclared(R"(^'([A-Za-z_][A-Za-z0-9_]*)' : undeclared identifier\s*$)");
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, located)) continue;
    std::string msg = m[1];
    // The expression shader wraps the expression: the token glslang names is not the user's.
    if (msg.find("syntax error") != std::string::npos) return "syntax error in '" + expr + "'";
    if (std::regex_match(msg, m, undeclared)) {
      std::string name = m[1];
      if (name.rfind("gl_", 0) == 0) return "'" + name + "' is not a built-in variable of this stage";
      return "no variable '" + name + "' in the current scope";
    }
    // glslang pads its messages ("'*' :  wrong operand types"): one space is enough.
    for (size_t p; (p = msg.find("  ")) != std::string::npos;) msg.erase(p, 1);
    while (!msg.empty() && std::isspace(static_cast<unsigned char>(msg.back()))) msg.pop_back();
    // A message glslang continues on the next line ("Possible extensions include:").
    std::string more;
    if (!msg.empty() && msg.back() == ':' && std::getline(in, more) && more.rfind("ERROR", 0) != 0) msg += " " + more;
    return msg;
  }
  return log.empty() ? "the expression does not compile" : log;
}

// The expression's GLSL type, from glslang's tree of a probe function that states it.
std::string probeType(vm::Stage stage, const std::string& source, const std::string& expr, std::string* error) {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
  glslang::TShader shader(stage == vm::Stage::Fragment ? EShLangFragment : EShLangVertex);
  const char* text = source.c_str();
  const char* name = "expression";
  shader.setStringsWithLengthsAndNames(&text, nullptr, &name, 1);
  TBuiltInResource res = resources();
  if (!shader.parse(&res, 110, ECompatibilityProfile, false, false, EShMsgDefault)) {
    *error = firstError(shader.getInfoLog(), expr);
    return "";
  }
  ProbeFinder finder;
  if (TIntermNode* root = shader.getIntermediate()->getTreeRoot()) root->traverse(&finder);
  if (!finder.type) {
    *error = "the expression has no value";
    return "";
  }
  return glslType(*finder.type, error);
}

// "float[3]" -> ("float", "[3]"): GLSL 1.10 declares arrays after the name.
std::pair<std::string, std::string> splitArray(const std::string& type) {
  size_t b = type.find('[');
  if (b == std::string::npos) return {type, ""};
  return {type.substr(0, b), type.substr(b)};
}

}  // namespace

const CompiledExpression& ExpressionCache::compile(vm::Stage stage, const std::string& header,
                                                   const std::string& declarations, const std::string& expr,
                                                   const std::string& assignTo) {
  std::string key = std::string(stage == vm::Stage::Fragment ? "f" : "v") + header + declarations + "\n" + assignTo +
                    "\n" + expr;
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second;
  CompiledExpression& c = cache_[key];
  std::string type = assignTo;
  if (type.empty()) {
    // The expression on a line of its own: a comment or a stray brace in it stays inside it.
    std::string probe = header + declarations + "void " + kProbe + "() {\n" + expr + "\n;}\nvoid main() {}\n";
    type = probeType(stage, probe, expr, &c.error);
    if (type.empty()) return c;
  }
  c.type = type;
  auto [base, array] = splitArray(type);
  std::string text = header + declarations + base + " " + kResult + array + ";\nvoid main() {\n" + kResult +
                     " = (\n" + expr + "\n);\n}\n";
  frontend::CompileResult r = frontend::compile(stage == vm::Stage::Fragment ? frontend::Stage::Fragment
                                                                             : frontend::Stage::Vertex,
                                                {frontend::Source{"expression", text, 1}});
  if (!r.ok()) {
    std::string log;
    for (const auto& d : r.diagnostics)
      if (d.kind != frontend::Diagnostic::Kind::Warning) log += "ERROR: expression:" + std::to_string(d.line) + ": " + d.message + "\n";
    c.error = firstError(log, expr);
    return c;
  }
  vm::LoadOptions lo;
  lo.validate = false;
  vm::LoadResult loaded = vm::Program::load(r.shader->spirv, lo);
  if (!loaded.ok()) {
    c.error = "the expression cannot run on the VM: " + loaded.error;
    return c;
  }
  c.program = loaded.program;
  c.result = c.program->findVariable(kResult, vm::Storage::Private);
  if (c.result < 0) c.error = "the expression's result was optimized away";
  return c;
}

namespace {

bool identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

std::string trimmed(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// Fills textures with nothing and remembers that it was asked: for a draw whose textures the
// device did not copy.
struct NoTextures : vm::Environment {
  bool asked = false;
  void texture(const vm::TextureRequest& q) override {
    asked = true;
    std::memset(q.result, 0, sizeof(uint32_t) * 4 * vm::kLanes);
  }
};

// One lane's flattened words of a recorded value.
std::vector<uint32_t> laneWords(const vm::TraceStep::Value& v, uint32_t scalars, int lane) {
  std::vector<uint32_t> out(scalars, 0);
  for (uint32_t s = 0; s < scalars; ++s) {
    size_t at = v.stride ? size_t(s) * v.stride + size_t(lane) : s;
    if (at < v.words.size()) out[s] = v.words[at];
  }
  return out;
}

}  // namespace

// The declarations of the names in scope at a step, as GLSL: struct types first, then one uniform
// per name (the innermost wins). Built-ins (gl_*) are the expression shader's own.
struct ScopeDeclarations {
  std::string header, text;
  std::map<std::string, const vm::TraceStep::Value*> names;    // declared user names
  std::map<std::string, const vm::TraceStep::Value*> builtins;  // recorded gl_* values
};

// The shader's own functions but main, as source text an expression that calls them is compiled
// with: their prototypes, then the struct types the source defines, then the definitions. Found
// at the top level of the sources (comments and preprocessor lines left out): a statement that
// opens a brace after ')' is a function, one that starts with 'struct' a struct type.
struct SourceFunctions {
  std::set<std::string> names;
  std::vector<std::pair<std::string, std::string>> structs;  // name, definition
  std::string prototypes, definitions;
};

static SourceFunctions sourceFunctions(const std::vector<frontend::Source>& sources) {
  std::string text;
  for (const frontend::Source& src : sources) {
    const std::string& t = src.text;
    bool lineStart = true;
    for (size_t i = 0; i < t.size(); ++i) {
      if (t.compare(i, 2, "//") == 0) {
        while (i < t.size() && t[i] != '\n') ++i;
      } else if (t.compare(i, 2, "/*") == 0) {
        size_t e = t.find("*/", i + 2);
        i = e == std::string::npos ? t.size() : e + 1;
        text += ' ';
        continue;
      } else if (lineStart && t[i] == '#') {
        while (i < t.size() && t[i] != '\n') i += t[i] == '\\' ? 2 : 1;
      }
      if (i >= t.size()) break;
      text += t[i];
      if (t[i] == '\n') lineStart = true;
      else if (!std::isspace(static_cast<unsigned char>(t[i]))) lineStart = false;
    }
    text += '\n';
  }
  SourceFunctions out;
  auto trim = [](std::string x) {
    size_t b = x.find_first_not_of(" \t\r\n"), e = x.find_last_not_of(" \t\r\n");
    return b == std::string::npos ? std::string() : x.substr(b, e - b + 1);
  };
  size_t start = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == ';') {
      start = i + 1;
      continue;
    }
    if (text[i] != '{') continue;
    int depth = 0;
    size_t close = i;
    for (; close < text.size(); ++close) {
      if (text[close] == '{') ++depth;
      if (text[close] == '}' && --depth == 0) break;
    }
    if (close >= text.size()) break;
    std::string head = trim(text.substr(start, i - start));
    if (!head.empty() && head.back() == ')') {
      size_t paren = head.find('(');
      size_t e = head.find_last_not_of(" \t\r\n", paren == 0 ? 0 : paren - 1);
      size_t b = e;
      while (b > 0 && (std::isalnum(static_cast<unsigned char>(head[b - 1])) || head[b - 1] == '_')) --b;
      std::string name = e == std::string::npos ? "" : head.substr(b, e - b + 1);
      if (!name.empty() && name != "main") {
        out.names.insert(name);
        out.prototypes += head + ";\n";
        out.definitions += head + "\n" + text.substr(i, close - i + 1) + "\n";
      }
      start = close + 1;
    } else if (head.rfind("struct", 0) == 0) {
      size_t semi = text.find(';', close);
      if (semi == std::string::npos) break;
      std::string name = trim(head.substr(6));
      out.structs.emplace_back(name, head + " " + text.substr(i, semi - i + 1) + "\n");
      start = semi + 1;
      close = semi;
    } else {
      start = close + 1;
    }
    i = close;
  }
  return out;
}

// The GLSL sampler type of an image type.
static std::string samplerName(const vm::TypeInfo& t) {
  switch (t.dim) {
    case vm::ImageDim::Dim1D: return t.depth ? "sampler1DShadow" : "sampler1D";
    case vm::ImageDim::Dim3D: return "sampler3D";
    case vm::ImageDim::Cube: return "samplerCube";
    case vm::ImageDim::Rect: return t.depth ? "sampler2DRectShadow" : "sampler2DRect";
    default: return t.depth ? "sampler2DShadow" : "sampler2D";
  }
}

static ScopeDeclarations declare(const Session& s, const std::vector<const vm::TraceStep::Value*>& values,
                                 const std::string& expr) {
  ScopeDeclarations d;
  const vm::Program& p = s.program();
  int version = s.stage().shader ? s.stage().shader->version : 120;
  bool es = s.stage().shader && s.stage().shader->es;
  if (es) d.header = "#version 100\nprecision highp float;\nprecision highp int;\n";
  else d.header = "#version " + std::to_string(std::max(version, 120)) + "\n";
  std::set<uint32_t> declaredStructs;
  std::string structs, uniforms;
  // Struct types in dependency order.
  std::function<bool(uint32_t)> needType = [&](uint32_t t) -> bool {
    if (t >= p.types().size()) return false;
    const vm::TypeInfo& ti = p.types()[t];
    if (ti.kind == Kind::Array) return ti.count > 0 && p.types()[ti.element].kind != Kind::Array && needType(ti.element);
    if (ti.kind != Kind::Struct) return ti.kind != Kind::Void && ti.kind != Kind::Pointer && ti.kind != Kind::Function;
    if (!identifier(ti.name) || ti.name.rfind("gl_", 0) == 0) return false;
    if (declaredStructs.count(t)) return true;
    std::string body;
    for (size_t m = 0; m < ti.members.size(); ++m) {
      if (m >= ti.memberNames.size() || !identifier(ti.memberNames[m]) || !needType(ti.members[m])) return false;
      auto [base, array] = [&] {
        std::string n = s.typeName(ti.members[m]);
        size_t b = n.find('[');
        return b == std::string::npos ? std::pair{n, std::string()} : std::pair{n.substr(0, b), n.substr(b)};
      }();
      body += "  " + base + " " + ti.memberNames[m] + array + ";\n";
    }
    declaredStructs.insert(t);
    structs += "struct " + ti.name + " {\n" + body + "};\n";
    return true;
  };
  for (const auto* v : values) {
    if (v->name.rfind("gl_", 0) == 0) {
      d.builtins.emplace(v->name, v);
      continue;
    }
    if (!identifier(v->name) || compilerTemporary(v->name) || d.names.count(v->name)) continue;
    if (!needType(v->type)) continue;
    d.names.emplace(v->name, v);
    std::string n = s.typeName(v->type);
    size_t b = n.find('[');
    std::string base = b == std::string::npos ? n : n.substr(0, b), array = b == std::string::npos ? "" : n.substr(b);
    if (base == "sampler") {
      uint32_t t = v->type;
      while (p.types()[t].kind == Kind::Array) t = p.types()[t].element;
      base = samplerName(p.types()[t]);
    }
    uniforms += "uniform " + base + " " + v->name + array + ";\n";
  }
  d.text = structs + uniforms;
  // An expression that calls one of the shader's functions is compiled with them.
  if (s.stage().shader && !s.stage().fixedFunction) {
    SourceFunctions fns = sourceFunctions(s.stage().shader->sources);
    bool calls = false;
    for (const std::string& f : fns.names)
      for (size_t at = expr.find(f); at != std::string::npos && !calls; at = expr.find(f, at + 1)) {
        bool before = at == 0 || !(std::isalnum(static_cast<unsigned char>(expr[at - 1])) || expr[at - 1] == '_');
        size_t after = expr.find_first_not_of(" \t", at + f.size());
        calls = before && after != std::string::npos && expr[after] == '(';
      }
    if (calls) {
      std::string types;
      for (const auto& [name, def] : fns.structs)
        if (structs.find("struct " + name + " {") == std::string::npos) types += def;
      d.text = structs + types + uniforms + fns.prototypes + fns.definitions;
    }
  }
  return d;
}

// Runs a compiled expression for one lane with the names in scope bound to its values.
static Evaluated runCompiled(const Session& s, const CompiledExpression& c, const ScopeDeclarations& d, int lane) {
  Evaluated r;
  auto fail = [&](std::string msg) {
    r.error = "error: " + msg;
    return r;
  };
  vm::Executor ex(c.program);
  const vm::Program& ep = *c.program;
  std::vector<std::vector<uint32_t>> keep;  // bound words live until the run ends
  for (size_t i = 0; i < ep.variables().size(); ++i) {
    const vm::Variable& var = ep.variables()[i];
    if (var.function >= 0) continue;
    if (var.storage == vm::Storage::Uniform || var.storage == vm::Storage::Input) {
      const vm::TraceStep::Value* v = nullptr;
      if (auto it = d.names.find(var.name); it != d.names.end()) v = it->second;
      else if (auto b = d.builtins.find(var.name); b != d.builtins.end()) v = b->second;
      std::vector<uint32_t> words;
      if (v) {
        words = laneWords(*v, var.scalars, lane);
      } else if (s.fragment() && var.builtIn == vm::BuiltIn::FragCoord) {
        // The pixel is known even when the shader does not read gl_FragCoord.
        int qx = (s.target().x & ~1) + (lane & 1), qy = (s.target().y & ~1) + ((lane >> 1) & 1);
        float fc[4] = {float(qx) + 0.5f, float(qy) + 0.5f, s.outcome().fragCoord[2], s.outcome().fragCoord[3]};
        words.resize(4);
        std::memcpy(words.data(), fc, sizeof fc);
      } else if (s.fragment() && var.builtIn == vm::BuiltIn::FrontFacing) {
        words = {s.outcome().frontFacing ? 1u : 0u};
      } else if (s.fragment() && var.builtIn == vm::BuiltIn::PointCoord) {
        words.resize(2);
        std::memcpy(words.data(), s.outcome().pointCoord, sizeof(float) * 2);
      } else if (s.fragment() && var.builtIn == vm::BuiltIn::HelperInvocation) {
        words = {s.helperLane(lane) ? 1u : 0u};
      } else if (var.name.rfind("gl_", 0) == 0) {
        return fail("'" + var.name + "' is not used by the " + s.stageName() + " shader, so it has no value here");
      } else {
        continue;
      }
      words.resize(var.scalars, 0);
      keep.push_back(std::move(words));
      const std::vector<uint32_t>& w = keep.back();
      if (var.storage == vm::Storage::Uniform) {
        ex.bindUniform(int(i), w.data(), uint32_t(w.size()));
      } else {
        // Inputs are per lane: every lane of the quad gets the stopped lane's value.
        std::vector<uint32_t> lanes(size_t(var.scalars) * vm::kLanes);
        for (uint32_t sc = 0; sc < var.scalars; ++sc)
          for (int l = 0; l < vm::kLanes; ++l) lanes[size_t(sc) * vm::kLanes + size_t(l)] = w[sc];
        keep.push_back(std::move(lanes));
        ex.bindInput(int(i), keep.back().data());
      }
    }
  }
  // Texture lookups sample the copies of the draw's textures the device took.
  NoTextures none;
  ex.setEnvironment(s.outcome().textures ? s.outcome().textures.get() : &none);
  ex.setBudget(1u << 20);
  vm::RunResult run = s.fragment() ? ex.run(0xF, 0xE) : ex.run(1);
  if (!run.ok) return fail("the expression stopped: " + run.error);
  if (none.asked) return fail("texture lookups are not evaluated here: the draw's textures were not kept");
  vm::ValueRef out = ex.variableValue(c.result);
  r.program = c.program;
  r.type = ep.variables()[size_t(c.result)].type;
  r.words.resize(out.scalars);
  for (uint32_t sc = 0; sc < out.scalars; ++sc) r.words[sc] = out.at(sc, 0);
  return r;
}

Evaluated Session::evaluate(const std::string& exprIn, size_t stepIndex, int lane) const {
  Evaluated r;
  auto fail = [&](std::string msg) {
    r.error = "error: " + msg;
    return r;
  };
  std::string expr = trimmed(exprIn);
  if (expr.empty()) return fail("print needs an expression");
  if (t_->steps.empty()) return fail("the invocation executed no source line");
  if (stepIndex >= t_->steps.size()) stepIndex = t_->final.empty() ? t_->steps.size() - 1 : t_->steps.size();
  std::vector<const vm::TraceStep::Value*> vals = values(stepIndex);

  // A name alone is its recorded value, whatever its type (samplers included).
  if (identifier(expr))
    for (const auto* v : vals)
      if (v->name == expr && v->type < program().types().size()) {
        r.program = t_->stage.program;
        r.type = v->type;
        r.words = laneWords(*v, program().types()[v->type].scalars, lane);
        return r;
      }

  ScopeDeclarations d = declare(*this, vals, expr);
  const CompiledExpression& c = expressions_->compile(program().stage(), d.header, d.text, expr);
  if (!c.error.empty()) return fail(c.error);

  return runCompiled(*this, c, d, lane);
}

std::string Session::setVariable(const std::string& nameIn, const std::string& exprIn) {
  std::string name = trimmed(nameIn);
  if (!t_->started || t_->finished) return "error: the invocation is not stopped at a line (try 'start')";
  if (t_ != threads_.back().get())
    return "error: the vertices of the pixel's primitive are shaded again after the draw, so a new value there "
           "cannot reach the pixel: set var works in the fragment shader here (debug a vertex with --vertex N)";
  size_t at = here();
  const vm::TraceStep::Value* target = nullptr;
  std::vector<const vm::TraceStep::Value*> vals = values(at);
  for (const auto* v : vals)
    if (v->name == name) {
      target = v;
      break;
    }
  if (!target) return "error: no variable '" + name + "' in the current scope";
  if (target->stride == 0) return "error: '" + name + "' is a uniform: it is the same for every invocation of the draw";
  ScopeDeclarations d = declare(*this, vals, exprIn);
  std::string type = typeName(target->type);
  const CompiledExpression& c = expressions_->compile(program().stage(), d.header, d.text, trimmed(exprIn), type);
  if (!c.error.empty()) return "error: " + c.error;
  // The value as GLSL's assignment converts it (int to float), computed for the debugged lane.
  Evaluated conv = runCompiled(*this, c, d, t_->lane);
  if (!conv.ok()) return conv.error;
  if (conv.words.size() != program().types()[target->type].scalars)
    return "error: the value does not fit '" + name + "' (" + type + ")";
  Patch p;
  p.step = t_->recIndex[at];
  p.id = target->id;
  p.lane = t_->lane;
  p.words = conv.words;
  std::vector<Patch> saved = patches_;
  // A later patch of the same value at the same step replaces the earlier one.
  std::erase_if(patches_, [&](const Patch& q) { return q.step == p.step && q.id == p.id; });
  patches_.push_back(p);
  // Where each thread stands, to stand there again in the new recording.
  struct Place {
    size_t pos;
    bool started, finished;
    int frameSel;
  };
  std::vector<Place> places;
  for (const auto& inv : threads_) places.push_back({inv->pos, inv->started, inv->finished, inv->frameSel});
  const int sel = sel_, run = run_;
  auto restore = [&] {
    for (size_t t = 0; t < threads_.size() && t < places.size(); ++t) {
      Invocation& inv = *threads_[t];
      inv.pos = std::min(places[t].pos, inv.steps.empty() ? 0 : inv.steps.size() - 1);
      inv.started = places[t].started;
      inv.finished = places[t].finished;
      inv.frameSel = places[t].frameSel;
    }
    run_ = std::min(run, threadCount() - 1);
    select(std::min(sel, threadCount() - 1));
  };
  std::string error;
  if (!load(&error)) {
    patches_ = saved;
    std::string ignored;
    load(&ignored);
    restore();
    return error;
  }
  restore();
  return "";
}

}  // namespace vgpu::debugger
