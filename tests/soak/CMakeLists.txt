# The soaks from several threads (tests/soak/run.sh runs them long, under ThreadSanitizer): of
# vgpu's device, and of the GL library through its C API; ctest runs short ones.
add_executable(device_soak device_soak.cpp)
target_link_libraries(device_soak PRIVATE vgpu_device Threads::Threads)
vgpu_target(device_soak)
add_test(NAME soak.device_short COMMAND device_soak 4 200 100)

add_executable(gl_soak gl_soak.cpp)
target_link_libraries(gl_soak PRIVATE vgpu_osmesa Threads::Threads)
vgpu_target(gl_soak)
add_test(NAME soak.gl_short COMMAND gl_soak 4 200 100)
