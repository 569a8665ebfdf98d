// [config]
// expect_result: pass
// glsl_version: 1.20
// [end config]
//
// A unit with no main(): it compiles; linked alone it fails.
#version 120
vec4 helper(float x) { return vec4(min(x, 1)); }
