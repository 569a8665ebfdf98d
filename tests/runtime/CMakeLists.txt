# Runtime tests: the shader_test interpreter on a recording fake device, the tools' parts, and
# end-to-end runs on the Mesa device (skipped where it cannot be created). context_* files test
# vgpu's own device.
file(GLOB VGPU_RUNTIME_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vgpu_runtime_tests ${VGPU_RUNTIME_TEST_SOURCES})
target_include_directories(vgpu_runtime_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vgpu_runtime_tests PRIVATE vgpu_runtime GTest::gtest_main)
vgpu_target(vgpu_runtime_tests)
gtest_discover_tests(vgpu_runtime_tests DISCOVERY_TIMEOUT 60)
target_compile_definitions(vgpu_runtime_tests PRIVATE VGPU_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Fixed-function scenes (lighting, texture environments, texgen, fog, alpha test, colour
# material, clip planes): their probes on vgpu, and the whole image against Mesa.
if(TARGET vgpu)
  file(GLOB VGPU_FF_SCENES ${CMAKE_CURRENT_SOURCE_DIR}/fixed_function/*.shader_test)
  foreach(scene ${VGPU_FF_SCENES})
    get_filename_component(name ${scene} NAME_WE)
    add_test(NAME fixed_function.run.${name} COMMAND $<TARGET_FILE:vgpu> run ${scene})
    add_test(NAME fixed_function.compare_with_mesa.${name}
             COMMAND $<TARGET_FILE:vgpu> compare ${scene} --diff ${CMAKE_CURRENT_BINARY_DIR}/${name}-diff.png)
    set_tests_properties(fixed_function.compare_with_mesa.${name} PROPERTIES LABELS mesa TIMEOUT 120)
  endforeach()
endif()
