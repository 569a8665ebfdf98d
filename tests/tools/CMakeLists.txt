# The tools' parts: compare's verdict on given images, the conformance expectations file and the
# conformance gate (on fake tests).
add_executable(vgpu_tools_tests compare_test.cpp conformance_expectations_test.cpp conformance_gate_test.cpp)
target_include_directories(vgpu_tools_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/src ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(vgpu_tools_tests PRIVATE vgpu_tools GTest::gtest_main)
vgpu_target(vgpu_tools_tests)
gtest_discover_tests(vgpu_tools_tests DISCOVERY_TIMEOUT 60)
target_compile_definitions(vgpu_tools_tests PRIVATE VGPU_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The compare command itself on two images that differ (and agree, and one that is missing).
add_test(NAME tools.compare_cli
         COMMAND ${CMAKE_COMMAND} -DVGPU=$<TARGET_FILE:vgpu> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/compare_cli -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_cli.cmake)
