find_package(benchmark REQUIRED)

if(TARGET vgpu_vm AND TARGET vgpu_frontend)
  add_executable(vm_bench vm_lighting_bench.cpp)
  target_link_libraries(vm_bench PRIVATE vgpu_vm vgpu_frontend benchmark::benchmark)
  # The native reference gets the same optimisation flags as the VM's handlers.
  target_compile_options(vm_bench PRIVATE -O3 -fno-math-errno)
  vgpu_target(vm_bench)
endif()

# --- raster: rasterizer overhead (bench/raster_bench.cpp, owned by raster/) ---
if(TARGET vgpu_raster)
  add_executable(raster_bench raster_bench.cpp)
  target_link_libraries(raster_bench PRIVATE vgpu_raster benchmark::benchmark)
  vgpu_target(raster_bench)
endif()

if(TARGET vgpu_vm AND TARGET vgpu_frontend)
  add_executable(vm_dump vm_dump.cpp)
  target_link_libraries(vm_dump PRIVATE vgpu_vm vgpu_frontend)
  vgpu_target(vm_dump)
endif()

# --- draw speed, vgpu beside Mesa (bench/draw_speed.cpp, owned by runtime/) ---
if(TARGET vgpu_runtime)
  add_executable(draw_speed draw_speed.cpp)
  target_link_libraries(draw_speed PRIVATE vgpu_runtime)
  set_target_properties(draw_speed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  vgpu_target(draw_speed)
endif()
