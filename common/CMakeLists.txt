# vgpu_types (vgpu/types.h): the stage and GL's scalar types, for every layer.
add_library(vgpu_types INTERFACE)
target_include_directories(vgpu_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# vgpu_common: what several libraries share and no GL knowledge: PNG files (libpng), JSON values
# (read and written by nlohmann-json) and the memory limit.
add_library(vgpu_common STATIC
  src/json.cpp
  src/memory.cpp
  src/png.cpp
)
target_include_directories(vgpu_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(vgpu_common PUBLIC vgpu_types PRIVATE PNG::PNG nlohmann_json::nlohmann_json)
vgpu_target(vgpu_common)
