# The debugger: scripted console sessions against golden transcripts, DAP sessions (request by
# request in dap_protocol_test.cpp), JSON, and draws of an apitrace trace (trace_debug_test.cpp).
add_executable(vgpu_debugger_tests debugger_test.cpp dap_protocol_test.cpp trace_debug_test.cpp)
target_include_directories(vgpu_debugger_tests PRIVATE ${PROJECT_SOURCE_DIR}/debugger/src ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(vgpu_debugger_tests PRIVATE vgpu_debugger vgpu_shader_test vgpu_trace vgpu_common PNG::PNG GTest::gtest_main)
vgpu_target(vgpu_debugger_tests)
gtest_discover_tests(vgpu_debugger_tests DISCOVERY_TIMEOUT 60)
target_compile_definitions(vgpu_debugger_tests PRIVATE VGPU_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           VGPU_EXE="$<TARGET_FILE:vgpu>")
add_dependencies(vgpu_debugger_tests vgpu)
