// vgpu builtins: OpenGL 2.1 fixed-function state, the gl_* uniforms derived
// from it, texture objects and sampling, and the fixed-function pipeline
// emulated as generated GLSL 1.10.
//
// builtins/ knows nothing about how pixels are produced. Every entry point
// takes GL enums and values exactly as the GL call of the same name does, so
// a GL-shaped device forwards calls one to one; errors are returned as GL
// error codes (0 == GL_NO_ERROR) and a failing call changes nothing.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "vgpu/frontend.h"
#include "vgpu/types.h"

namespace vgpu::builtins {

// Implementation limits, as Mesa's llvmpipe reports them (GL_MAX_*).
constexpr int kMaxLights = 8;
constexpr int kMaxTextureUnits = 8;   // fixed-function units == texture coordinate sets
constexpr int kMaxClipPlanes = 8;
constexpr int kModelViewStackDepth = 32;
constexpr int kProjectionStackDepth = 32;
constexpr int kTextureStackDepth = 10;
constexpr int kMaxTextureLevels = 15;  // 16384 texels, 1D/2D/cube
constexpr int kMax3DTextureLevels = 12;  // 2048 texels
constexpr float kMaxPointSize = 255.0f;
constexpr float kMaxTextureLodBias = 16.0f;

// ===========================================================================
// 1. GL 2.1 fixed-function state
// ===========================================================================

class MatrixStack {
 public:
  explicit MatrixStack(int maxDepth) : maxDepth_(maxDepth), stack_(1, glm::mat4(1.0f)) {}
  const glm::mat4& top() const { return stack_.back(); }
  int depth() const { return static_cast<int>(stack_.size()); }
  int maxDepth() const { return maxDepth_; }
  void load(const glm::mat4& m) { stack_.back() = m; }
  void mult(const glm::mat4& m) { stack_.back() = stack_.back() * m; }
  GLenum push();  // GL_STACK_OVERFLOW when full
  GLenum pop();   // GL_STACK_UNDERFLOW when only one matrix is left

 private:
  int maxDepth_;
  std::vector<glm::mat4> stack_;
};

struct Light {
  glm::vec4 ambient{0, 0, 0, 1};
  glm::vec4 diffuse{0, 0, 0, 1};   // light 0: (1,1,1,1)
  glm::vec4 specular{0, 0, 0, 1};  // light 0: (1,1,1,1)
  glm::vec4 position{0, 0, 1, 0};  // eye coordinates (transformed when set)
  glm::vec3 spotDirection{0, 0, -1};  // eye coordinates
  float spotExponent = 0;
  float spotCutoff = 180;
  float constantAttenuation = 1, linearAttenuation = 0, quadraticAttenuation = 0;
  bool enabled = false;
};

struct Material {
  glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1};
  glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1};
  glm::vec4 specular{0, 0, 0, 1};
  glm::vec4 emission{0, 0, 0, 1};
  float shininess = 0;
};

struct LightModel {
  glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1};
  bool localViewer = false;
  bool twoSide = false;
  GLenum colorControl = 0x81F9;  // GL_SINGLE_COLOR
};

struct Fog {
  GLenum mode = 0x0800;  // GL_EXP
  float density = 1, start = 0, end = 1, index = 0;
  glm::vec4 color{0, 0, 0, 0};
  GLenum coordSource = 0x8452;  // GL_FRAGMENT_DEPTH
};

struct TexGen {
  GLenum mode = 0x2400;      // GL_EYE_LINEAR
  glm::vec4 objectPlane{0};  // S: (1,0,0,0), T: (0,1,0,0), R and Q: 0
  glm::vec4 eyePlane{0};     // eye coordinates (transformed by the inverse modelview when set)
  bool enabled = false;
};

// GL_TEXTURE_ENV state of one unit, with GL_COMBINE's parameters.
struct TexEnv {
  GLenum mode = 0x2100;  // GL_MODULATE
  glm::vec4 color{0, 0, 0, 0};
  GLenum combineRgb = 0x2100, combineAlpha = 0x2100;  // GL_MODULATE
  std::array<GLenum, 3> srcRgb{0x1702, 0x8578, 0x8576};    // TEXTURE, PREVIOUS, CONSTANT
  std::array<GLenum, 3> srcAlpha{0x1702, 0x8578, 0x8576};
  std::array<GLenum, 3> operandRgb{0x0300, 0x0300, 0x0302};  // SRC_COLOR, SRC_COLOR, SRC_ALPHA
  std::array<GLenum, 3> operandAlpha{0x0302, 0x0302, 0x0302};  // SRC_ALPHA
  float rgbScale = 1, alphaScale = 1;
  float lodBias = 0;          // GL_TEXTURE_FILTER_CONTROL / GL_TEXTURE_LOD_BIAS
  bool coordReplace = false;  // GL_POINT_SPRITE / GL_COORD_REPLACE
};

struct TextureUnit {
  TexEnv env;
  std::array<TexGen, 4> gen;  // S, T, R, Q
  MatrixStack matrix{kTextureStackDepth};
  bool enabled1D = false, enabled2D = false, enabled3D = false, enabledCube = false;
  glm::vec4 currentTexCoord{0, 0, 0, 1};
};

struct UserClipPlane {
  glm::vec4 eyePlane{0};  // transformed by the inverse modelview when set
  bool enabled = false;
};

struct PointState {
  float size = 1;
  float sizeMin = 0, sizeMax = kMaxPointSize;
  float fadeThreshold = 1;
  glm::vec3 distanceAttenuation{1, 0, 0};
  GLenum spriteCoordOrigin = 0x8CA2;  // GL_UPPER_LEFT
  bool sprite = false;                // GL_POINT_SPRITE
  bool programPointSize = false;      // GL_VERTEX_PROGRAM_POINT_SIZE
  bool smooth = false;
};

// Groups of state, each with its own version so derived values and uniform
// leaves are recomputed only when what they read changed.
enum StateGroup : uint32_t {
  kGroupModelView, kGroupProjection, kGroupTexMatrix, kGroupLights, kGroupMaterial,
  kGroupLightModel, kGroupTexEnv, kGroupTexGen, kGroupClip, kGroupPoint, kGroupFog,
  kGroupDepthRange, kGroupEnables, kGroupCount
};

class GLState {
 public:
  GLState();

  // --- matrices: act on the stack MatrixMode selected (texture: of the active unit) ---
  GLenum MatrixMode(GLenum mode);
  GLenum LoadIdentity();
  GLenum LoadMatrixf(const GLfloat* m);  // column major
  GLenum MultMatrixf(const GLfloat* m);
  GLenum Translatef(GLfloat x, GLfloat y, GLfloat z);
  GLenum Rotatef(GLfloat angleDegrees, GLfloat x, GLfloat y, GLfloat z);  // zero axis: no change (as Mesa)
  GLenum Scalef(GLfloat x, GLfloat y, GLfloat z);
  GLenum Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f);
  GLenum Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f);
  GLenum PushMatrix();
  GLenum PopMatrix();
  GLenum matrixMode() const { return matrixMode_; }
  const MatrixStack& stack(GLenum mode, int unit = 0) const;  // GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE
  const glm::mat4& modelView() const { return modelView_.top(); }
  const glm::mat4& projection() const { return projection_.top(); }
  const glm::mat4& textureMatrix(int unit) const { return units_[unit].matrix.top(); }

  // --- texture units ---
  GLenum ActiveTexture(GLenum unit);  // GL_TEXTURE0 + i
  int activeTexture() const { return activeUnit_; }
  const TextureUnit& unit(int i) const { return units_[i]; }

  // --- lighting ---
  GLenum Lightfv(GLenum light, GLenum pname, const GLfloat* params);
  GLenum Materialfv(GLenum face, GLenum pname, const GLfloat* params);
  GLenum LightModelfv(GLenum pname, const GLfloat* params);
  GLenum ColorMaterial(GLenum face, GLenum mode);
  const Light& light(int i) const { return lights_[i]; }
  const Material& material(int back) const { return materials_[back]; }  // 0 front, 1 back
  const LightModel& lightModel() const { return lightModel_; }
  GLenum colorMaterialFace() const { return colorMaterialFace_; }
  GLenum colorMaterialMode() const { return colorMaterialMode_; }

  // --- other fixed-function state ---
  GLenum Fogfv(GLenum pname, const GLfloat* params);
  GLenum TexEnvfv(GLenum target, GLenum pname, const GLfloat* params);  // enum values given as floats
  GLenum TexGenfv(GLenum coord, GLenum pname, const GLfloat* params);
  GLenum ClipPlane(GLenum plane, const GLdouble* equation);
  GLenum PointParameterfv(GLenum pname, const GLfloat* params);
  GLenum PointSize(GLfloat size);
  GLenum DepthRange(GLdouble n, GLdouble f);
  GLenum ShadeModel(GLenum mode);
  GLenum AlphaFunc(GLenum func, GLfloat ref);
  const Fog& fog() const { return fog_; }
  const UserClipPlane& clipPlane(int i) const { return clipPlanes_[i]; }
  const PointState& point() const { return point_; }
  float depthNear() const { return depthNear_; }
  float depthFar() const { return depthFar_; }
  GLenum shadeModel() const { return shadeModel_; }
  GLenum alphaFunc() const { return alphaFunc_; }
  float alphaRef() const { return alphaRef_; }

  // --- current vertex attributes (the values used when no array supplies them) ---
  // Color4f also updates the tracked material while GL_COLOR_MATERIAL is enabled.
  void Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a);
  void SecondaryColor3f(GLfloat r, GLfloat g, GLfloat b) { secondaryColor_ = {r, g, b, 1}; }
  void Normal3f(GLfloat x, GLfloat y, GLfloat z) { normal_ = {x, y, z}; }
  GLenum MultiTexCoord4f(GLenum texture, GLfloat s, GLfloat t, GLfloat r, GLfloat q);
  void FogCoordf(GLfloat f) { fogCoord_ = f; }
  const glm::vec4& currentColor() const { return color_; }
  const glm::vec4& currentSecondaryColor() const { return secondaryColor_; }
  const glm::vec3& currentNormal() const { return normal_; }
  float currentFogCoord() const { return fogCoord_; }

  // --- enables ---
  // Fixed-function capabilities only (lighting, lights, normalize, rescale normal, colour material,
  // fog, alpha test, texture targets and texgen of the active unit, clip planes, colour sum, point
  // sprite/smooth, vertex program point size). Others return GL_INVALID_ENUM and change nothing.
  static bool isCapability(GLenum cap);
  GLenum Enable(GLenum cap) { return setEnabled(cap, true); }
  GLenum Disable(GLenum cap) { return setEnabled(cap, false); }
  GLenum setEnabled(GLenum cap, bool on);
  bool IsEnabled(GLenum cap) const;  // false for unknown caps
  bool lighting() const { return lighting_; }
  bool normalize() const { return normalize_; }
  bool rescaleNormal() const { return rescaleNormal_; }
  bool colorMaterial() const { return colorMaterialEnabled_; }
  bool fogEnabled() const { return fogEnabled_; }
  bool alphaTest() const { return alphaTest_; }
  bool colorSum() const { return colorSum_; }

  // --- glPopAttrib ---
  // Copies back from `saved` the state of the attribute groups in `mask` (GL_*_BIT values as
  // glPushAttrib takes them); matrices and the change counters are not part of any group.
  void restoreAttribs(const GLState& saved, uint32_t mask);

  // --- change tracking ---
  uint64_t generation() const { return generation_; }  // bumps on every change
  uint64_t version(StateGroup g) const { return versions_[g]; }

  // --- derived values (cached; recomputed only when their group changed) ---
  const glm::mat4& modelViewInverse() const;
  const glm::mat4& projectionInverse() const;
  const glm::mat4& modelViewProjection() const;
  const glm::mat4& modelViewProjectionInverse() const;
  const glm::mat4& textureMatrixInverse(int unit) const;
  const glm::mat3& normalMatrix() const;  // transpose(inverse(mat3(modelview)))
  float normalScale() const;              // 1 / |third row of inverse(mat3(modelview))|

 private:
  void touch(StateGroup g);
  MatrixStack* current();
  void trackColor();
  StateGroup currentGroup() const;

  GLenum matrixMode_ = 0x1700;  // GL_MODELVIEW
  MatrixStack modelView_{kModelViewStackDepth};
  MatrixStack projection_{kProjectionStackDepth};
  std::array<TextureUnit, kMaxTextureUnits> units_;
  int activeUnit_ = 0;
  std::array<Light, kMaxLights> lights_;
  std::array<Material, 2> materials_;
  LightModel lightModel_;
  GLenum colorMaterialFace_ = 0x0408, colorMaterialMode_ = 0x1602;  // FRONT_AND_BACK, AMBIENT_AND_DIFFUSE
  Fog fog_;
  std::array<UserClipPlane, kMaxClipPlanes> clipPlanes_;
  PointState point_;
  float depthNear_ = 0, depthFar_ = 1;
  GLenum shadeModel_ = 0x1D01;  // GL_SMOOTH
  GLenum alphaFunc_ = 0x0207;   // GL_ALWAYS
  float alphaRef_ = 0;
  glm::vec4 color_{1, 1, 1, 1}, secondaryColor_{0, 0, 0, 1};
  glm::vec3 normal_{0, 0, 1};
  float fogCoord_ = 0;
  bool lighting_ = false, normalize_ = false, rescaleNormal_ = false, colorMaterialEnabled_ = false;
  bool fogEnabled_ = false, alphaTest_ = false, colorSum_ = false;

  uint64_t generation_ = 1;
  std::array<uint64_t, kGroupCount> versions_{};

  // Cache behind the const derived accessors; each entry remembers the
  // version of the group it was computed from (0: never).
  struct Derived {
    uint64_t modelView = 0, projection = 0, mvpModelView = 0, mvpProjection = 0;
    uint64_t mvpInvModelView = 0, mvpInvProjection = 0;
    std::array<uint64_t, kMaxTextureUnits> texture{};
    uint64_t texVersion = 0;
    glm::mat4 modelViewInverse{1}, projectionInverse{1}, mvp{1}, mvpInverse{1};
    std::array<glm::mat4, kMaxTextureUnits> textureInverse{};
    glm::mat3 normalMatrix{1};
    float normalScale = 1;
  };
  mutable Derived derived_;
};

// ===========================================================================
// 2. Built-in uniforms (GLSL 1.20 section 7.5)
// ===========================================================================

// Computes one gl_* leaf as its reflection names it ("gl_LightSource[0].position",
// "gl_TextureMatrix[0]" with arraySize elements, "gl_Fog.scale"). `out` receives
// arraySize * components floats in the flattened layout (elements past GL's
// array size, which glslang may declare, are zero). False with a message
// for names that are not GL 2.1 built-in uniforms or whose type does not match.
class BuiltinUniform {
 public:
  static bool resolve(const frontend::Uniform& leaf, BuiltinUniform* out, std::string* error);
  static bool resolve(const std::string& name, int arraySize, BuiltinUniform* out, std::string* error);
  void evaluate(const GLState& state, float* out) const;
  int scalars() const { return count_ * components_; }  // floats written by evaluate
  frontend::Type type() const { return type_; }
  uint32_t groupMask() const { return groups_; }  // StateGroup bits this leaf reads

 private:
  using Fn = void (*)(const GLState&, int index, float* out);
  Fn fn_ = nullptr;
  int first_ = 0, count_ = 1, components_ = 0, length_ = 1;  // length_: GL's array size
  frontend::Type type_;
  uint32_t groups_ = 0;
};

// Every built-in leaf of a program, resolved once at link time. update() writes
// the leaves whose state changed since the previous update into the variables'
// flat 32-bit storage.
class BuiltinUniformTable {
 public:
  // Resolves the `builtin` leaves of `uniforms` (others are skipped). False with
  // "unknown built-in uniform 'gl_X'" when a gl_* name is not one GL defines.
  bool build(const std::vector<frontend::Uniform>& uniforms, std::string* error);
  // storageOf(variableId) returns the variable's storage (scalarOffset counts from it).
  // Returns the number of leaves written.
  int update(const GLState& state, const std::function<uint32_t*(uint32_t variableId)>& storageOf);
  void invalidate() { lastGeneration_ = 0; }  // next update writes everything
  size_t size() const { return leaves_.size(); }

 private:
  struct Leaf {
    BuiltinUniform uniform;
    uint32_t variableId = 0;
    uint32_t scalarOffset = 0;
  };
  std::vector<Leaf> leaves_;
  uint64_t lastGeneration_ = 0;
  std::array<uint64_t, kGroupCount> lastVersions_{};
  std::vector<float> scratch_;
};

// ===========================================================================
// 3. Textures
// ===========================================================================

// The internal format a TexImage internalFormat resolves to.
struct InternalFormat {
  GLenum sized = 0;  // GL_RGBA8, GL_LUMINANCE8, GL_DEPTH_COMPONENT24, GL_RGBA32F, ...
  GLenum base = 0;   // GL_RGBA, GL_RGB, GL_RG, GL_RED, GL_LUMINANCE_ALPHA, GL_LUMINANCE, GL_ALPHA, GL_INTENSITY, GL_DEPTH_COMPONENT
  // SRGB: 8-bit sRGB-encoded R, G, B (or L) and a linear 8-bit alpha (GL 2.1 section 3.8.15).
  enum class Kind { UNorm, SNorm, Half, Float, SRGB } kind = Kind::UNorm;
  int bits = 8;  // per component for UNorm/SNorm/SRGB
};
// sRGB texture images (GL 2.1 section 3.8.15, from EXT_texture_sRGB) keep the linear values
// sampling filters (the conversion comes before filtering): an 8-bit sRGB-encoded component as
// its linear value (the equation of section 3.8.15), and a linear value as the nearest 8-bit
// encoding (the inverse, rounded; exact for the values srgbToLinear gives).
float srgbToLinear(uint8_t encoded);
uint8_t linearToSrgb(float linear);
inline bool isSrgb(const InternalFormat& f) { return f.kind == InternalFormat::Kind::SRGB; }
// GL_TEXTURE_INTERNAL_FORMAT of an image specified with `requested` (which resolved to `f`):
// the internalformat as given, as Mesa reports it, except that a generic compressed format,
// stored uncompressed here, reports the sized format it is stored as.
GLint reportedInternalFormat(GLint requested, const InternalFormat& f);
// False for unknown or unsupported (e.g. compressed) internal formats.
bool lookupInternalFormat(GLint internalFormat, InternalFormat* out);
// Depth formats of float values, which keep depths outside [0, 1] (GL_ARB_depth_buffer_float).
inline bool isFloatDepth(unsigned sized) { return sized == 0x8CAC || sized == 0x8CAD; }  // DEPTH_COMPONENT32F, DEPTH32F_STENCIL8
// Depth formats with a stencil index beside the depth.
inline bool isDepthStencilFormat(unsigned sized) { return sized == 0x88F0 || sized == 0x8CAD; }  // DEPTH24_STENCIL8, DEPTH32F_STENCIL8

// GL_UNPACK_* state that affects how client memory is read.
struct PixelUnpack {
  int alignment = 4;
  int rowLength = 0;    // 0: width
  int imageHeight = 0;  // 0: height
  bool swapBytes = false;
};

struct SamplerState {
  GLenum minFilter = 0x2702;  // GL_NEAREST_MIPMAP_LINEAR
  GLenum magFilter = 0x2601;  // GL_LINEAR
  GLenum wrapS = 0x2901, wrapT = 0x2901, wrapR = 0x2901;  // GL_REPEAT
  glm::vec4 borderColor{0, 0, 0, 0};
  float minLod = -1000, maxLod = 1000, lodBias = 0;
  int baseLevel = 0, maxLevel = 1000;
  GLenum compareMode = 0;       // GL_NONE or GL_COMPARE_R_TO_TEXTURE
  GLenum compareFunc = 0x0203;  // GL_LEQUAL
  GLenum depthMode = 0x1909;    // GL_LUMINANCE
  bool generateMipmap = false;  // GL_GENERATE_MIPMAP: base level changes regenerate the chain
};

// One mip level of one face: texels stored as RGBA floats, already quantised
// to the internal format's precision and expanded (L -> (L,L,L,1), A -> (0,0,0,A),
// I -> (I,I,I,I), depth -> (D,0,0,1)). The colour components of an sRGB format are the
// linear values of their 8-bit encodings (srgbToLinear).
struct TextureLevel {
  int width = 0, height = 0, depth = 0;
  InternalFormat format;
  GLint reportedFormat = 0;  // GL_TEXTURE_INTERNAL_FORMAT (reportedInternalFormat)
  std::vector<float> texels;
  bool defined() const { return width > 0 && height > 0 && depth > 0; }
  const float* texel(int x, int y, int z) const { return &texels[((size_t(z) * height + y) * width + x) * 4]; }
};

// SoA lanes for one sampling call. Null arrays are absent.
struct SampleInput {
  int count = 0;
  const float* coord[3] = {};   // s, t, r (cube maps: the direction)
  const float* proj = nullptr;  // q of projective lookups: coords and dref are divided by it first
  const float* dref = nullptr;  // shadow compare reference (shadow samplers)
  const float* lod = nullptr;   // explicit LOD (texture*Lod): no derivatives used
  const float* bias = nullptr;  // shader bias argument
  // Explicit derivatives of the (already projected) coordinates (texture*Grad).
  const float* dPdx[3] = {};
  const float* dPdy[3] = {};
  // The derivatives are the same in the four lanes of each quad (as above): lane 4k's.
  bool quadDerivatives = false;
  // With neither lod nor dPdx: true means lanes are 2x2 quads (lane 4k+0 at (x,y),
  // +1 at (x+1,y), +2 at (x,y+1), +3 at (x+1,y+1)) and the LOD comes from the
  // coordinate differences inside each quad, one LOD per quad; false means LOD 0
  // (vertex shaders).
  bool quads = false;
  float unitLodBias = 0;          // GL_TEXTURE_LOD_BIAS of the texture unit
  const uint8_t* active = nullptr;  // lanes to compute, null: all
};
struct SampleOutput {
  float* rgba[4] = {};
};

struct FetchInput {
  int count = 0;
  const int32_t* coord[3] = {};
  const int32_t* lod = nullptr;  // null: 0 (relative to the base level)
  const uint8_t* active = nullptr;
};

// Texture::sample runs eight lanes at a time with AVX2 where the CPU has it (unless the
// environment sets VGPU_ISA=baseline) for 2D 8-bit UNorm (not sRGB) textures filtered LINEAR in a level;
// it computes the same bits as the per-lane reference. Tests turn it off to compare.
bool vectorSampling();
void setVectorSampling(bool enabled);  // on only where the CPU has AVX2

struct Sampler;
namespace detail {
struct VectorSampler;
struct VectorLanes;
struct Unorm8Levels;
}  // namespace detail

class Texture {
 public:
  explicit Texture(GLenum target);  // GL_TEXTURE_1D, _2D, _3D, GL_TEXTURE_CUBE_MAP
  GLenum target() const { return target_; }

  // glTexImage{1,2,3}D. imageTarget is the texture's target or, for cube maps, a face.
  // Border texels (border 1) are stripped, as Mesa does. pixels may be null (zero texels).
  GLenum image(GLenum imageTarget, GLint level, GLint internalFormat, GLsizei width, GLsizei height,
               GLsizei depth, GLint border, GLenum format, GLenum type, const void* pixels,
               const PixelUnpack& unpack = {});
  // Replaces a region of a defined level with client pixels converted to its internal format
  // (glTexSubImage*): GL_INVALID_VALUE for a region outside the level (a border, stripped as
  // Mesa strips it, is no longer there to write), GL_INVALID_OPERATION for an undefined level.
  GLenum subImage(GLenum imageTarget, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width,
                  GLsizei height, GLsizei depth, GLenum format, GLenum type, const void* pixels,
                  const PixelUnpack& unpack);
  // The level of `imageTarget` (a cube face for cube maps), or null for a bad target or level.
  const TextureLevel* levelOf(GLenum imageTarget, GLint level) const;
  GLenum parameteri(GLenum pname, GLint param);
  GLenum parameterfv(GLenum pname, const GLfloat* params);  // enum-valued params given as floats
  GLenum generateMipmap();  // GL_INVALID_OPERATION when the base level is undefined (or cube not complete)

  const SamplerState& sampler() const { return sampler_; }
  const TextureLevel& level(int face, int level) const { return faces_[face][level]; }
  int faces() const { return target_ == 0x8513 ? 6 : 1; }
  // GL 2.1 section 3.8.10 completeness for the current filters and levels.
  bool complete() const;
  // The base internal format of the base level (what the texture environment sees:
  // a depth texture reports its GL_DEPTH_TEXTURE_MODE), 0 when undefined.
  GLenum baseFormat() const;
  bool isDepth() const;

  // Filtered lookups. Incomplete textures return (0,0,0,1).
  void sample(const SampleInput& in, const SampleOutput& out) const;
  // texelFetch: no filtering or wrapping; out-of-range texels return (0,0,0,0).
  void fetch(const FetchInput& in, const SampleOutput& out) const;
  // textureSize: dimensions of level base+lod (0 when out of range).
  void size(int lod, int* width, int* height, int* depth) const;

  uint64_t generation() const { return generation_; }

 private:
  friend struct Sampler;
  // The vector path's sampler for the current generation, or null when it does not take
  // the texture in its current state.
  const detail::VectorSampler* vectorSampler() const;
  int maxLevels() const;
  int lastLevel() const;  // q of the spec: the last level the mipmap chain uses
  void regenerateIfAuto(int face, int level);
  GLenum target_;
  SamplerState sampler_;
  std::array<std::array<TextureLevel, kMaxTextureLevels>, 6> faces_;
  uint64_t generation_ = 1;
  mutable uint64_t completeGeneration_ = 0;
  mutable bool complete_ = false;
  // What sampling derives from the levels and keeps until they change (sample.cpp): the
  // 8-bit texels of face 0 for the vector path. A copy of the texture starts without it.
  struct SampleCache {
    std::shared_ptr<detail::Unorm8Levels> unorm8;
    SampleCache();
    SampleCache(const SampleCache&) : SampleCache() {}
    SampleCache& operator=(const SampleCache&) {
      *this = SampleCache();
      return *this;
    }
    SampleCache(SampleCache&&) = default;
    SampleCache& operator=(SampleCache&&) = default;
  };
  mutable SampleCache cache_;
};

// Converts client pixels (format/type, unpack state) to expanded RGBA floats
// quantised to `internal`. Returns a GL error for invalid format/type pairs.
GLenum convertPixels(const InternalFormat& internal, int width, int height, int depth, GLenum format,
                     GLenum type, const void* pixels, const PixelUnpack& unpack, std::vector<float>* texels);

// ===========================================================================
// 4. Fixed-function pipeline as generated GLSL 1.10
// ===========================================================================

// Only enables and modes: numeric state comes from the gl_* uniforms, so one
// key covers every value.
struct VertexKey {
  bool lighting = false, twoSide = false, localViewer = false, separateSpecular = false;
  bool normalize = false, rescaleNormal = false;
  bool colorMaterial = false;
  uint8_t colorMaterialFaces = 0;  // bit 0 front, bit 1 back
  GLenum colorMaterialMode = 0;
  uint8_t lightMask = 0;       // enabled lights
  uint8_t positionalMask = 0;  // position.w != 0
  uint8_t spotMask = 0;        // spotCutoff != 180
  uint8_t texCoordMask = 0;    // gl_TexCoord[i] written
  std::array<std::array<GLenum, 4>, kMaxTextureUnits> texGen{};  // 0: disabled, else the mode (S,T,R,Q)
  bool fogCoordSource = false;  // GL_FOG_COORD instead of fragment depth
  bool pointAttenuation = false;
  bool clipVertex = false;
  bool operator==(const VertexKey&) const = default;
};

struct FragmentUnitKey {
  GLenum target = 0;      // 0: unit disabled, else GL_TEXTURE_1D/2D/3D/CUBE_MAP
  GLenum baseFormat = 0;  // GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA
  bool shadow = false;    // depth texture with GL_COMPARE_R_TO_TEXTURE
  GLenum mode = 0;        // GL_TEXTURE_ENV_MODE
  GLenum combineRgb = 0, combineAlpha = 0;
  std::array<GLenum, 3> srcRgb{}, srcAlpha{}, operandRgb{}, operandAlpha{};
  bool rgbScale = false, alphaScale = false;  // scale != 1 (the value is a uniform-free constant: 1, 2 or 4)
  float rgbScaleValue = 1, alphaScaleValue = 1;
  bool operator==(const FragmentUnitKey&) const = default;
};

struct FragmentKey {
  std::array<FragmentUnitKey, kMaxTextureUnits> units{};
  bool colorSum = false;
  GLenum fogMode = 0;  // 0: fog disabled
  bool operator==(const FragmentKey&) const = default;
};

// What the Context knows about a texture unit's binding when building keys.
// Returns the texture bound to `target` on `unit` (null when none).
using TextureLookup = std::function<const Texture*(int unit, GLenum target)>;

// texCoordsNeeded: gl_TexCoord[] units the fragment stage reads (for a user
// fragment shader); the key adds the units fixed-function texturing uses.
VertexKey makeVertexKey(const GLState& state, uint32_t texCoordsNeeded);
// userVertexShader: colour sum is always on with fixed-function lighting, but
// only with GL_COLOR_SUM when a vertex shader is active.
FragmentKey makeFragmentKey(const GLState& state, const TextureLookup& textures, bool userVertexShader);

std::string describe(const VertexKey& key);    // one line, for the debugger and cache logs
std::string describe(const FragmentKey& key);
size_t hashKey(const VertexKey& key);
size_t hashKey(const FragmentKey& key);

std::string generateVertexShader(const VertexKey& key);
std::string generateFragmentShader(const FragmentKey& key);
// The sampler uniform the generated fragment shader uses for unit i ("ff_texture0").
std::string fixedFunctionSamplerName(int unit);

// Generated and compiled stages, cached by key.
class FixedFunctionCache {
 public:
  struct Entry {
    std::string source;
    std::shared_ptr<const frontend::Shader> shader;  // null when compilation failed
    std::string log;                                  // frontend diagnostics
  };
  const Entry& vertex(const VertexKey& key);
  const Entry& fragment(const FragmentKey& key);
  size_t size() const { return vertex_.size() + fragment_.size(); }

 private:
  struct VHash { size_t operator()(const VertexKey& k) const { return hashKey(k); } };
  struct FHash { size_t operator()(const FragmentKey& k) const { return hashKey(k); } };
  std::unordered_map<VertexKey, Entry, VHash> vertex_;
  std::unordered_map<FragmentKey, Entry, FHash> fragment_;
};

}  // namespace vgpu::builtins
