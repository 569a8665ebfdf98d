# vgpu_trace: apitrace's trace format, read and written (no GL knowledge).
find_package(Snappy CONFIG REQUIRED)
add_library(vgpu_trace STATIC
  src/reader.cpp
  src/value.cpp
  src/writer.cpp
)
target_include_directories(vgpu_trace PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vgpu_trace PRIVATE Snappy::snappy)
vgpu_target(vgpu_trace)
