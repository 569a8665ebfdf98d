add_library(vgpu_builtins
  src/matrix_stack.cpp
  src/gl_state.cpp
  src/gl_state_fixed.cpp
  src/derived.cpp
  src/uniforms.cpp
  src/pixel_convert.cpp
  src/texture.cpp
  src/sample.cpp
  src/ff_key.cpp
  src/ff_vertex.cpp
  src/ff_fragment.cpp
  src/ff_cache.cpp
)
target_include_directories(vgpu_builtins PUBLIC include)
target_link_libraries(vgpu_builtins PUBLIC glm::glm)
if(TARGET vgpu_frontend)
  target_link_libraries(vgpu_builtins PUBLIC vgpu_frontend)
else()
  # The frontend's header is enough for the types; compiling generated shaders needs the library.
  target_include_directories(vgpu_builtins PUBLIC ${PROJECT_SOURCE_DIR}/frontend/include)
  target_compile_definitions(vgpu_builtins PRIVATE VGPU_BUILTINS_NO_FRONTEND=1)
endif()
vgpu_target(vgpu_builtins)
