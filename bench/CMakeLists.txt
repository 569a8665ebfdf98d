find_package(benchmark REQUIRED)

# --- raster: rasterizer overhead (bench/raster_bench.cpp) ---------------------
if(TARGET vgpu_raster)
  add_executable(raster_bench raster_bench.cpp)
  target_link_libraries(raster_bench PRIVATE vgpu_raster benchmark::benchmark)
  vgpu_target(raster_bench)
endif()
