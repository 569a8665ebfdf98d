add_library(vgpu_raster
  src/clip.cpp
  src/fragment_ops.cpp
  src/framebuffer.cpp
  src/pipeline.cpp
  src/primitives.cpp
  src/rasterize.cpp
  src/setup.cpp
)
target_include_directories(vgpu_raster PUBLIC include PRIVATE src)
target_link_libraries(vgpu_raster PUBLIC Threads::Threads)
vgpu_target(vgpu_raster)
