// The shader_test command interpreter: runs a parsed script on any GLApi device, with the
// semantics of Mesa's shader_runner (piglit tests/shaders/shader_runner.c).
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "shader_test/script.h"
#include "vgpu/runtime.h"

namespace vgpu::shader_test {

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
