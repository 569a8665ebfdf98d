# vgpu_debugger: `vgpu debug` (gdb-like console, JSON events) and `vgpu dap` (Debug Adapter
# Protocol) over one recorded invocation of a draw of a shader_test or an apitrace trace on vgpu's device.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)
add_library(vgpu_debugger STATIC
  src/console.cpp
  src/dap.cpp
  src/debug_command.cpp
  src/draw_state.cpp
  src/expression.cpp
  src/line_editor.cpp
  src/navigate.cpp
  src/session.cpp
  src/trace_source.cpp
  src/values.cpp
)
target_include_directories(vgpu_debugger PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vgpu_debugger PUBLIC vgpu_device PRIVATE vgpu_shader_test vgpu_replay vgpu_common vgpu_frontend vgpu_vm
  glslang::glslang glslang::glslang-default-resource-limits PkgConfig::LIBEDIT)
vgpu_target(vgpu_debugger)
