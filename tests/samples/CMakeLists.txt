# Every sample must render on vgpu as Mesa renders it (vgpu compare: within the probe tolerance).
file(GLOB VGPU_SAMPLES ${PROJECT_SOURCE_DIR}/samples/*.shader_test)
foreach(sample ${VGPU_SAMPLES})
  get_filename_component(name ${sample} NAME_WE)
  add_test(NAME samples.compare_with_mesa.${name}
           COMMAND $<TARGET_FILE:vgpu> compare ${sample} --diff ${CMAKE_CURRENT_BINARY_DIR}/${name}-diff.png)
  set_tests_properties(samples.compare_with_mesa.${name} PROPERTIES LABELS mesa TIMEOUT 120)
  add_test(NAME samples.run.${name} COMMAND $<TARGET_FILE:vgpu> run ${sample})
endforeach()
