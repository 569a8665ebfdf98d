# The trace format: reader, writer, bad input, apitrace's captures.
add_executable(vgpu_trace_tests trace_test.cpp)
find_package(Snappy CONFIG REQUIRED)
target_link_libraries(vgpu_trace_tests PRIVATE vgpu_trace Snappy::snappy GTest::gtest_main)
target_include_directories(vgpu_trace_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(vgpu_trace_tests PRIVATE VGPU_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vgpu_target(vgpu_trace_tests)
gtest_discover_tests(vgpu_trace_tests DISCOVERY_TIMEOUT 60)
