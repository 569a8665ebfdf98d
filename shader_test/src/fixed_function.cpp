// Commands for the GL 2.1 fixed-function state: color, normal, light, material, lightmodel,
// fog, texenv, texgen, matrix, blend, alphafunc, colormaterial. A parameter whose value is an
// enum takes its name (fog GL_FOG_MODE GL_LINEAR); other values are numbers.
#include <cstdlib>
#include <cstring>

#include "gl_constants.h"
#include "interpreter_impl.h"

namespace vgpu::shader_test {
namespace {

struct Param {
  const char* name;
  int count;  // values the parameter takes
};

constexpr Param kLightParams[] = {
    {"GL_AMBIENT", 4},        {"GL_DIFFUSE", 4},          {"GL_SPECULAR", 4},
    {"GL_POSITION", 4},       {"GL_SPOT_DIRECTION", 3},   {"GL_SPOT_EXPONENT", 1},
    {"GL_SPOT_CUTOFF", 1},    {"GL_CONSTANT_ATTENUATION", 1}, {"GL_LINEAR_ATTENUATION", 1},
    {"GL_QUADRATIC_ATTENUATION", 1},
};
constexpr Param kMaterialParams[] = {
    {"GL_AMBIENT", 4}, {"GL_DIFFUSE", 4}, {"GL_SPECULAR", 4}, {"GL_EMISSION", 4},
    {"GL_AMBIENT_AND_DIFFUSE", 4}, {"GL_SHININESS", 1}, {"GL_COLOR_INDEXES", 3},
};
constexpr Param kLightModelParams[] = {
    {"GL_LIGHT_MODEL_AMBIENT", 4}, {"GL_LIGHT_MODEL_LOCAL_VIEWER", 1}, {"GL_LIGHT_MODEL_TWO_SIDE", 1},
    {"GL_LIGHT_MODEL_COLOR_CONTROL", 1},
};
constexpr Param kFogParams[] = {
    {"GL_FOG_MODE", 1}, {"GL_FOG_DENSITY", 1}, {"GL_FOG_START", 1}, {"GL_FOG_END", 1},
    {"GL_FOG_INDEX", 1}, {"GL_FOG_COLOR", 4}, {"GL_FOG_COORD_SRC", 1}, {"GL_FOG_COORDINATE_SOURCE", 1},
};
constexpr Param kTexEnvParams[] = {
    {"GL_TEXTURE_ENV_MODE", 1}, {"GL_TEXTURE_ENV_COLOR", 4}, {"GL_COMBINE_RGB", 1}, {"GL_COMBINE_ALPHA", 1},
    {"GL_SRC0_RGB", 1},  {"GL_SRC1_RGB", 1},  {"GL_SRC2_RGB", 1},  {"GL_SRC0_ALPHA", 1},
    {"GL_SRC1_ALPHA", 1}, {"GL_SRC2_ALPHA", 1}, {"GL_SOURCE0_RGB", 1}, {"GL_SOURCE1_RGB", 1},
    {"GL_SOURCE2_RGB", 1}, {"GL_SOURCE0_ALPHA", 1}, {"GL_SOURCE1_ALPHA", 1}, {"GL_SOURCE2_ALPHA", 1},
    {"GL_OPERAND0_RGB", 1}, {"GL_OPERAND1_RGB", 1}, {"GL_OPERAND2_RGB", 1}, {"GL_OPERAND0_ALPHA", 1},
    {"GL_OPERAND1_ALPHA", 1}, {"GL_OPERAND2_ALPHA", 1}, {"GL_RGB_SCALE", 1}, {"GL_ALPHA_SCALE", 1},
    {"GL_TEXTURE_LOD_BIAS", 1},
};
constexpr Param kTexGenParams[] = {{"GL_TEXTURE_GEN_MODE", 1}, {"GL_OBJECT_PLANE", 4}, {"GL_EYE_PLANE", 4}};

template <size_t N>
const Param* findParam(const Param (&table)[N], const std::string& name) {
  for (const Param& p : table)
    if (name == p.name) return &p;
  return nullptr;
}

}  // namespace

std::vector<float> Interpreter::enumOrFloatValues(Cursor& c, size_t count, const char* what) {
  std::vector<float> v;
  for (size_t i = 0; i < count; ++i) {
    c.skipTuplePunctuation();
    std::string_view rest = c.rest();
    if (rest.substr(0, 3) == "GL_") {
      v.push_back(static_cast<float>(enumName(c, what)));
    } else {
      v.push_back(number(c, what));
    }
  }
  expectEnd(c);
  return v;
}

bool Interpreter::fixedFunctionCommand(const std::string& verb, Cursor& c) {
  // Reads "PNAME [float|int] VALUES..." for a table of parameters.
  auto paramValues = [&](const auto& table, const char* command, GLenum* pname) {
    std::string name;
    if (!c.word(&name)) error(std::string("expected a ") + command + " parameter name");
    const Param* p = findParam(table, name);
    if (!p) error(std::string("'") + name + "' is not a " + command + " parameter");
    glEnumFromName(name, pname);
    // piglit's light command names the value type; both spellings are accepted.
    if (!c.keyword("float")) c.keyword("int");
    return enumOrFloatValues(c, static_cast<size_t>(p->count), "a parameter value");
  };

  if (verb == "color") {
    c.keyword("color");
    auto v = numbers(c, 3, "a colour component", true);
    c.skipTuplePunctuation();
    float a = c.atEnd() ? 1.0f : number(c, "a colour component");
    expectEnd(c);
    gl_.Color4f(v[0], v[1], v[2], a);
  } else if (verb == "normal") {
    c.keyword("normal");
    auto v = numbers(c, 3, "a normal component", true);
    expectEnd(c);
    gl_.Normal3f(v[0], v[1], v[2]);
  } else if (verb == "light") {
    c.keyword("light");
    std::string which;
    c.word(&which);
    GLenum light = 0;
    char* end = nullptr;
    long i = std::strtol(which.c_str(), &end, 10);
    if (!which.empty() && *end == '\0') {
      if (i < 0 || i > 7) error("light index " + which + " out of range (0 to 7)");
      light = glc::LIGHT0 + static_cast<GLenum>(i);
    } else if (!glEnumFromName(which, &light) || light < glc::LIGHT0 || light > glc::LIGHT0 + 7) {
      error("bad light '" + which + "' (a number 0 to 7 or GL_LIGHTi)");
    }
    GLenum pname;
    auto v = paramValues(kLightParams, "light", &pname);
    gl_.Lightfv(light, pname, v.data());
    checkGLError("glLightfv");
  } else if (verb == "lightmodel") {
    c.keyword("lightmodel");
    GLenum pname;
    auto v = paramValues(kLightModelParams, "lightmodel", &pname);
    gl_.LightModelfv(pname, v.data());
    checkGLError("glLightModelfv");
  } else if (verb == "material") {
    c.keyword("material");
    GLenum face = enumName(c, "a face (GL_FRONT, GL_BACK or GL_FRONT_AND_BACK)");
    GLenum pname;
    auto v = paramValues(kMaterialParams, "material", &pname);
    gl_.Materialfv(face, pname, v.data());
    checkGLError("glMaterialfv");
  } else if (verb == "fog") {
    c.keyword("fog");
    GLenum pname;
    auto v = paramValues(kFogParams, "fog", &pname);
    gl_.Fogfv(pname, v.data());
    checkGLError("glFogfv");
  } else if (verb == "texenv") {
    c.keyword("texenv");
    GLenum pname;
    auto v = paramValues(kTexEnvParams, "texenv", &pname);
    gl_.TexEnvfv(pname == glc::TEXTURE_LOD_BIAS ? 0x8500u /* GL_TEXTURE_FILTER_CONTROL */ : glc::TEXTURE_ENV, pname,
                 v.data());
    checkGLError("glTexEnvfv");
  } else if (verb == "texgen") {
    c.keyword("texgen");
    std::string coordName;
    c.word(&coordName);
    GLenum coord = 0;
    if (coordName == "GL_S" || coordName == "s") coord = glc::S;
    else if (coordName == "GL_T" || coordName == "t") coord = glc::T;
    else if (coordName == "GL_R" || coordName == "r") coord = glc::R;
    else if (coordName == "GL_Q" || coordName == "q") coord = glc::Q;
    else error("bad texgen coordinate '" + coordName + "' (GL_S, GL_T, GL_R or GL_Q)");
    GLenum pname;
    auto v = paramValues(kTexGenParams, "texgen", &pname);
    gl_.TexGenfv(coord, pname, v.data());
    checkGLError("glTexGenfv");
  } else if (verb == "matrix") {
    c.keyword("matrix");
    GLenum mode = enumName(c, "a matrix mode (GL_MODELVIEW, GL_PROJECTION or GL_TEXTURE)");
    if (mode != glc::MODELVIEW && mode != glc::PROJECTION && mode != glc::TEXTURE)
      error("bad matrix mode " + glEnumName(mode) + " (GL_MODELVIEW, GL_PROJECTION or GL_TEXTURE)");
    std::string op;
    if (!c.word(&op)) error("expected a matrix operation");
    gl_.MatrixMode(mode);
    if (op == "identity") {
      expectEnd(c);
      gl_.LoadIdentity();
    } else if (op == "load" || op == "mult") {
      auto m = numbers(c, 16, "a matrix element (16, column major)", true);
      expectEnd(c);
      if (op == "load") gl_.LoadMatrixf(m.data());
      else gl_.MultMatrixf(m.data());
    } else if (op == "translate" || op == "scale") {
      auto v = numbers(c, 3, "a vector component", true);
      expectEnd(c);
      if (op == "translate") gl_.Translatef(v[0], v[1], v[2]);
      else gl_.Scalef(v[0], v[1], v[2]);
    } else if (op == "rotate") {
      auto v = numbers(c, 4, "an angle in degrees and an axis", true);
      expectEnd(c);
      gl_.Rotatef(v[0], v[1], v[2], v[3]);
    } else if (op == "ortho" || op == "frustum") {
      auto v = numbers(c, 6, "a bound (left right bottom top near far)", true);
      expectEnd(c);
      if (op == "ortho") gl_.Ortho(v[0], v[1], v[2], v[3], v[4], v[5]);
      else gl_.Frustum(v[0], v[1], v[2], v[3], v[4], v[5]);
    } else if (op == "push") {
      expectEnd(c);
      gl_.PushMatrix();
    } else if (op == "pop") {
      expectEnd(c);
      gl_.PopMatrix();
    } else {
      error("unknown matrix operation '" + op +
            "' (identity, load, mult, translate, rotate, scale, ortho, frustum, push, pop)");
    }
    GLenum e = gl_.GetError();
    // Later commands (ortho, frustum, clip plane) expect the modelview matrix to be current.
    gl_.MatrixMode(glc::MODELVIEW);
    if (e != glc::NO_ERROR) error("matrix " + op + " raised " + glEnumName(e) + " (a stack overflow or underflow?)");
  } else if (verb == "blend") {
    c.keyword("blend");
    if (c.keyword("func")) {
      GLenum src = enumName(c, "a source factor"), dst = enumName(c, "a destination factor");
      c.skipBlanks();
      if (!c.atEnd()) {
        GLenum srcA = enumName(c, "a source alpha factor"), dstA = enumName(c, "a destination alpha factor");
        expectEnd(c);
        gl_.BlendFuncSeparate(src, dst, srcA, dstA);
      } else {
        gl_.BlendFuncSeparate(src, dst, src, dst);
      }
      checkGLError("glBlendFunc");
    } else if (c.keyword("equation")) {
      GLenum rgb = enumName(c, "a blend equation");
      GLenum alpha = c.atEnd() ? rgb : enumName(c, "an alpha blend equation");
      expectEnd(c);
      gl_.BlendEquationSeparate(rgb, alpha);
      checkGLError("glBlendEquation");
    } else if (c.keyword("color")) {
      auto v = numbers(c, 4, "a colour component", true);
      expectEnd(c);
      gl_.BlendColor(v[0], v[1], v[2], v[3]);
    } else {
      error("expected 'blend func SRC DST', 'blend equation MODE' or 'blend color R G B A'");
    }
  } else if (verb == "secondarycolor") {
    c.keyword("secondarycolor");
    auto v = numbers(c, 3, "a colour component", true);
    expectEnd(c);
    gl_.SecondaryColor3f(v[0], v[1], v[2]);
  } else if (verb == "fogcoord") {
    c.keyword("fogcoord");
    float f = number(c, "a fog coordinate");
    expectEnd(c);
    gl_.FogCoordf(f);
  } else if (verb == "vertex") {
    // "vertex attrib TYPE NAME VALUES": the current value of a generic attribute (shader_runner
    // knows only bindless handles here; float types are vgpu's addition).
    c.keyword("vertex");
    if (!c.keyword("attrib")) error("expected 'vertex attrib TYPE NAME VALUES'");
    std::string type, name;
    c.word(&type);
    c.word(&name);
    size_t n = type == "float" ? 1 : type == "vec2" ? 2 : type == "vec3" ? 3 : type == "vec4" ? 4 : 0;
    if (!n) error("unsupported vertex attrib type \"" + type + "\" (float, vec2, vec3 or vec4)");
    GLint loc;
    char* end = nullptr;
    long num = std::strtol(name.c_str(), &end, 0);
    if (!name.empty() && *end == '\0') loc = static_cast<GLint>(num);
    else loc = gl_.GetAttribLocation(program_, name);
    if (loc < 0) error("cannot get location of vertex attrib \"" + name + "\"");
    auto v = numbers(c, n, "an attribute component", true);
    expectEnd(c);
    float full[4] = {0, 0, 0, 1};
    for (size_t i = 0; i < n; ++i) full[i] = v[i];
    gl_.VertexAttrib4fv(static_cast<GLuint>(loc), full);
    checkGLError("glVertexAttrib4fv");
  } else if (verb == "viewport") {
    c.keyword("viewport");
    int x = integer(c, "x"), y = integer(c, "y"), w = integer(c, "a width"), h = integer(c, "a height");
    expectEnd(c);
    gl_.Viewport(x, y, w, h);
    checkGLError("glViewport");
  } else if (verb == "pointsize" || verb == "linewidth") {
    std::string w;
    c.word(&w);
    float s = number(c, "a size");
    expectEnd(c);
    if (verb == "pointsize") gl_.PointSize(s);
    else gl_.LineWidth(s);
    checkGLError(verb == "pointsize" ? "glPointSize" : "glLineWidth");
  } else if (verb == "cullface" || verb == "frontface") {
    std::string w;
    c.word(&w);
    GLenum mode = enumName(c, verb == "cullface" ? "a face" : "a winding (GL_CW or GL_CCW)");
    expectEnd(c);
    if (verb == "cullface") gl_.CullFace(mode);
    else gl_.FrontFace(mode);
    checkGLError(verb == "cullface" ? "glCullFace" : "glFrontFace");
  } else if (verb == "alphafunc") {
    c.keyword("alphafunc");
    GLenum f = enumName(c, "an alpha function");
    float ref = number(c, "a reference value");
    expectEnd(c);
    gl_.AlphaFunc(f, ref);
    checkGLError("glAlphaFunc");
  } else if (verb == "colormaterial") {
    c.keyword("colormaterial");
    GLenum face = enumName(c, "a face");
    GLenum mode = enumName(c, "a material parameter");
    expectEnd(c);
    gl_.ColorMaterial(face, mode);
    checkGLError("glColorMaterial");
  } else {
    return false;
  }
  return true;
}

}  // namespace vgpu::shader_test
