f#version 120
struct Light { vec3 dir; float power[2]; };
uniform Light lights[3];
uniform sampler2D tex;
varying vec2 uv;
float shade(in Light l, inout int calls) {
  calls++;
  return max(dot(normalize(l.dir), vec3(0.0, 0.0, 1.0)), 0.0) * l.power[calls > 1 ? 1 : 0];
}
void main() {
  int calls = 0;
  float sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (lights[i].power[0] < 0.0) continue;
    sum += shade(lights[i], calls);
    if (sum > 4.0) break;
  }
  vec4 t = texture2D(tex, uv * 2.0 - 1.0);
  int k = 0;
  do { k += 2; } while (k < calls * 3);
  if (t.a < 0.01) discard;
  gl_FragColor = vec4(sum, float(k) / 9.0, dFdx(uv.x), 1.0) * t;
}
