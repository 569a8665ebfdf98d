# vgpu's GL library: libOSMesa.so.8 and libGL.so.1, a thin C layer of the GL and OSMesa entry
# points (gl_table.inc, generated from the Khronos registry by generate_table.py) over vgpu's
# device. One engine: the device lives in libOSMesa.so.8; libGL.so.1 forwards to it.

# The layer itself, for the shared libraries and for C++ inside the project (vgpu::gl::lookup).
# An object library, so that every implementation object is linked and replaces its weak default.
add_library(vgpu_gl OBJECT
  src/defaults.cpp
  src/lookup.cpp
  src/osmesa.cpp
  src/api/arrays.cpp
  src/api/attribute_variants.cpp
  src/api/buffers.cpp
  src/api/attrib.cpp
  src/api/evaluators.cpp
  src/api/fixed_function.cpp
  src/api/framebuffers.cpp
  src/api/get.cpp
  src/api/immediate.cpp
  src/api/legacy.cpp
  src/api/lists.cpp
  src/api/pixels.cpp
  src/api/queries.cpp
  src/api/select_feedback.cpp
  src/api/shaders.cpp
  src/api/state.cpp
  src/api/textures.cpp
)
# The implementations reach vgpu's Context (device/src/context/context.h) for what GLApi lacks.
target_include_directories(vgpu_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/device/src)
target_link_libraries(vgpu_gl PUBLIC vgpu_device PRIVATE vgpu_builtins vgpu_raster)
set_target_properties(vgpu_gl PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
vgpu_target(vgpu_gl)

# The fuzz build (tests/fuzz/fuzz_gl) links the layer itself; the shared libraries are for users.
if(VGPU_FUZZ)
  return()
endif()

set(VGPU_GL_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib)
set(VGPU_GL_MAP ${CMAKE_CURRENT_SOURCE_DIR}/src/exports.map)

add_library(vgpu_osmesa SHARED src/exports.cpp $<TARGET_OBJECTS:vgpu_gl>)
target_include_directories(vgpu_osmesa PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vgpu_osmesa PRIVATE vgpu_device)
set_target_properties(vgpu_osmesa PROPERTIES
  OUTPUT_NAME OSMesa VERSION 8.0.0 SOVERSION 8
  LIBRARY_OUTPUT_DIRECTORY ${VGPU_GL_OUTPUT_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${VGPU_GL_MAP})
target_link_options(vgpu_osmesa PRIVATE -Wl,--version-script=${VGPU_GL_MAP} -Wl,--no-undefined
                    -Wl,--exclude-libs,ALL)
vgpu_target(vgpu_osmesa)

add_library(vgpu_libgl SHARED src/libgl.cpp)
target_link_libraries(vgpu_libgl PRIVATE vgpu_osmesa)
set_target_properties(vgpu_libgl PROPERTIES
  OUTPUT_NAME GL VERSION 1.7.0 SOVERSION 1
  LIBRARY_OUTPUT_DIRECTORY ${VGPU_GL_OUTPUT_DIR}
  CXX_VISIBILITY_PRESET hidden LINK_DEPENDS ${VGPU_GL_MAP}
  INSTALL_RPATH "$ORIGIN")  # finds libOSMesa.so.8 beside it
target_link_options(vgpu_libgl PRIVATE -Wl,--version-script=${VGPU_GL_MAP} -Wl,--no-undefined)
vgpu_target(vgpu_libgl)

# The table's functions, and those not implemented yet (for the README).
add_executable(vgpu_gl_functions list_functions.cpp)
target_link_libraries(vgpu_gl_functions PRIVATE vgpu_gl)
vgpu_target(vgpu_gl_functions)

# Installed under PREFIX/lib/vgpu/, so that they never shadow Mesa's libraries by accident
# (`vgpu exec` finds them from PREFIX/bin/vgpu), with a pkg-config file for the directory.
include(GNUInstallDirs)
install(TARGETS vgpu_osmesa vgpu_libgl LIBRARY DESTINATION lib/vgpu COMPONENT runtime)
configure_file(vgpu-gl.pc.in ${CMAKE_CURRENT_BINARY_DIR}/vgpu-gl.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vgpu-gl.pc DESTINATION lib/pkgconfig COMPONENT runtime)
