// A piglit shader_test file split into its sections, as Mesa's shader_runner reads it.
#pragma once

#include <string>
#include <vector>

#include "vgpu/runtime.h"

namespace vgpu::shader_test {

struct Line {
  int number = 0;  // 1-based line in the file
  std::string text;
};

struct ShaderSection {
  GLenum stage = 0;          // GL_VERTEX_SHADER or GL_FRAGMENT_SHADER
  std::string source;        // the section's lines, verbatim
  int firstLine = 0;         // file line of the section header
  bool passthrough = false;  // [vertex shader passthrough]: piglit's built-in vertex shader
  // shader_runner prepends "#version N" only when "#version " appears nowhere from the start of
  // this section to the end of the file (it searches the rest of the file, not the section).
  bool hasVersion = false;
};

struct Script {
  std::string path;
  bool hasRequire = false;
  std::vector<Line> require;           // non-blank lines of [require]
  std::vector<ShaderSection> shaders;  // in file order
  std::vector<Line> vertexData;        // non-blank lines of [vertex data]
  bool hasVertexData = false;
  std::vector<Line> test;              // non-blank, non-comment lines of [test], leading blanks removed
  // Why this file cannot run here (a section type neither device runs), or empty.
  std::string unsupported;
};

// The passthrough vertex shader of [vertex shader passthrough].
extern const char* const kPassthroughVertexShader;

// Parses `text` (the contents of `path`). A syntax error (an unknown section) is returned in
// *error as "path:line: error: ..." and the function returns false.
bool parseScript(const std::string& path, const std::string& text, Script* script, std::string* error);

}  // namespace vgpu::shader_test
