# The GL library: its table inside the project (vgpu_gl objects) and the C API of the built
# libOSMesa.so.8 called as a program calls it, bad input included (under ASan+UBSan in CI).
add_executable(vgpu_gl_table_tests gl_table_test.cpp)
target_link_libraries(vgpu_gl_table_tests PRIVATE vgpu_gl GTest::gtest_main)
vgpu_target(vgpu_gl_table_tests)
gtest_discover_tests(vgpu_gl_table_tests DISCOVERY_TIMEOUT 60)

add_executable(vgpu_osmesa_api_tests osmesa_api_test.cpp osmesa_eval_pixel_map_test.cpp osmesa_compressed_test.cpp osmesa_share_test.cpp
               osmesa_pbo_test.cpp osmesa_srgb_test.cpp osmesa_pixel_state_test.cpp)
target_link_libraries(vgpu_osmesa_api_tests PRIVATE vgpu_osmesa GTest::gtest_main Threads::Threads)
vgpu_target(vgpu_osmesa_api_tests)
gtest_discover_tests(vgpu_osmesa_api_tests DISCOVERY_TIMEOUT 60)

# The README's list of the functions not implemented is the table's (gl/update_readme.sh writes it).
add_test(NAME gl.readme_missing_functions COMMAND ${PROJECT_SOURCE_DIR}/gl/update_readme.sh --check ${CMAKE_BINARY_DIR})

# Real programs, each run unchanged on Mesa's libOSMesa and on vgpu's, images compared:
# vgpu_gl_program(NAME "COMPARE OPTIONS" PROGRAM [ARGS...]) and, for a C program of programs/,
# vgpu_gl_c_program(NAME [LIBRARIES...]) builds it.
function(vgpu_gl_program name compare)
  add_test(NAME gl.program.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_program.sh $<TARGET_FILE:vgpu> ${CMAKE_CURRENT_BINARY_DIR}/programs
                   ${name} "${compare}" ${ARGN})
  set_tests_properties(gl.program.${name} PROPERTIES LABELS mesa TIMEOUT 120)
endfunction()
function(vgpu_gl_c_program name)
  add_executable(${name} programs/${name}.c)
  target_link_libraries(${name} PRIVATE ${ARGN} ${VGPU_SYSTEM_OSMESA} PNG::PNG m)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
endfunction()

find_library(VGPU_SYSTEM_OSMESA OSMesa)
if(VGPU_SYSTEM_OSMESA)
  # The highlight of the per-pixel Phong tile differs by a few pixels (pow near its peak).
  vgpu_gl_c_program(lecture_scenes)
  vgpu_gl_program(lecture_scenes "--allow 0.05" $<TARGET_FILE:lecture_scenes>)
  vgpu_gl_c_program(classic_scenes)
  vgpu_gl_program(classic_scenes "" $<TARGET_FILE:classic_scenes>)
  # Evaluators (curves, a lit surface with GL_AUTO_NORMAL, glEvalCoord in a display list) and
  # glDrawPixels through the pixel maps.
  vgpu_gl_c_program(eval_scenes)
  vgpu_gl_program(eval_scenes "" $<TARGET_FILE:eval_scenes>)
  # Pixel buffer objects: glReadPixels and glGetTexImage into pack buffers, glDrawPixels,
  # glTexImage2D, glTexSubImage2D, glBitmap and glPolygonStipple from unpack buffers, a display
  # list compiled from one.
  vgpu_gl_c_program(pixel_buffer_scenes)
  vgpu_gl_program(pixel_buffer_scenes "" $<TARGET_FILE:pixel_buffer_scenes>)
  # sRGB textures: filtered after the conversion, through the fixed function and GLSL, mipmapped,
  # rendered into through a framebuffer object.
  vgpu_gl_c_program(srgb_scenes)
  vgpu_gl_program(srgb_scenes "" $<TARGET_FILE:srgb_scenes>)
  # 4x multisampling: coverage, depth and stencil per sample, alpha-to-coverage, glSampleCoverage,
  # the resolve by glBlitFramebuffer.
  vgpu_gl_c_program(msaa_scene)
  vgpu_gl_program(msaa_scene "" $<TARGET_FILE:msaa_scene>)
  # MuJoCo's renderer (libmujoco-dev): framebuffer objects (an offscreen renderbuffer framebuffer,
  # 4x multisampled as MuJoCo's default has it and single-sampled, and a depth-texture shadow
  # map), stencil reflections, display lists, bitmap fonts.
  find_library(VGPU_MUJOCO mujoco)
  if(VGPU_MUJOCO)
    vgpu_gl_c_program(mujoco_scene ${VGPU_MUJOCO})
    # It takes only the PNG writer of osmesa_program.h (MuJoCo makes no context of its own).
    target_compile_options(mujoco_scene PRIVATE -Wno-unused-function)
    vgpu_gl_program(mujoco_scene "" $<TARGET_FILE:mujoco_scene> ${CMAKE_CURRENT_SOURCE_DIR}/programs/mujoco_scene.xml)
    vgpu_gl_program(mujoco_scene_single_sample "" $<TARGET_FILE:mujoco_scene>
                    ${CMAKE_CURRENT_SOURCE_DIR}/programs/mujoco_scene.xml --offsamples 0)
  elseif("$ENV{VGPU_REQUIRE_DEPENDENCIES}" STREQUAL "1")
    message(FATAL_ERROR "vgpu: MuJoCo (libmujoco-dev) not found: the MuJoCo program test needs it")
  endif()
  # PyOpenGL (python3-opengl) over OSMesa: GLU's quadrics draw in immediate mode.
  if(EXISTS /usr/lib/python3/dist-packages/OpenGL)
    vgpu_gl_program(pyopengl_scene "" /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/programs/pyopengl_scene.py)
  elseif("$ENV{VGPU_REQUIRE_DEPENDENCIES}" STREQUAL "1")
    message(FATAL_ERROR "vgpu: PyOpenGL (python3-opengl) not found: the PyOpenGL program test needs it")
  endif()
elseif("$ENV{VGPU_REQUIRE_DEPENDENCIES}" STREQUAL "1")
  message(FATAL_ERROR "vgpu: Mesa's libOSMesa (libosmesa6-dev) not found: the GL program tests need it")
else()
  message(STATUS "vgpu: Mesa's libOSMesa not found, the GL program tests are not built")
endif()
