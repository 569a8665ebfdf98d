add_executable(vgpu_builtins_tests
  matrix_test.cpp
  uniforms_test.cpp
  texture_format_test.cpp
  texture_sample_test.cpp
)
target_link_libraries(vgpu_builtins_tests PRIVATE vgpu_builtins GTest::gtest_main)
vgpu_target(vgpu_builtins_tests)
gtest_discover_tests(vgpu_builtins_tests)
