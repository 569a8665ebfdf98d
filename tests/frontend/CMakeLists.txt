add_executable(frontend_tests frontend_test.cpp bad_input_test.cpp link_test.cpp)
target_link_libraries(frontend_tests PRIVATE vgpu_frontend GTest::gtest_main)
target_compile_definitions(frontend_tests PRIVATE VGPU_FRONTEND_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
vgpu_target(frontend_tests)
gtest_discover_tests(frontend_tests DISCOVERY_TIMEOUT 60)

# The CLI's contract: `FILE:LINE: error:` and a non-zero exit for bad input.
add_test(NAME cli.compile_accepts_lecture_example
  COMMAND $<TARGET_FILE:vgpu> compile ${CMAKE_CURRENT_SOURCE_DIR}/shaders/normals.vert
          ${CMAKE_CURRENT_SOURCE_DIR}/shaders/normals.frag)
add_test(NAME cli.compile_rejects_syntax_error_on_line_3
  COMMAND ${CMAKE_COMMAND} -DVGPU=$<TARGET_FILE:vgpu> -DSRC=${CMAKE_CURRENT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_compile_checks.cmake)
