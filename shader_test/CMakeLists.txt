# vgpu_shader_test: piglit's shader_test files parsed and run as shader_runner runs them.
add_library(vgpu_shader_test STATIC
  src/commands.cpp
  src/cursor.cpp
  src/fixed_function.cpp
  src/gl_enums.cpp
  src/interpreter.cpp
  src/probes.cpp
  src/run.cpp
  src/script.cpp
  src/textures.cpp
  src/vertex_data.cpp
)
target_include_directories(vgpu_shader_test PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vgpu_shader_test PUBLIC vgpu_device PRIVATE vgpu_common)
vgpu_target(vgpu_shader_test)
