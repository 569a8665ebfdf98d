// an unterminated comment
void main() { gl_FragColor = vec4(1.0); }
/* never closed
