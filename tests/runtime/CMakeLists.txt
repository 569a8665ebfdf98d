# Runtime tests: the shader_test interpreter on a recording fake device, the tools' parts, and
# end-to-end runs on the Mesa device (skipped where it cannot be created). context_* files test
# vgpu's own device.
file(GLOB VGPU_RUNTIME_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vgpu_runtime_tests ${VGPU_RUNTIME_TEST_SOURCES})
target_include_directories(vgpu_runtime_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vgpu_runtime_tests PRIVATE vgpu_runtime GTest::gtest_main)
vgpu_target(vgpu_runtime_tests)
gtest_discover_tests(vgpu_runtime_tests DISCOVERY_TIMEOUT 60)
target_compile_definitions(vgpu_runtime_tests PRIVATE VGPU_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
