add_library(vgpu_builtins
  src/matrix_stack.cpp
  src/gl_state.cpp
  src/gl_state_fixed.cpp
  src/gl_state_attrib.cpp
  src/derived.cpp
  src/uniforms.cpp
  src/pixel_convert.cpp
  src/texture.cpp
  src/sample.cpp
  src/sample_avx2.cpp
  src/ff_key.cpp
  src/ff_vertex.cpp
  src/ff_fragment.cpp
  src/ff_cache.cpp
)
target_include_directories(vgpu_builtins PUBLIC include)
target_link_libraries(vgpu_builtins PUBLIC glm::glm vgpu_frontend)
vgpu_target(vgpu_builtins)
# The vector sampling path computes what the reference computes: each operation rounded.
set_source_files_properties(src/sample.cpp src/sample_avx2.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
