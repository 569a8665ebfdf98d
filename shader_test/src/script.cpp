#include "vgpu/shader_test.h"

#include <cstring>

namespace vgpu::shader_test {

const char* const kPassthroughVertexShader =
    "#if __VERSION__ >= 130\n"
    "in vec4 piglit_vertex;\n"
    "#else\n"
    "attribute vec4 piglit_vertex;\n"
    "#endif\n"
    "void main() { gl_Position = piglit_vertex; }\n";

namespace {

constexpr GLenum kVertexShader = 0x8B31;
constexpr GLenum kFragmentShader = 0x8B30;

enum class Kind { None, Require, Vertex, VertexPassthrough, Fragment, VertexData, Test, Ignored, Unsupported };

struct SectionName {
  const char* name;
  Kind kind;
};

// Sections shader_runner knows. The ones vgpu's GL 2.1 devices cannot run make the test skip.
constexpr SectionName kSections[] = {
    {"require", Kind::Require},
    {"vertex shader", Kind::Vertex},
    {"vertex shader passthrough", Kind::VertexPassthrough},
    {"fragment shader", Kind::Fragment},
    {"vertex data", Kind::VertexData},
    {"test", Kind::Test},
    {"vertex program", Kind::Unsupported},
    {"fragment program", Kind::Unsupported},
    {"vertex shader spirv", Kind::Unsupported},
    {"fragment shader spirv", Kind::Unsupported},
    {"vertex shader specializations", Kind::Ignored},
    {"fragment shader specializations", Kind::Ignored},
    {"tessellation control shader", Kind::Unsupported},
    {"tessellation control shader spirv", Kind::Unsupported},
    {"tessellation control shader specializations", Kind::Ignored},
    {"tessellation evaluation shader", Kind::Unsupported},
    {"tessellation evaluation shader spirv", Kind::Unsupported},
    {"tessellation evaluation shader specializations", Kind::Ignored},
    {"geometry shader", Kind::Unsupported},
    {"geometry shader spirv", Kind::Unsupported},
    {"geometry shader specializations", Kind::Ignored},
    {"geometry layout", Kind::Unsupported},
    {"compute shader", Kind::Unsupported},
    {"compute shader spirv", Kind::Unsupported},
    {"compute shader specializations", Kind::Ignored},
    {"shader include", Kind::Unsupported},
    {"shader include paths", Kind::Unsupported},
};

bool blank(const std::string& s) {
  for (char c : s)
    if (c != ' ' && c != '\t' && c != '\r') return false;
  return true;
}

std::string stripLeading(const std::string& s) {
  size_t i = 0;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  size_t end = s.size();
  while (end > i && (s[end - 1] == '\r' || s[end - 1] == ' ' || s[end - 1] == '\t')) --end;
  return s.substr(i, end - i);
}

}  // namespace

bool parseScript(const std::string& path, const std::string& text, Script* script, std::string* error) {
  *script = Script{};
  script->path = path;
  // Split into lines, remembering where each starts (for the "#version" search).
  std::vector<std::string> lines;
  std::vector<size_t> starts;
  for (size_t pos = 0; pos < text.size();) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    starts.push_back(pos);
    lines.push_back(text.substr(pos, nl - pos));
    pos = nl + 1;
  }

  Kind kind = Kind::None;
  ShaderSection* shader = nullptr;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    const int number = static_cast<int>(i) + 1;
    if (!line.empty() && line[0] == '[') {
      if (kind == Kind::Test) {
        // shader_runner stops reading sections at [test]: everything after is commands.
      } else {
        size_t close = line.find(']');
        std::string name = close == std::string::npos ? "" : line.substr(1, close - 1);
        const SectionName* found = nullptr;
        for (const SectionName& s : kSections)
          if (name == s.name) found = &s;
        if (!found) {
          *error = path + ":" + std::to_string(number) + ": error: unknown section '" + line +
                   "' (perhaps a missing closing ']'?)";
          return false;
        }
        kind = found->kind;
        shader = nullptr;
        if (kind == Kind::Require) script->hasRequire = true;
        if (kind == Kind::VertexData) script->hasVertexData = true;
        if (kind == Kind::Unsupported && script->unsupported.empty())
          script->unsupported = "vgpu does not run [" + name + "] sections (line " + std::to_string(number) + ")";
        if (kind == Kind::Vertex || kind == Kind::VertexPassthrough || kind == Kind::Fragment) {
          ShaderSection s;
          s.stage = kind == Kind::Fragment ? kFragmentShader : kVertexShader;
          s.firstLine = number;
          s.passthrough = kind == Kind::VertexPassthrough;
          if (s.passthrough) {
            s.source = kPassthroughVertexShader;
          } else {
            size_t from = i + 1 < starts.size() ? starts[i + 1] : text.size();
            s.hasVersion = text.find("#version ", from) != std::string::npos;
          }
          script->shaders.push_back(std::move(s));
          shader = &script->shaders.back();
        }
        continue;
      }
    }
    switch (kind) {
      case Kind::Require:
        if (!blank(line)) script->require.push_back({number, stripLeading(line)});
        break;
      case Kind::Vertex:
      case Kind::Fragment:
        if (shader) shader->source += line + "\n";
        break;
      case Kind::VertexData:
        if (!blank(line)) script->vertexData.push_back({number, line});
        break;
      case Kind::Test: {
        std::string t = stripLeading(line);
        if (!t.empty() && t[0] != '#') script->test.push_back({number, t});
        break;
      }
      default:
        break;
    }
  }
  if (!script->hasRequire) {
    *error = path + ": error: [require] section missing";
    return false;
  }
  return true;
}

}  // namespace vgpu::shader_test
