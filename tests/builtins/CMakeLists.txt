add_executable(vgpu_builtins_tests
  matrix_test.cpp
  uniforms_test.cpp
  texture_format_test.cpp
  texture_sample_test.cpp
  texture_targets_test.cpp
  texture_vector_test.cpp
  ff_generator_test.cpp
  lighting_reference_test.cpp
)
target_link_libraries(vgpu_builtins_tests PRIVATE vgpu_builtins GTest::gtest_main)
vgpu_target(vgpu_builtins_tests)
gtest_discover_tests(vgpu_builtins_tests)

# The generated fixed-function vertex stage run on the VM against the hand-computed lighting cases.
add_executable(vgpu_ff_lighting_vm_tests ff_lighting_vm_test.cpp)
target_link_libraries(vgpu_ff_lighting_vm_tests PRIVATE vgpu_builtins vgpu_vm vgpu_frontend GTest::gtest_main)
vgpu_target(vgpu_ff_lighting_vm_tests)
gtest_discover_tests(vgpu_ff_lighting_vm_tests)
