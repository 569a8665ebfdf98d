# The soak of vgpu's device from several threads (tests/soak/run.sh runs it long, under
# ThreadSanitizer); ctest runs a short one: 4 threads, 200 frames.
add_executable(device_soak device_soak.cpp)
target_link_libraries(device_soak PRIVATE vgpu_device Threads::Threads)
vgpu_target(device_soak)
add_test(NAME soak.device_short COMMAND device_soak 4 200 100)
