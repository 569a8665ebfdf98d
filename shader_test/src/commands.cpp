// [test] commands: uniforms, draws, clears, state, and the dispatch of every command.
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <sstream>

#include "gl_constants.h"
#include "interpreter_impl.h"

namespace vgpu::shader_test {

float Interpreter::number(Cursor& c, const char* what) {
  float v;
  c.skipTuplePunctuation();
  if (!c.parseFloat(&v)) {
    std::string rest(c.rest());
    error(std::string("expected ") + what + (rest.empty() ? ", got the end of the line" : ", got '" + rest + "'"));
  }
  return v;
}

int Interpreter::integer(Cursor& c, const char* what) {
  int v;
  c.skipTuplePunctuation();
  if (!c.parseInt(&v)) {
    std::string rest(c.rest());
    error(std::string("expected ") + what + " (an integer)" +
          (rest.empty() ? ", got the end of the line" : ", got '" + rest + "'"));
  }
  return v;
}

int Interpreter::pixels(float v, const char* what) {
  constexpr float limit = float(1 << 30);
  if (!std::isfinite(v) || v >= limit || v <= -limit) {
    std::ostringstream m;
    m << what << " " << v << " is out of range (pixel values lie within +-2^30)";
    error(m.str());
  }
  return static_cast<int>(v);
}

std::vector<float> Interpreter::numbers(Cursor& c, size_t count, const char* what, bool tuple) {
  std::vector<float> v;
  for (size_t i = 0; i < count; ++i) {
    if (tuple) c.skipTuplePunctuation();
    v.push_back(number(c, what));
  }
  return v;
}

GLenum Interpreter::enumName(Cursor& c, const char* what) {
  std::string w;
  if (!c.word(&w)) error(std::string("expected ") + what + " (a GL enum name), got the end of the line");
  GLenum e = 0;
  if (!glEnumFromName(w, &e)) error(std::string("expected ") + what + " (a GL enum name), got '" + w + "'");
  return e;
}

void Interpreter::expectEnd(Cursor& c) {
  c.skipTuplePunctuation();
  // shader_runner reads what it needs and ignores the rest; corpus tests rely on that (extra
  // components, trailing comments), so the rest is only worth a warning.
  if (!c.atEnd() && c.rest()[0] != '#') warning("ignored text at the end of the command: '" + std::string(c.rest()) + "'");
}

void Interpreter::checkGLError(const char* call) {
  GLenum e = gl_.GetError();
  if (e == glc::OUT_OF_MEMORY) {
    reportDeviceMessages();
    error(std::string(call) + " raised GL_OUT_OF_MEMORY");
  }
  if (e != glc::NO_ERROR) error(std::string(call) + " raised " + glEnumName(e) + ": a value is not valid here");
}

void Interpreter::checkOutOfMemory(const char* call) {
  if (gl_.GetError() != glc::OUT_OF_MEMORY) return;
  reportDeviceMessages();
  error(std::string(call) + " raised GL_OUT_OF_MEMORY");
}

MemoryReservation Interpreter::reserve(uint64_t bytes, const std::string& what) {
  MemoryReservation r;
  if (!r.resize(bytes)) error(memoryLimitMessage(what, bytes));
  return r;
}

Result Interpreter::programMustBeInUse() {
  if (!linkOk_) {
    out_ << "Failed to link:\n" << linkLog_ << "\n";
    return Result::Fail;
  }
  if (!programInUse_) {
    out_ << "Failed to use program: " << linkLog_ << "\n";
    return Result::Fail;
  }
  return Result::Pass;
}

void Interpreter::uniform(Cursor& c) {
  std::string type, name;
  if (!c.word(&type) || !c.word(&name)) error("expected 'uniform TYPE NAME VALUES...'");
  GLint loc;
  if (std::isdigit(static_cast<unsigned char>(name[0]))) {
    loc = static_cast<GLint>(std::strtol(name.c_str(), nullptr, 0));
  } else {
    loc = gl_.GetUniformLocation(program_, name);
    if (loc < 0) {
      gl_.GetError();
      error("cannot get location of uniform \"" + name + "\"");
    }
  }
  // Values beyond those given are zero (shader_runner would read uninitialised memory).
  auto values = [&](size_t n, auto parse, auto zero) {
    std::vector<decltype(zero)> v;
    for (size_t i = 0; i < n; ++i) {
      decltype(zero) x = zero;
      if (c.atEnd()) {
        warning("uniform " + name + " of type " + type + " needs " + std::to_string(n) + " values, got " +
                std::to_string(i) + "; the rest are 0");
        v.resize(n, zero);
        return v;
      }
      if (!parse(&x)) {
        if (i == 0) error("bad value '" + std::string(c.rest()) + "' for uniform " + name + " of type " + type);
        // shader_runner stops at the first text that is not a number, as here.
        warning("uniform " + name + " of type " + type + ": read " + std::to_string(i) + " of " + std::to_string(n) +
                " values, stopping at '" + std::string(c.rest()) + "'; the rest are 0");
        v.resize(n, zero);
        return v;
      }
      v.push_back(x);
    }
    return v;
  };
  auto floats = [&](size_t n) { return values(n, [&](float* x) { return c.parseFloat(x); }, 0.0f); };
  auto ints = [&](size_t n) { return values(n, [&](int* x) { return c.parseInt(x); }, 0); };
  auto uints = [&](size_t n) { return values(n, [&](unsigned* x) { return c.parseUint(x); }, 0u); };

  auto vecSize = [&](size_t prefix) -> int {
    if (type.size() == prefix + 1 && type[prefix] >= '2' && type[prefix] <= '4') return type[prefix] - '0';
    error("unknown uniform type \"" + type + "\"");
  };
  if (type == "float") {
    gl_.Uniformfv(loc, 1, 1, floats(1).data());
  } else if (type == "int") {
    gl_.Uniformiv(loc, 1, 1, ints(1).data());
  } else if (type == "uint") {
    gl_.Uniformuiv(loc, 1, 1, uints(1).data());
  } else if (type.rfind("vec", 0) == 0) {
    int n = vecSize(3);
    gl_.Uniformfv(loc, n, 1, floats(n).data());
  } else if (type.rfind("ivec", 0) == 0) {
    int n = vecSize(4);
    gl_.Uniformiv(loc, n, 1, ints(n).data());
  } else if (type.rfind("uvec", 0) == 0) {
    int n = vecSize(4);
    gl_.Uniformuiv(loc, n, 1, uints(n).data());
  } else if (type.rfind("mat", 0) == 0 && type.size() >= 4) {
    int cols = type[3] - '0', rows = cols;
    if (type.size() == 6 && type[4] == 'x') rows = type[5] - '0';
    else if (type.size() != 4) cols = 0;
    if (cols < 2 || cols > 4 || rows < 2 || rows > 4) error("unknown uniform type \"" + type + "\"");
    gl_.UniformMatrixfv(loc, cols, rows, 1, 0, floats(static_cast<size_t>(cols * rows)).data());
  } else if (type == "double" || type.rfind("dvec", 0) == 0 || type.rfind("dmat", 0) == 0 ||
             type.find("64") != std::string::npos || type == "handle") {
    out_ << "uniform type \"" << type << "\" needs GL 4 (doubles, 64-bit integers or bindless textures)\n";
    throw Stop{Result::Skip};
  } else {
    error("unknown uniform type \"" + type + "\"");
  }
  GLenum e = gl_.GetError();
  if (e != glc::NO_ERROR)
    warning("setting uniform " + name + " as " + type + " raised " + glEnumName(e) +
            " (its declared type does not take these values); the uniform keeps its value");
}

void Interpreter::drawRect(float x, float y, float w, float h, const float* tex) {
  const float verts[16] = {x, y, 0, 1, x + w, y, 0, 1, x, y + h, 0, 1, x + w, y + h, 0, 1};
  float tc[8] = {};
  if (tex) {
    const float tx = tex[0], ty = tex[1], tw = tex[2], th = tex[3];
    const float t[8] = {tx, ty, tx + tw, ty, tx, ty + th, tx + tw, ty + th};
    std::copy(t, t + 8, tc);
  }
  // piglit_draw_rect: generic attribute 0 when the program has piglit_vertex, else the legacy
  // vertex array (which the fixed-function pipeline and gl_Vertex read).
  bool generic = programInUse_ && program_ && gl_.GetAttribLocation(program_, "piglit_vertex") != -1;
  if (!generic) {
    if (arrayBuffer_) gl_.BindBuffer(glc::ARRAY_BUFFER, 0);
    gl_.LegacyArrayPointer(glc::VERTEX_ARRAY, 4, glc::FLOAT, 0, verts);
    gl_.EnableClientState(glc::VERTEX_ARRAY);
    if (tex) {
      gl_.LegacyArrayPointer(glc::TEXTURE_COORD_ARRAY, 2, glc::FLOAT, 0, tc);
      gl_.EnableClientState(glc::TEXTURE_COORD_ARRAY);
    }
    gl_.DrawArrays(glc::TRIANGLE_STRIP, 0, 4);
    gl_.DisableClientState(glc::VERTEX_ARRAY);
    if (tex) gl_.DisableClientState(glc::TEXTURE_COORD_ARRAY);
    if (arrayBuffer_) gl_.BindBuffer(glc::ARRAY_BUFFER, arrayBuffer_);
  } else {
    GLuint buf = gl_.GenBuffer();
    gl_.BindBuffer(glc::ARRAY_BUFFER, buf);
    gl_.BufferData(glc::ARRAY_BUFFER, sizeof verts + sizeof tc, nullptr, glc::STATIC_DRAW);
    gl_.BufferSubData(glc::ARRAY_BUFFER, 0, sizeof verts, verts);
    gl_.VertexAttribPointer(0, 4, glc::FLOAT, 0, 0, nullptr);
    gl_.EnableVertexAttribArray(0);
    if (tex) {
      gl_.BufferSubData(glc::ARRAY_BUFFER, sizeof verts, sizeof tc, tc);
      gl_.VertexAttribPointer(1, 2, glc::FLOAT, 0, 0, reinterpret_cast<const void*>(sizeof verts));
      gl_.EnableVertexAttribArray(1);
    }
    gl_.DrawArrays(glc::TRIANGLE_STRIP, 0, 4);
    gl_.DisableVertexAttribArray(0);
    if (tex) gl_.DisableVertexAttribArray(1);
    gl_.BindBuffer(glc::ARRAY_BUFFER, arrayBuffer_);
    gl_.DeleteBuffer(buf);
  }
}

void Interpreter::drawArrays(Cursor& c) {
  static const struct { const char* n; GLenum m; } kModes[] = {
      {"GL_POINTS", glc::POINTS},         {"GL_LINES", glc::LINES},
      {"GL_LINE_LOOP", glc::LINE_LOOP},   {"GL_LINE_STRIP", glc::LINE_STRIP},
      {"GL_TRIANGLES", glc::TRIANGLES},   {"GL_TRIANGLE_STRIP", glc::TRIANGLE_STRIP},
      {"GL_TRIANGLE_FAN", glc::TRIANGLE_FAN}, {"GL_QUADS", glc::QUADS},
      {"GL_QUAD_STRIP", glc::QUAD_STRIP}, {"GL_POLYGON", glc::POLYGON},
  };
  std::string mode;
  if (!c.word(&mode)) error("expected 'draw arrays MODE FIRST COUNT'");
  GLenum m = ~0u;
  for (auto& e : kModes)
    if (mode == e.n) m = e.m;
  if (m == ~0u) error("unknown drawing mode \"" + mode + "\"");
  int first = integer(c, "first vertex"), count = integer(c, "vertex count");
  expectEnd(c);
  if (first < 0) error("draw arrays 'first' must be >= 0");
  if (count <= 0) error("draw arrays 'count' must be > 0");
  if (vboPresent_ && (static_cast<size_t>(first) >= vboRows_ || static_cast<size_t>(count) > vboRows_ - first))
    error("draw arrays cannot draw beyond the " + std::to_string(vboRows_) + " rows of [vertex data]");
  gl_.DrawArrays(m, first, count);
  checkOutOfMemory("glDrawArrays");
}

void Interpreter::enableDisable(Cursor& c, bool enable) {
  GLenum cap = enumName(c, "a capability");
  expectEnd(c);
  if (enable) gl_.Enable(cap);
  else gl_.Disable(cap);
  checkGLError(enable ? "glEnable" : "glDisable");
}

namespace {

// Consumes the whole words `ws` when the line continues with them all.
bool words(Cursor& c, std::initializer_list<const char*> ws) {
  Cursor tryIt = c;
  for (const char* w : ws)
    if (!tryIt.keyword(w)) return false;
  c = tryIt;
  return true;
}

}  // namespace

Result Interpreter::command(const Line& line) {
  Cursor c(line.text);
  std::string verb;
  Cursor peek(line.text);
  peek.word(&verb);

  if (words(c, {"clear", "color"})) {
    auto v = numbers(c, 4, "a colour component");
    gl_.ClearColor(v[0], v[1], v[2], v[3]);
    clearBits_ |= glc::COLOR_BUFFER_BIT;
  } else if (words(c, {"clear", "depth"})) {
    float d = number(c, "a depth value");
    gl_.ClearDepth(d);
    clearBits_ |= glc::DEPTH_BUFFER_BIT;
  } else if (c.keyword("clear")) {
    // shader_runner clears only the buffers a "clear color"/"clear depth" named before.
    gl_.Clear(clearBits_);
  } else if (words(c, {"draw", "rect"})) {
    Result r = programMustBeInUse();
    bool tex = c.keyword("tex"), ortho = !tex && c.keyword("ortho");
    if (c.keyword("patch")) error("unsupported: patches need tessellation shaders");
    auto v = numbers(c, tex ? 8 : 4, "a rectangle coordinate");
    expectEnd(c);
    if (ortho)
      drawRect(-1.0f + 2.0f * (v[0] / exec_.width), -1.0f + 2.0f * (v[1] / exec_.height), 2.0f * (v[2] / exec_.width),
               2.0f * (v[3] / exec_.height), nullptr);
    else
      drawRect(v[0], v[1], v[2], v[3], tex ? &v[4] : nullptr);
    return r;
  } else if (words(c, {"draw", "arrays"})) {
    Result r = programMustBeInUse();
    if (c.keyword("instanced")) error("unsupported: instanced draws need GL 3.1");
    drawArrays(c);
    return r;
  } else if (words(c, {"draw", "instanced"})) {
    error("unsupported: instanced draws need GL 3.1");
  } else if (verb == "probe") {
    c.keyword("probe");
    return probe(c, false);
  } else if (words(c, {"relative", "probe"})) {
    return probe(c, true);
  } else if (c.keyword("tolerance")) {
    for (int i = 0; i < 4 && !c.atEnd(); ++i) exec_.tolerance[i] = number(c, "a tolerance");
    expectEnd(c);
  } else if (c.keyword("uniform")) {
    Result r = programMustBeInUse();
    uniform(c);
    return r;
  } else if (verb == "texture") {
    c.keyword("texture");
    texture(c);
  } else if (c.keyword("texparameter")) {
    texparameter(c);
  } else if (c.keyword("texcoord")) {
    int unit = integer(c, "a texture unit");
    auto v = numbers(c, 4, "a texture coordinate", true);
    expectEnd(c);
    gl_.MultiTexCoord4f(glc::TEXTURE0 + unit, v[0], v[1], v[2], v[3]);
    checkGLError("glMultiTexCoord4f");
  } else if (c.keyword("ortho")) {
    double l = 0, r = exec_.width, b = 0, t = exec_.height;
    if (!c.atEnd()) {
      auto v = numbers(c, 4, "an ortho bound");
      l = v[0], r = v[1], b = v[2], t = v[3];
    }
    expectEnd(c);
    gl_.MatrixMode(glc::PROJECTION);
    gl_.LoadIdentity();
    gl_.Ortho(l, r, b, t, -1, 1);
    gl_.MatrixMode(glc::MODELVIEW);
    gl_.LoadIdentity();
  } else if (c.keyword("frustum")) {
    auto v = numbers(c, 6, "a frustum bound");
    expectEnd(c);
    gl_.MatrixMode(glc::PROJECTION);
    gl_.LoadIdentity();
    gl_.Frustum(v[0], v[1], v[2], v[3], v[4], v[5]);
    gl_.MatrixMode(glc::MODELVIEW);
    gl_.LoadIdentity();
    checkGLError("glFrustum");
  } else if (words(c, {"clip", "plane"})) {
    int i = integer(c, "a clip plane number");
    double eq[4];
    for (double& d : eq) {
      c.skipTuplePunctuation();
      if (!c.parseDouble(&d)) error("expected a plane coefficient, got '" + std::string(c.rest()) + "'");
    }
    expectEnd(c);
    if (i < 0 || i >= maxClipPlanes_) error("clip plane id " + std::to_string(i) + " out of range");
    gl_.ClipPlane(glc::CLIP_PLANE0 + i, eq);
  } else if (c.keyword("enable")) {
    enableDisable(c, true);
  } else if (c.keyword("disable")) {
    enableDisable(c, false);
  } else if (c.keyword("hint")) {
    GLenum target = enumName(c, "a hint target");
    GLenum mode = enumName(c, "a hint mode");
    expectEnd(c);
    gl_.Hint(target, mode);
    checkGLError("glHint");
  } else if (words(c, {"shade", "model"})) {
    std::string m;
    c.word(&m);
    if (m == "smooth" || m == "GL_SMOOTH") gl_.ShadeModel(glc::SMOOTH);
    else if (m == "flat" || m == "GL_FLAT") gl_.ShadeModel(glc::FLAT);
    else error("expected 'shade model smooth' or 'shade model flat', got '" + m + "'");
    expectEnd(c);
  } else if (c.keyword("depthfunc")) {
    GLenum f = enumName(c, "a depth function");
    expectEnd(c);
    gl_.DepthFunc(f);
    checkGLError("glDepthFunc");
  } else if (words(c, {"polygon", "mode"})) {
    GLenum face = enumName(c, "a face");
    GLenum mode = enumName(c, "a polygon mode");
    expectEnd(c);
    gl_.PolygonMode(face, mode);
    checkGLError("glPolygonMode");
  } else if (words(c, {"provoking", "vertex"})) {
    std::string w;
    c.word(&w);
    GLenum m = 0;
    if (w == "first" || w == "GL_FIRST_VERTEX_CONVENTION") m = glc::FIRST_VERTEX_CONVENTION;
    else if (w == "last" || w == "GL_LAST_VERTEX_CONVENTION") m = glc::LAST_VERTEX_CONVENTION;
    else error("expected 'provoking vertex first' or 'provoking vertex last', got '" + w + "'");
    expectEnd(c);
    gl_.ProvokingVertex(m);
  } else if (words(c, {"link", "error"})) {
    linkErrorExpected_ = true;
    if (linkOk_) {
      out_ << "shader link error expected, but it was successful!\n";
      throw Stop{Result::Fail};
    }
    out_ << "Failed to link:\n" << linkLog_ << "\n";
  } else if (words(c, {"link", "success"})) {
    return programMustBeInUse();
  } else if (fixedFunctionCommand(verb, c)) {
    // handled
  } else {
    error("unknown command \"" + line.text + "\"");
  }
  return Result::Pass;
}

}  // namespace vgpu::shader_test
