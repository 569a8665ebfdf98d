add_executable(raster_tests
  clip_test.cpp
  faces_test.cpp
  framebuffer_test.cpp
  fragment_ops_test.cpp
  mesa_rules_test.cpp
  modes_test.cpp
  pipeline_test.cpp
  triangle_test.cpp
)
target_link_libraries(raster_tests PRIVATE vgpu_raster GTest::gtest_main)
vgpu_target(raster_tests)
gtest_discover_tests(raster_tests)
