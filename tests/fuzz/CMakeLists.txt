# libFuzzer targets, built only in the VGPU_FUZZ configuration (clang, every library instrumented):
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DVGPU_FUZZ=ON && cmake --build build-fuzz
# tests/fuzz/run.sh runs them (seeds in corpus/<target>/, dictionaries in dict/).
function(vgpu_fuzz_target name source)
  add_executable(${name} ${source})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  vgpu_target(${name})
endfunction()

vgpu_fuzz_target(fuzz_frontend fuzz_frontend.cpp vgpu_frontend vgpu_vm)
vgpu_fuzz_target(fuzz_spirv_validated fuzz_spirv.cpp vgpu_vm)
target_compile_definitions(fuzz_spirv_validated PRIVATE VGPU_FUZZ_VALIDATE=1)
vgpu_fuzz_target(fuzz_spirv_raw fuzz_spirv.cpp vgpu_vm)
target_compile_definitions(fuzz_spirv_raw PRIVATE VGPU_FUZZ_VALIDATE=0)
vgpu_fuzz_target(fuzz_shader_test fuzz_shader_test.cpp vgpu_shader_test vgpu_device)
vgpu_fuzz_target(fuzz_trace fuzz_trace.cpp vgpu_trace)

# The GL C API over the library's table; the enum values come from the system's GL headers.
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/gl_enums.inc
  COMMAND sh -c "cat /usr/include/GL/gl.h /usr/include/GL/glext.h | sed -n 's/^#define GL_[A-Z0-9_]*[[:space:]]*\\(0x[0-9A-Fa-f]*\\)$/\\1,/p' | sort -u > ${CMAKE_CURRENT_BINARY_DIR}/gl_enums.inc"
  VERBATIM)
vgpu_fuzz_target(fuzz_gl fuzz_gl.cpp vgpu_gl)
target_sources(fuzz_gl PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/gl_enums.inc)
target_include_directories(fuzz_gl PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/gl/src)
