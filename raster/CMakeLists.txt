add_library(vgpu_raster
  src/avx2.cpp
  src/blend8.cpp
  src/clip.cpp
  src/fragment_ops.cpp
  src/framebuffer.cpp
  src/lines_points.cpp
  src/pipeline.cpp
  src/primitives.cpp
  src/resolve.cpp
  src/rasterize.cpp
  src/setup.cpp
  src/smooth.cpp
)
target_include_directories(vgpu_raster PUBLIC include PRIVATE src)
target_link_libraries(vgpu_raster PUBLIC Threads::Threads)
vgpu_target(vgpu_raster)
# Lets GCC if-convert float min/max and compares (colour clamps, depth clamps) into vector code.
# raster never inspects floating-point exception flags, so results are unchanged.
target_compile_options(vgpu_raster PRIVATE -fno-trapping-math)
