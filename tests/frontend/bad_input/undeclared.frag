void main() {
  gl_FragColor = undefined_thing;
}
