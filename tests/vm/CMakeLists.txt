add_executable(vm_tests
  vm_test_util.cpp
  vm_basic_test.cpp
  vm_control_test.cpp
)
target_link_libraries(vm_tests PRIVATE vgpu_vm vgpu_frontend GTest::gtest GTest::gtest_main)
vgpu_target(vm_tests)
gtest_discover_tests(vm_tests)
