#version 120
// glslang continues this error on a line of blanks.
struct x {
  invariant vec4 y;
};
void main() { gl_FragColor = vec4(0); }
