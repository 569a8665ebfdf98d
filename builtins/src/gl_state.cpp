// GL 2.1 state: defaults, lighting, materials, colour material, enables.
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "gl_enums.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {

GLState::GLState() {
  // GL 2.1 table 6.x defaults that differ from the structs' member defaults.
  lights_[0].diffuse = glm::vec4(1);
  lights_[0].specular = glm::vec4(1);
  for (auto& u : units_) {
    u.gen[0].objectPlane = u.gen[0].eyePlane = glm::vec4(1, 0, 0, 0);
    u.gen[1].objectPlane = u.gen[1].eyePlane = glm::vec4(0, 1, 0, 0);
  }
  versions_.fill(1);
}

void GLState::touch(StateGroup g) {
  ++generation_;
  versions_[g] = generation_;
}

GLenum GLState::ActiveTexture(GLenum unit) {
  if (unit < GL_TEXTURE0 || unit >= GL_TEXTURE0 + kMaxTextureUnits) return GL_INVALID_ENUM;
  activeUnit_ = int(unit - GL_TEXTURE0);
  return GL_NO_ERROR;
}

GLenum GLState::MultiTexCoord4f(GLenum texture, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + kMaxTextureUnits) return GL_INVALID_ENUM;
  units_[texture - GL_TEXTURE0].currentTexCoord = glm::vec4(s, t, r, q);
  return GL_NO_ERROR;
}

// --- lights -----------------------------------------------------------------

GLenum GLState::Lightfv(GLenum lightEnum, GLenum pname, const GLfloat* p) {
  if (lightEnum < GL_LIGHT0 || lightEnum >= GL_LIGHT0 + kMaxLights) return GL_INVALID_ENUM;
  Light& l = lights_[lightEnum - GL_LIGHT0];
  switch (pname) {
    case GL_AMBIENT: l.ambient = glm::make_vec4(p); break;
    case GL_DIFFUSE: l.diffuse = glm::make_vec4(p); break;
    case GL_SPECULAR: l.specular = glm::make_vec4(p); break;
    case GL_POSITION: l.position = modelView() * glm::make_vec4(p); break;
    case GL_SPOT_DIRECTION: l.spotDirection = glm::mat3(modelView()) * glm::make_vec3(p); break;
    case GL_SPOT_EXPONENT:
      if (p[0] < 0 || p[0] > 128) return GL_INVALID_VALUE;
      l.spotExponent = p[0];
      break;
    case GL_SPOT_CUTOFF:
      if (p[0] != 180 && (p[0] < 0 || p[0] > 90)) return GL_INVALID_VALUE;
      l.spotCutoff = p[0];
      touch(kGroupEnables);  // spot vs not is part of the fixed-function key
      break;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      if (p[0] < 0) return GL_INVALID_VALUE;
      (pname == GL_CONSTANT_ATTENUATION ? l.constantAttenuation
       : pname == GL_LINEAR_ATTENUATION ? l.linearAttenuation
                                        : l.quadraticAttenuation) = p[0];
      break;
    default: return GL_INVALID_ENUM;
  }
  touch(kGroupLights);
  return GL_NO_ERROR;
}

// --- materials --------------------------------------------------------------

namespace {

// Which material parameters a GL_COLOR_MATERIAL mode tracks.
bool tracks(GLenum mode, GLenum pname) {
  if (mode == GL_AMBIENT_AND_DIFFUSE) return pname == GL_AMBIENT || pname == GL_DIFFUSE;
  return mode == pname;
}

}  // namespace

GLenum GLState::Materialfv(GLenum face, GLenum pname, const GLfloat* p) {
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return GL_INVALID_ENUM;
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_EMISSION: case GL_AMBIENT_AND_DIFFUSE:
      break;
    case GL_SHININESS:
      if (p[0] < 0 || p[0] > 128) return GL_INVALID_VALUE;
      break;
    case GL_COLOR_INDEXES: return GL_NO_ERROR;  // colour-index mode does not exist here
    default: return GL_INVALID_ENUM;
  }
  for (int back = 0; back < 2; ++back) {
    GLenum thisFace = back ? GL_BACK : GL_FRONT;
    if (face != GL_FRONT_AND_BACK && face != thisFace) continue;
    Material& m = materials_[back];
    // While colour material is on, the tracked parameters follow the current
    // colour; Mesa ignores explicit values for them.
    bool tracked = colorMaterialEnabled_ &&
                   (colorMaterialFace_ == GL_FRONT_AND_BACK || colorMaterialFace_ == thisFace);
    auto set = [&](GLenum which, glm::vec4& dst) {
      if (!(tracked && tracks(colorMaterialMode_, which))) dst = glm::make_vec4(p);
    };
    switch (pname) {
      case GL_AMBIENT: set(GL_AMBIENT, m.ambient); break;
      case GL_DIFFUSE: set(GL_DIFFUSE, m.diffuse); break;
      case GL_AMBIENT_AND_DIFFUSE: set(GL_AMBIENT, m.ambient); set(GL_DIFFUSE, m.diffuse); break;
      case GL_SPECULAR: set(GL_SPECULAR, m.specular); break;
      case GL_EMISSION: set(GL_EMISSION, m.emission); break;
      case GL_SHININESS: m.shininess = p[0]; break;
    }
  }
  touch(kGroupMaterial);
  return GL_NO_ERROR;
}

GLenum GLState::LightModelfv(GLenum pname, const GLfloat* p) {
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT: lightModel_.ambient = glm::make_vec4(p); break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: lightModel_.localViewer = p[0] != 0; break;
    case GL_LIGHT_MODEL_TWO_SIDE: lightModel_.twoSide = p[0] != 0; break;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
      GLenum v = enumFromFloat(p[0]);
      if (v != GL_SINGLE_COLOR && v != GL_SEPARATE_SPECULAR_COLOR) return GL_INVALID_ENUM;
      lightModel_.colorControl = v;
      break;
    }
    default: return GL_INVALID_ENUM;
  }
  touch(kGroupLightModel);
  touch(kGroupEnables);  // local viewer, two side and colour control are key bits
  return GL_NO_ERROR;
}

GLenum GLState::ColorMaterial(GLenum face, GLenum mode) {
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return GL_INVALID_ENUM;
  if (mode != GL_EMISSION && mode != GL_AMBIENT && mode != GL_DIFFUSE && mode != GL_SPECULAR &&
      mode != GL_AMBIENT_AND_DIFFUSE)
    return GL_INVALID_ENUM;
  colorMaterialFace_ = face;
  colorMaterialMode_ = mode;
  touch(kGroupEnables);
  trackColor();
  return GL_NO_ERROR;
}

void GLState::Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  color_ = glm::vec4(r, g, b, a);
  trackColor();
}

void GLState::trackColor() {
  if (!colorMaterialEnabled_) return;
  for (int back = 0; back < 2; ++back) {
    GLenum thisFace = back ? GL_BACK : GL_FRONT;
    if (colorMaterialFace_ != GL_FRONT_AND_BACK && colorMaterialFace_ != thisFace) continue;
    Material& m = materials_[back];
    switch (colorMaterialMode_) {
      case GL_AMBIENT: m.ambient = color_; break;
      case GL_DIFFUSE: m.diffuse = color_; break;
      case GL_AMBIENT_AND_DIFFUSE: m.ambient = m.diffuse = color_; break;
      case GL_SPECULAR: m.specular = color_; break;
      case GL_EMISSION: m.emission = color_; break;
    }
  }
  touch(kGroupMaterial);
}

// --- enables ----------------------------------------------------------------

bool GLState::isCapability(GLenum cap) {
  switch (cap) {
    case GL_LIGHTING: case GL_NORMALIZE: case GL_RESCALE_NORMAL: case GL_COLOR_MATERIAL: case GL_FOG:
    case GL_ALPHA_TEST: case GL_TEXTURE_1D: case GL_TEXTURE_2D: case GL_TEXTURE_3D: case GL_TEXTURE_CUBE_MAP:
    case GL_TEXTURE_GEN_S: case GL_TEXTURE_GEN_T: case GL_TEXTURE_GEN_R: case GL_TEXTURE_GEN_Q:
    case GL_COLOR_SUM: case GL_POINT_SPRITE: case GL_VERTEX_PROGRAM_POINT_SIZE: case GL_POINT_SMOOTH:
      return true;
    default:
      return (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) ||
             (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + kMaxClipPlanes);
  }
}

GLenum GLState::setEnabled(GLenum cap, bool on) {
  TextureUnit& u = units_[activeUnit_];
  switch (cap) {
    case GL_LIGHTING: lighting_ = on; break;
    case GL_NORMALIZE: normalize_ = on; break;
    case GL_RESCALE_NORMAL: rescaleNormal_ = on; break;
    case GL_COLOR_MATERIAL:
      colorMaterialEnabled_ = on;
      trackColor();  // enabling copies the current colour into the tracked material at once
      break;
    case GL_FOG: fogEnabled_ = on; break;
    case GL_ALPHA_TEST: alphaTest_ = on; break;
    case GL_TEXTURE_1D: u.enabled1D = on; break;
    case GL_TEXTURE_2D: u.enabled2D = on; break;
    case GL_TEXTURE_3D: u.enabled3D = on; break;
    case GL_TEXTURE_CUBE_MAP: u.enabledCube = on; break;
    case GL_TEXTURE_GEN_S: case GL_TEXTURE_GEN_T: case GL_TEXTURE_GEN_R: case GL_TEXTURE_GEN_Q:
      u.gen[cap - GL_TEXTURE_GEN_S].enabled = on;
      break;
    case GL_COLOR_SUM: colorSum_ = on; break;
    case GL_POINT_SPRITE: point_.sprite = on; break;
    case GL_VERTEX_PROGRAM_POINT_SIZE: point_.programPointSize = on; break;
    case GL_POINT_SMOOTH: point_.smooth = on; break;
    default:
      if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) {
        lights_[cap - GL_LIGHT0].enabled = on;
      } else if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + kMaxClipPlanes) {
        clipPlanes_[cap - GL_CLIP_PLANE0].enabled = on;
      } else {
        return GL_INVALID_ENUM;
      }
  }
  touch(kGroupEnables);
  return GL_NO_ERROR;
}

bool GLState::IsEnabled(GLenum cap) const {
  const TextureUnit& u = units_[activeUnit_];
  switch (cap) {
    case GL_LIGHTING: return lighting_;
    case GL_NORMALIZE: return normalize_;
    case GL_RESCALE_NORMAL: return rescaleNormal_;
    case GL_COLOR_MATERIAL: return colorMaterialEnabled_;
    case GL_FOG: return fogEnabled_;
    case GL_ALPHA_TEST: return alphaTest_;
    case GL_TEXTURE_1D: return u.enabled1D;
    case GL_TEXTURE_2D: return u.enabled2D;
    case GL_TEXTURE_3D: return u.enabled3D;
    case GL_TEXTURE_CUBE_MAP: return u.enabledCube;
    case GL_TEXTURE_GEN_S: case GL_TEXTURE_GEN_T: case GL_TEXTURE_GEN_R: case GL_TEXTURE_GEN_Q:
      return u.gen[cap - GL_TEXTURE_GEN_S].enabled;
    case GL_COLOR_SUM: return colorSum_;
    case GL_POINT_SPRITE: return point_.sprite;
    case GL_VERTEX_PROGRAM_POINT_SIZE: return point_.programPointSize;
    case GL_POINT_SMOOTH: return point_.smooth;
    default:
      if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) return lights_[cap - GL_LIGHT0].enabled;
      if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + kMaxClipPlanes)
        return clipPlanes_[cap - GL_CLIP_PLANE0].enabled;
      return false;
  }
}

}  // namespace vgpu::builtins
