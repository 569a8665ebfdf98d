# vgpu_runtime: the GL-shaped device API, vgpu's Context, the Mesa backend and the tools.
file(GLOB_RECURSE VGPU_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The Mesa backend is built only where EGL and GL are found (see the Mesa block below).
list(FILTER VGPU_RUNTIME_SOURCES EXCLUDE REGEX "/src/mesa/")
add_library(vgpu_runtime STATIC ${VGPU_RUNTIME_SOURCES})
target_include_directories(vgpu_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vgpu_runtime PUBLIC vgpu_frontend Threads::Threads)
foreach(dep vgpu_vm vgpu_builtins vgpu_raster)
  if(TARGET ${dep})
    target_link_libraries(vgpu_runtime PUBLIC ${dep})
  endif()
endforeach()
vgpu_target(vgpu_runtime)

# --- Mesa backend (EGL surfaceless + GL compatibility context) ---
