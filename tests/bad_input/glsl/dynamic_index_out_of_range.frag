// Dynamic indexes far outside their arrays, read and written: the VM clamps them to the array.
uniform int big;
float a[4];
void main() {
  int i = big * 1000000 - 2147483647;
  a[i] = 1.0;
  a[-i] = a[i + 1] + a[i * i];
  gl_FragColor = vec4(a[i], a[-i], a[3], a[0]);
}
