cmake_minimum_required(VERSION 3.20)
project(vgpu VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every library's code goes into the shared libOSMesa.so.8 too (gl/).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# A compiler cache, where one is installed, for rebuilds of several checkouts and build types.
find_program(VGPU_CCACHE ccache)
if(VGPU_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER ${VGPU_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${VGPU_CCACHE})
endif()

option(VGPU_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VGPU_TSAN "Build with ThreadSanitizer (tests/soak/run.sh)" OFF)
option(VGPU_TESTS "Build the unit tests" ON)
option(VGPU_BENCH "Build the benchmarks" ON)
# libFuzzer targets (tests/fuzz/): a separate configuration built with clang, every library
# instrumented for coverage with ASan and UBSan; no unit tests, benchmarks or CLI.
option(VGPU_FUZZ "Build the libFuzzer targets in tests/fuzz (CC=clang CXX=clang++)" OFF)
# Off for users, so that a newer compiler's new (or false) warning never breaks their build;
# tests/run.sh turns it on for CI and development.
option(VGPU_WERROR "Treat warnings in vgpu's own code as errors" OFF)

# Project code: all warnings. Applied per target through vgpu_target().
set(VGPU_WARNINGS -Wall -Wextra -Wno-missing-field-initializers)
if(VGPU_WERROR)
  list(APPEND VGPU_WARNINGS -Werror)
endif()
if(VGPU_SANITIZE)
  # vptr checks need RTTI from every library an object passes through; Debian's glslang has none.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  # GCC's maybe-uninitialized analysis gives false positives in libstdc++ (std::regex) under ASan.
  list(APPEND VGPU_WARNINGS -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

if(VGPU_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VGPU_FUZZ needs clang (CC=clang CXX=clang++): libFuzzer is clang's")
  endif()
  set(VGPU_TESTS OFF)
  set(VGPU_BENCH OFF)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
  # The project's warnings are GCC's; clang's extra ones do not stop the fuzz build.
  list(APPEND VGPU_WARNINGS -Wno-error)
endif()

if(VGPU_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_package(Threads REQUIRED)
find_package(SPIRV-Tools REQUIRED)
find_package(SPIRV-Tools-opt REQUIRED)
find_package(glslang REQUIRED)
find_package(glm REQUIRED)
find_package(PNG REQUIRED)

# vgpu_target(NAME): apply the project's flags to a target we own.
function(vgpu_target name)
  target_compile_options(${name} PRIVATE ${VGPU_WARNINGS})
endfunction()

if(VGPU_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

# The modules, each a library with its public header in MODULE/include/vgpu/, in dependency
# order: common and frontend know nothing of the others; cli links them into `vgpu`.
set(VGPU_MODULES common trace frontend vm builtins raster device gl replay capture shader_test debugger tools cli)
if(VGPU_FUZZ)
  set(VGPU_MODULES common trace frontend vm builtins raster device gl shader_test)
endif()
foreach(module ${VGPU_MODULES})
  add_subdirectory(${module})
endforeach()
if(VGPU_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(VGPU_TESTS)
  add_subdirectory(tests)
endif()
if(VGPU_BENCH)
  add_subdirectory(bench)
endif()

# cmake --install build --prefix P: P/bin/vgpu, P/lib/vgpu/libOSMesa.so.8 and libGL.so.1, and
# P/lib/pkgconfig/vgpu-gl.pc; `cpack --config build/CPackConfig.cmake` makes a .deb of the same.
include(GNUInstallDirs)
if(TARGET vgpu)  # not in the fuzz build, which builds only the libFuzzer targets' modules
  install(TARGETS vgpu RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
endif()
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME vgpu)
set(CPACK_PACKAGE_CONTACT "vgpu maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "GLSL shader interpreter and virtual GPU, also as an OpenGL 2.1 library")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
include(CPack)
