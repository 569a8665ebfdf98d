# The capturing library for `vgpu capture`: a libOSMesa.so.8 (and libGL.so.1 that needs it) in
# build/lib/capture/ whose every GL and OSMesa function records the call into a trace and
# forwards it to vgpu's library.
add_library(vgpu_capture SHARED src/exports.cpp src/recorder.cpp)
target_include_directories(vgpu_capture PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/gl/src)
target_link_libraries(vgpu_capture PRIVATE vgpu_trace ${CMAKE_DL_LIBS})
set_target_properties(vgpu_capture PROPERTIES
  OUTPUT_NAME OSMesa VERSION 8.0.0 SOVERSION 8
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/capture
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(vgpu_capture PRIVATE -Wl,--no-undefined -Wl,--exclude-libs,ALL)
vgpu_target(vgpu_capture)
# The trace library goes into a shared object: it must be position independent.
set_target_properties(vgpu_trace PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(vgpu_capture_libgl SHARED src/libgl.cpp)
target_link_libraries(vgpu_capture_libgl PRIVATE vgpu_capture)
set_target_properties(vgpu_capture_libgl PROPERTIES
  OUTPUT_NAME GL VERSION 1.7.0 SOVERSION 1
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/capture)
target_link_options(vgpu_capture_libgl PRIVATE -Wl,--no-as-needed)
vgpu_target(vgpu_capture_libgl)
