# The GL library: its table inside the project (vgpu_gl objects) and the C API of the built
# libOSMesa.so.8 called as a program calls it, bad input included (under ASan+UBSan in CI).
add_executable(vgpu_gl_table_tests gl_table_test.cpp)
target_link_libraries(vgpu_gl_table_tests PRIVATE vgpu_gl GTest::gtest_main)
vgpu_target(vgpu_gl_table_tests)
gtest_discover_tests(vgpu_gl_table_tests DISCOVERY_TIMEOUT 60)

add_executable(vgpu_osmesa_api_tests osmesa_api_test.cpp)
target_link_libraries(vgpu_osmesa_api_tests PRIVATE vgpu_osmesa GTest::gtest_main Threads::Threads)
vgpu_target(vgpu_osmesa_api_tests)
gtest_discover_tests(vgpu_osmesa_api_tests DISCOVERY_TIMEOUT 60)

# Real programs, each run unchanged on Mesa's libOSMesa and on vgpu's, images compared.
find_library(VGPU_SYSTEM_OSMESA OSMesa)
if(VGPU_SYSTEM_OSMESA)
  add_executable(lecture_scenes programs/lecture_scenes.c)
  target_link_libraries(lecture_scenes PRIVATE ${VGPU_SYSTEM_OSMESA} PNG::PNG m)
  target_compile_options(lecture_scenes PRIVATE -Wall -Wextra)
  # The highlight of the per-pixel Phong tile differs by a few pixels (pow near its peak).
  add_test(NAME gl.program.lecture_scenes
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_program.sh $<TARGET_FILE:vgpu> ${CMAKE_CURRENT_BINARY_DIR}/programs
                   lecture_scenes "--allow 0.05" $<TARGET_FILE:lecture_scenes>)
  set_tests_properties(gl.program.lecture_scenes PROPERTIES LABELS mesa TIMEOUT 120)
  add_executable(classic_scenes programs/classic_scenes.c)
  target_link_libraries(classic_scenes PRIVATE ${VGPU_SYSTEM_OSMESA} PNG::PNG m)
  target_compile_options(classic_scenes PRIVATE -Wall -Wextra)
  add_test(NAME gl.program.classic_scenes
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_program.sh $<TARGET_FILE:vgpu> ${CMAKE_CURRENT_BINARY_DIR}/programs
                   classic_scenes "" $<TARGET_FILE:classic_scenes>)
  set_tests_properties(gl.program.classic_scenes PROPERTIES LABELS mesa TIMEOUT 120)
  # MuJoCo's renderer (libmujoco-dev): framebuffer objects (an offscreen renderbuffer framebuffer
  # and a depth-texture shadow map), stencil reflections, display lists, bitmap fonts. The scene
  # is single-sampled (vgpu has no multisampling); the images agree within 2/255 on a few pixels.
  find_library(VGPU_MUJOCO mujoco)
  if(VGPU_MUJOCO)
    add_executable(mujoco_scene programs/mujoco_scene.c)
    target_link_libraries(mujoco_scene PRIVATE ${VGPU_MUJOCO} ${VGPU_SYSTEM_OSMESA} PNG::PNG m)
    # It takes only the PNG writer of osmesa_program.h (MuJoCo makes no context of its own).
    target_compile_options(mujoco_scene PRIVATE -Wall -Wextra -Wno-unused-function)
    add_test(NAME gl.program.mujoco_scene
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_program.sh $<TARGET_FILE:vgpu> ${CMAKE_CURRENT_BINARY_DIR}/programs
                     mujoco_scene "" $<TARGET_FILE:mujoco_scene> ${CMAKE_CURRENT_SOURCE_DIR}/programs/mujoco_scene.xml)
    set_tests_properties(gl.program.mujoco_scene PROPERTIES LABELS mesa TIMEOUT 120)
  elseif("$ENV{VGPU_REQUIRE_DEPENDENCIES}" STREQUAL "1")
    message(FATAL_ERROR "vgpu: MuJoCo (libmujoco-dev) not found: the MuJoCo program test needs it")
  endif()
  # PyOpenGL (python3-opengl) over OSMesa: GLU's quadrics draw in immediate mode.
  if(EXISTS /usr/lib/python3/dist-packages/OpenGL)
    add_test(NAME gl.program.pyopengl_scene
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_program.sh $<TARGET_FILE:vgpu> ${CMAKE_CURRENT_BINARY_DIR}/programs
                     pyopengl_scene "" /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/programs/pyopengl_scene.py)
    set_tests_properties(gl.program.pyopengl_scene PROPERTIES LABELS mesa TIMEOUT 120)
  elseif("$ENV{VGPU_REQUIRE_DEPENDENCIES}" STREQUAL "1")
    message(FATAL_ERROR "vgpu: PyOpenGL (python3-opengl) not found: the PyOpenGL program test needs it")
  endif()
elseif("$ENV{VGPU_REQUIRE_DEPENDENCIES}" STREQUAL "1")
  message(FATAL_ERROR "vgpu: Mesa's libOSMesa (libosmesa6-dev) not found: the GL program tests need it")
else()
  message(STATUS "vgpu: Mesa's libOSMesa not found, the GL program tests are not built")
endif()
