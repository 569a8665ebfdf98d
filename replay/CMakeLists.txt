# vgpu_replay: apitrace traces replayed through a GL library's entry points by name: vgpu's own
# (vgpu_gl, whose table gl/src/gl_table.inc gives every entry point's C signature) or Mesa's
# libOSMesa.so.8 (dlopen).
add_library(vgpu_replay STATIC
  src/dispatch.cpp
  src/history.cpp
  src/library.cpp
  src/library_vgpu.cpp
  src/replay.cpp
)
target_include_directories(vgpu_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/gl/src)
target_link_libraries(vgpu_replay PUBLIC vgpu_trace PRIVATE vgpu_gl vgpu_common ${CMAKE_DL_LIBS})
vgpu_target(vgpu_replay)
