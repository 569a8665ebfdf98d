# The vgpu executable: one file per subcommand, each a thin layer over a library.
add_executable(vgpu
  args.cpp
  capture.cpp
  compare.cpp
  compile.cpp
  conformance.cpp
  dap.cpp
  debug.cpp
  exec.cpp
  glslparsertest.cpp
  main.cpp
  render.cpp
  replay.cpp
  run.cpp
)
set_target_properties(vgpu PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(vgpu PRIVATE vgpu_frontend vgpu_vm vgpu_shader_test vgpu_debugger vgpu_tools vgpu_replay vgpu_trace)
# vgpu capture runs programs on the capturing library.
add_dependencies(vgpu vgpu_capture vgpu_capture_libgl)
vgpu_target(vgpu)
add_dependencies(vgpu vgpu_osmesa vgpu_libgl)  # vgpu exec runs programs on them
