// A version past any integer type glslang keeps.
#version 18446744073709551615
void main() { gl_FragColor = vec4(0); }
