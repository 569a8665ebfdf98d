// GL 2.1 state: fog, texture environment, texgen, clip planes, points, depth
// range, shading and alpha-test parameters.
#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "gl_enums.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {

namespace {

float clamp01(float v) { return std::min(1.0f, std::max(0.0f, v)); }

bool isCombineSource(GLenum v) {
  return v == GL_TEXTURE || v == GL_CONSTANT || v == GL_PRIMARY_COLOR || v == GL_PREVIOUS ||
         (v >= GL_TEXTURE0 && v < GL_TEXTURE0 + kMaxTextureUnits);
}

}  // namespace

GLenum GLState::Fogfv(GLenum pname, const GLfloat* p) {
  switch (pname) {
    case GL_FOG_MODE: {
      GLenum m = enumFromFloat(p[0]);
      if (m != GL_LINEAR && m != GL_EXP && m != GL_EXP2) return GL_INVALID_ENUM;
      fog_.mode = m;
      touch(kGroupEnables);
      break;
    }
    case GL_FOG_DENSITY:
      if (p[0] < 0) return GL_INVALID_VALUE;
      fog_.density = p[0];
      break;
    case GL_FOG_START: fog_.start = p[0]; break;
    case GL_FOG_END: fog_.end = p[0]; break;
    case GL_FOG_INDEX: fog_.index = p[0]; break;
    case GL_FOG_COLOR:
      fog_.color = glm::vec4(clamp01(p[0]), clamp01(p[1]), clamp01(p[2]), clamp01(p[3]));
      break;
    case GL_FOG_COORD_SRC: {
      GLenum s = enumFromFloat(p[0]);
      if (s != GL_FOG_COORD && s != GL_FRAGMENT_DEPTH) return GL_INVALID_ENUM;
      fog_.coordSource = s;
      touch(kGroupEnables);
      break;
    }
    default: return GL_INVALID_ENUM;
  }
  touch(kGroupFog);
  return GL_NO_ERROR;
}

GLenum GLState::TexEnvfv(GLenum target, GLenum pname, const GLfloat* p) {
  TexEnv& env = units_[activeUnit_].env;
  if (target == GL_TEXTURE_FILTER_CONTROL) {
    if (pname != GL_TEXTURE_LOD_BIAS) return GL_INVALID_ENUM;
    env.lodBias = p[0];
    touch(kGroupTexEnv);
    return GL_NO_ERROR;
  }
  if (target == GL_POINT_SPRITE) {
    if (pname != GL_COORD_REPLACE) return GL_INVALID_ENUM;
    env.coordReplace = p[0] != 0;
    touch(kGroupEnables);
    return GL_NO_ERROR;
  }
  if (target != GL_TEXTURE_ENV) return GL_INVALID_ENUM;
  GLenum v = enumFromFloat(p[0]);
  switch (pname) {
    case GL_TEXTURE_ENV_MODE:
      if (v != GL_MODULATE && v != GL_DECAL && v != GL_BLEND && v != GL_REPLACE && v != GL_ADD &&
          v != GL_COMBINE)
        return GL_INVALID_ENUM;
      env.mode = v;
      break;
    case GL_TEXTURE_ENV_COLOR:
      env.color = glm::vec4(clamp01(p[0]), clamp01(p[1]), clamp01(p[2]), clamp01(p[3]));
      touch(kGroupTexEnv);
      return GL_NO_ERROR;
    case GL_COMBINE_RGB:
    case GL_COMBINE_ALPHA: {
      bool ok = v == GL_REPLACE || v == GL_MODULATE || v == GL_ADD || v == GL_ADD_SIGNED ||
                v == GL_INTERPOLATE || v == GL_SUBTRACT ||
                (pname == GL_COMBINE_RGB && (v == GL_DOT3_RGB || v == GL_DOT3_RGBA));
      if (!ok) return GL_INVALID_ENUM;
      (pname == GL_COMBINE_RGB ? env.combineRgb : env.combineAlpha) = v;
      break;
    }
    case GL_SRC0_RGB: case GL_SRC1_RGB: case GL_SRC2_RGB:
      if (!isCombineSource(v)) return GL_INVALID_ENUM;
      env.srcRgb[pname - GL_SRC0_RGB] = v;
      break;
    case GL_SRC0_ALPHA: case GL_SRC1_ALPHA: case GL_SRC2_ALPHA:
      if (!isCombineSource(v)) return GL_INVALID_ENUM;
      env.srcAlpha[pname - GL_SRC0_ALPHA] = v;
      break;
    case GL_OPERAND0_RGB: case GL_OPERAND1_RGB: case GL_OPERAND2_RGB:
      if (v != GL_SRC_COLOR && v != GL_ONE_MINUS_SRC_COLOR && v != GL_SRC_ALPHA && v != GL_ONE_MINUS_SRC_ALPHA)
        return GL_INVALID_ENUM;
      env.operandRgb[pname - GL_OPERAND0_RGB] = v;
      break;
    case GL_OPERAND0_ALPHA: case GL_OPERAND1_ALPHA: case GL_OPERAND2_ALPHA:
      if (v != GL_SRC_ALPHA && v != GL_ONE_MINUS_SRC_ALPHA) return GL_INVALID_ENUM;
      env.operandAlpha[pname - GL_OPERAND0_ALPHA] = v;
      break;
    case GL_RGB_SCALE:
    case GL_ALPHA_SCALE:
      if (p[0] != 1 && p[0] != 2 && p[0] != 4) return GL_INVALID_VALUE;
      (pname == GL_RGB_SCALE ? env.rgbScale : env.alphaScale) = p[0];
      break;
    default: return GL_INVALID_ENUM;
  }
  touch(kGroupEnables);  // every parameter but the colour and bias is part of the fragment key
  touch(kGroupTexEnv);
  return GL_NO_ERROR;
}

GLenum GLState::TexGenfv(GLenum coord, GLenum pname, const GLfloat* p) {
  if (coord < GL_S || coord > GL_Q) return GL_INVALID_ENUM;
  int c = int(coord - GL_S);
  TexGen& g = units_[activeUnit_].gen[c];
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      GLenum m = enumFromFloat(p[0]);
      bool ok = m == GL_OBJECT_LINEAR || m == GL_EYE_LINEAR || (m == GL_SPHERE_MAP && c < 2) ||
                ((m == GL_NORMAL_MAP || m == GL_REFLECTION_MAP) && c < 3);
      if (!ok) return GL_INVALID_ENUM;
      g.mode = m;
      touch(kGroupEnables);
      break;
    }
    case GL_OBJECT_PLANE: g.objectPlane = glm::make_vec4(p); break;
    case GL_EYE_PLANE:
      // A plane is a row vector: p_eye = p * inverse(modelview).
      g.eyePlane = glm::transpose(modelViewInverse()) * glm::make_vec4(p);
      break;
    default: return GL_INVALID_ENUM;
  }
  touch(kGroupTexGen);
  return GL_NO_ERROR;
}

GLenum GLState::ClipPlane(GLenum plane, const GLdouble* eq) {
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes) return GL_INVALID_ENUM;
  glm::vec4 p{float(eq[0]), float(eq[1]), float(eq[2]), float(eq[3])};
  clipPlanes_[plane - GL_CLIP_PLANE0].eyePlane = glm::transpose(modelViewInverse()) * p;
  touch(kGroupClip);
  return GL_NO_ERROR;
}

GLenum GLState::PointParameterfv(GLenum pname, const GLfloat* p) {
  switch (pname) {
    case GL_POINT_SIZE_MIN:
    case GL_POINT_SIZE_MAX:
    case GL_POINT_FADE_THRESHOLD_SIZE:
      if (p[0] < 0) return GL_INVALID_VALUE;
      (pname == GL_POINT_SIZE_MIN ? point_.sizeMin
       : pname == GL_POINT_SIZE_MAX ? point_.sizeMax
                                    : point_.fadeThreshold) = p[0];
      break;
    case GL_POINT_DISTANCE_ATTENUATION:
      point_.distanceAttenuation = glm::make_vec3(p);
      touch(kGroupEnables);
      break;
    case GL_POINT_SPRITE_COORD_ORIGIN: {
      GLenum o = enumFromFloat(p[0]);
      if (o != GL_LOWER_LEFT && o != GL_UPPER_LEFT) return GL_INVALID_ENUM;
      point_.spriteCoordOrigin = o;
      break;
    }
    default: return GL_INVALID_ENUM;
  }
  touch(kGroupPoint);
  return GL_NO_ERROR;
}

GLenum GLState::PointSize(GLfloat size) {
  if (!(size > 0)) return GL_INVALID_VALUE;
  point_.size = size;
  touch(kGroupPoint);
  return GL_NO_ERROR;
}

GLenum GLState::DepthRange(GLdouble n, GLdouble f) {
  depthNear_ = clamp01(float(n));
  depthFar_ = clamp01(float(f));
  touch(kGroupDepthRange);
  return GL_NO_ERROR;
}

GLenum GLState::ShadeModel(GLenum mode) {
  if (mode != GL_FLAT && mode != GL_SMOOTH) return GL_INVALID_ENUM;
  shadeModel_ = mode;
  touch(kGroupEnables);
  return GL_NO_ERROR;
}

GLenum GLState::AlphaFunc(GLenum func, GLfloat ref) {
  if (func < GL_NEVER || func > GL_ALWAYS) return GL_INVALID_ENUM;
  alphaFunc_ = func;
  alphaRef_ = clamp01(ref);
  touch(kGroupEnables);
  return GL_NO_ERROR;
}

}  // namespace vgpu::builtins
