void main() {
  for (;;) {
