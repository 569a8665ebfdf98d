#version 120
uniform sampler2D tex;
uniform mat4 mvp;
varying vec2 v_uv;
varying vec3 v_color;
void main() {
  gl_FragColor = texture2D(tex, v_uv) * vec4(v_color, 1.0);
}
