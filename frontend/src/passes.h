// Internal steps of frontend::compile.
#pragma once

#include <vgpu/frontend.h>

#include <functional>
#include <set>

#include "spirv_module.h"

namespace glslang {
class TIntermediate;
class TPoolAllocator;
}

namespace vgpu::frontend {

// Rejects input glslang must not see: NUL/control bytes, invalid UTF-8, too large, too deeply nested.
// Appends an error naming the file and line; returns false when the source is refused.
bool checkSource(const Source& source, std::vector<Diagnostic>* diagnostics);

// Rewrites spellings Mesa accepts and glslang refuses for old versions (line continuations,
// `1.0f` before GLSL 1.20), keeping line numbers.
std::string normalizeSource(const std::string& text, int defaultVersion);

// GLSL 1.20 constant expressions folded in single precision as Mesa folds them: array
// sizes and the initializers of `const` (and 1.20 `uniform`) declarations that are
// constant expressions are replaced by their values, each token kept on its line. An
// array size that is a constant of a type other than int is an error (appended, naming
// `file`); what is not a constant expression is left for glslang. The same scan checks
// the declaration rules glslang leaves out (reserved gl_ struct names, samplers in out
// parameters and returned structs, arrays sized smaller than an index used before, 1.10's
// out arrays, gl_TexCoord past its limit, gl_FragColor with gl_FragData, `#` in macros)
// and turns unary `+` into a double negation so that its operand is type-checked (the
// lines where it did are added to *unaryPlusLines, for messages).
std::string foldConstantExpressions(const std::string& text, int version, const std::string& file,
                                    std::vector<Diagnostic>* diagnostics, std::set<int>* unaryPlusLines);

// GLSL source as tokens, each on the line it was on: comments and white space are Blank,
// a float's f/F suffix is kept apart, tokens of preprocessor lines are marked.
struct SourceToken {
  enum Kind { Blank, Ident, Int, Float, Punct } kind;
  size_t begin, end;       // [begin, end) in the text; a Float's end excludes its suffix
  size_t suffix = 0;       // length of a float's f/F suffix
  bool directive = false;  // on a preprocessor line
};
std::vector<SourceToken> lexSource(const std::string& text);

// The #version a source declares, or defaultVersion.
int sourceVersion(const std::string& text, int defaultVersion);

// Integer abs/sign/min/max/clamp for desktop GLSL before 1.30, as Mesa offers them:
// definitions of the families `text` calls that no earlier unit defined (recorded
// in *defined), prototypes of the others. Empty when nothing is needed.
std::string integerBuiltinPreamble(const std::string& text, int version, std::set<std::string>* defined);

// Those functions carry no source lines (their text is not the user's): drops
// OpLine/OpNoLine inside the functions of the named families.
void stripProvidedFunctionLines(spirv::Module& module, const std::set<std::string>& families);

// Runs work on a thread with a 512 MiB stack (glslang's recursion), and waits for it.
void runWithLargeStack(const std::function<void()>& work);

// Output of the glslang step: SPIR-V straight from GlslangToSpv, plus what only the AST knows.
struct GlslangOutput {
  std::vector<uint32_t> spirv;
  int version = 110;
  bool es = false;
  std::vector<Variable> declaredInputs;   // every global `attribute`/`varying in` declared, used or not
  std::vector<Variable> declaredOutputs;  // every global `varying out` declared, used or not
  std::set<std::string> providedFunctions;  // integer built-in families defined by integerBuiltinPreamble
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

// Functions called, but only from branches glslang folded to never run, and defined
// nowhere: turns a prototype of each into a definition with an empty body (in *texts,
// on the same line). Returns the indices of the units changed.
std::vector<size_t> defineUnreachedFunctions(const std::vector<const glslang::TIntermediate*>& units,
                                             std::vector<std::string>* texts);

// An `out` argument whose copy-out glslang converts (`f(i, value[i])` with int to float)
// has its variable indexes evaluated before the call, as GLSL says; nodes come from pool.
void hoistOutArgumentIndexes(glslang::TIntermediate& unit, glslang::TPoolAllocator* pool);

bool lowerBoolUniforms(spirv::Module& module, std::string* error);

// Fills iface from the module (before bool lowering, so bools reflect as bools).
void reflect(const spirv::Module& module, Stage stage, Interface* iface);

// Line of the first declaration of `name` in the sources (0 when not found), for messages.
int declarationLine(const std::vector<Source>& sources, const std::string& name, std::string* file);

}  // namespace vgpu::frontend
