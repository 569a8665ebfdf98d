#version 120
// Reads every member of gl_LightSource[i], gl_FrontMaterial, gl_LightModel and the matrix built-ins.
uniform int i;
varying vec4 sum;
void main() {
  vec4 s = gl_LightSource[i].ambient + gl_LightSource[i].diffuse + gl_LightSource[i].specular
         + gl_LightSource[i].position + gl_LightSource[i].halfVector
         + vec4(gl_LightSource[i].spotDirection, gl_LightSource[i].spotExponent)
         + vec4(gl_LightSource[i].spotCutoff, gl_LightSource[i].spotCosCutoff,
                gl_LightSource[i].constantAttenuation, gl_LightSource[i].linearAttenuation)
         + vec4(gl_LightSource[i].quadraticAttenuation);
  s += gl_FrontMaterial.emission + gl_FrontMaterial.ambient + gl_FrontMaterial.diffuse
     + gl_FrontMaterial.specular + vec4(gl_FrontMaterial.shininess);
  s += gl_LightModel.ambient;
  mat4 m = gl_ModelViewMatrix + gl_ProjectionMatrix + gl_ModelViewProjectionMatrix + gl_TextureMatrix[0]
         + gl_ModelViewMatrixInverse + gl_ProjectionMatrixInverse + gl_ModelViewProjectionMatrixInverse
         + gl_TextureMatrixInverse[0] + gl_ModelViewMatrixTranspose + gl_ProjectionMatrixTranspose
         + gl_ModelViewProjectionMatrixTranspose + gl_TextureMatrixTranspose[0]
         + gl_ModelViewMatrixInverseTranspose + gl_ProjectionMatrixInverseTranspose
         + gl_ModelViewProjectionMatrixInverseTranspose + gl_TextureMatrixInverseTranspose[0];
  vec3 n = gl_NormalMatrix * gl_Normal * gl_NormalScale;
  sum = s + m * vec4(n, 1.0);
  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
