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
# Built only where CMake finds EGL and the GLVND OpenGL library; elsewhere createMesaContext()
# returns null with the reason. The shader_test runner and tools write PNG through libpng.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL COMPONENTS OpenGL EGL)
if(OpenGL_OpenGL_FOUND AND OpenGL_EGL_FOUND)
  target_sources(vgpu_runtime PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/mesa/mesa_device.cpp)
  target_link_libraries(vgpu_runtime PRIVATE OpenGL::OpenGL OpenGL::EGL)
else()
  message(STATUS "vgpu: EGL or OpenGL not found, the Mesa backend is not built")
  target_sources(vgpu_runtime PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/mesa/mesa_unavailable.cpp)
endif()
target_link_libraries(vgpu_runtime PRIVATE PNG::PNG)
# While vgpu's own device (src/context/) has no sources, createContext() says so at run time.
if(NOT VGPU_RUNTIME_SOURCES MATCHES "/src/context/")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/context_missing.cpp
       "#include \"vgpu/runtime.h\"\nnamespace vgpu {\nstd::unique_ptr<GLApi> createContext(const ContextOptions&) { return nullptr; }\n}\n")
  target_sources(vgpu_runtime PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/context_missing.cpp)
endif()
# vgpu conformance finds the project's expectations file from here by default.
target_compile_definitions(vgpu_runtime PRIVATE VGPU_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
