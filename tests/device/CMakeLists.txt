# vgpu's device on its own. context_*: GL state and its errors, programs, draws read back;
# immediate mode, display lists, attribute stacks, queries, pixels: GL 2.1 compatibility
# semantics. Expectations are hand-derived from the spec; the comparison cases run the same
# calls on Mesa's libOSMesa (dlopen'ed; they skip where it is not installed).
add_executable(vgpu_device_tests
  context_state_test.cpp
  context_program_test.cpp
  context_draw_test.cpp
  immediate_test.cpp
  display_list_test.cpp
  state_query_test.cpp
  pixels_test.cpp
  proxy_list_accum_test.cpp
  draw_buffer_test.cpp
  texture_images_test.cpp
  objects_test.cpp
  debug_outcome_test.cpp
  framebuffer_object_test.cpp
  occlusion_query_test.cpp
  select_feedback_test.cpp
  stipple_test.cpp
  vertex_threads_test.cpp
)
target_include_directories(vgpu_device_tests PRIVATE ${PROJECT_SOURCE_DIR}/device/src ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(vgpu_device_tests PRIVATE vgpu_device vgpu_builtins vgpu_raster GTest::gtest_main ${CMAKE_DL_LIBS})
vgpu_target(vgpu_device_tests)
gtest_discover_tests(vgpu_device_tests DISCOVERY_TIMEOUT 60)

# The fixed-function scenes (lighting, texture environments, texgen, fog, alpha test, colour
# material, clip planes) by their probes and against Mesa.
file(GLOB VGPU_FF_SCENES ${CMAKE_CURRENT_SOURCE_DIR}/fixed_function/*.shader_test)
foreach(scene ${VGPU_FF_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME fixed_function.run.${name} COMMAND $<TARGET_FILE:vgpu> run ${scene})
  add_test(NAME fixed_function.compare_with_mesa.${name}
           COMMAND $<TARGET_FILE:vgpu> compare ${scene} --diff ${CMAKE_CURRENT_BINARY_DIR}/${name}-diff.png)
  set_tests_properties(fixed_function.compare_with_mesa.${name} PROPERTIES LABELS mesa TIMEOUT 120)
endforeach()
