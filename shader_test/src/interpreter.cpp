// Set-up of a shader_test run: window, [require], compiling and linking, [vertex data].
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "gl_constants.h"
#include "interpreter_impl.h"

namespace vgpu::shader_test {

const char* resultName(Result r) {
  switch (r) {
    case Result::Pass: return "pass";
    case Result::Warn: return "warn";
    case Result::Skip: return "skip";
    case Result::Fail: return "fail";
  }
  return "fail";
}

namespace {

enum class Cmp { Eq, Ne, Lt, Le, Gt, Ge };

bool parseCmp(Cursor& c, Cmp* cmp) {
  if (c.literal("==")) *cmp = Cmp::Eq;
  else if (c.literal("!=")) *cmp = Cmp::Ne;
  else if (c.literal("<=")) *cmp = Cmp::Le;
  else if (c.literal("<")) *cmp = Cmp::Lt;
  else if (c.literal(">=")) *cmp = Cmp::Ge;
  else if (c.literal(">")) *cmp = Cmp::Gt;
  else return false;
  return true;
}

const char* cmpName(Cmp c) {
  switch (c) {
    case Cmp::Eq: return "==";
    case Cmp::Ne: return "!=";
    case Cmp::Lt: return "<";
    case Cmp::Le: return "<=";
    case Cmp::Gt: return ">";
    case Cmp::Ge: return ">=";
  }
  return "?";
}

// True when `have` satisfies "have CMP ref" (a requirement "X >= ref").
bool compare(int ref, int have, Cmp c) {
  switch (c) {
    case Cmp::Eq: return have == ref;
    case Cmp::Ne: return have != ref;
    case Cmp::Lt: return have < ref;
    case Cmp::Le: return have <= ref;
    case Cmp::Gt: return have > ref;
    case Cmp::Ge: return have >= ref;
  }
  return false;
}

// "4.5 (Compatibility Profile) Mesa 22.3.6" -> 45 (scale 10); "1.20" -> 120 (scale 100).
int parseVersion(const std::string& s, int scale) {
  size_t i = 0;
  while (i < s.size() && !(s[i] >= '0' && s[i] <= '9')) ++i;
  int major = std::atoi(s.c_str() + i);
  size_t dot = s.find('.', i);
  int minor = dot == std::string::npos ? 0 : std::atoi(s.c_str() + dot + 1);
  if (scale == 10 && minor >= 10) minor /= 10;
  return major * scale + minor;
}

std::string versionString(int v, int scale) {
  char buf[32];
  if (scale == 100) std::snprintf(buf, sizeof buf, "%d.%02d", v / 100, v % 100);
  else std::snprintf(buf, sizeof buf, "%d.%d", v / 10, v % 10);
  return buf;
}

bool hasExtension(const std::string& list, const std::string& name) {
  size_t pos = 0;
  while ((pos = list.find(name, pos)) != std::string::npos) {
    bool startOk = pos == 0 || list[pos - 1] == ' ';
    size_t end = pos + name.size();
    bool endOk = end == list.size() || list[end] == ' ';
    if (startOk && endOk) return true;
    pos = end;
  }
  return false;
}

}  // namespace

std::string Interpreter::where() const {
  return s_.path + ":" + std::to_string(line_ ? line_->number : 0);
}

void Interpreter::error(const std::string& message) {
  out_ << where() << ": error: " << message << "\n";
  throw Stop{Result::Fail};
}

void Interpreter::warning(const std::string& message) { out_ << where() << ": warning: " << message << "\n"; }

void Interpreter::readWindowConfig() {
  for (const Line& l : s_.require) {
    Cursor c(l.text);
    if (c.keyword("SIZE")) {
      line_ = &l;
      sizeLine_ = &l;
      int w = integer(c, "window width"), h = integer(c, "window height");
      if (w <= 0 || h <= 0 || w > 16384 || h > 16384) error("bad window size " + std::to_string(w) + "x" + std::to_string(h));
      exec_.width = w;
      exec_.height = h;
    }
  }
  line_ = nullptr;
}

void Interpreter::processRequirements() {
  for (const Line& l : s_.require) {
    line_ = &l;
    if (!requirement(l)) throw Stop{Result::Skip};
  }
  line_ = nullptr;
}

bool Interpreter::requirement(const Line& line) {
  Cursor c(line.text);
  static const char* const kLimits[] = {
      "GL_MAX_VERTEX_OUTPUT_COMPONENTS", "GL_MAX_FRAGMENT_UNIFORM_COMPONENTS", "GL_MAX_VERTEX_UNIFORM_COMPONENTS",
      "GL_MAX_VERTEX_ATTRIBS",           "GL_MAX_VARYING_COMPONENTS",          "GL_NUM_PROGRAM_BINARY_FORMATS",
  };
  auto limit = [&](const std::string& name) {
    GLenum e = 0;
    if (!glEnumFromName(name, &e)) error("unknown GL enum " + name);
    Cmp cmp;
    if (!parseCmp(c, &cmp)) error("expected a comparison after " + name);
    int want = integer(c, "limit");
    GLint have = 0;
    gl_.GetIntegerv(e, &have);
    if (gl_.GetError() != glc::NO_ERROR) have = 0;
    if (!compare(want, have, cmp)) {
      out_ << "Test requires " << name << " " << cmpName(cmp) << " " << want << ".  The driver supports " << have
           << ".\n";
      return false;
    }
    return true;
  };
  if (c.keyword("INT")) {
    std::string name;
    c.word(&name);
    return limit(name);
  }
  for (const char* name : kLimits)
    if (c.keyword(name)) return limit(name);

  std::string word;
  Cursor peek(line.text);
  peek.word(&word);
  if (word.rfind("GL_", 0) == 0 || word.rfind("!GL_", 0) == 0) {
    bool negate = word[0] == '!';
    std::string ext = negate ? word.substr(1) : word;
    if (hasExtension(extensions_, ext) == negate) {
      out_ << "Test requires " << (negate ? "the absence of" : "unsupported") << " extension " << ext << "\n";
      return false;
    }
    return true;
  }
  if (c.keyword("GLSL") || c.keyword("GL")) {
    bool glsl = word == "GLSL";
    bool es = c.keyword("ES");
    bool core = c.keyword("CORE");
    bool compat = c.keyword("COMPAT");
    (void)core;
    (void)compat;
    Cmp cmp;
    if (!parseCmp(c, &cmp)) error("expected a comparison in '" + line.text + "'");
    std::string v;
    if (!c.word(&v) || !(v[0] >= '0' && v[0] <= '9')) error("expected a version number in '" + line.text + "'");
    int scale = glsl ? 100 : 10;
    int want = parseVersion(v, scale);
    if (es) {
      out_ << "Test requires " << (glsl ? "GLSL ES" : "GL ES") << " " << v
           << ".  vgpu's devices are desktop GL compatibility contexts.\n";
      return false;
    }
    if (glsl) {
      if (cmp != Cmp::Ge) {
        out_ << "Unsupported GLSL version comparison\n";
        throw Stop{Result::Fail};
      }
      requiredGlsl_ = want;
    }
    int have = glsl ? glslVersion_ : glVersion_;
    if (!compare(want, have, cmp)) {
      out_ << "Test requires " << (glsl ? "GLSL " : "GL ") << cmpName(cmp) << " " << versionString(want, scale)
           << ".  Actual version " << versionString(have, scale) << ".\n";
      return false;
    }
    return true;
  }
  if (c.keyword("rlimit")) {
    unsigned lim = 0;
    if (!c.parseUint(&lim)) error("expected a byte count after rlimit");
    if (options_.applyRlimit) {
      struct rlimit rl;
      rl.rlim_cur = rl.rlim_max = lim;
      setrlimit(RLIMIT_AS, &rl);
    }
    return true;
  }
  if (c.keyword("SSO") || c.literal("SEPARABLE PROGRAM")) {
    out_ << "Test requires separate shader objects, which vgpu's GL 2.1 devices do not have.\n";
    return false;
  }
  if (c.keyword("SPIRV")) {
    out_ << "Test requires SPIR-V shader sections, which vgpu does not run.\n";
    return false;
  }
  // shader_runner ignores anything else in [require] (SIZE, depthbuffer, comments).
  return true;
}

void Interpreter::compileShaders() {
  for (const ShaderSection& sec : s_.shaders) {
    Line header{sec.firstLine, ""};
    line_ = &header;
    if (requiredGlsl_ == 0) {
      out_ << "GLSL version requirement missing\n";
      throw Stop{Result::Fail};
    }
    std::vector<std::string> strings;
    if (sec.passthrough || !sec.hasVersion) {
      // The passthrough source has no #version either; shader_runner gives it the required one.
      strings.push_back("#version " + std::to_string(requiredGlsl_) + "\n");
    }
    strings.push_back(sec.source);
    GLuint sh = gl_.CreateShader(sec.stage);
    gl_.ShaderSource(sh, strings);
    gl_.CompileShader(sh);
    GLint ok = 0;
    gl_.GetShaderiv(sh, glc::COMPILE_STATUS, &ok);
    if (!ok) {
      const char* stage = sec.stage == glc::VERTEX_SHADER ? "VS" : "FS";
      out_ << "Failed to compile " << stage << ": " << gl_.GetShaderInfoLog(sh) << "\n";
      out_ << where() << ": error: the " << (sec.stage == glc::VERTEX_SHADER ? "vertex" : "fragment")
           << " shader of this section does not compile\n";
      gl_.DeleteShader(sh);
      throw Stop{Result::Fail};
    }
    shaders_.push_back(sh);
  }
  line_ = nullptr;
}

void Interpreter::link() {
  if (s_.shaders.empty()) {
    // No shader section: the fixed-function pipeline draws (an extension of shader_runner,
    // which would fail such a test).
    fixedFunctionOnly_ = true;
    linkOk_ = programInUse_ = true;
    return;
  }
  program_ = gl_.CreateProgram();
  for (GLuint sh : shaders_) gl_.AttachShader(program_, sh);
  // Fixed locations for piglit's own attributes, as shader_runner binds them.
  gl_.BindAttribLocation(program_, 0, "piglit_vertex");
  gl_.BindAttribLocation(program_, 1, "piglit_texcoord");
  gl_.LinkProgram(program_);
  GLint ok = 0;
  gl_.GetProgramiv(program_, glc::LINK_STATUS, &ok);
  if (ok) {
    linkOk_ = true;
    gl_.UseProgram(program_);
    if (gl_.GetError() == glc::NO_ERROR) programInUse_ = true;
    else linkLog_ = gl_.GetProgramInfoLog(program_);
  } else {
    linkLog_ = gl_.GetProgramInfoLog(program_);
  }
  for (GLuint sh : shaders_) gl_.DeleteShader(sh);
  shaders_.clear();
}

bool Interpreter::reportDeviceMessages() {
  // Devices may explain more than a GL error can (a draw stopped by vgpu's instruction budget,
  // with the shader's file:line); the test's line goes in front.
  bool error = false;
  for (const std::string& m : gl_.takeDeviceMessages()) {
    out_ << where() << ": " << m << "\n";
    error |= m.find("error:") != std::string::npos;
  }
  return error;
}

Execution Interpreter::run() {
  try {
    if (!s_.unsupported.empty()) {
      out_ << s_.unsupported << "\n";
      throw Stop{Result::Skip};
    }
    readWindowConfig();
    gl_.createFramebuffer(exec_.width, exec_.height, floatFramebuffer_);
    if (gl_.GetError() != glc::NO_ERROR) {
      line_ = sizeLine_;
      reportDeviceMessages();
      error("cannot create the " + std::to_string(exec_.width) + "x" + std::to_string(exec_.height) + " window");
    }
    exec_.drew = true;
    glVersion_ = parseVersion(gl_.GetString(glc::VERSION), 10);
    glslVersion_ = parseVersion(gl_.GetString(glc::SHADING_LANGUAGE_VERSION), 100);
    extensions_ = gl_.GetString(glc::EXTENSIONS);
    GLint planes = 0;
    gl_.GetIntegerv(glc::MAX_CLIP_PLANES, &planes);
    if (gl_.GetError() == glc::NO_ERROR && planes > 0) maxClipPlanes_ = planes;

    processRequirements();
    compileShaders();
    link();
    if (linkOk_ && options_.afterLink && !options_.afterLink(gl_, program_)) throw Stop{Result::Fail};
    if (linkOk_ && s_.hasVertexData) setupVertexData();

    Result full = Result::Pass;
    for (const Line& l : s_.test) {
      line_ = &l;
      Result r = command(l);
      // A draw the device stopped (the instruction budget, the memory limit) fails its line.
      if (reportDeviceMessages()) r = Result::Fail;
      if (r != Result::Pass) {
        out_ << "Test failure on line " << l.number << "\n";
        // As piglit merges results: a failure stays, a warn replaces only a pass.
        if (r == Result::Fail || full == Result::Pass) full = r;
      }
    }
    line_ = nullptr;
    if (!linkOk_ && !linkErrorExpected_) full = programMustBeInUse();
    exec_.result = full;
  } catch (const Stop& stop) {
    exec_.result = stop.result;
  }
  return exec_;
}

Execution execute(const Script& script, GLApi& gl, std::ostream& out, const ExecuteOptions& options) {
  Interpreter in(script, gl, out, options);
  return in.run();
}

Execution executeFile(const std::string& path, GLApi& gl, std::ostream& out, const ExecuteOptions& options) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    out << path << ": error: cannot read the file\n";
    Execution e;
    e.result = Result::Fail;
    return e;
  }
  std::stringstream ss;
  ss << f.rdbuf();
  Script script;
  std::string err;
  if (!parseScript(path, ss.str(), &script, &err)) {
    out << err << "\n";
    Execution e;
    e.result = Result::Fail;
    return e;
  }
  return execute(script, gl, out, options);
}

}  // namespace vgpu::shader_test
