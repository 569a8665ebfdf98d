#line 4294967295
void main() { undeclared; }
