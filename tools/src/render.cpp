// vgpu render: one full-window rectangle drawn with a fragment shader, written as PNG.
#include <fstream>
#include <ostream>
#include <sstream>

#include "vgpu/shader_test.h"
#include "vgpu/png.h"
#include "vgpu/device.h"
#include "vgpu/tools.h"

namespace vgpu {
namespace {

bool readText(const std::string& path, std::string* text, std::ostream& out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    out << path << ": error: cannot read the file\n";
    return false;
  }
  std::stringstream ss;
  ss << f.rdbuf();
  *text = ss.str();
  return true;
}

// Columns and rows of a uniform type, and whether it takes integers (ints, bools, samplers).
bool uniformShape(GLenum type, int* cols, int* rows, bool* integer) {
  *cols = 1;
  *integer = false;
  switch (type) {
    case 0x1406: *rows = 1; return true;  // GL_FLOAT
    case 0x8B50: *rows = 2; return true;  // GL_FLOAT_VEC2
    case 0x8B51: *rows = 3; return true;
    case 0x8B52: *rows = 4; return true;
    case 0x1404: case 0x8B56: *rows = 1; *integer = true; return true;  // GL_INT, GL_BOOL
    case 0x8B53: case 0x8B57: *rows = 2; *integer = true; return true;
    case 0x8B54: case 0x8B58: *rows = 3; *integer = true; return true;
    case 0x8B55: case 0x8B59: *rows = 4; *integer = true; return true;
    case 0x8B5A: *cols = *rows = 2; return true;  // GL_FLOAT_MAT2
    case 0x8B5B: *cols = *rows = 3; return true;
    case 0x8B5C: *cols = *rows = 4; return true;
    case 0x8B65: *cols = 2; *rows = 3; return true;  // GL_FLOAT_MAT2x3
    case 0x8B66: *cols = 2; *rows = 4; return true;
    case 0x8B67: *cols = 3; *rows = 2; return true;
    case 0x8B68: *cols = 3; *rows = 4; return true;
    case 0x8B69: *cols = 4; *rows = 2; return true;
    case 0x8B6A: *cols = 4; *rows = 3; return true;
    default:
      if (type >= 0x8B5D && type <= 0x8B62) {  // sampler1D ... sampler2DShadow: a texture unit
        *rows = 1;
        *integer = true;
        return true;
      }
      return false;
  }
}

bool setUniform(GLApi& gl, GLuint program, const std::string& name, const std::string& value, std::ostream& out) {
  GLint loc = gl.GetUniformLocation(program, name);
  GLint count = 0;
  gl.GetProgramiv(program, 0x8B86 /* GL_ACTIVE_UNIFORMS */, &count);
  GLenum type = 0;
  for (GLint i = 0; i < count; ++i) {
    GLint size = 0;
    GLenum t = 0;
    std::string n;
    gl.GetActiveUniform(program, static_cast<GLuint>(i), &size, &t, &n);
    if (n == name || n == name + "[0]") type = t;
  }
  if (loc < 0 || type == 0) {
    out << "vgpu render: --uniform " << name << ": the program has no active uniform of that name\n";
    return false;
  }
  int cols, rows;
  bool integer;
  if (!uniformShape(type, &cols, &rows, &integer)) {
    out << "vgpu render: --uniform " << name << ": its type (0x" << std::hex << type << std::dec
        << ") cannot be set from the command line\n";
    return false;
  }
  shader_test::Cursor c(value);
  std::vector<float> f;
  std::vector<int> iv;
  for (int k = 0; k < cols * rows; ++k) {
    c.skipTuplePunctuation();
    bool ok = integer ? (iv.emplace_back(), c.parseInt(&iv.back())) : (f.emplace_back(), c.parseFloat(&f.back()));
    if (!ok) {
      out << "vgpu render: --uniform " << name << "=" << value << ": expected " << cols * rows
          << (integer ? " integers" : " numbers") << "\n";
      return false;
    }
  }
  c.skipTuplePunctuation();
  if (!c.atEnd()) {
    out << "vgpu render: --uniform " << name << "=" << value << ": more values than the uniform has\n";
    return false;
  }
  if (integer) gl.Uniformiv(loc, rows, 1, iv.data());
  else if (cols > 1) gl.UniformMatrixfv(loc, cols, rows, 1, 0, f.data());
  else gl.Uniformfv(loc, rows, 1, f.data());
  return true;
}

}  // namespace

int renderFragment(const RenderOptions& o, std::ostream& out) {
  if (o.fragmentPath.empty() || o.outputPath.empty()) {
    out << "vgpu render: --frag and -o are required\n";
    return 2;
  }
  if (o.width <= 0 || o.height <= 0 || o.width > 16384 || o.height > 16384) {
    out << "vgpu render: bad size " << o.width << "x" << o.height << "\n";
    return 2;
  }
  shader_test::Script script;
  script.path = o.fragmentPath;
  script.hasRequire = true;
  script.require.push_back({0, "GLSL >= 1.10"});
  script.require.push_back({0, "SIZE " + std::to_string(o.width) + " " + std::to_string(o.height)});
  shader_test::ShaderSection vs, fs;
  vs.stage = 0x8B31;
  fs.stage = 0x8B30;
  if (o.vertexPath.empty()) {
    vs.passthrough = true;
    vs.source = shader_test::kPassthroughVertexShader;
  } else if (!readText(o.vertexPath, &vs.source, out)) {
    return 1;
  }
  if (!readText(o.fragmentPath, &fs.source, out)) return 1;
  vs.hasVersion = !vs.passthrough && vs.source.find("#version ") != std::string::npos;
  fs.hasVersion = fs.source.find("#version ") != std::string::npos;
  script.shaders = {vs, fs};
  script.test = {{1, "clear color 0.0 0.0 0.0 1.0"}, {2, "clear"}, {3, "draw rect -1 -1 2 2"}};

  std::string err;
  auto device = createDevice(o.backend, &err);
  if (!device) {
    out << err << "\n";
    return 1;
  }
  shader_test::ExecuteOptions eo;
  bool badUniform = false;
  eo.afterLink = [&](GLApi& gl, GLuint program) {
    for (auto& [name, value] : o.uniforms)
      if (!setUniform(gl, program, name, value, out)) badUniform = true;
    return !badUniform;
  };
  shader_test::Execution ex = shader_test::execute(script, *device, out, eo);
  if (ex.result != shader_test::Result::Pass) {
    if (!badUniform) out << "vgpu render: nothing written: the shaders did not compile, link or draw\n";
    return 1;
  }
  auto pixels = readFramebuffer(*device, ex.width, ex.height);
  if (!writePng(o.outputPath, ex.width, ex.height, pixels.data(), &err)) {
    out << err << "\n";
    return 1;
  }
  out << "wrote " << o.outputPath << " (" << ex.width << "x" << ex.height << ", " << device->deviceName() << ")\n";
  return 0;
}

}  // namespace vgpu
