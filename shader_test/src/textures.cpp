// texture and texparameter commands: piglit's generated textures (piglit-util-gl.c) and
// shader_runner's short parameter names.
#include <cstring>

#include "gl_constants.h"
#include "interpreter_impl.h"

namespace vgpu::shader_test {
namespace {

struct Named {
  const char* name;
  GLenum value;
};

template <size_t N>
bool lookup(const Named (&table)[N], const std::string& name, GLenum* value) {
  for (const Named& e : table)
    if (name == e.name) {
      *value = e.value;
      return true;
    }
  return false;
}

constexpr Named kTargets[] = {
    {"1D", glc::TEXTURE_1D},           {"2D", glc::TEXTURE_2D},
    {"3D", glc::TEXTURE_3D},           {"Rect", glc::TEXTURE_RECTANGLE},
    {"Cube", glc::TEXTURE_CUBE_MAP},   {"1DArray", glc::TEXTURE_1D_ARRAY},
    {"2DArray", glc::TEXTURE_2D_ARRAY}, {"CubeArray", glc::TEXTURE_CUBE_MAP_ARRAY},
};

}  // namespace

void Interpreter::texture(Cursor& c) {
  auto basicParams = [&](GLenum target, GLenum wrap) {
    gl_.TexParameteri(target, glc::TEXTURE_WRAP_S, static_cast<GLint>(wrap));
    gl_.TexParameteri(target, glc::TEXTURE_WRAP_T, static_cast<GLint>(wrap));
    gl_.TexParameteri(target, glc::TEXTURE_MAG_FILTER, static_cast<GLint>(glc::NEAREST));
    gl_.TexParameteri(target, glc::TEXTURE_MIN_FILTER, static_cast<GLint>(glc::NEAREST));
  };
  auto bindNew = [&](int unit, GLenum target) {
    if (unit < 0 || unit > 31) error("texture unit " + std::to_string(unit) + " out of range");
    gl_.ActiveTexture(glc::TEXTURE0 + unit);
    GLuint tex = gl_.GenTexture();
    gl_.BindTexture(target, tex);
  };
  auto checkSize = [&](int w, int h) {
    if (w <= 0 || h <= 0 || w > 8192 || h > 8192)
      error("bad texture size " + std::to_string(w) + "x" + std::to_string(h));
  };
  static const float kRed[4] = {1, 0, 0, 1}, kGreen[4] = {0, 1, 0, 1}, kBlue[4] = {0, 0, 1, 1}, kWhite[4] = {1, 1, 1, 1};

  if (c.keyword("rgbw")) {
    if (c.keyword("1D")) {
      int unit = integer(c, "a texture unit");
      expectEnd(c);
      bindNew(unit, glc::TEXTURE_1D);
      basicParams(glc::TEXTURE_1D, glc::CLAMP_TO_EDGE);
      float img[16];
      const float* texels[4] = {kRed, kGreen, kBlue, kWhite};
      for (int i = 0; i < 4; ++i) std::memcpy(img + 4 * i, texels[i], 16);
      gl_.TexImage(glc::TEXTURE_1D, 0, static_cast<GLint>(glc::RGBA), 4, 1, 1, 0, glc::RGBA, glc::FLOAT, img);
      return;
    }
    if (c.keyword("3D")) {
      int unit = integer(c, "a texture unit");
      expectEnd(c);
      bindNew(unit, glc::TEXTURE_3D);
      basicParams(glc::TEXTURE_3D, glc::CLAMP_TO_EDGE);
      gl_.TexParameteri(glc::TEXTURE_3D, glc::TEXTURE_WRAP_R, static_cast<GLint>(glc::CLAMP_TO_EDGE));
      // red, green, blue, white, yellow, magenta, cyan, black
      static const float img[32] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 1, 1,
                                    1, 1, 0, 1, 1, 0, 1, 1, 0, 1, 1, 1, 0, 0, 0, 1};
      gl_.TexImage(glc::TEXTURE_3D, 0, static_cast<GLint>(glc::RGBA), 2, 2, 2, 0, glc::RGBA, glc::FLOAT, img);
      return;
    }
    if (c.keyword("2DArray") || c.keyword("1DArray")) error("unsupported: array textures need GL 3.0");
    int unit = integer(c, "a texture unit");
    auto size = numbers(c, 2, "a texture size", true);
    c.skipTuplePunctuation();
    GLenum internal = glc::RGBA;
    if (!c.atEnd()) internal = enumName(c, "an internal format");
    expectEnd(c);
    int w = pixels(size[0], "a texture size"), h = pixels(size[1], "a texture size");
    checkSize(w, h);
    bindNew(unit, glc::TEXTURE_2D);
    basicParams(glc::TEXTURE_2D, glc::CLAMP_TO_EDGE);
    // Quadrants: red bottom left, green bottom right, blue top left, white top right.
    MemoryReservation imgMemory = reserve(uint64_t(w) * uint64_t(h) * 16, "a " + std::to_string(w) + "x" + std::to_string(h) + " texture image");
    std::vector<float> img(static_cast<size_t>(w) * h * 4);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float* col = (x < w / 2 && y < h / 2) ? kRed : (y < h / 2) ? kGreen : (x < w / 2) ? kBlue : kWhite;
        std::memcpy(&img[(static_cast<size_t>(y) * w + x) * 4], col, 16);
      }
    gl_.TexImage(glc::TEXTURE_2D, 0, static_cast<GLint>(internal), w, h, 1, 0, glc::RGBA, glc::FLOAT, img.data());
    checkGLError("glTexImage2D");
    gl_.Enable(glc::TEXTURE_2D);
    return;
  }
  if (c.keyword("miptree")) {
    // 8x8 with its three smaller levels, each one solid: red, green, blue, white.
    int unit = integer(c, "a texture unit");
    expectEnd(c);
    bindNew(unit, glc::TEXTURE_2D);
    basicParams(glc::TEXTURE_2D, glc::CLAMP_TO_EDGE);
    gl_.TexParameteri(glc::TEXTURE_2D, glc::TEXTURE_MIN_FILTER, static_cast<GLint>(glc::NEAREST_MIPMAP_NEAREST));
    const float* wheel[4] = {kRed, kGreen, kBlue, kWhite};
    for (int level = 0; level < 4; ++level) {
      int size = 8 >> level;
      std::vector<float> img(static_cast<size_t>(size) * size * 4);
      for (int i = 0; i < size * size; ++i) std::memcpy(&img[static_cast<size_t>(i) * 4], wheel[level], 16);
      gl_.TexImage(glc::TEXTURE_2D, level, static_cast<GLint>(glc::RGBA), size, size, 1, 0, glc::RGBA, glc::FLOAT,
                   img.data());
    }
    gl_.Enable(glc::TEXTURE_2D);
    return;
  }
  if (c.keyword("checkerboard")) {
    int unit = integer(c, "a texture unit");
    int level = integer(c, "a mipmap level");
    auto size = numbers(c, 2, "a texture size", true);
    auto colours = numbers(c, 8, "a colour component", true);
    expectEnd(c);
    int w = pixels(size[0], "a texture size"), h = pixels(size[1], "a texture size");
    checkSize(w, h);
    if (level < 0) error("bad mipmap level");
    bindNew(unit, glc::TEXTURE_2D);
    gl_.TexParameteri(glc::TEXTURE_2D, glc::TEXTURE_MIN_FILTER, static_cast<GLint>(glc::NEAREST));
    gl_.TexParameteri(glc::TEXTURE_2D, glc::TEXTURE_MAG_FILTER, static_cast<GLint>(glc::NEAREST));
    gl_.TexParameteri(glc::TEXTURE_2D, glc::TEXTURE_WRAP_S, static_cast<GLint>(glc::CLAMP_TO_BORDER));
    gl_.TexParameteri(glc::TEXTURE_2D, glc::TEXTURE_WRAP_T, static_cast<GLint>(glc::CLAMP_TO_BORDER));
    static const float border[4] = {1, 0, 0, 1};
    gl_.TexParameterfv(glc::TEXTURE_2D, glc::TEXTURE_BORDER_COLOR, border);
    // Squares of half the texture: the first colour at (0,0) and alternating.
    const int sw = w / 2 > 0 ? w / 2 : 1, sh = h / 2 > 0 ? h / 2 : 1;
    MemoryReservation imgMemory = reserve(uint64_t(w) * uint64_t(h) * 16, "a " + std::to_string(w) + "x" + std::to_string(h) + " texture image");
    std::vector<float> img(static_cast<size_t>(w) * h * 4);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        bool odd = ((y / sh) & 1) != ((x / sw) & 1);
        std::memcpy(&img[(static_cast<size_t>(y) * w + x) * 4], &colours[odd ? 4 : 0], 16);
      }
    gl_.TexImage(glc::TEXTURE_2D, level, static_cast<GLint>(glc::RGBA), w, h, 1, 0, glc::RGBA, glc::FLOAT, img.data());
    checkGLError("glTexImage2D");
    gl_.Enable(glc::TEXTURE_2D);
    return;
  }
  bool shadow1D = c.keyword("shadow1D");
  if (shadow1D || c.keyword("shadow2D")) {
    GLenum target = shadow1D ? glc::TEXTURE_1D : glc::TEXTURE_2D;
    int unit = integer(c, "a texture unit");
    auto size = numbers(c, shadow1D ? 1 : 2, "a texture size", true);
    expectEnd(c);
    int w = pixels(size[0], "a texture size"), h = shadow1D ? 1 : pixels(size[1], "a texture size");
    checkSize(w, h);
    bindNew(unit, target);
    basicParams(target, glc::CLAMP_TO_EDGE);
    // Depth rises from 0 at the left column to 1 at the right one.
    MemoryReservation imgMemory = reserve(uint64_t(w) * uint64_t(h) * 4, "a " + std::to_string(w) + "x" + std::to_string(h) + " depth texture image");
    std::vector<float> img(static_cast<size_t>(w) * h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) img[static_cast<size_t>(y) * w + x] = w > 1 ? float(x) / float(w - 1) : 0.0f;
    gl_.TexImage(target, 0, static_cast<GLint>(glc::DEPTH_COMPONENT), w, h, 1, 0, glc::DEPTH_COMPONENT, glc::FLOAT,
                 img.data());
    checkGLError("glTexImage");
    gl_.TexParameteri(target, glc::TEXTURE_COMPARE_MODE, static_cast<GLint>(glc::COMPARE_R_TO_TEXTURE));
    gl_.TexParameteri(target, glc::TEXTURE_COMPARE_FUNC, static_cast<GLint>(glc::GREATER));
    if (!shadow1D) gl_.Enable(glc::TEXTURE_2D);
    return;
  }
  std::string rest(c.rest());
  error("unknown or unsupported texture command 'texture" + rest + "'");
}

void Interpreter::texparameter(Cursor& c) {
  static const Named kCompare[] = {{"greater", glc::GREATER}, {"gequal", glc::GEQUAL}, {"less", glc::LESS},
                                   {"lequal", glc::LEQUAL},   {"equal", glc::EQUAL},   {"notequal", glc::NOTEQUAL},
                                   {"never", glc::NEVER},     {"always", glc::ALWAYS}};
  static const Named kDepthModes[] = {
      {"intensity", glc::INTENSITY}, {"luminance", glc::LUMINANCE}, {"alpha", glc::ALPHA}, {"red", glc::RED}};
  static const Named kMin[] = {{"nearest_mipmap_nearest", glc::NEAREST_MIPMAP_NEAREST},
                               {"linear_mipmap_nearest", glc::LINEAR_MIPMAP_NEAREST},
                               {"nearest_mipmap_linear", glc::NEAREST_MIPMAP_LINEAR},
                               {"linear_mipmap_linear", glc::LINEAR_MIPMAP_LINEAR},
                               {"nearest", glc::NEAREST},
                               {"linear", glc::LINEAR}};
  static const Named kMag[] = {{"nearest", glc::NEAREST}, {"linear", glc::LINEAR}};
  static const Named kWrap[] = {
      {"repeat", glc::REPEAT}, {"clamp_to_edge", glc::CLAMP_TO_EDGE}, {"clamp_to_border", glc::CLAMP_TO_BORDER}};
  static const Named kSwizzle[] = {{"red", glc::RED}, {"green", glc::GREEN}, {"blue", glc::BLUE}, {"alpha", glc::ALPHA}};

  std::string t, param, value;
  GLenum target;
  if (!c.word(&t) || !lookup(kTargets, t, &target)) error("bad texture target '" + t + "'");
  if (!c.word(&param)) error("expected a texture parameter name");
  auto pick = [&](const auto& table, GLenum pname) {
    GLenum v;
    if (!c.word(&value) || !lookup(table, value, &v)) error("bad " + param + " value '" + value + "'");
    expectEnd(c);
    gl_.TexParameteri(target, pname, static_cast<GLint>(v));
  };
  if (param == "compare_func") pick(kCompare, glc::TEXTURE_COMPARE_FUNC);
  else if (param == "depth_mode") pick(kDepthModes, glc::DEPTH_TEXTURE_MODE);
  else if (param == "min") pick(kMin, glc::TEXTURE_MIN_FILTER);
  else if (param == "mag") pick(kMag, glc::TEXTURE_MAG_FILTER);
  else if (param == "wrap_s") pick(kWrap, glc::TEXTURE_WRAP_S);
  else if (param == "wrap_t") pick(kWrap, glc::TEXTURE_WRAP_T);
  else if (param == "wrap_r") pick(kWrap, glc::TEXTURE_WRAP_R);
  else if (param == "swizzle_r") pick(kSwizzle, glc::TEXTURE_SWIZZLE_R);
  else if (param == "lod_bias") {
    float b = number(c, "a LOD bias");
    expectEnd(c);
    gl_.TexParameterfv(target, glc::TEXTURE_LOD_BIAS, &b);
  } else if (param == "max_level" || param == "base_level") {
    int l = integer(c, "a mipmap level");
    expectEnd(c);
    gl_.TexParameteri(target, param == "max_level" ? glc::TEXTURE_MAX_LEVEL : glc::TEXTURE_BASE_LEVEL, l);
  } else if (param == "border_color") {
    auto v = numbers(c, 4, "a border colour component");
    expectEnd(c);
    gl_.TexParameterfv(target, glc::TEXTURE_BORDER_COLOR, v.data());
  } else {
    error("unknown texture parameter '" + param + "'");
  }
  checkGLError("glTexParameter");
}

}  // namespace vgpu::shader_test
