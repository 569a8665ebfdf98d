# The replayer: on Mesa's libOSMesa against eglretrace, and on traces written by the tests.
add_executable(vgpu_replay_tests replay_test.cpp)
target_link_libraries(vgpu_replay_tests PRIVATE vgpu_replay vgpu_trace vgpu_common GTest::gtest_main)
target_include_directories(vgpu_replay_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(vgpu_replay_tests PRIVATE VGPU_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vgpu_target(vgpu_replay_tests)
# Mesa's libOSMesa is loaded: run with the Mesa-device tests (not under the sanitizers).
gtest_discover_tests(vgpu_replay_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS mesa)

# The command line: errors name the file and exit non-zero; a trace compared on one library twice
# agrees on every frame.
add_test(NAME replay.cli.missing_trace COMMAND $<TARGET_FILE:vgpu> replay --no-progress missing.trace)
set_tests_properties(replay.cli.missing_trace PROPERTIES PASS_REGULAR_EXPRESSION "missing.trace: error: cannot open")
add_test(NAME replay.cli.bad_frames COMMAND $<TARGET_FILE:vgpu> replay x.trace --frames 5-2)
set_tests_properties(replay.cli.bad_frames PROPERTIES PASS_REGULAR_EXPRESSION "--frames takes A-B")
add_test(NAME replay.cli.not_a_trace COMMAND $<TARGET_FILE:vgpu> replay --no-progress ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(replay.cli.not_a_trace PROPERTIES PASS_REGULAR_EXPRESSION "not a snappy-compressed apitrace trace")
add_test(NAME replay.cli.compare_mesa_with_itself
         COMMAND $<TARGET_FILE:vgpu> compare ${PROJECT_SOURCE_DIR}/tests/trace/data/glxgears.trace --backends mesa,mesa)
set_tests_properties(replay.cli.compare_mesa_with_itself PROPERTIES LABELS mesa
                     PASS_REGULAR_EXPRESSION "5 frames;.*every frame agrees within the tolerance")

# Each capture replayed on vgpu's library and on Mesa's: every frame complete and within the
# tolerance (exit status 0).
foreach(trace glxgears morph3d superquadrics)
  add_test(NAME replay.vgpu_matches_mesa.${trace}
           COMMAND $<TARGET_FILE:vgpu> compare ${PROJECT_SOURCE_DIR}/tests/trace/data/${trace}.trace)
  set_tests_properties(replay.vgpu_matches_mesa.${trace} PROPERTIES LABELS mesa TIMEOUT 300
                       FAIL_REGULAR_EXPRESSION "incomplete|not implemented")
endforeach()
