// A compilation unit with no main(): helper functions another unit calls.
uniform vec4 tint;
vec4 shade(vec4 c);
vec4 tinted(vec4 c) { return shade(c) * tint; }
