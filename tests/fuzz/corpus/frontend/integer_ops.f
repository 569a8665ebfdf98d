f#version 130
flat in ivec4 a;
uniform uint u;
out vec4 color;
void main() {
  ivec4 b = a / (a - a) + (a % 3) + (a << 31) + (a >> 33);
  uint c = u * 0xffffffffu + uint(b.x);
  int s = 0;
  switch (b.y & 3) { case 0: s = 1; break; case 1: s = 2; default: s += 4; }
  color = vec4(float(c) / 4294967296.0, float(s), float(abs(-2147483647 - 1)), float(b.w));
}
