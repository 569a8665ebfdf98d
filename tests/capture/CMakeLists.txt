# vgpu capture on an OSMesa program built against Debian's libOSMesa (libosmesa6-dev).
find_library(VGPU_OSMESA_LIB OSMesa)
find_path(VGPU_OSMESA_INCLUDE GL/osmesa.h)
if(VGPU_OSMESA_LIB AND VGPU_OSMESA_INCLUDE)
  add_executable(osmesa_scene osmesa_scene.c)
  target_include_directories(osmesa_scene PRIVATE ${VGPU_OSMESA_INCLUDE})
  target_link_libraries(osmesa_scene PRIVATE ${VGPU_OSMESA_LIB})
  add_executable(vgpu_capture_tests capture_test.cpp)
  target_include_directories(vgpu_capture_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(vgpu_capture_tests PRIVATE vgpu_common GTest::gtest_main)
  target_compile_definitions(vgpu_capture_tests PRIVATE VGPU_EXE="$<TARGET_FILE:vgpu>"
                             OSMESA_SCENE="$<TARGET_FILE:osmesa_scene>")
  add_dependencies(vgpu_capture_tests vgpu osmesa_scene)
  vgpu_target(vgpu_capture_tests)
  # The captured program is not sanitized and the replay loads Mesa: a Mesa-device test.
  gtest_discover_tests(vgpu_capture_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS mesa)
elseif("$ENV{VGPU_REQUIRE_DEPENDENCIES}" STREQUAL "1")
  message(FATAL_ERROR "the capture test needs Debian's libosmesa6-dev")
endif()
