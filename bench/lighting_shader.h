// The per-pixel lighting fragment shader the benchmarks share: three point lights
// (lpos[3], lcol[3]) with attenuation, diffuse and specular terms, from varyings n and v.
// kLightingBody leaves main() open after the loop: the sum is in `c`.
#pragma once

#include <string>

inline const char* kLightingBody = R"(
varying vec3 n; varying vec3 v; uniform vec3 lpos[3]; uniform vec3 lcol[3];
void main() {
  vec3 N = normalize(n), E = normalize(-v), c = vec3(0.05);
  for (int i = 0; i < 3; i++) {
    vec3 L = lpos[i] - v; float d = length(L); L /= d;
    float att = 1.0 / (1.0 + 0.1 * d + 0.01 * d * d);
    float diff = max(dot(N, L), 0.0);
    float spec = pow(max(dot(reflect(-L, N), E), 0.0), 32.0);
    c += att * lcol[i] * (diff + spec);
  }
)";

// The whole shader; `beforeOutput` goes between the loop and the write of gl_FragColor.
inline std::string lightingShader(const std::string& beforeOutput = "") {
  return kLightingBody + beforeOutput + "  gl_FragColor = vec4(c, 1.0);\n}\n";
}
