# vgpu_device: the GL 2.1-shaped device API (GLApi), vgpu's own device (Context, over frontend,
# VM, raster and builtins) and Mesa's device through EGL.
add_library(vgpu_device STATIC
  src/backend.cpp
  src/context/accum.cpp
  src/context/attrib_stack.cpp
  src/context/create.cpp
  src/context/display_list.cpp
  src/context/draw.cpp
  src/context/evaluators.cpp
  src/context/debug_state.cpp
  src/context/draw_pipeline.cpp
  src/context/fixed_state.cpp
  src/context/framebuffer_objects.cpp
  src/context/immediate.cpp
  src/context/objects.cpp
  src/context/occlusion.cpp
  src/context/pixel_pack.cpp
  src/context/pixels.cpp
  src/context/program.cpp
  src/context/queries.cpp
  src/context/select_feedback.cpp
  src/context/share_group.cpp
  src/context/state.cpp
  src/context/stipple.cpp
  src/context/texture_environment.cpp
  src/context/texture_images.cpp
)
target_include_directories(vgpu_device PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vgpu_device PUBLIC vgpu_frontend vgpu_vm PRIVATE vgpu_builtins vgpu_raster vgpu_common Threads::Threads)
vgpu_target(vgpu_device)

# The Mesa device (EGL surfaceless + a GL compatibility context) is built where CMake finds EGL
# and the GLVND OpenGL library; elsewhere createMesaContext() returns null with the reason.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL COMPONENTS OpenGL EGL)
if(OpenGL_OpenGL_FOUND AND OpenGL_EGL_FOUND)
  target_sources(vgpu_device PRIVATE src/mesa/mesa_device.cpp)
  target_link_libraries(vgpu_device PRIVATE OpenGL::OpenGL OpenGL::EGL)
else()
  if("$ENV{VGPU_REQUIRE_DEPENDENCIES}" STREQUAL "1")
    message(FATAL_ERROR "vgpu: EGL or OpenGL not found: the Mesa device is required (VGPU_REQUIRE_DEPENDENCIES=1)")
  endif()
  message(STATUS "vgpu: EGL or OpenGL not found, the Mesa device is not built")
  target_sources(vgpu_device PRIVATE src/mesa/mesa_unavailable.cpp)
endif()
