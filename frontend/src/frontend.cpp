// frontend::compile: checks, glslang, bool lowering, reflection, validation.
#include <spirv-tools/libspirv.hpp>

#include <sstream>

#include "passes.h"

namespace vgpu::frontend {

const char* stageName(Stage s) { return s == Stage::Vertex ? "vertex" : "fragment"; }

const Limits& limits() {
  static const Limits l;
  return l;
}

std::string Diagnostic::str() const {
  std::string s;
  if (!file.empty()) {
    s += file;
    s += ':';
    if (line > 0) s += std::to_string(line) + ':';
    s += ' ';
  }
  switch (kind) {
    case Kind::Error: s += "error: "; break;
    case Kind::Warning: s += "warning: "; break;
    case Kind::Unsupported: s += "unsupported: "; break;
    case Kind::Internal: s += "internal error: "; break;
  }
  return s + message;
}

static std::string joinLog(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const Diagnostic& d : ds) s += d.str() + "\n";
  return s;
}

std::string CompileResult::log() const { return joinLog(diagnostics); }
std::string LinkResult::log() const { return joinLog(diagnostics); }
bool LinkResult::ok() const {
  for (const Diagnostic& d : diagnostics)
    if (d.kind != Diagnostic::Kind::Warning) return false;
  return true;
}

bool isSampler(BaseType b) { return b >= BaseType::Sampler1D; }

std::string Type::glsl() const {
  static const char* samplers[] = {
      "sampler1D", "sampler2D", "sampler3D", "samplerCube", "sampler2DRect", "sampler1DShadow", "sampler2DShadow",
      "sampler2DRectShadow", "sampler1DArray", "sampler2DArray", "sampler1DArrayShadow", "sampler2DArrayShadow",
      "samplerCubeShadow", "samplerBuffer", "isampler1D", "isampler2D", "isampler3D", "isamplerCube",
      "isampler2DRect", "isampler1DArray", "isampler2DArray", "usampler1D", "usampler2D", "usampler3D",
      "usamplerCube", "usampler2DRect", "usampler1DArray", "usampler2DArray"};
  if (isSampler(base)) return samplers[int(base) - int(BaseType::Sampler1D)];
  if (base == BaseType::Void) return "void";
  if (base == BaseType::Struct) return "struct";
  const char* scalar = base == BaseType::Float ? "float" : base == BaseType::Int ? "int"
                       : base == BaseType::UInt ? "uint" : "bool";
  const char* prefix = base == BaseType::Float ? "" : base == BaseType::Int ? "i" : base == BaseType::UInt ? "u" : "b";
  if (columns > 1) {
    std::string s = std::string(prefix) + "mat" + std::to_string(columns);
    if (rows != columns) s += "x" + std::to_string(rows);
    return s;
  }
  if (rows > 1) return std::string(prefix) + "vec" + std::to_string(rows);
  return scalar;
}

std::string validate(const std::vector<uint32_t>& spirv) {
  spvtools::SpirvTools tools(SPV_ENV_OPENGL_4_5);
  std::string messages;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t& pos, const char* m) {
    messages += "word " + std::to_string(pos.index) + ": " + m + "\n";
  });
  if (tools.Validate(spirv)) return "";
  return messages.empty() ? "invalid module" : messages;
}

std::string disassemble(const std::vector<uint32_t>& spirv) {
  spvtools::SpirvTools tools(SPV_ENV_OPENGL_4_5);
  std::string text;
  if (!tools.Disassemble(spirv, &text, SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES | SPV_BINARY_TO_TEXT_OPTION_INDENT))
    return "; (the module could not be disassembled)\n";
  return text;
}

CompileResult compile(Stage stage, const std::vector<Source>& sources, const Options& options) {
  CompileResult result;
  if (sources.empty()) {
    result.diagnostics.push_back({Diagnostic::Kind::Error, "", 0, std::string("no source for the ") +
                                                                   stageName(stage) + " shader"});
    return result;
  }
  bool clean = true;
  size_t total = 0;
  for (const Source& s : sources) {
    clean = checkSource(s, &result.diagnostics) && clean;
    total += s.text.size();
  }
  if (!clean) return result;
  if (total > size_t(limits().maxSourceBytes)) {
    result.diagnostics.push_back({Diagnostic::Kind::Error, sources[0].name, 0,
                                  "the stage's sources together exceed " +
                                      std::to_string(limits().maxSourceBytes >> 20) + " MiB"});
    return result;
  }
  bool blank = true;
  for (const Source& s : sources)
    if (s.text.find_first_not_of(" \t\r\n\v\f") != std::string::npos) blank = false;
  if (blank) {
    result.diagnostics.push_back({Diagnostic::Kind::Error, sources[0].name, 0,
                                  std::string("the ") + stageName(stage) + " shader is empty (no main function)"});
    return result;
  }

  GlslangOutput out;
  bool compiled = false;
  runWithLargeStack([&] { compiled = compileWithGlslang(stage, sources, options, &out, &result.diagnostics); });
  if (!compiled) return result;
  if (options.compileOnly) {
    auto shader = std::make_shared<Shader>();
    shader->stage = stage;
    shader->version = out.version;
    shader->es = out.es;
    shader->sources = sources;
    result.shader = std::move(shader);
    return result;
  }

  spirv::Module module;
  std::string error;
  if (!module.parse(out.spirv, &error)) {
    result.diagnostics.push_back({Diagnostic::Kind::Internal, "", 0, "glslang's SPIR-V: " + error});
    return result;
  }
  stripProvidedFunctionLines(module, out.providedFunctions);
  auto shader = std::make_shared<Shader>();
  shader->stage = stage;
  shader->version = out.version;
  shader->es = out.es;
  shader->sources = sources;
  reflect(module, stage, &shader->iface);
  // Declared but unused varyings count for linking (GL speaks of declarations).
  for (const Variable& d : out.declaredOutputs) {
    bool present = false;
    for (const Variable& v : shader->iface.outputs) present = present || v.name == d.name;
    if (!present) shader->iface.outputs.push_back(d);
  }
  if (!lowerBoolUniforms(module, &error)) {
    result.diagnostics.push_back({Diagnostic::Kind::Internal, sources[0].name, 0, error});
    return result;
  }
  shader->spirv = module.words();
  std::string invalid = validate(shader->spirv);
  if (!invalid.empty()) {
    result.diagnostics.push_back({Diagnostic::Kind::Internal, sources[0].name, 0,
                                  "the generated SPIR-V does not validate: " + invalid});
    return result;
  }
  result.shader = std::move(shader);
  return result;
}

}  // namespace vgpu::frontend
