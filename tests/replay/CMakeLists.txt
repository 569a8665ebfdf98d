# The replayer: on Mesa's libOSMesa against eglretrace, and on traces written by the tests.
add_executable(vgpu_replay_tests replay_test.cpp)
target_link_libraries(vgpu_replay_tests PRIVATE vgpu_replay vgpu_trace vgpu_common GTest::gtest_main)
target_include_directories(vgpu_replay_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(vgpu_replay_tests PRIVATE VGPU_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vgpu_target(vgpu_replay_tests)
gtest_discover_tests(vgpu_replay_tests DISCOVERY_TIMEOUT 60)
