#version 120
attribute vec3 position;
attribute vec2 uv;
uniform mat4 mvp;
uniform struct Light { vec3 pos; vec3 color; } lights[3];
uniform float weights[4];
uniform vec2 scale = vec2(2.0, 3.0);
uniform bool enabled;
varying vec2 v_uv;
varying vec3 v_color;
void main() {
  v_uv = uv * scale;
  v_color = enabled ? lights[2].color * weights[3] : lights[0].pos;
  gl_Position = mvp * vec4(position, 1.0);
}
