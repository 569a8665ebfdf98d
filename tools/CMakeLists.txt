# vgpu_tools: compare (shader_test files and traces), conformance and render, built on the devices and the shader_test runner.
add_library(vgpu_tools STATIC
  src/compare.cpp
  src/conformance.cpp
  src/expectations.cpp
  src/glslparser.cpp
  src/render.cpp
  src/subprocess.cpp
  src/trace_compare.cpp
)
target_include_directories(vgpu_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vgpu_tools PRIVATE vgpu_frontend vgpu_device vgpu_shader_test vgpu_replay vgpu_common Threads::Threads)
vgpu_target(vgpu_tools)
# vgpu conformance finds the project's expectations file from here by default.
target_compile_definitions(vgpu_tools PRIVATE VGPU_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
