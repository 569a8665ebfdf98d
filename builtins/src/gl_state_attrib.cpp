// glPopAttrib for the fixed-function state (GL 2.1 table 6.x's "attribute" column): the
// groups named by the mask are copied back from the state glPushAttrib saved.
#include "gl_enums.h"
#include "vgpu/builtins.h"

namespace vgpu::builtins {

void GLState::restoreAttribs(const GLState& s, uint32_t mask) {
  if (mask & GL_CURRENT_BIT) {
    color_ = s.color_;
    secondaryColor_ = s.secondaryColor_;
    normal_ = s.normal_;
    fogCoord_ = s.fogCoord_;
    for (int i = 0; i < kMaxTextureUnits; ++i) units_[i].currentTexCoord = s.units_[i].currentTexCoord;
  }
  if (mask & GL_POINT_BIT) {
    const bool programPointSize = point_.programPointSize;
    point_ = s.point_;
    point_.programPointSize = programPointSize;  // an enable of GL_ENABLE_BIT only
    for (int i = 0; i < kMaxTextureUnits; ++i) units_[i].env.coordReplace = s.units_[i].env.coordReplace;
  }
  if (mask & GL_LIGHTING_BIT) {
    lights_ = s.lights_;
    materials_ = s.materials_;
    lightModel_ = s.lightModel_;
    colorMaterialFace_ = s.colorMaterialFace_;
    colorMaterialMode_ = s.colorMaterialMode_;
    colorMaterialEnabled_ = s.colorMaterialEnabled_;
    shadeModel_ = s.shadeModel_;
    lighting_ = s.lighting_;
  }
  if (mask & GL_FOG_BIT) {
    fog_ = s.fog_;
    fogEnabled_ = s.fogEnabled_;
  }
  if (mask & GL_TRANSFORM_BIT) {
    matrixMode_ = s.matrixMode_;
    clipPlanes_ = s.clipPlanes_;
    normalize_ = s.normalize_;
    rescaleNormal_ = s.rescaleNormal_;
  }
  if (mask & GL_VIEWPORT_BIT) {
    depthNear_ = s.depthNear_;
    depthFar_ = s.depthFar_;
  }
  if (mask & (GL_COLOR_BUFFER_BIT | GL_ENABLE_BIT)) alphaTest_ = s.alphaTest_;
  if (mask & GL_COLOR_BUFFER_BIT) {
    alphaFunc_ = s.alphaFunc_;
    alphaRef_ = s.alphaRef_;
  }
  if (mask & GL_ENABLE_BIT) {
    lighting_ = s.lighting_;
    for (int i = 0; i < kMaxLights; ++i) lights_[i].enabled = s.lights_[i].enabled;
    normalize_ = s.normalize_;
    rescaleNormal_ = s.rescaleNormal_;
    colorMaterialEnabled_ = s.colorMaterialEnabled_;
    fogEnabled_ = s.fogEnabled_;
    colorSum_ = s.colorSum_;
    point_.sprite = s.point_.sprite;
    point_.smooth = s.point_.smooth;
    point_.programPointSize = s.point_.programPointSize;
    for (int i = 0; i < kMaxClipPlanes; ++i) clipPlanes_[i].enabled = s.clipPlanes_[i].enabled;
  }
  if (mask & (GL_ENABLE_BIT | GL_TEXTURE_BIT)) {
    for (int i = 0; i < kMaxTextureUnits; ++i) {
      TextureUnit& u = units_[i];
      const TextureUnit& v = s.units_[i];
      u.enabled1D = v.enabled1D, u.enabled2D = v.enabled2D, u.enabled3D = v.enabled3D;
      u.enabledCube = v.enabledCube;
      for (int c = 0; c < 4; ++c) u.gen[c].enabled = v.gen[c].enabled;
    }
  }
  if (mask & GL_TEXTURE_BIT) {
    activeUnit_ = s.activeUnit_;
    for (int i = 0; i < kMaxTextureUnits; ++i) {
      const bool coordReplace = units_[i].env.coordReplace;  // of GL_POINT_BIT
      units_[i].env = s.units_[i].env;
      units_[i].env.coordReplace = coordReplace;
      units_[i].gen = s.units_[i].gen;
    }
  }
  for (uint32_t g = 0; g < kGroupCount; ++g) touch(StateGroup(g));
}

}  // namespace vgpu::builtins
