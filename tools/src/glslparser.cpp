// The glslparser test format and vgpu's glslparsertest: the unit compiled on its own,
// then, when it compiled, linked alone when --check-link asks (GL 2.1 lets a program have
// one stage; the fixed-function pipeline supplies the other).
#include "glslparser.h"

#include <vgpu/frontend.h>

#include <cstdlib>
#include <fstream>
#include <ostream>
#include <regex>
#include <sstream>

#include "vgpu/tools.h"

namespace vgpu::tools {

bool readParserTestConfig(const std::string& path, ParserTestConfig* out, std::string* error) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    *error = path + ": cannot read the test";
    return false;
  }
  static const std::regex header(R"(^(//|/\*|\*)\s*\[config\])"), footer(R"(^(//|/\*|\*)\s*\[end config\])");
  static const std::regex entry(R"(^(//|/\*|\*)\s*([a-z_]*):\s(.*)$)");
  std::string line;
  int number = 0;
  bool inside = false, ended = false, haveExpect = false, haveVersion = false;
  *out = ParserTestConfig();
  while (std::getline(f, line)) {
    ++number;
    size_t b = line.find_first_not_of(" \t\r"), e = line.find_last_not_of(" \t\r");
    line = b == std::string::npos ? "" : line.substr(b, e - b + 1);
    if (!inside) {
      inside = std::regex_search(line, header);
      continue;
    }
    if (line.empty() || line == "//" || line == "*") continue;
    if (std::regex_search(line, footer)) {
      ended = true;
      break;
    }
    std::smatch m;
    if (!std::regex_match(line, m, entry)) {
      *error = path + ":" + std::to_string(number) + ": the [config] block is malformed";
      return false;
    }
    const std::string key = m[2], value = m[3];
    if (key == "expect_result") {
      out->expectResult = value;
      haveExpect = true;
    } else if (key == "glsl_version") {
      out->glslVersion = value;
      haveVersion = true;
    } else if (key == "require_extensions") {
      std::istringstream words(value);
      for (std::string w; words >> w;) out->requireExtensions.push_back(w);
    } else if (key == "check_link") {
      out->checkLink = value == "true" || value == "True" || value == "TRUE";
    } else if (key != "dummy_shader_include" && key != "shader_include_path") {
      *error = path + ":" + std::to_string(number) + ": '" + key + "' is not a glslparser test key";
      return false;
    }
  }
  if (!inside || !ended) {
    *error = path + (inside ? ": no [end config]" : ": no [config] block");
    return false;
  }
  if (!haveExpect || !haveVersion || (out->expectResult != "pass" && out->expectResult != "fail")) {
    *error = path + ": the [config] block needs expect_result (pass or fail) and glsl_version";
    return false;
  }
  return true;
}

std::vector<std::string> parserTestArguments(const std::string& file, const ParserTestConfig& config) {
  std::vector<std::string> args = {file, config.expectResult, config.glslVersion};
  if (config.checkLink) args.push_back("--check-link");
  args.insert(args.end(), config.requireExtensions.begin(), config.requireExtensions.end());
  return args;
}

}  // namespace vgpu::tools

namespace vgpu {

namespace fe = vgpu::frontend;

int runParserTest(const std::vector<std::string>& args, std::ostream& out) {
  std::string file, expect, version = "1.10";
  bool checkLink = false;
  std::vector<std::string> extensions;
  std::vector<std::string> positional;
  for (const std::string& a : args) {
    if (a == "--check-link") checkLink = true;
    else positional.push_back(a);
  }
  if (positional.size() < 2 || (positional[1] != "pass" && positional[1] != "fail")) {
    out << "usage: vgpu glslparsertest FILE.vert|FILE.frag pass|fail [GLSL_VERSION] [--check-link] [EXTENSION...]\n";
    return 2;
  }
  file = positional[0];
  expect = positional[1];
  if (positional.size() > 2) version = positional[2];
  extensions.assign(positional.begin() + std::min<size_t>(3, positional.size()), positional.end());
  const bool expectPass = expect == "pass";

  auto report = [&](const char* result) {
    out << "PIGLIT: {\"result\": \"" << result << "\" }\n";
    return std::string(result) == "pass" ? 0 : std::string(result) == "skip" ? 77 : 1;
  };
  fe::Stage stage;
  auto endsWith = [&](const char* s) {
    std::string x = s;
    return file.size() >= x.size() && file.compare(file.size() - x.size(), x.size(), x) == 0;
  };
  if (endsWith("frag")) stage = fe::Stage::Fragment;
  else if (endsWith("vert")) stage = fe::Stage::Vertex;
  else {
    out << file << ": vgpu has only vertex and fragment shaders (.vert, .frag)\n";
    return report("skip");
  }
  // vgpu is a GL 2.1 device: GLSL 1.10 and 1.20, no extensions that a test could require.
  char* end = nullptr;
  double requested = std::strtod(version.c_str(), &end);
  if (end == version.c_str()) {
    out << "ill-formed GLSL version: " << version << "\n";
    return report("fail");
  }
  if (requested > 1.20 + 1e-9 || requested < 1.10 - 1e-9) {
    out << "GLSL " << version << " is required; vgpu offers GLSL 1.10 and 1.20\n";
    return report("skip");
  }
  for (const std::string& e : extensions)
    if (!e.empty() && e[0] != '!') {
      out << e << " is required; vgpu offers no GL extensions to shaders\n";
      return report("skip");
    }

  std::ifstream f(file, std::ios::binary);
  if (!f) {
    out << file << ": cannot read the test\n";
    return report("fail");
  }
  std::ostringstream text;
  text << f.rdbuf();
  fe::Options options;
  options.compileOnly = true;
  fe::CompileResult unit = fe::compile(stage, {{file, text.str()}}, options);
  bool ok = unit.ok();
  std::string log = unit.log(), failing = "compile";
  if (ok && checkLink) {
    options.compileOnly = false;
    fe::CompileResult linked = fe::compile(stage, {{file, text.str()}}, options);
    ok = linked.ok();
    log += linked.log();
    failing = "link";
  }
  const char* stageName = stage == fe::Stage::Fragment ? "fragment" : "vertex";
  if (ok) out << "Successfully " << (checkLink ? "compiled and linked " : "compiled ") << stageName << " shader " << file;
  else out << "Failed to " << failing << " " << stageName << " shader " << file;
  out << ": " << (log.empty() ? "(no compiler output)\n" : log);
  return report(ok == expectPass ? "pass" : "fail");
}

}  // namespace vgpu
