// vgpu frontend: legacy GLSL (1.10/1.20, ES 1.00, 1.30) -> validated SPIR-V,
// reflection of the GL-visible interface, and GL 2.1-style linking.
//
// The frontend knows nothing about rasterization or GL state. Everything it
// returns is plain data; the SPIR-V keeps OpLine/OpSource/OpName so the VM and
// the debugger can map instructions back to source lines and names.
//
// Errors: values, never exceptions. A compile or link returns its Diagnostics (kind, file,
// line, message: "FILE:LINE: error: ..."); user errors, unsupported features and internal
// bugs are different kinds. No input crashes or hangs the frontend (limits are in the README).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vgpu/types.h"

namespace vgpu::frontend {

using Stage = vgpu::Stage;

const char* stageName(Stage s);  // "vertex" / "fragment"

// One compilation unit of a stage. `name` is what diagnostics print as FILE.
struct Source {
  std::string name;
  std::string text;
  int firstLine = 1;  // line number of text's first line in `name` (shader_test sections)
};

struct Diagnostic {
  enum class Kind { Error, Warning, Unsupported, Internal };
  Kind kind = Kind::Error;
  std::string file;  // empty when the message is not tied to a file
  int line = 0;      // 0 when unknown
  std::string message;
  // "FILE:LINE: error: message" (or "unsupported:", "internal error:", "warning:").
  std::string str() const;
};

// Scalar kind of a GLSL type, or the sampler it is.
enum class BaseType {
  Void, Float, Int, UInt, Bool, Struct,
  Sampler1D, Sampler2D, Sampler3D, SamplerCube, Sampler2DRect,
  Sampler1DShadow, Sampler2DShadow, Sampler2DRectShadow,
  Sampler1DArray, Sampler2DArray, Sampler1DArrayShadow, Sampler2DArrayShadow,
  SamplerCubeShadow, SamplerBuffer,
  ISampler1D, ISampler2D, ISampler3D, ISamplerCube, ISampler2DRect, ISampler1DArray, ISampler2DArray,
  USampler1D, USampler2D, USampler3D, USamplerCube, USampler2DRect, USampler1DArray, USampler2DArray,
};

bool isSampler(BaseType b);

// A non-aggregate GLSL type: scalar, vector, matrix or sampler.
// vecN: columns=1, rows=N. matCxR: columns=C, rows=R.
struct Type {
  BaseType base = BaseType::Float;
  int columns = 1;
  int rows = 1;
  int components() const { return columns * rows; }
  std::string glsl() const;  // "float", "vec3", "mat2x3", "ivec4", "sampler2D", ...
  bool operator==(const Type& o) const { return base == o.base && columns == o.columns && rows == o.rows; }
  bool operator!=(const Type& o) const { return !(*this == o); }
};

// One GL-visible leaf of a uniform: what glGetActiveUniform lists.
// `name` is GL-style: "m", "lights[2].pos", "arr[0]" (arrays of non-aggregates
// are one entry named "arr[0]" with arraySize N, as GL reports them).
struct Uniform {
  std::string name;
  Type type;
  int arraySize = 1;            // elements of the innermost array of this leaf, 1 when not an array
  std::string variable;         // the SPIR-V variable's name (OpName) that holds this leaf
  uint32_t variableId = 0;      // its SPIR-V result id
  uint32_t scalarOffset = 0;    // offset, in 32-bit scalars, of element 0 inside the variable (flattened layout)
  uint32_t elementStride = 0;   // scalars between array elements (== type.components())
  bool builtin = false;         // a gl_* uniform (state the application sets through GL calls)
  std::vector<double> initializer;  // GLSL 1.20 `uniform T x = ...;` values (all elements), empty if none
};

// An attribute or a varying.
struct Variable {
  std::string name;
  Type type;
  int arraySize = 1;        // 1 when not an array
  uint32_t variableId = 0;  // SPIR-V result id
  bool builtin = false;     // gl_Vertex, gl_FrontColor, gl_TexCoord, ...
  bool flat = false;
  bool invariant = false;
  bool written = false;     // outputs: statically assigned somewhere in the stage
  bool read = false;        // inputs: statically read somewhere in the stage
};

// The flattened layout rule shared with vm/: a variable's value is a sequence
// of 32-bit scalars, arrays element by element, structs member by member in
// declaration order, matrices column by column, vectors component by component.
// Bools occupy one scalar (0 or 1).

struct Interface {
  std::vector<Variable> inputs;    // VS: attributes (user and gl_Vertex...); FS: varyings read
  std::vector<Variable> outputs;   // VS: varyings written; FS: gl_FragColor / gl_FragData / user outs
  std::vector<Uniform> uniforms;   // user and built-in leaves, including samplers
  std::vector<std::string> builtinsRead;     // every gl_* name this stage reads (sorted, unique)
  std::vector<std::string> builtinsWritten;  // every gl_* name this stage writes (sorted, unique)
  bool usesDiscard = false;
  bool writesDepth = false;
};

// A compiled stage: validated SPIR-V plus what the rest of vgpu needs.
struct Shader {
  Stage stage = Stage::Vertex;
  int version = 110;                // the GLSL #version in force
  bool es = false;                  // GLSL ES
  std::vector<uint32_t> spirv;      // validated against the OpenGL 4.5 environment
  Interface iface;
  std::vector<Source> sources;      // as given, for the debugger's listings
};

// Implementation limits the compiled shaders see (gl_MaxLights, ...) and that a
// device reports through glGetIntegerv: one table, so the two always agree.
struct Limits {
  int maxLights = 8;
  int maxClipPlanes = 8;
  int maxTextureUnits = 8;            // fixed-function units (GL_MAX_TEXTURE_UNITS)
  int maxTextureCoords = 8;
  int maxVertexAttribs = 16;
  int maxVertexUniformComponents = 4096;
  int maxFragmentUniformComponents = 4096;
  int maxVaryingFloats = 128;         // GL_MAX_VARYING_FLOATS / _COMPONENTS
  int maxVertexTextureImageUnits = 16;
  int maxCombinedTextureImageUnits = 32;
  int maxTextureImageUnits = 16;
  int maxDrawBuffers = 8;
  int maxSourceBytes = 4 << 20;       // per stage; larger sources are refused with a message
  int maxNesting = 200;               // bracket nesting depth accepted by the frontend
  // Control flow per source: SPIR-Tools' structured-CFG validation takes time quadratic
  // in the number of constructs (4,000 loops take seconds), so longer sources are refused.
  int maxLoops = 1024;                // for, while, do-while
  int maxBranches = 4096;             // if, ?:, &&, || and loops together
};
const Limits& limits();

struct Options {
  int defaultVersion = 110;  // used when a source has no #version
  // Keep OpLine/OpSource (with the source text) and OpName. NonSemantic.Shader.DebugInfo.100 is not
  // requested: glslang 12's generator crashes emitting it for intermediates parsed without a SPIR-V target.
  bool debugInfo = true;
  // Parse and check the units without linking them into a stage: what glCompileShader does for
  // one unit, which may lack main() or call functions another unit defines. The result has no
  // SPIR-V and an empty interface; LinkProgram compiles the units together.
  bool compileOnly = false;
};

struct CompileResult {
  std::shared_ptr<const Shader> shader;  // null on failure
  std::vector<Diagnostic> diagnostics;   // errors and warnings
  bool ok() const { return shader != nullptr; }
  std::string log() const;  // every diagnostic's str(), one per line (the info log)
};

// Compiles several compilation units of one stage into one validated module.
CompileResult compile(Stage stage, const std::vector<Source>& sources, const Options& options = {});

struct LinkResult {
  std::vector<Diagnostic> diagnostics;
  bool ok() const;
  std::string log() const;
};

// Checks a vertex/fragment pair as GL 2.1 links them: every varying the
// fragment stage reads is written by the vertex stage with the same type,
// uniforms of the same name agree in type and array size. Either may be null
// (fixed function supplies that stage).
LinkResult link(const Shader* vertex, const Shader* fragment);

// SPIRV-Tools' text disassembly of a module.
std::string disassemble(const std::vector<uint32_t>& spirv);

// Runs SPIRV-Tools' validator (OpenGL 4.5 environment); empty string when valid.
std::string validate(const std::vector<uint32_t>& spirv);

}  // namespace vgpu::frontend
