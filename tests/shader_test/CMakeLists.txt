# The shader_test runner: the parser, the interpreter on a recording fake device, and whole
# tests on both devices (vgpu's and Mesa's; the Mesa cases skip where it cannot be created).
add_executable(vgpu_shader_test_tests
  device_runner_test.cpp
  shader_test_interpreter_test.cpp
  shader_test_parser_test.cpp
)
target_include_directories(vgpu_shader_test_tests PRIVATE ${PROJECT_SOURCE_DIR}/shader_test/src ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(vgpu_shader_test_tests PRIVATE vgpu_shader_test vgpu_tools GTest::gtest_main PNG::PNG)
vgpu_target(vgpu_shader_test_tests)
gtest_discover_tests(vgpu_shader_test_tests DISCOVERY_TIMEOUT 60)
