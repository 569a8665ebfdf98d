// The glGet family (GL 2.1 section 6.1): one table of state variables (stateValue), read by
// glGetBooleanv/Integerv/Floatv/Doublev with the conversions of section 6.1.2, glIsEnabled,
// and the per-object queries (lights, materials, texture environment and generation, texture
// parameters and levels, clip planes, vertex attributes, pointers).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "context.h"

namespace vgpu::ctx {

struct StateValue {
  // Color: a normalized value GetIntegerv maps linearly to [-2^31+1, 2^31-1] (GL 2.1 6.1.2).
  enum class Kind { Int, Float, Bool, Color } kind = Kind::Int;
  int count = 0;
  double v[16] = {};

  template <class... T>
  void set(Kind k, T... values) {
    kind = k;
    count = 0;
    ((v[count++] = double(values)), ...);
  }
  void setMatrix(const glm::mat4& m, bool transpose) {
    kind = Kind::Float;
    count = 16;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) v[transpose ? r * 4 + c : c * 4 + r] = double(m[c][r]);
  }
  void setVec(Kind k, const float* p, int n) {
    kind = k;
    count = n;
    for (int i = 0; i < n; ++i) v[i] = double(p[i]);
  }
};

namespace {

using Kind = StateValue::Kind;

GLint toInt(double v, Kind k) {
  if (k == Kind::Color) {
    double x = std::clamp(v, -1.0, 1.0) * 2147483647.0;
    return GLint(x);
  }
  if (v >= 2147483647.0) return 2147483647;
  if (v <= -2147483648.0) return GLint(-2147483647 - 1);
  return GLint(std::lround(v));
}

template <class Out>
void emit(const StateValue& s, Out* out) {
  for (int i = 0; i < s.count; ++i) {
    if constexpr (std::is_same_v<Out, GLint>) out[i] = s.kind == Kind::Float || s.kind == Kind::Color
                                                           ? toInt(s.v[i], s.kind)
                                                           : GLint(int64_t(s.v[i]));
    else if constexpr (std::is_same_v<Out, GLboolean>) out[i] = s.v[i] != 0 ? 1 : 0;
    else out[i] = Out(s.v[i]);
  }
}

}  // namespace

bool Context::isStoredCapability(GLenum cap) {
  switch (cap) {
    case GL_AUTO_NORMAL: case GL_INDEX_LOGIC_OP:
    case GL_MAP1_COLOR_4: case GL_MAP1_INDEX: case GL_MAP1_NORMAL: case GL_MAP1_TEXTURE_COORD_1:
    case GL_MAP1_TEXTURE_COORD_2: case GL_MAP1_TEXTURE_COORD_3: case GL_MAP1_TEXTURE_COORD_4:
    case GL_MAP1_VERTEX_3: case GL_MAP1_VERTEX_4:
    case GL_MAP2_COLOR_4: case GL_MAP2_INDEX: case GL_MAP2_NORMAL: case GL_MAP2_TEXTURE_COORD_1:
    case GL_MAP2_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_3: case GL_MAP2_TEXTURE_COORD_4:
    case GL_MAP2_VERTEX_3: case GL_MAP2_VERTEX_4:
    case GL_TEXTURE_CUBE_MAP_SEAMLESS:
      return true;
    default: return false;
  }
}

bool Context::capability(GLenum cap, bool* on) {
  switch (cap) {
    case GL_DEPTH_TEST: *on = draw_.depthTest; return true;
    case GL_BLEND: *on = draw_.blend.enable; return true;
    case GL_CULL_FACE: *on = draw_.cullEnable; return true;
    case GL_SCISSOR_TEST: *on = draw_.scissorEnable; return true;
    case GL_STENCIL_TEST: *on = draw_.stencilTest; return true;
    case GL_POLYGON_OFFSET_FILL: *on = draw_.offsetFill; return true;
    case GL_POLYGON_OFFSET_LINE: *on = draw_.offsetLine; return true;
    case GL_POLYGON_OFFSET_POINT: *on = draw_.offsetPoint; return true;
    case GL_DEPTH_CLAMP: *on = draw_.depthClamp; return true;
    case GL_COLOR_LOGIC_OP: *on = draw_.logicOpEnable; return true;
    case GL_VERTEX_PROGRAM_TWO_SIDE: *on = vertexProgramTwoSide_; return true;
    case GL_LINE_SMOOTH: *on = lineSmooth_; return true;
    case GL_LINE_STIPPLE: *on = draw_.lineStipple; return true;
    case GL_POLYGON_STIPPLE: *on = draw_.polygonStipple; return true;
    case GL_POLYGON_SMOOTH: *on = polygonSmooth_; return true;
    case GL_DITHER: *on = dither_; return true;
    case GL_MULTISAMPLE: *on = draw_.multisample; return true;
    case GL_SAMPLE_ALPHA_TO_COVERAGE: *on = draw_.alphaToCoverage; return true;
    case GL_SAMPLE_ALPHA_TO_ONE: *on = draw_.alphaToOne; return true;
    case GL_SAMPLE_COVERAGE: *on = draw_.sampleCoverage; return true;
    // Client state (glEnableClientState), which glIsEnabled reports too.
    case GL_VERTEX_ARRAY: *on = vertexArray_.enabled; return true;
    case GL_NORMAL_ARRAY: *on = normalArray_.enabled; return true;
    case GL_COLOR_ARRAY: *on = colorArray_.enabled; return true;
    case GL_SECONDARY_COLOR_ARRAY: *on = secondaryColorArray_.enabled; return true;
    case GL_FOG_COORD_ARRAY: *on = fogCoordArray_.enabled; return true;
    case GL_EDGE_FLAG_ARRAY: *on = edgeFlagArray_.enabled; return true;
    case GL_INDEX_ARRAY: *on = indexArray_.enabled; return true;
    case GL_TEXTURE_COORD_ARRAY: *on = texCoordArrays_[size_t(clientActiveTexture_)].enabled; return true;
    default: break;
  }
  if (builtins::GLState::isCapability(cap)) {
    *on = ff_.IsEnabled(cap);
    return true;
  }
  if (isStoredCapability(cap)) {
    auto it = storedCaps_.find(cap);
    *on = it != storedCaps_.end() && it->second;
    return true;
  }
  return false;
}

GLboolean Context::IsEnabled(GLenum cap) {
  VGPU_NOT_IN_BEGIN(0);
  bool on = false;
  if (!capability(cap, &on)) {
    record(GL_INVALID_ENUM);
    return 0;
  }
  return on ? 1 : 0;
}

bool Context::stateValue(GLenum pname, StateValue* s) {
  const frontend::Limits& l = frontend::limits();
  const Kind I = Kind::Int, F = Kind::Float, B = Kind::Bool, C = Kind::Color;
  auto arrayState = [&](const AttribArray& a, GLenum what) {
    switch (what) {
      case 0: s->set(I, a.size); break;
      case 1: s->set(I, a.type); break;
      case 2: s->set(I, a.stride); break;
      default: s->set(I, publicBufferName(a.buffer)); break;
    }
  };
  const raster::StencilFace& sf = draw_.stencilFront;
  const raster::StencilFace& sb = draw_.stencilBack;
  const builtins::TextureUnit& unit = ff_.unit(ff_.activeTexture());
  switch (pname) {
    // --- implementation limits (table 6.50-6.52) ---
    case GL_MAX_LIGHTS: s->set(I, l.maxLights); return true;
    case GL_MAX_CLIP_PLANES: s->set(I, l.maxClipPlanes); return true;
    case GL_MAX_TEXTURE_UNITS: s->set(I, l.maxTextureUnits); return true;
    case GL_MAX_TEXTURE_COORDS: s->set(I, l.maxTextureCoords); return true;
    case GL_MAX_VERTEX_ATTRIBS: s->set(I, l.maxVertexAttribs); return true;
    case GL_MAX_VERTEX_UNIFORM_COMPONENTS: s->set(I, l.maxVertexUniformComponents); return true;
    case GL_MAX_FRAGMENT_UNIFORM_COMPONENTS: s->set(I, l.maxFragmentUniformComponents); return true;
    case GL_MAX_VARYING_FLOATS: s->set(I, l.maxVaryingFloats); return true;
    case GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS: s->set(I, l.maxVertexTextureImageUnits); return true;
    case GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS: s->set(I, l.maxCombinedTextureImageUnits); return true;
    case GL_MAX_TEXTURE_IMAGE_UNITS: s->set(I, l.maxTextureImageUnits); return true;
    case GL_MAX_DRAW_BUFFERS: s->set(I, l.maxDrawBuffers); return true;
    case GL_MAX_TEXTURE_SIZE: s->set(I, 16384); return true;
    case GL_MAX_3D_TEXTURE_SIZE: s->set(I, 2048); return true;
    case GL_MAX_CUBE_MAP_TEXTURE_SIZE: s->set(I, 16384); return true;
    case GL_MAX_VIEWPORT_DIMS: s->set(I, 16384, 16384); return true;
    case GL_MAX_MODELVIEW_STACK_DEPTH: s->set(I, builtins::kModelViewStackDepth); return true;
    case GL_MAX_PROJECTION_STACK_DEPTH: s->set(I, builtins::kProjectionStackDepth); return true;
    case GL_MAX_TEXTURE_STACK_DEPTH: s->set(I, builtins::kTextureStackDepth); return true;
    case GL_MAX_ELEMENTS_VERTICES: case GL_MAX_ELEMENTS_INDICES: s->set(I, 1 << 20); return true;
    case GL_MAX_LIST_NESTING: s->set(I, kMaxListNesting); return true;
    case GL_MAX_ATTRIB_STACK_DEPTH: case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: s->set(I, kMaxAttribStackDepth); return true;
    case GL_MAX_TEXTURE_LOD_BIAS: s->set(F, builtins::kMaxTextureLodBias); return true;
    case GL_ALIASED_POINT_SIZE_RANGE: case GL_SMOOTH_POINT_SIZE_RANGE:
      s->set(F, 1, builtins::kMaxPointSize);
      return true;
    case GL_SMOOTH_POINT_SIZE_GRANULARITY: case GL_SMOOTH_LINE_WIDTH_GRANULARITY: s->set(F, 0.1); return true;
    case GL_ALIASED_LINE_WIDTH_RANGE: case GL_SMOOTH_LINE_WIDTH_RANGE: s->set(F, 1, 255); return true;
    case GL_SUBPIXEL_BITS: s->set(I, raster::kSubpixelBits); return true;
    case GL_NUM_COMPRESSED_TEXTURE_FORMATS: s->set(I, 0); return true;
    case GL_COMPRESSED_TEXTURE_FORMATS: s->count = 0; return true;
    case GL_MAJOR_VERSION: s->set(I, 2); return true;
    case GL_MINOR_VERSION: s->set(I, 1); return true;
    case GL_NUM_EXTENSIONS: s->set(I, 0); return true;

    // --- framebuffer (table 6.34) ---
    case GL_RED_BITS: case GL_GREEN_BITS: case GL_BLUE_BITS: case GL_ALPHA_BITS:
      if (drawFbo_) {
        s->set(I, framebufferBits(pname));
        return true;
      }
      s->set(I, fb_->format() == raster::ColorFormat::RGBA8 ? 8 : 32);
      return true;
    case GL_DEPTH_BITS: s->set(I, drawFbo_ ? framebufferBits(pname) : 24); return true;
    case GL_STENCIL_BITS: s->set(I, drawFbo_ ? framebufferBits(pname) : 8); return true;
    case GL_ACCUM_RED_BITS: case GL_ACCUM_GREEN_BITS: case GL_ACCUM_BLUE_BITS: case GL_ACCUM_ALPHA_BITS:
      s->set(I, 16);  // stored as floats; 16 is what a 16-bit accumulation buffer reports
      return true;
    case GL_ACCUM_CLEAR_VALUE: s->setVec(C, accumClear_.data(), 4); return true;
    case GL_INDEX_BITS: case GL_AUX_BUFFERS: s->set(I, 0); return true;
    case GL_SAMPLES: s->set(I, framebufferSamples(drawFbo_)); return true;
    case GL_SAMPLE_BUFFERS: s->set(I, framebufferSamples(drawFbo_) > 0 ? 1 : 0); return true;
    case GL_RGBA_MODE: s->set(B, 1); return true;
    case GL_INDEX_MODE: case GL_DOUBLEBUFFER: case GL_STEREO: s->set(B, 0); return true;

    // --- current values (table 6.5) ---
    case GL_CURRENT_COLOR: s->setVec(C, &ff_.currentColor()[0], 4); return true;
    case GL_CURRENT_SECONDARY_COLOR: s->setVec(C, &ff_.currentSecondaryColor()[0], 4); return true;
    case GL_CURRENT_NORMAL: s->setVec(C, &ff_.currentNormal()[0], 3); return true;
    case GL_CURRENT_TEXTURE_COORDS: s->setVec(F, &unit.currentTexCoord[0], 4); return true;
    case GL_CURRENT_FOG_COORD: s->set(F, ff_.currentFogCoord()); return true;
    case GL_CURRENT_INDEX: s->set(F, currentIndex_); return true;
    case GL_EDGE_FLAG: s->set(B, edgeFlag_); return true;
    case GL_CURRENT_RASTER_POSITION: s->setVec(F, rasterPos_.window.data(), 4); return true;
    case GL_CURRENT_RASTER_POSITION_VALID: s->set(B, rasterPos_.valid); return true;
    case GL_CURRENT_RASTER_DISTANCE: s->set(F, rasterPos_.distance); return true;
    case GL_CURRENT_RASTER_COLOR: s->setVec(C, rasterPos_.color.data(), 4); return true;
    case GL_CURRENT_RASTER_SECONDARY_COLOR: s->setVec(C, rasterPos_.secondaryColor.data(), 4); return true;
    case GL_CURRENT_RASTER_TEXTURE_COORDS:
      s->setVec(F, rasterPos_.texCoord[size_t(ff_.activeTexture())].data(), 4);
      return true;
    case GL_CURRENT_RASTER_INDEX: s->set(F, 1); return true;

    // --- pixel transfer (table 6.28) ---
    case GL_RED_SCALE: s->set(F, transfer_.scale[0]); return true;
    case GL_GREEN_SCALE: s->set(F, transfer_.scale[1]); return true;
    case GL_BLUE_SCALE: s->set(F, transfer_.scale[2]); return true;
    case GL_ALPHA_SCALE: s->set(F, transfer_.scale[3]); return true;
    case GL_RED_BIAS: s->set(F, transfer_.bias[0]); return true;
    case GL_GREEN_BIAS: s->set(F, transfer_.bias[1]); return true;
    case GL_BLUE_BIAS: s->set(F, transfer_.bias[2]); return true;
    case GL_ALPHA_BIAS: s->set(F, transfer_.bias[3]); return true;
    case GL_DEPTH_SCALE: s->set(F, transfer_.depthScale); return true;
    case GL_DEPTH_BIAS: s->set(F, transfer_.depthBias); return true;
    case GL_INDEX_SHIFT: s->set(I, transfer_.indexShift); return true;
    case GL_INDEX_OFFSET: s->set(I, transfer_.indexOffset); return true;
    case GL_MAP_COLOR: s->set(B, transfer_.mapColor); return true;
    case GL_MAP_STENCIL: s->set(B, transfer_.mapStencil); return true;
    case GL_MAX_PIXEL_MAP_TABLE: s->set(I, PixelMaps::kMaxSize); return true;
    case GL_PIXEL_MAP_I_TO_I_SIZE: case GL_PIXEL_MAP_S_TO_S_SIZE: case GL_PIXEL_MAP_I_TO_R_SIZE:
    case GL_PIXEL_MAP_I_TO_G_SIZE: case GL_PIXEL_MAP_I_TO_B_SIZE: case GL_PIXEL_MAP_I_TO_A_SIZE:
    case GL_PIXEL_MAP_R_TO_R_SIZE: case GL_PIXEL_MAP_G_TO_G_SIZE: case GL_PIXEL_MAP_B_TO_B_SIZE:
    case GL_PIXEL_MAP_A_TO_A_SIZE:
      s->set(I, pixelMaps_.maps[size_t(pname - GL_PIXEL_MAP_I_TO_I_SIZE)].size());
      return true;
    case GL_MAX_EVAL_ORDER: s->set(I, kMaxEvalOrder); return true;
    case GL_MAP1_GRID_DOMAIN: s->set(F, grid1_.u1, grid1_.u2); return true;
    case GL_MAP1_GRID_SEGMENTS: s->set(I, grid1_.un); return true;
    case GL_MAP2_GRID_DOMAIN: s->set(F, grid2_.u1, grid2_.u2, grid2_.v1, grid2_.v2); return true;
    case GL_MAP2_GRID_SEGMENTS: s->set(I, grid2_.un, grid2_.vn); return true;
    case GL_ZOOM_X: s->set(F, transfer_.zoomX); return true;
    case GL_ZOOM_Y: s->set(F, transfer_.zoomY); return true;

    // --- vertex arrays (tables 6.6-6.9) ---
    case GL_CLIENT_ACTIVE_TEXTURE: s->set(I, GL_TEXTURE0 + clientActiveTexture_); return true;
    case GL_VERTEX_ARRAY_SIZE: arrayState(vertexArray_, 0); return true;
    case GL_VERTEX_ARRAY_TYPE: arrayState(vertexArray_, 1); return true;
    case GL_VERTEX_ARRAY_STRIDE: arrayState(vertexArray_, 2); return true;
    case GL_VERTEX_ARRAY_BUFFER_BINDING: arrayState(vertexArray_, 3); return true;
    case GL_NORMAL_ARRAY_TYPE: arrayState(normalArray_, 1); return true;
    case GL_NORMAL_ARRAY_STRIDE: arrayState(normalArray_, 2); return true;
    case GL_NORMAL_ARRAY_BUFFER_BINDING: arrayState(normalArray_, 3); return true;
    case GL_COLOR_ARRAY_SIZE: arrayState(colorArray_, 0); return true;
    case GL_COLOR_ARRAY_TYPE: arrayState(colorArray_, 1); return true;
    case GL_COLOR_ARRAY_STRIDE: arrayState(colorArray_, 2); return true;
    case GL_COLOR_ARRAY_BUFFER_BINDING: arrayState(colorArray_, 3); return true;
    case GL_SECONDARY_COLOR_ARRAY_SIZE: arrayState(secondaryColorArray_, 0); return true;
    case GL_SECONDARY_COLOR_ARRAY_TYPE: arrayState(secondaryColorArray_, 1); return true;
    case GL_SECONDARY_COLOR_ARRAY_STRIDE: arrayState(secondaryColorArray_, 2); return true;
    case GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING: arrayState(secondaryColorArray_, 3); return true;
    case GL_FOG_COORD_ARRAY_TYPE: arrayState(fogCoordArray_, 1); return true;
    case GL_FOG_COORD_ARRAY_STRIDE: arrayState(fogCoordArray_, 2); return true;
    case GL_FOG_COORD_ARRAY_BUFFER_BINDING: arrayState(fogCoordArray_, 3); return true;
    case GL_EDGE_FLAG_ARRAY_STRIDE: arrayState(edgeFlagArray_, 2); return true;
    case GL_EDGE_FLAG_ARRAY_BUFFER_BINDING: arrayState(edgeFlagArray_, 3); return true;
    case GL_INDEX_ARRAY_TYPE: arrayState(indexArray_, 1); return true;
    case GL_INDEX_ARRAY_STRIDE: arrayState(indexArray_, 2); return true;
    case GL_INDEX_ARRAY_BUFFER_BINDING: arrayState(indexArray_, 3); return true;
    case GL_TEXTURE_COORD_ARRAY_SIZE: arrayState(texCoordArrays_[size_t(clientActiveTexture_)], 0); return true;
    case GL_TEXTURE_COORD_ARRAY_TYPE: arrayState(texCoordArrays_[size_t(clientActiveTexture_)], 1); return true;
    case GL_TEXTURE_COORD_ARRAY_STRIDE: arrayState(texCoordArrays_[size_t(clientActiveTexture_)], 2); return true;
    case GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING:
      arrayState(texCoordArrays_[size_t(clientActiveTexture_)], 3);
      return true;
    case GL_ARRAY_BUFFER_BINDING: s->set(I, publicBufferName(arrayBuffer_)); return true;
    case GL_ELEMENT_ARRAY_BUFFER_BINDING: s->set(I, publicBufferName(elementBuffer_)); return true;
    case GL_PIXEL_PACK_BUFFER_BINDING: s->set(I, publicBufferName(pixelPackBuffer_)); return true;
    case GL_PIXEL_UNPACK_BUFFER_BINDING: s->set(I, publicBufferName(pixelUnpackBuffer_)); return true;

    // --- transformation (table 6.10) ---
    case GL_MODELVIEW_MATRIX: s->setMatrix(ff_.modelView(), false); return true;
    case GL_PROJECTION_MATRIX: s->setMatrix(ff_.projection(), false); return true;
    case GL_TEXTURE_MATRIX: s->setMatrix(ff_.textureMatrix(ff_.activeTexture()), false); return true;
    case GL_TRANSPOSE_MODELVIEW_MATRIX: s->setMatrix(ff_.modelView(), true); return true;
    case GL_TRANSPOSE_PROJECTION_MATRIX: s->setMatrix(ff_.projection(), true); return true;
    case GL_TRANSPOSE_TEXTURE_MATRIX: s->setMatrix(ff_.textureMatrix(ff_.activeTexture()), true); return true;
    case GL_MODELVIEW_STACK_DEPTH: s->set(I, ff_.stack(GL_MODELVIEW).depth()); return true;
    case GL_PROJECTION_STACK_DEPTH: s->set(I, ff_.stack(GL_PROJECTION).depth()); return true;
    case GL_TEXTURE_STACK_DEPTH: s->set(I, ff_.stack(GL_TEXTURE, ff_.activeTexture()).depth()); return true;
    case GL_MATRIX_MODE: s->set(I, ff_.matrixMode()); return true;
    case GL_VIEWPORT:
      s->set(I, draw_.viewport.x, draw_.viewport.y, draw_.viewport.width, draw_.viewport.height);
      return true;
    case GL_DEPTH_RANGE: s->set(C, draw_.depthNear, draw_.depthFar); return true;

    // --- colouring and lighting (tables 6.11-6.13) ---
    case GL_SHADE_MODEL: s->set(I, ff_.shadeModel()); return true;
    case GL_COLOR_MATERIAL_FACE: s->set(I, ff_.colorMaterialFace()); return true;
    case GL_COLOR_MATERIAL_PARAMETER: s->set(I, ff_.colorMaterialMode()); return true;
    case GL_LIGHT_MODEL_AMBIENT: s->setVec(C, &ff_.lightModel().ambient[0], 4); return true;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: s->set(B, ff_.lightModel().localViewer); return true;
    case GL_LIGHT_MODEL_TWO_SIDE: s->set(B, ff_.lightModel().twoSide); return true;
    case GL_LIGHT_MODEL_COLOR_CONTROL: s->set(I, ff_.lightModel().colorControl); return true;
    case GL_FOG_COLOR: s->setVec(C, &ff_.fog().color[0], 4); return true;
    case GL_FOG_INDEX: s->set(F, ff_.fog().index); return true;
    case GL_FOG_DENSITY: s->set(F, ff_.fog().density); return true;
    case GL_FOG_START: s->set(F, ff_.fog().start); return true;
    case GL_FOG_END: s->set(F, ff_.fog().end); return true;
    case GL_FOG_MODE: s->set(I, ff_.fog().mode); return true;
    case GL_FOG_COORD_SRC: s->set(I, ff_.fog().coordSource); return true;

    // --- rasterization (tables 6.14-6.16) ---
    case GL_POINT_SIZE: s->set(F, draw_.pointSize); return true;
    case GL_POINT_SIZE_MIN: s->set(F, ff_.point().sizeMin); return true;
    case GL_POINT_SIZE_MAX: s->set(F, ff_.point().sizeMax); return true;
    case GL_POINT_FADE_THRESHOLD_SIZE: s->set(F, ff_.point().fadeThreshold); return true;
    case GL_POINT_DISTANCE_ATTENUATION: s->setVec(F, &ff_.point().distanceAttenuation[0], 3); return true;
    case GL_POINT_SPRITE_COORD_ORIGIN: s->set(I, ff_.point().spriteCoordOrigin); return true;
    case GL_LINE_WIDTH: s->set(F, draw_.lineWidth); return true;
    case GL_CULL_FACE_MODE: s->set(I, GLenum(draw_.cullFace)); return true;
    case GL_FRONT_FACE: s->set(I, GLenum(draw_.frontFace)); return true;
    case GL_POLYGON_MODE: s->set(I, GLenum(draw_.polygonModeFront), GLenum(draw_.polygonModeBack)); return true;
    case GL_POLYGON_OFFSET_FACTOR: s->set(F, draw_.offsetFactor); return true;
    case GL_SAMPLE_COVERAGE_VALUE: s->set(F, draw_.sampleCoverageValue); return true;
    case GL_SAMPLE_COVERAGE_INVERT: s->set(B, draw_.sampleCoverageInvert ? 1 : 0); return true;
    case GL_POLYGON_OFFSET_UNITS: s->set(F, draw_.offsetUnits); return true;

    // --- texturing (tables 6.17-6.22) ---
    case GL_ACTIVE_TEXTURE: s->set(I, GL_TEXTURE0 + activeUnit_); return true;
    case GL_TEXTURE_BINDING_1D: s->set(I, publicTextureName(units_[size_t(activeUnit_)].tex1D)); return true;
    case GL_TEXTURE_BINDING_2D: s->set(I, publicTextureName(units_[size_t(activeUnit_)].tex2D)); return true;
    case GL_TEXTURE_BINDING_3D: s->set(I, publicTextureName(units_[size_t(activeUnit_)].tex3D)); return true;
    case GL_TEXTURE_BINDING_CUBE_MAP: s->set(I, publicTextureName(units_[size_t(activeUnit_)].texCube)); return true;

    // --- pixel operations (tables 6.23-6.25) ---
    case GL_SCISSOR_BOX:
      s->set(I, draw_.scissor.x, draw_.scissor.y, draw_.scissor.width, draw_.scissor.height);
      return true;
    case GL_ALPHA_TEST_FUNC: s->set(I, ff_.alphaFunc()); return true;
    case GL_ALPHA_TEST_REF: s->set(C, ff_.alphaRef()); return true;
    case GL_STENCIL_FUNC: s->set(I, GLenum(sf.func)); return true;
    case GL_STENCIL_VALUE_MASK: s->set(I, sf.valueMask); return true;
    case GL_STENCIL_REF: s->set(I, sf.ref); return true;
    case GL_STENCIL_FAIL: s->set(I, GLenum(sf.sfail)); return true;
    case GL_STENCIL_PASS_DEPTH_FAIL: s->set(I, GLenum(sf.dpfail)); return true;
    case GL_STENCIL_PASS_DEPTH_PASS: s->set(I, GLenum(sf.dppass)); return true;
    case GL_STENCIL_BACK_FUNC: s->set(I, GLenum(sb.func)); return true;
    case GL_STENCIL_BACK_VALUE_MASK: s->set(I, sb.valueMask); return true;
    case GL_STENCIL_BACK_REF: s->set(I, sb.ref); return true;
    case GL_STENCIL_BACK_FAIL: s->set(I, GLenum(sb.sfail)); return true;
    case GL_STENCIL_BACK_PASS_DEPTH_FAIL: s->set(I, GLenum(sb.dpfail)); return true;
    case GL_STENCIL_BACK_PASS_DEPTH_PASS: s->set(I, GLenum(sb.dppass)); return true;
    case GL_DEPTH_FUNC: s->set(I, GLenum(draw_.depthFunc)); return true;
    case GL_BLEND_SRC_RGB: s->set(I, GLenum(draw_.blend.srcRGB)); return true;
    case GL_BLEND_DST_RGB: s->set(I, GLenum(draw_.blend.dstRGB)); return true;
    case GL_BLEND_SRC_ALPHA: s->set(I, GLenum(draw_.blend.srcAlpha)); return true;
    case GL_BLEND_DST_ALPHA: s->set(I, GLenum(draw_.blend.dstAlpha)); return true;
    case GL_BLEND_EQUATION_RGB: s->set(I, GLenum(draw_.blend.eqRGB)); return true;
    case GL_BLEND_EQUATION_ALPHA: s->set(I, GLenum(draw_.blend.eqAlpha)); return true;
    case GL_BLEND_COLOR: s->setVec(C, draw_.blendColor.data(), 4); return true;
    case GL_LOGIC_OP_MODE: s->set(I, GLenum(draw_.logicOp)); return true;

    // --- framebuffer control (table 6.26) ---
    case GL_COLOR_WRITEMASK: {
      const auto& m = draw_.colorMask[0];
      s->set(B, m[0], m[1], m[2], m[3]);
      return true;
    }
    case GL_DEPTH_WRITEMASK: s->set(B, draw_.depthWrite); return true;
    case GL_STENCIL_WRITEMASK: s->set(I, sf.writeMask); return true;
    case GL_STENCIL_BACK_WRITEMASK: s->set(I, sb.writeMask); return true;
    case GL_COLOR_CLEAR_VALUE: s->setVec(C, clearColor_.data(), 4); return true;
    case GL_DEPTH_CLEAR_VALUE: s->set(C, clearDepth_); return true;
    case GL_STENCIL_CLEAR_VALUE: s->set(I, clearStencil_); return true;
    case GL_INDEX_CLEAR_VALUE: s->set(F, clearIndex_); return true;
    case GL_INDEX_WRITEMASK: s->set(I, int32_t(indexMask_)); return true;
    case GL_DRAW_BUFFER: case GL_DRAW_BUFFER0:
      s->set(I, drawFbo_ ? framebuffers_[drawFbo_].drawBuffers[0] : drawBuffer_);
      return true;
    case GL_DRAW_BUFFER1: case GL_DRAW_BUFFER2: case GL_DRAW_BUFFER3: case GL_DRAW_BUFFER4:
    case GL_DRAW_BUFFER5: case GL_DRAW_BUFFER6: case GL_DRAW_BUFFER7:
      s->set(I, drawFbo_ ? framebuffers_[drawFbo_].drawBuffers[size_t(pname - GL_DRAW_BUFFER0)] : GL_NONE);
      return true;
    case GL_READ_BUFFER: s->set(I, readFbo_ ? framebuffers_[readFbo_].readBuffer : readBuffer_); return true;

    // --- framebuffer objects (GL_ARB_framebuffer_object) ---
    case GL_DRAW_FRAMEBUFFER_BINDING: s->set(I, drawFbo_); return true;
    case GL_READ_FRAMEBUFFER_BINDING: s->set(I, readFbo_); return true;
    case GL_RENDERBUFFER_BINDING: s->set(I, publicRenderbufferName(renderbuffer_)); return true;
    case GL_MAX_RENDERBUFFER_SIZE: s->set(I, kMaxRenderbufferSize); return true;
    case GL_MAX_COLOR_ATTACHMENTS: s->set(I, raster::kMaxColorAttachments); return true;
    case GL_MAX_SAMPLES: s->set(I, raster::kMaxSamples); return true;

    // --- pixel store (table 6.27) ---
    case GL_UNPACK_SWAP_BYTES: s->set(B, unpack_.swapBytes); return true;
    case GL_UNPACK_LSB_FIRST: s->set(B, unpack_.lsbFirst); return true;
    case GL_UNPACK_ROW_LENGTH: s->set(I, unpack_.rowLength); return true;
    case GL_UNPACK_SKIP_ROWS: s->set(I, unpack_.skipRows); return true;
    case GL_UNPACK_SKIP_PIXELS: s->set(I, unpack_.skipPixels); return true;
    case GL_UNPACK_SKIP_IMAGES: s->set(I, unpack_.skipImages); return true;
    case GL_UNPACK_IMAGE_HEIGHT: s->set(I, unpack_.imageHeight); return true;
    case GL_UNPACK_ALIGNMENT: s->set(I, unpack_.alignment); return true;
    case GL_PACK_SWAP_BYTES: s->set(B, pack_.swapBytes); return true;
    case GL_PACK_LSB_FIRST: s->set(B, pack_.lsbFirst); return true;
    case GL_PACK_ROW_LENGTH: s->set(I, pack_.rowLength); return true;
    case GL_PACK_SKIP_ROWS: s->set(I, pack_.skipRows); return true;
    case GL_PACK_SKIP_PIXELS: s->set(I, pack_.skipPixels); return true;
    case GL_PACK_SKIP_IMAGES: s->set(I, pack_.skipImages); return true;
    case GL_PACK_IMAGE_HEIGHT: s->set(I, pack_.imageHeight); return true;
    case GL_PACK_ALIGNMENT: s->set(I, pack_.alignment); return true;

    // --- hints (table 6.49) ---
    case GL_PERSPECTIVE_CORRECTION_HINT: s->set(I, hints_[0]); return true;
    case GL_POINT_SMOOTH_HINT: s->set(I, hints_[1]); return true;
    case GL_LINE_SMOOTH_HINT: s->set(I, hints_[2]); return true;
    case GL_POLYGON_SMOOTH_HINT: s->set(I, hints_[3]); return true;
    case GL_FOG_HINT: s->set(I, hints_[4]); return true;
    case GL_GENERATE_MIPMAP_HINT: s->set(I, hints_[5]); return true;
    case GL_FRAGMENT_SHADER_DERIVATIVE_HINT: s->set(I, hints_[6]); return true;
    case GL_TEXTURE_COMPRESSION_HINT: s->set(I, hints_[7]); return true;

    // --- programs, lists, stacks (tables 6.29, 6.37, 6.53) ---
    case GL_CURRENT_PROGRAM: s->set(I, current_); return true;
    case GL_LIST_BASE: s->set(I, listBase_); return true;
    case GL_LINE_STIPPLE_PATTERN: s->set(I, draw_.lineStipplePattern); return true;
    case GL_LINE_STIPPLE_REPEAT: s->set(I, draw_.lineStippleFactor); return true;
    case GL_RENDER_MODE: s->set(I, renderMode_); return true;
    case GL_NAME_STACK_DEPTH: s->set(I, select_.names.size()); return true;
    case GL_MAX_NAME_STACK_DEPTH: s->set(I, kMaxNameStackDepth); return true;
    case GL_SELECTION_BUFFER_SIZE: s->set(I, select_.size); return true;
    case GL_FEEDBACK_BUFFER_SIZE: s->set(I, feedback_.size); return true;
    case GL_FEEDBACK_BUFFER_TYPE: s->set(I, feedback_.type); return true;
    case GL_LIST_INDEX: s->set(I, compiling_ ? compilingName_ : 0); return true;
    case GL_LIST_MODE: s->set(I, compiling_ ? compileMode_ : 0); return true;
    case GL_ATTRIB_STACK_DEPTH: s->set(I, attribStack_.size()); return true;
    case GL_CLIENT_ATTRIB_STACK_DEPTH: s->set(I, clientAttribStack_.size()); return true;
    default: break;
  }
  // Every capability is also a boolean state variable.
  bool on = false;
  if (capability(pname, &on)) {
    s->set(B, on);
    return true;
  }
  return false;
}

template <class T>
void Context::getState(GLenum pname, T* data) {
  VGPU_NOT_IN_BEGIN();
  StateValue s;
  if (!stateValue(pname, &s)) return record(GL_INVALID_ENUM);
  if (data) emit(s, data);
}

void Context::GetBooleanv(GLenum pname, GLboolean* data) { getState(pname, data); }
void Context::GetIntegerv(GLenum pname, GLint* data) { getState(pname, data); }
void Context::GetFloatv(GLenum pname, GLfloat* data) { getState(pname, data); }
void Context::GetDoublev(GLenum pname, GLdouble* data) { getState(pname, data); }

void Context::GetPointerv(GLenum pname, void** data) {
  VGPU_NOT_IN_BEGIN();
  if (!data) return record(GL_INVALID_VALUE);
  const AttribArray* a = nullptr;
  switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: a = &vertexArray_; break;
    case GL_NORMAL_ARRAY_POINTER: a = &normalArray_; break;
    case GL_COLOR_ARRAY_POINTER: a = &colorArray_; break;
    case GL_SECONDARY_COLOR_ARRAY_POINTER: a = &secondaryColorArray_; break;
    case GL_FOG_COORD_ARRAY_POINTER: a = &fogCoordArray_; break;
    case GL_EDGE_FLAG_ARRAY_POINTER: a = &edgeFlagArray_; break;
    case GL_INDEX_ARRAY_POINTER: a = &indexArray_; break;
    case GL_SELECTION_BUFFER_POINTER: *data = select_.buffer; return;
    case GL_FEEDBACK_BUFFER_POINTER: *data = feedback_.buffer; return;
    case GL_TEXTURE_COORD_ARRAY_POINTER: a = &texCoordArrays_[size_t(clientActiveTexture_)]; break;
    default: return record(GL_INVALID_ENUM);
  }
  *data = const_cast<void*>(a->pointer);
}

// --- lights and materials (table 6.12-6.13) ----------------------------------------

namespace {

bool lightValue(const builtins::GLState& ff, GLenum light, GLenum pname, StateValue* s) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + builtins::kMaxLights) return false;
  const builtins::Light& l = ff.light(int(light - GL_LIGHT0));
  switch (pname) {
    case GL_AMBIENT: s->setVec(Kind::Color, &l.ambient[0], 4); return true;
    case GL_DIFFUSE: s->setVec(Kind::Color, &l.diffuse[0], 4); return true;
    case GL_SPECULAR: s->setVec(Kind::Color, &l.specular[0], 4); return true;
    case GL_POSITION: s->setVec(Kind::Float, &l.position[0], 4); return true;
    case GL_SPOT_DIRECTION: s->setVec(Kind::Float, &l.spotDirection[0], 3); return true;
    case GL_SPOT_EXPONENT: s->set(Kind::Float, l.spotExponent); return true;
    case GL_SPOT_CUTOFF: s->set(Kind::Float, l.spotCutoff); return true;
    case GL_CONSTANT_ATTENUATION: s->set(Kind::Float, l.constantAttenuation); return true;
    case GL_LINEAR_ATTENUATION: s->set(Kind::Float, l.linearAttenuation); return true;
    case GL_QUADRATIC_ATTENUATION: s->set(Kind::Float, l.quadraticAttenuation); return true;
    default: return false;
  }
}

bool materialValue(const builtins::GLState& ff, GLenum face, GLenum pname, StateValue* s) {
  if (face != GL_FRONT && face != GL_BACK) return false;
  const builtins::Material& m = ff.material(face == GL_BACK ? 1 : 0);
  switch (pname) {
    case GL_AMBIENT: s->setVec(Kind::Color, &m.ambient[0], 4); return true;
    case GL_DIFFUSE: s->setVec(Kind::Color, &m.diffuse[0], 4); return true;
    case GL_SPECULAR: s->setVec(Kind::Color, &m.specular[0], 4); return true;
    case GL_EMISSION: s->setVec(Kind::Color, &m.emission[0], 4); return true;
    case GL_SHININESS: s->set(Kind::Float, m.shininess); return true;
    case GL_COLOR_INDEXES: s->set(Kind::Float, 0, 1, 1); return true;
    default: return false;
  }
}

bool texEnvValue(const builtins::TextureUnit& u, GLenum target, GLenum pname, StateValue* s) {
  const builtins::TexEnv& e = u.env;
  if (target == GL_TEXTURE_FILTER_CONTROL) {
    if (pname != GL_TEXTURE_LOD_BIAS) return false;
    s->set(Kind::Float, e.lodBias);
    return true;
  }
  if (target == GL_POINT_SPRITE) {
    if (pname != GL_COORD_REPLACE) return false;
    s->set(Kind::Bool, e.coordReplace);
    return true;
  }
  if (target != GL_TEXTURE_ENV) return false;
  switch (pname) {
    case GL_TEXTURE_ENV_MODE: s->set(Kind::Int, e.mode); return true;
    case GL_TEXTURE_ENV_COLOR: s->setVec(Kind::Color, &e.color[0], 4); return true;
    case GL_COMBINE_RGB: s->set(Kind::Int, e.combineRgb); return true;
    case GL_COMBINE_ALPHA: s->set(Kind::Int, e.combineAlpha); return true;
    case GL_SRC0_RGB: case GL_SRC1_RGB: case GL_SRC2_RGB: s->set(Kind::Int, e.srcRgb[pname - GL_SRC0_RGB]); return true;
    case GL_SRC0_ALPHA: case GL_SRC1_ALPHA: case GL_SRC2_ALPHA:
      s->set(Kind::Int, e.srcAlpha[pname - GL_SRC0_ALPHA]);
      return true;
    case GL_OPERAND0_RGB: case GL_OPERAND1_RGB: case GL_OPERAND2_RGB:
      s->set(Kind::Int, e.operandRgb[pname - GL_OPERAND0_RGB]);
      return true;
    case GL_OPERAND0_ALPHA: case GL_OPERAND1_ALPHA: case GL_OPERAND2_ALPHA:
      s->set(Kind::Int, e.operandAlpha[pname - GL_OPERAND0_ALPHA]);
      return true;
    case GL_RGB_SCALE: s->set(Kind::Float, e.rgbScale); return true;
    case GL_ALPHA_SCALE: s->set(Kind::Float, e.alphaScale); return true;
    default: return false;
  }
}

bool texGenValue(const builtins::TextureUnit& u, GLenum coord, GLenum pname, StateValue* s) {
  if (coord < GL_S || coord > GL_Q) return false;
  const builtins::TexGen& g = u.gen[coord - GL_S];
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: s->set(Kind::Int, g.mode); return true;
    case GL_OBJECT_PLANE: s->setVec(Kind::Float, &g.objectPlane[0], 4); return true;
    case GL_EYE_PLANE: s->setVec(Kind::Float, &g.eyePlane[0], 4); return true;
    default: return false;
  }
}

}  // namespace

#define VGPU_OBJECT_QUERY(Name, Type, lookup)          \
  void Context::Name(GLenum a, GLenum pname, Type* data) { \
    VGPU_NOT_IN_BEGIN();                               \
    StateValue s;                                      \
    if (!(lookup)) return record(GL_INVALID_ENUM);     \
    if (data) emit(s, data);                           \
  }

VGPU_OBJECT_QUERY(GetLightfv, GLfloat, lightValue(ff_, a, pname, &s))
VGPU_OBJECT_QUERY(GetLightiv, GLint, lightValue(ff_, a, pname, &s))
VGPU_OBJECT_QUERY(GetMaterialfv, GLfloat, materialValue(ff_, a, pname, &s))
VGPU_OBJECT_QUERY(GetMaterialiv, GLint, materialValue(ff_, a, pname, &s))
VGPU_OBJECT_QUERY(GetTexEnvfv, GLfloat, texEnvValue(ff_.unit(ff_.activeTexture()), a, pname, &s))
VGPU_OBJECT_QUERY(GetTexEnviv, GLint, texEnvValue(ff_.unit(ff_.activeTexture()), a, pname, &s))
VGPU_OBJECT_QUERY(GetTexGendv, GLdouble, texGenValue(ff_.unit(ff_.activeTexture()), a, pname, &s))
VGPU_OBJECT_QUERY(GetTexGenfv, GLfloat, texGenValue(ff_.unit(ff_.activeTexture()), a, pname, &s))
VGPU_OBJECT_QUERY(GetTexGeniv, GLint, texGenValue(ff_.unit(ff_.activeTexture()), a, pname, &s))
#undef VGPU_OBJECT_QUERY

void Context::GetClipPlane(GLenum plane, GLdouble* equation) {
  VGPU_NOT_IN_BEGIN();
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + builtins::kMaxClipPlanes) return record(GL_INVALID_ENUM);
  if (!equation) return record(GL_INVALID_VALUE);
  const glm::vec4& p = ff_.clipPlane(int(plane - GL_CLIP_PLANE0)).eyePlane;
  for (int i = 0; i < 4; ++i) equation[i] = double(p[i]);
}

// --- textures (tables 6.18-6.20) -----------------------------------------------------

namespace {

bool texParameterValue(const builtins::Texture& t, GLenum pname, StateValue* s) {
  const builtins::SamplerState& p = t.sampler();
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER: s->set(Kind::Int, p.minFilter); return true;
    case GL_TEXTURE_MAG_FILTER: s->set(Kind::Int, p.magFilter); return true;
    case GL_TEXTURE_WRAP_S: s->set(Kind::Int, p.wrapS); return true;
    case GL_TEXTURE_WRAP_T: s->set(Kind::Int, p.wrapT); return true;
    case GL_TEXTURE_WRAP_R: s->set(Kind::Int, p.wrapR); return true;
    case GL_TEXTURE_BORDER_COLOR: s->setVec(Kind::Color, &p.borderColor[0], 4); return true;
    case GL_TEXTURE_MIN_LOD: s->set(Kind::Float, p.minLod); return true;
    case GL_TEXTURE_MAX_LOD: s->set(Kind::Float, p.maxLod); return true;
    case GL_TEXTURE_LOD_BIAS: s->set(Kind::Float, p.lodBias); return true;
    case GL_TEXTURE_BASE_LEVEL: s->set(Kind::Int, p.baseLevel); return true;
    case GL_TEXTURE_MAX_LEVEL: s->set(Kind::Int, p.maxLevel); return true;
    case GL_TEXTURE_COMPARE_MODE: s->set(Kind::Int, p.compareMode); return true;
    case GL_TEXTURE_COMPARE_FUNC: s->set(Kind::Int, p.compareFunc); return true;
    case GL_DEPTH_TEXTURE_MODE: s->set(Kind::Int, p.depthMode); return true;
    case GL_GENERATE_MIPMAP: s->set(Kind::Bool, p.generateMipmap); return true;
    case GL_TEXTURE_PRIORITY: s->set(Kind::Float, 1); return true;
    case GL_TEXTURE_RESIDENT: s->set(Kind::Bool, 1); return true;
    default: return false;
  }
}

// Component sizes of a texture level for GL_TEXTURE_{RED..DEPTH}_SIZE.
int componentBits(const builtins::InternalFormat& f, GLenum pname) {
  const GLenum b = f.base;
  bool has = false;
  switch (pname) {
    case GL_TEXTURE_RED_SIZE: case GL_TEXTURE_GREEN_SIZE: case GL_TEXTURE_BLUE_SIZE:
      has = b == GL_RGB || b == GL_RGBA || (b == GL_RG && pname != GL_TEXTURE_BLUE_SIZE) ||
            (b == GL_RED && pname == GL_TEXTURE_RED_SIZE);
      break;
    case GL_TEXTURE_ALPHA_SIZE: has = b == GL_RGBA || b == GL_ALPHA || b == GL_LUMINANCE_ALPHA; break;
    case GL_TEXTURE_LUMINANCE_SIZE: has = b == GL_LUMINANCE || b == GL_LUMINANCE_ALPHA; break;
    case GL_TEXTURE_INTENSITY_SIZE: has = b == GL_INTENSITY; break;
    case GL_TEXTURE_DEPTH_SIZE: has = b == GL_DEPTH_COMPONENT; break;
    default: break;
  }
  return has ? f.bits : 0;
}

}  // namespace

template <class T>
void Context::getTexParameter(GLenum target, GLenum pname, T* data) {
  VGPU_NOT_IN_BEGIN();
  builtins::Texture* t = textureFor(target);
  if (!t || target != t->target()) return record(GL_INVALID_ENUM);
  StateValue s;
  if (!texParameterValue(*t, pname, &s)) return record(GL_INVALID_ENUM);
  if (data) emit(s, data);
}

void Context::GetTexParameterfv(GLenum target, GLenum pname, GLfloat* data) { getTexParameter(target, pname, data); }
void Context::GetTexParameteriv(GLenum target, GLenum pname, GLint* data) { getTexParameter(target, pname, data); }

void Context::GetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* data) {
  VGPU_NOT_IN_BEGIN();
  if (isProxyTarget(target)) {
    if (level < 0 || level >= builtins::kMaxTextureLevels) return record(GL_INVALID_VALUE);
    const ProxyLevel& p = proxies_[target][size_t(level)];
    const bool defined = p.width > 0;
    GLint v = 0;
    switch (pname) {
      case GL_TEXTURE_WIDTH: v = p.width; break;
      case GL_TEXTURE_HEIGHT: v = p.height; break;
      case GL_TEXTURE_DEPTH: v = p.depth; break;
      case GL_TEXTURE_BORDER: case GL_TEXTURE_COMPRESSED: v = 0; break;
      case GL_TEXTURE_INTERNAL_FORMAT: v = GLint(p.internalFormat); break;
      case GL_TEXTURE_RED_SIZE: case GL_TEXTURE_GREEN_SIZE: case GL_TEXTURE_BLUE_SIZE: case GL_TEXTURE_ALPHA_SIZE:
      case GL_TEXTURE_LUMINANCE_SIZE: case GL_TEXTURE_INTENSITY_SIZE: case GL_TEXTURE_DEPTH_SIZE:
        v = defined ? componentBits(p.format, pname) : 0;
        break;
      default: return record(GL_INVALID_ENUM);
    }
    if (data) *data = v;
    return;
  }
  bool face = false;
  builtins::Texture* t = textureFor(target, &face);
  if (!t || (t->target() == GL_TEXTURE_CUBE_MAP && !face)) return record(GL_INVALID_ENUM);
  if (level < 0 || level >= builtins::kMaxTextureLevels) return record(GL_INVALID_VALUE);
  const int f = face ? int(target - GL_TEXTURE_CUBE_MAP_POSITIVE_X) : 0;
  const builtins::TextureLevel& lv = t->level(f, level);
  GLint v = 0;
  switch (pname) {
    case GL_TEXTURE_WIDTH: v = lv.width; break;
    case GL_TEXTURE_HEIGHT: v = lv.defined() ? lv.height : 0; break;
    case GL_TEXTURE_DEPTH: v = lv.defined() ? lv.depth : 0; break;
    case GL_TEXTURE_BORDER: v = 0; break;  // borders are stripped when the image is specified
    case GL_TEXTURE_INTERNAL_FORMAT:
      v = !lv.defined() ? 1 : lv.reportedFormat ? lv.reportedFormat : GLint(lv.format.sized);
      break;
    case GL_TEXTURE_COMPRESSED: v = 0; break;
    case GL_TEXTURE_COMPRESSED_IMAGE_SIZE: return record(GL_INVALID_OPERATION);
    case GL_TEXTURE_RED_SIZE: case GL_TEXTURE_GREEN_SIZE: case GL_TEXTURE_BLUE_SIZE: case GL_TEXTURE_ALPHA_SIZE:
    case GL_TEXTURE_LUMINANCE_SIZE: case GL_TEXTURE_INTENSITY_SIZE: case GL_TEXTURE_DEPTH_SIZE:
      v = lv.defined() ? componentBits(lv.format, pname) : 0;
      break;
    default: return record(GL_INVALID_ENUM);
  }
  if (data) *data = v;
}

void Context::GetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat* data) {
  GLint v = 0;
  const GLenum before = error_;
  GetTexLevelParameteriv(target, level, pname, &v);
  if (error_ != before && !before) return;
  if (data) *data = GLfloat(v);
}

// --- generic vertex attributes (table 6.8) --------------------------------------------

void Context::GetVertexAttribdv(GLuint index, GLenum pname, GLdouble* data) {
  VGPU_NOT_IN_BEGIN();
  if (index >= generic_.size()) return record(GL_INVALID_VALUE);
  const AttribArray& a = generic_[index];
  StateValue s;
  switch (pname) {
    case GL_VERTEX_ATTRIB_ARRAY_ENABLED: s.set(Kind::Bool, a.enabled); break;
    case GL_VERTEX_ATTRIB_ARRAY_SIZE: s.set(Kind::Int, a.size); break;
    case GL_VERTEX_ATTRIB_ARRAY_STRIDE: s.set(Kind::Int, a.stride); break;
    case GL_VERTEX_ATTRIB_ARRAY_TYPE: s.set(Kind::Int, a.type); break;
    case GL_VERTEX_ATTRIB_ARRAY_NORMALIZED: s.set(Kind::Bool, a.normalized); break;
    case GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING: s.set(Kind::Int, publicBufferName(a.buffer)); break;
    case GL_CURRENT_VERTEX_ATTRIB:
      if (index == 0) return record(GL_INVALID_OPERATION);  // attribute 0 has no current value
      s.setVec(Kind::Float, genericCurrent_[index].data(), 4);
      break;
    default: return record(GL_INVALID_ENUM);
  }
  if (data) emit(s, data);
}

void Context::GetVertexAttribfv(GLuint index, GLenum pname, GLfloat* data) {
  GLdouble v[4] = {};
  const GLenum before = error_;
  GetVertexAttribdv(index, pname, v);
  if (error_ != before && !before) return;
  if (data) std::copy(v, v + (pname == GL_CURRENT_VERTEX_ATTRIB ? 4 : 1), data);
}

void Context::GetVertexAttribiv(GLuint index, GLenum pname, GLint* data) {
  GLdouble v[4] = {};
  const GLenum before = error_;
  GetVertexAttribdv(index, pname, v);
  if (error_ != before && !before) return;
  if (data)
    for (int i = 0; i < (pname == GL_CURRENT_VERTEX_ATTRIB ? 4 : 1); ++i) data[i] = toInt(v[i], Kind::Float);
}

void Context::GetVertexAttribPointerv(GLuint index, GLenum pname, void** pointer) {
  VGPU_NOT_IN_BEGIN();
  if (index >= generic_.size()) return record(GL_INVALID_VALUE);
  if (pname != GL_VERTEX_ATTRIB_ARRAY_POINTER) return record(GL_INVALID_ENUM);
  if (pointer) *pointer = const_cast<void*>(generic_[index].pointer);
}

}  // namespace vgpu::ctx
