// Internal steps of frontend::compile.
#pragma once

#include <vgpu/frontend.h>

#include <set>

#include "spirv_module.h"

namespace glslang {
class TIntermediate;
}

namespace vgpu::frontend {

// Rejects input glslang must not see: NUL/control bytes, invalid UTF-8, too large, too deeply nested.
// Appends an error naming the file and line; returns false when the source is refused.
bool checkSource(const Source& source, std::vector<Diagnostic>* diagnostics);

// Rewrites spellings Mesa accepts and glslang refuses for old versions (line continuations,
// `1.0f` before GLSL 1.20), keeping line numbers.
std::string normalizeSource(const std::string& text, int defaultVersion);

// Output of the glslang step: SPIR-V straight from GlslangToSpv, plus what only the AST knows.
struct GlslangOutput {
  std::vector<uint32_t> spirv;
  int version = 110;
  bool es = false;
  std::vector<Variable> declaredInputs;   // every global `attribute`/`varying in` declared, used or not
  std::vector<Variable> declaredOutputs;  // every global `varying out` declared, used or not
};
bool compileWithGlslang(Stage stage, const std::vector<Source>& sources, const Options& options,
                        GlslangOutput* out, std::vector<Diagnostic>* diagnostics);

// The link rule for globals that several compilation units of a stage initialize:
// equal constant values only. Appends an error per conflict; false when there is one.
bool checkGlobalInitializers(const std::vector<const glslang::TIntermediate*>& units,
                             std::vector<Diagnostic>* diagnostics);

// A const declaration glslang refused for a "non-constant initializer": drops the
// `const` on the reported line of *text, sets *line; false when there is none.
bool demoteUnfoldableConst(const std::string& log, std::string* text, int* line);
// After such a unit parsed: each demoted declaration's initializer must be a
// constant expression and the variable never written; errors name `file`.
bool checkDemotedConsts(const glslang::TIntermediate& unit, const std::set<int>& lines, const std::string& file,
                        std::vector<Diagnostic>* diagnostics);

bool lowerBoolUniforms(spirv::Module& module, std::string* error);

// Fills iface from the module (before bool lowering, so bools reflect as bools).
void reflect(const spirv::Module& module, Stage stage, Interface* iface);

// Line of the first declaration of `name` in the sources (0 when not found), for messages.
int declarationLine(const std::vector<Source>& sources, const std::string& name, std::string* file);

}  // namespace vgpu::frontend
