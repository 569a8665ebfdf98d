# vgpu_common: what several libraries share and no GL knowledge: PNG files and JSON values.
add_library(vgpu_common STATIC
  src/json.cpp
  src/png.cpp
)
target_include_directories(vgpu_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vgpu_common PRIVATE PNG::PNG)
vgpu_target(vgpu_common)
