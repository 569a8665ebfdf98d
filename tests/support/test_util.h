// Helpers for the shader_test and device tests: run a shader_test text on a device and capture the output.
#pragma once

#include <sstream>
#include <string>

#include "vgpu/shader_test.h"

namespace vgpu::testing {

struct Outcome {
  shader_test::Result result = shader_test::Result::Fail;
  std::string output;
};

inline Outcome runText(const std::string& text, GLApi& gl, const std::string& path = "t.shader_test") {
  shader_test::Script script;
  std::string err;
  Outcome o;
  if (!shader_test::parseScript(path, text, &script, &err)) {
    o.output = err;
    return o;
  }
  std::ostringstream out;
  o.result = shader_test::execute(script, gl, out).result;
  o.output = out.str();
  return o;
}

}  // namespace vgpu::testing
