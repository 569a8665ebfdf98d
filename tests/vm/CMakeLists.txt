add_executable(vm_tests
  vm_test_util.cpp
  vm_basic_test.cpp
  vm_control_test.cpp
  vm_image_test.cpp
  vm_glsl_test.cpp
  vm_legacy_glsl_test.cpp
  vm_debug_test.cpp
  vm_diff_test.cpp
  vm_robust_test.cpp
  vm_layout_test.cpp
  vm_table_test.cpp
  vm_verify_test.cpp
  vm_trace_test.cpp
)
target_include_directories(vm_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(vm_tests PRIVATE vgpu_vm vgpu_frontend GTest::gtest GTest::gtest_main)
# The table test expands vm/src/handlers.def itself.
target_include_directories(vm_tests PRIVATE ${CMAKE_SOURCE_DIR}/vm/src)
vgpu_target(vm_tests)
gtest_discover_tests(vm_tests)

# The corpus coverage check is its own executable: it compiles ~5,700 stages.
add_executable(vm_corpus_tests vm_corpus_test.cpp)
target_include_directories(vm_corpus_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(vm_corpus_tests PRIVATE vgpu_vm vgpu_frontend GTest::gtest GTest::gtest_main)
target_compile_definitions(vm_corpus_tests PRIVATE
  VGPU_CONFORMANCE_LIST="${CMAKE_SOURCE_DIR}/../shared/conformance/piglit-legacy-glsl.tsv")
vgpu_target(vm_corpus_tests)
gtest_discover_tests(vm_corpus_tests PROPERTIES TIMEOUT 600 LABELS slow)
# Under VGPU_REQUIRE_DEPENDENCIES=1 (CI) a missing corpus fails the corpus test instead of skipping it.
add_test(NAME VmCorpus.MissingPiglitFailsWhereRequired
         COMMAND vm_corpus_tests --gtest_filter=VmCorpus.EveryStageCompilesAndLoads)
set_tests_properties(VmCorpus.MissingPiglitFailsWhereRequired PROPERTIES
  ENVIRONMENT "VGPU_REQUIRE_DEPENDENCIES=1;VGPU_PIGLIT_DIR=${CMAKE_CURRENT_BINARY_DIR}/no-piglit-here"
  PASS_REGULAR_EXPRESSION "missing dependency: the piglit corpus is not in .*\\[  FAILED  \\] VmCorpus.EveryStageCompilesAndLoads")
