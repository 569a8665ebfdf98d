v#version 110
attribute vec4 weight;
uniform mat4 bones[4];
varying vec3 normal;
const float kScale = 0.5;
void main() {
  mat4 m = bones[0] * weight.x + bones[1] * weight.y + bones[2] * weight.z + bones[3] * weight.w;
  vec4 p = m * gl_Vertex;
  normal = gl_NormalMatrix * gl_Normal;
  gl_FrontColor = gl_Color * gl_LightSource[0].diffuse;
  gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;
  gl_Position = gl_ModelViewProjectionMatrix * p * kScale + ftransform() * (1.0 - kScale);
  gl_PointSize = clamp(length(p.xyz), 1.0, 64.0);
}
