// vgpu shader_test: piglit's shader_test files read and run as Mesa's shader_runner
// (piglit tests/shaders/shader_runner.c) runs them, on any GLApi device.
//
// Errors: a file that cannot be read or parsed is a bool false with "path:line: error: ..." in
// *error; while a test runs, every problem (compile logs, failed probes, a bad command with its
// file:line) is written to the output stream and reflected in the Result, never thrown.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "vgpu/device.h"

namespace vgpu::shader_test {

// A name for a GL enum value, as the shader_test format spells it (the alphabetically first of
// equal names: GL_LINES, not GL_ONE, for 1), or its hex spelling "0x8D40" when it has none.
std::string glEnumName(GLenum value);

// ----- The file: sections as shader_runner splits them -----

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

// ----- One shader_test line: literals, words and numbers with piglit's spellings -----
// (floats may be given as 0x bit patterns, integers in C syntax).

class Cursor {
 public:
  explicit Cursor(std::string_view text) : s_(text) {}

  void skipBlanks();
  // Consumes `lit` (after blanks) when the text continues with it.
  bool literal(std::string_view lit);
  // Consumes `lit` only when it is a whole word (followed by a blank or the end).
  bool keyword(std::string_view lit);
  // The next blank-separated word; false at the end.
  bool word(std::string* out);
  // Consumes blanks and the punctuation of tuples: '(' ',' ')'.
  void skipTuplePunctuation();
  bool parseFloat(float* v);    // decimal, inf, nan, or 0xBITS
  bool parseDouble(double* v);  // decimal, or 0xBITS of a double
  bool parseInt(int* v);        // C syntax (0x, 0 octal), wrapped to 32 bits as piglit does
  bool parseUint(unsigned* v);
  bool atEnd();  // only blanks remain
  std::string_view rest() const { return s_.substr(pos_); }

 private:
  std::string token();  // the characters a number may use, without consuming them
  std::string_view s_;
  size_t pos_ = 0;
};

// ----- Running a parsed script (the semantics of shader_runner) -----

enum class Result { Pass, Warn, Skip, Fail };
const char* resultName(Result r);  // "pass", "warn", "skip", "fail"

struct ExecuteOptions {
  bool applyRlimit = false;  // honour [require] rlimit (an address-space limit for the process)
  // Called once the program is linked and in use, before [vertex data] and [test]; returning
  // false fails the test (vgpu render sets its uniforms here).
  std::function<bool(GLApi&, GLuint program)> afterLink;
};

struct Execution {
  Result result = Result::Pass;
  int width = 250, height = 250;  // the window piglit would have opened
  float tolerance[4] = {0.01f, 0.01f, 0.01f, 0.01f};  // the probe tolerance when the test ended
  bool drew = false;  // a framebuffer was created (false when the test stopped in [require])
};

// Runs the script on the device; messages (compile logs, failed probes, errors with
// file:line) are written to out. The device's framebuffer holds the final image afterwards.
Execution execute(const Script& script, GLApi& gl, std::ostream& out, const ExecuteOptions& options = {});

// Reads `path`, parses and executes it. A file that cannot be read or parsed fails.
Execution executeFile(const std::string& path, GLApi& gl, std::ostream& out, const ExecuteOptions& options = {});

}  // namespace vgpu::shader_test

namespace vgpu {

struct RunOptions {
  std::string backend = "vgpu";  // "vgpu" or "mesa"
  std::string pngPath;           // when set, the framebuffer after the test is written there
};
// Runs one piglit shader_test file as Mesa's shader_runner does, printing what it prints and
// its last line (PIGLIT: {"result": "pass" }). Returns 0 on pass (and warn), 77 on skip, 1 otherwise.
int runShaderTest(const std::string& path, const RunOptions& options, std::ostream& out);

}  // namespace vgpu
