find_package(benchmark REQUIRED)

add_executable(vm_bench vm_lighting_bench.cpp)
target_link_libraries(vm_bench PRIVATE vgpu_vm vgpu_frontend benchmark::benchmark)
# The native reference gets the same optimisation flags as the VM's handlers.
target_compile_options(vm_bench PRIVATE -O3 -fno-math-errno)
vgpu_target(vm_bench)

# --- raster: rasterizer overhead (bench/raster_bench.cpp, owned by raster/) ---
add_executable(raster_bench raster_bench.cpp)
target_link_libraries(raster_bench PRIVATE vgpu_raster benchmark::benchmark)
vgpu_target(raster_bench)

add_executable(vm_dump vm_dump.cpp)
target_link_libraries(vm_dump PRIVATE vgpu_vm vgpu_frontend)
vgpu_target(vm_dump)

# --- draw speed, vgpu beside Mesa (bench/draw_speed.cpp, owned by device/) ---
add_executable(draw_speed draw_speed.cpp)
target_link_libraries(draw_speed PRIVATE vgpu_device)
set_target_properties(draw_speed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
vgpu_target(draw_speed)
