# The bad-input corpus: inputs a user cannot break vgpu with (the limits: window, texture and draw
# sizes, the memory limit, the instruction budget) and every input the fuzzers of tests/fuzz/ found
# a crash, hang or leak with. Each runs through the normal build and must fail cleanly.
file(GLOB VGPU_BAD_INPUTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.shader_test
     ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag)
foreach(input ${VGPU_BAD_INPUTS})
  get_filename_component(name ${input} NAME)
  add_test(NAME bad_input.${name}
           COMMAND ${CMAKE_COMMAND} -DVGPU=$<TARGET_FILE:vgpu> -DINPUT=${input}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_checks.cmake)
  if(name MATCHES "infinite_loop")
    # 2^32 lane-instructions: seconds in the optimized build, minutes unoptimized, so left out
    # of the sanitized run (BadInput.BudgetStopsALoopOnOneLaneInEveryTier covers it there).
    set_tests_properties(bad_input.${name} PROPERTIES LABELS slow)
  endif()
endforeach()

# SPIR-V and GLSL the fuzzers found, through the loader and the VM (spirv/, glsl/), and the memory
# limit's own checks on the device.
add_executable(bad_input_tests bad_input_test.cpp memory_limit_test.cpp)
target_link_libraries(bad_input_tests PRIVATE vgpu_device vgpu_common vgpu_frontend vgpu_vm GTest::gtest_main)
target_compile_definitions(bad_input_tests PRIVATE VGPU_BAD_INPUT_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
vgpu_target(bad_input_tests)
gtest_discover_tests(bad_input_tests DISCOVERY_TIMEOUT 60)
