// piglit's glslparser tests: a .vert or .frag file whose [config] block gives the expected
// result, the GLSL version it needs, the extensions it needs and whether linking counts.
#pragma once

#include <string>
#include <vector>

namespace vgpu::tools {

struct ParserTestConfig {
  std::string expectResult;  // "pass" or "fail"
  std::string glslVersion;   // "1.10", "1.20", ...
  std::vector<std::string> requireExtensions;  // a leading '!' means the extension must be absent
  bool checkLink = false;
};

// Reads the [config] ... [end config] block as piglit's framework does; false with *error
// naming the file (and the line) when the block is missing or malformed.
bool readParserTestConfig(const std::string& path, ParserTestConfig* out, std::string* error);

// The arguments of piglit's glslparsertest for the test: FILE pass|fail VERSION [--check-link] EXT...
std::vector<std::string> parserTestArguments(const std::string& file, const ParserTestConfig& config);

}  // namespace vgpu::tools
