// The lecture's example: normals as colours.
varying vec4 color;
void main() {
  color = vec4(clamp(abs((gl_Normal + 1.0) * 0.5), 0.0, 1.0), 1.0);
  gl_Position = ftransform();
}
