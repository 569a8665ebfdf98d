add_executable(raster_tests
  clip_test.cpp
  faces_test.cpp
  framebuffer_test.cpp
  fragment_ops_test.cpp
  mesa_rules_test.cpp
  modes_test.cpp
  multisample_test.cpp
  pipeline_test.cpp
  triangle_test.cpp
  smooth_test.cpp
  vector_paths_test.cpp
)
target_link_libraries(raster_tests PRIVATE vgpu_raster GTest::gtest_main)
vgpu_target(raster_tests)
gtest_discover_tests(raster_tests)
# The vector paths again with their four-lane versions (no AVX2), against the reference.
add_test(NAME raster_vector_paths_baseline COMMAND raster_tests --gtest_filter=VectorPaths.*)
set_tests_properties(raster_vector_paths_baseline PROPERTIES ENVIRONMENT VGPU_ISA=baseline)

# raster against Mesa's llvmpipe, where EGL and GL are found (skips without a Mesa device).
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL COMPONENTS OpenGL EGL)
if(OpenGL_OpenGL_FOUND AND OpenGL_EGL_FOUND)
  add_executable(raster_llvmpipe_tests llvmpipe_test.cpp)
  target_include_directories(raster_llvmpipe_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(raster_llvmpipe_tests PRIVATE vgpu_raster GTest::gtest_main OpenGL::OpenGL OpenGL::EGL)
  vgpu_target(raster_llvmpipe_tests)
  gtest_discover_tests(raster_llvmpipe_tests)
endif()
