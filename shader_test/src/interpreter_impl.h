// Internal: the state of one shader_test execution, shared by the interpreter's source files.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "vgpu/memory.h"
#include "vgpu/shader_test.h"
#include "gl_enums.h"

namespace vgpu::shader_test {

// Thrown to end the test at once (piglit_report_result in shader_runner).
struct Stop {
  Result result;
};

class Interpreter {
 public:
  Interpreter(const Script& script, GLApi& gl, std::ostream& out, const ExecuteOptions& options)
      : s_(script), gl_(gl), out_(out), options_(options) {}
  Execution run();

 private:
  // --- set-up (interpreter.cpp) ---
  void readWindowConfig();
  void processRequirements();
  bool requirement(const Line& line);  // false: skip
  void compileShaders();
  void link();
  void setupVertexData();

  // --- [test] commands (commands.cpp) ---
  Result command(const Line& line);
  Result programMustBeInUse();
  void uniform(Cursor& c);
  void drawRect(float x, float y, float w, float h, const float* tex);
  void drawArrays(Cursor& c);
  void enableDisable(Cursor& c, bool enable);

  // --- probes (probes.cpp) ---
  Result probe(Cursor& c, bool relative);
  bool probePixel(int x, int y, const float* expected, int components);
  bool probeRect(int x, int y, int w, int h, const float* expected, int components);
  bool probeDepth(int x, int y, float expected);

  // --- textures (textures.cpp) ---
  void texture(Cursor& c);
  void texparameter(Cursor& c);

  // --- fixed-function state (fixed_function.cpp) ---
  bool fixedFunctionCommand(const std::string& verb, Cursor& c);  // false: not one of these
  std::vector<float> enumOrFloatValues(Cursor& c, size_t count, const char* what);

  // --- helpers ---
  [[noreturn]] void error(const std::string& message);  // prints file:line: error and fails the test
  void warning(const std::string& message);
  std::string where() const;
  float number(Cursor& c, const char* what);
  int integer(Cursor& c, const char* what);
  std::vector<float> numbers(Cursor& c, size_t count, const char* what, bool tuple = false);
  // A pixel coordinate or size given as a number: truncated toward zero like piglit's (int) cast;
  // one that is not finite or lies past +-2^30 is an error naming WHAT.
  int pixels(float v, const char* what);
  GLenum enumName(Cursor& c, const char* what);
  void expectEnd(Cursor& c);
  void checkGLError(const char* call);  // a GL error from a state command is a bad value
  void checkOutOfMemory(const char* call);  // GL_OUT_OF_MEMORY (vgpu's memory limit) fails the test
  // Holds `bytes` of vgpu's memory limit for the interpreter's own copy of WHAT, or fails the test.
  MemoryReservation reserve(uint64_t bytes, const std::string& what);
  bool reportDeviceMessages();  // true when one of them is an error

  const Script& s_;
  GLApi& gl_;
  std::ostream& out_;
  ExecuteOptions options_;
  Execution exec_;
  const Line* line_ = nullptr;  // the line being run, for messages
  const Line* sizeLine_ = nullptr;  // [require]'s SIZE line, when there is one

  int glVersion_ = 0;    // 21 for "2.1"
  int glslVersion_ = 0;  // 120 for "1.20"
  int requiredGlsl_ = 0; // from [require] GLSL >= N
  bool floatFramebuffer_ = false;
  std::string extensions_;
  int maxClipPlanes_ = 6;

  GLuint program_ = 0;
  bool linkOk_ = false, programInUse_ = false, linkErrorExpected_ = false;
  bool fixedFunctionOnly_ = false;  // no shader section: the fixed-function pipeline draws
  std::string linkLog_;
  std::vector<GLuint> shaders_;
  GLbitfield clearBits_ = 0;
  GLuint arrayBuffer_ = 0;  // what this test left bound to GL_ARRAY_BUFFER
  size_t vboRows_ = 0;
  bool vboPresent_ = false;
};

}  // namespace vgpu::shader_test
