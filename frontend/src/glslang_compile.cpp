// The legacy path through glslang: parse with no SPIR-V client or target (the
// only way glslang accepts #version 110/120), link the compilation units of
// the stage, then generate SPIR-V from the intermediate after giving it a
// SPIR-V version. ftransform() is lowered by a preamble macro because
// glslang's SPIR-V generator crashes on it.
#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <algorithm>
#include <memory>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>

#include "passes.h"

namespace vgpu::frontend {

namespace {

// ftransform() is exactly the fixed-function transform of gl_Vertex, which
// vgpu's fixed-function vertex shader computes with the same expression.
const char* kPreamble = "#define ftransform() (gl_ModelViewProjectionMatrix * gl_Vertex)\n";

// The unit's own pool allocator (a protected member; glslang has no accessor), so that
// the frontend can add tree nodes that live as long as the unit. Never instantiated:
// glslang is built without RTTI, so a class derived from TShader cannot be.
struct PoolOf : glslang::TShader {
  static glslang::TPoolAllocator* of(glslang::TShader& s) {
    glslang::TPoolAllocator* glslang::TShader::*member = &PoolOf::pool;
    return s.*member;
  }
};

std::once_flag gInitOnce;
std::mutex gGlslangMutex;  // glslang's symbol-table setup is not safe to run concurrently

TBuiltInResource resources() {
  TBuiltInResource r = *GetDefaultResources();
  const Limits& l = limits();
  r.maxLights = l.maxLights;
  r.maxClipPlanes = l.maxClipPlanes;
  r.maxTextureUnits = l.maxTextureUnits;
  r.maxTextureCoords = l.maxTextureCoords;
  r.maxVertexAttribs = l.maxVertexAttribs;
  r.maxVertexUniformComponents = l.maxVertexUniformComponents;
  r.maxFragmentUniformComponents = l.maxFragmentUniformComponents;
  r.maxVaryingFloats = l.maxVaryingFloats;
  r.maxVaryingComponents = l.maxVaryingFloats;
  r.maxVaryingVectors = l.maxVaryingFloats / 4;
  r.maxVertexUniformVectors = l.maxVertexUniformComponents / 4;
  r.maxFragmentUniformVectors = l.maxFragmentUniformComponents / 4;
  r.maxVertexTextureImageUnits = l.maxVertexTextureImageUnits;
  r.maxCombinedTextureImageUnits = l.maxCombinedTextureImageUnits;
  r.maxTextureImageUnits = l.maxTextureImageUnits;
  r.maxDrawBuffers = l.maxDrawBuffers;
  r.maxClipDistances = l.maxClipPlanes;
  return r;
}

// glslang reports "ERROR: name:line: 'token' : message"; turn each into a Diagnostic.
void parseLog(const std::string& log, const std::vector<Source>& sources, std::vector<Diagnostic>* out) {
  static const std::regex located(R"(^(ERROR|WARNING|UNIMPLEMENTED|INTERNAL ERROR): (.*?):(\d+): (.*)$)");
  static const std::regex plain(R"(^(ERROR|WARNING|UNIMPLEMENTED|INTERNAL ERROR): (.*)$)");
  std::istringstream in(log);
  std::string line;
  bool sawError = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::smatch m;
    Diagnostic d;
    std::string kind;
    if (std::regex_match(line, m, located)) {
      kind = m[1];
      d.file = m[2];
      // A line past INT_MAX (`#line 4294967295`) is reported as unknown rather than wrapped.
      const std::string digits = m[3];
      d.line = digits.size() > 9 ? 0 : std::stoi(digits);
      d.message = m[4];
    } else if (std::regex_match(line, m, plain)) {
      kind = m[1];
      d.message = m[2];
      if (d.message.find("compilation errors.  No code generated") != std::string::npos) continue;
      if (d.message.find("Linking ") == 0 && d.message.find("stage: ") != std::string::npos)
        d.message = d.message.substr(d.message.find("stage: ") + 7);
      if (sources.size() == 1) d.file = sources[0].name;
    } else {
      // glslang continues some link errors on indented lines ("found:\n    never(").
      const size_t text = line.find_first_not_of(" \t");
      if (!out->empty() && text != std::string::npos && text > 0) {
        std::string more = line.substr(text);
        if (!more.empty() && more.back() == '(') more += ")";
        out->back().message += (out->back().message.empty() ? "" : " ") + more;
      }
      continue;
    }
    d.kind = kind == "WARNING" ? Diagnostic::Kind::Warning
             : kind == "UNIMPLEMENTED" ? Diagnostic::Kind::Unsupported
             : kind == "INTERNAL ERROR" ? Diagnostic::Kind::Internal
                                        : Diagnostic::Kind::Error;
    // "'tok' : msg" reads better as "'tok': msg"; trim glslang's trailing blanks.
    auto sep = d.message.find("' : ");
    if (sep != std::string::npos) d.message.erase(sep + 1, 1);
    if (d.message.rfind("'': ", 0) == 0) d.message.erase(0, 4);
    while (!d.message.empty() && d.message.front() == ' ') d.message.erase(0, 1);
    while (!d.message.empty() && d.message.back() == ' ') d.message.pop_back();
    // glslang stops parsing at its first error, inside any open #if, and then reports
    // that #if as unterminated: only the first error is the user's.
    if (d.message == "missing #endif" && sawError) continue;
    sawError = sawError || d.kind == Diagnostic::Kind::Error;
    out->push_back(std::move(d));
  }
}

Type typeOf(const glslang::TType& t) {
  Type out;
  switch (t.getBasicType()) {
    case glslang::EbtFloat: out.base = BaseType::Float; break;
    case glslang::EbtInt: out.base = BaseType::Int; break;
    case glslang::EbtUint: out.base = BaseType::UInt; break;
    case glslang::EbtBool: out.base = BaseType::Bool; break;
    case glslang::EbtStruct: out.base = BaseType::Struct; break;
    default: out.base = BaseType::Void; break;
  }
  if (t.isMatrix()) {
    out.columns = t.getMatrixCols();
    out.rows = t.getMatrixRows();
  } else if (t.isVector()) {
    out.rows = t.getVectorSize();
  }
  return out;
}

Variable variableOf(const glslang::TIntermSymbol& sym) {
  Variable v;
  v.name = sym.getName().c_str();
  const glslang::TType& t = sym.getType();
  v.type = typeOf(t);
  v.arraySize = t.isSizedArray() ? t.getOuterArraySize() : (t.isArray() ? 0 : 1);
  v.builtin = v.name.rfind("gl_", 0) == 0;
  v.flat = t.getQualifier().flat;
  v.invariant = t.getQualifier().invariant;
  return v;
}

constexpr int kMaxConstRetries = 32;

// Every global the linker sees, used or not: GL's linking rules talk about declarations.
void collectDeclarations(const glslang::TIntermediate& im, Stage stage, GlslangOutput* out) {
  TIntermNode* root = im.getTreeRoot();
  if (!root || !root->getAsAggregate()) return;
  for (TIntermNode* node : root->getAsAggregate()->getSequence()) {
    glslang::TIntermAggregate* agg = node->getAsAggregate();
    if (!agg || agg->getOp() != glslang::EOpLinkerObjects) continue;
    for (TIntermNode* obj : agg->getSequence()) {
      glslang::TIntermSymbol* sym = obj->getAsSymbolNode();
      if (!sym) continue;
      glslang::TStorageQualifier q = sym->getQualifier().storage;
      bool in = q == glslang::EvqVaryingIn || (stage == Stage::Vertex && q == glslang::EvqIn);
      bool outq = q == glslang::EvqVaryingOut || q == glslang::EvqOut;
      if (in) out->declaredInputs.push_back(variableOf(*sym));
      if (outq) out->declaredOutputs.push_back(variableOf(*sym));
    }
  }
}

}  // namespace

bool compileWithGlslang(Stage stage, const std::vector<Source>& sources, const Options& options,
                        GlslangOutput* out, std::vector<Diagnostic>* diagnostics) {
  std::call_once(gInitOnce, [] { glslang::InitializeProcess(); });
  std::lock_guard<std::mutex> lock(gGlslangMutex);
  const EShLanguage lang = stage == Stage::Vertex ? EShLangVertex : EShLangFragment;
  const TBuiltInResource res = resources();
  const EShMessages messages = EShMessages(EShMsgDefault);

  // Lines of a source that starts at line N of its file are padded with N-1
  // newlines, so every location glslang reports (and every OpLine) is a file line.
  std::vector<std::string> texts;
  std::vector<std::vector<Diagnostic>> foldErrors(sources.size());
  std::vector<std::set<int>> unaryPlusLines(sources.size());
  for (size_t i = 0; i < sources.size(); ++i) {
    const Source& s = sources[i];
    std::string text = std::string(size_t(std::max(0, s.firstLine - 1)), '\n') +
                       normalizeSource(s.text, options.defaultVersion);
    texts.push_back(foldConstantExpressions(text, sourceVersion(text, options.defaultVersion), s.name, &foldErrors[i],
                                            &unaryPlusLines[i]));
  }

  std::vector<std::string> preambles;
  std::set<std::string> integerFamiliesDefined;
  for (const std::string& t : texts)
    preambles.push_back(kPreamble +
                        integerBuiltinPreamble(t, sourceVersion(t, options.defaultVersion), &integerFamiliesDefined));

  // Parses unit i into shaders[i], its diagnostics into unitLogs[i].
  std::vector<std::unique_ptr<glslang::TShader>> shaders(sources.size());
  std::vector<std::vector<Diagnostic>> unitLogs(sources.size());
  auto parseUnit = [&](size_t i) {
    std::unique_ptr<glslang::TShader> sh;
    bool ok = false;
    std::set<int> demoted;  // lines whose `const` was dropped
    unitLogs[i] = foldErrors[i];
    if (!foldErrors[i].empty()) return false;
    // A `const` whose initializer calls a built-in glslang cannot fold (transpose,
    // matrixCompMult, ...) is a constant expression in GLSL 1.20 and for Mesa; such a
    // declaration is compiled again as a plain variable, which has the same value.
    for (int attempt = 0; attempt < kMaxConstRetries; ++attempt) {
      sh = std::make_unique<glslang::TShader>(lang);
      const char* text = texts[i].c_str();
      const int length = int(texts[i].size());
      const char* name = sources[i].name.c_str();
      sh->setStringsWithLengthsAndNames(&text, &length, &name, 1);
      sh->setPreamble(preambles[i].c_str());
      // Not setDebugInfo(): with it glslang 12 emits debug lexical blocks and crashes in
      // makeDebugLexicalBlock on the legacy path. OpLine and OpName come from generateDebugInfo.
      sh->setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientNone, 0);
      ok = sh->parse(&res, options.defaultVersion, ENoProfile, false, false, messages);
      int line = 0;
      if (ok || !demoteUnfoldableConst(sh->getInfoLog(), &texts[i], &line)) break;
      demoted.insert(line);
    }
    parseLog(sh->getInfoLog(), {sources[i]}, &unitLogs[i]);
    // A unary `+` was compiled as `- -`: its errors speak of the `+` written.
    for (Diagnostic& d : unitLogs[i])
      if (unaryPlusLines[i].count(d.line) && d.message.rfind("'-':", 0) == 0 &&
          d.message.find("wrong operand type") != std::string::npos) {
        std::smatch m;
        static const std::regex type(R"(of type +(?:global |const |temp )?(.*?) \(or there)");
        std::string given = std::regex_search(d.message, m, type) ? ", not " + m[1].str() : "";
        d.message = "'+': unary + takes a number, a vector or a matrix" + given;
      }
    unitLogs[i].erase(std::unique(unitLogs[i].begin(), unitLogs[i].end(),
                                  [](const Diagnostic& a, const Diagnostic& b) {
                                    return a.line == b.line && a.message == b.message && a.file == b.file;
                                  }),
                      unitLogs[i].end());
    if (ok) ok = checkDemotedConsts(*sh->getIntermediate(), demoted, sources[i].name, &unitLogs[i]);
    if (ok) hoistOutArgumentIndexes(*sh->getIntermediate(), PoolOf::of(*sh));
    shaders[i] = std::move(sh);
    return ok;
  };
  bool parsed = true;
  for (size_t i = 0; i < sources.size(); ++i) parsed = parseUnit(i) && parsed;
  if (parsed && !options.compileOnly) {
    // Functions without a body that only code folded away calls get an empty one, as
    // Mesa drops such calls before linking; the units given one are parsed again.
    std::vector<const glslang::TIntermediate*> units;
    for (auto& sh : shaders) units.push_back(sh->getIntermediate());
    for (size_t i : defineUnreachedFunctions(units, &texts)) parsed = parseUnit(i) && parsed;
  }
  for (auto& log : unitLogs) diagnostics->insert(diagnostics->end(), log.begin(), log.end());
  if (!parsed) return false;
  if (options.compileOnly) {
    out->version = shaders[0]->getIntermediate()->getVersion();
    out->es = shaders[0]->getIntermediate()->getProfile() == EEsProfile;
    return true;
  }

  std::vector<const glslang::TIntermediate*> units;
  for (auto& sh : shaders) units.push_back(sh->getIntermediate());
  if (!checkGlobalInitializers(units, diagnostics)) return false;

  glslang::TProgram program;
  for (auto& sh : shaders) program.addShader(sh.get());
  if (!program.link(messages)) {
    parseLog(program.getInfoLog(), sources, diagnostics);
    return false;
  }
  glslang::TIntermediate* im = program.getIntermediate(lang);
  if (!im) {
    diagnostics->push_back({Diagnostic::Kind::Internal, "", 0, "glslang produced no intermediate for the stage"});
    return false;
  }
  out->providedFunctions = integerFamiliesDefined;
  out->version = im->getVersion();
  out->es = im->getProfile() == EEsProfile;
  collectDeclarations(*im, stage, out);

  glslang::SpvVersion spv;
  spv.spv = 0x00010000;  // SPIR-V 1.0: what the OpenGL 4.5 environment takes
  im->setSpv(spv);
  glslang::SpvOptions spvOptions;
  spvOptions.generateDebugInfo = options.debugInfo;
  spvOptions.disableOptimizer = true;
  spv::SpvBuildLogger logger;
  glslang::GlslangToSpv(*im, out->spirv, &logger, &spvOptions);
  std::string messagesText = logger.getAllMessages();
  if (out->spirv.empty()) {
    diagnostics->push_back({Diagnostic::Kind::Internal, "", 0, "SPIR-V generation failed: " + messagesText});
    return false;
  }
  return true;
}

}  // namespace vgpu::frontend
