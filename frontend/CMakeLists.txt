add_library(vgpu_frontend STATIC
  src/frontend.cpp src/glslang_compile.cpp src/check_source.cpp src/reflect.cpp
  src/lower_bool_uniforms.cpp src/link.cpp src/spirv_module.cpp src/normalize_source.cpp
  src/global_initializers.cpp src/const_initializers.cpp src/const_fold.cpp
  src/integer_builtins.cpp src/unreached_functions.cpp
  src/out_argument_indexes.cpp src/large_stack.cpp)
target_include_directories(vgpu_frontend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vgpu_frontend PUBLIC vgpu_types PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
  SPIRV-Tools-opt SPIRV-Tools-static Threads::Threads)
vgpu_target(vgpu_frontend)
