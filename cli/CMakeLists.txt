file(GLOB VGPU_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT TARGET vgpu_runtime)
  # Without the runtime only `vgpu compile` exists (main.cpp references the others weakly).
  set(VGPU_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/compile.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/args.cpp)
endif()
add_executable(vgpu ${VGPU_CLI_SOURCES})
set_target_properties(vgpu PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
if(TARGET vgpu_runtime)
  target_link_libraries(vgpu PRIVATE vgpu_runtime)
else()
  target_link_libraries(vgpu PRIVATE vgpu_frontend)
endif()
vgpu_target(vgpu)
