// The stages the frontend rejects, one "path:line" each (line: the stage's first source line):
// piglit linker tests that expect a link error, and glsl-arrays-copy-size-mismatch, which
// requires GL_ARB_arrays_of_arrays (the corpus test that vgpu fails).
"tests/spec/arb_arrays_of_arrays/execution/glsl-arrays-copy-size-mismatch.shader_test:27",
"tests/spec/arb_arrays_of_arrays/execution/glsl-arrays-copy-size-mismatch.shader_test:5",
"tests/spec/glsl-1.10/linker/global-const-intializer-mismatch.shader_test:5",
"tests/spec/glsl-1.10/linker/global-initializer-matched-expression.shader_test:5",
"tests/spec/glsl-1.10/linker/global-initializer-mismatch-2-shaders.shader_test:5",
"tests/spec/glsl-1.10/linker/global-initializer-mismatch-3-shaders.shader_test:5",
"tests/spec/glsl-1.10/linker/global-initializer-unmatched-expression.shader_test:5",
"tests/spec/glsl-1.20/linker/centroid-mismatched.shader_test:5",
"tests/spec/glsl-1.20/linker/intrastage-unsized-array-mismatch.shader_test:8",
"tests/spec/glsl-1.20/linker/intrastage-unsized-array-mismatch2.shader_test:8",
"tests/spec/glsl-1.20/linker/invariant-mismatched.shader_test:5",
