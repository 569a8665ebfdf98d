# Runs `vgpu compile` on inputs that must fail and checks the message and exit status.
function(expect_failure file pattern)
  execute_process(COMMAND ${VGPU} compile ${file} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  TIMEOUT 60)
  if(rc EQUAL 0)
    message(FATAL_ERROR "vgpu compile ${file} exited 0")
  endif()
  if(NOT rc MATCHES "^[0-9]+$")
    message(FATAL_ERROR "vgpu compile ${file} did not exit normally: ${rc}")
  endif()
  if(NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "vgpu compile ${file}: expected '${pattern}' in:\n${err}")
  endif()
endfunction()
expect_failure(${SRC}/bad_input/syntax_error_line3.frag "syntax_error_line3.frag:3: error: ")
expect_failure(${SRC}/bad_input/missing.frag "missing.frag: error: cannot read file")
expect_failure(${SRC}/bad_input/binary_garbage.frag "binary_garbage.frag:[0-9]+: error: ")
expect_failure(${SRC}/bad_input/empty.frag "empty.frag: error: .*empty")

# -c compiles each unit on its own without linking: a unit with no main() compiles,
# its errors still fail, and linking it (no -c) reports the missing entry point.
execute_process(COMMAND ${VGPU} compile -c ${SRC}/shaders/helper_unit.frag RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 0 OR NOT out MATCHES "helper_unit.frag: fragment shader unit, GLSL 110, compiled \\(not linked\\)")
  message(FATAL_ERROR "vgpu compile -c helper_unit.frag: exit ${rc}\n${out}${err}")
endif()
execute_process(COMMAND ${VGPU} compile ${SRC}/shaders/helper_unit.frag RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err TIMEOUT 60)
if(rc EQUAL 0 OR NOT err MATCHES "entry point")
  message(FATAL_ERROR "vgpu compile helper_unit.frag (linked) should fail on the missing main: ${rc}\n${err}")
endif()
function(expect_failure_c file pattern)
  execute_process(COMMAND ${VGPU} compile -c ${file} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  TIMEOUT 60)
  if(NOT rc EQUAL 1 OR NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "vgpu compile -c ${file}: exit ${rc}, expected '${pattern}' in:\n${err}")
  endif()
endfunction()
expect_failure_c(${SRC}/bad_input/syntax_error_line3.frag "syntax_error_line3.frag:3: error: ")

# -o writes SPIR-V that SPIRV-Tools' validator accepts for OpenGL 4.5.
set(out ${CMAKE_CURRENT_BINARY_DIR}/normals_cli_test.spv)
execute_process(COMMAND ${VGPU} compile ${SRC}/shaders/normals.vert -o ${out} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "vgpu compile -o failed")
endif()
find_program(SPIRV_VAL spirv-val REQUIRED)
execute_process(COMMAND ${SPIRV_VAL} --target-env opengl4.5 ${out} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "spirv-val rejected vgpu's output: ${err}")
endif()

# Argument errors: exit status 2 and a message naming the option.
function(expect_usage_error pattern)
  execute_process(COMMAND ${VGPU} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "vgpu ${ARGN} exited ${rc}, not 2")
  endif()
  if(NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "vgpu ${ARGN}: expected '${pattern}' in:\n${err}")
  endif()
endfunction()
expect_usage_error("vgpu compile: --version takes a whole number of at least 100, not 'x'"
                   compile --version x ${SRC}/shaders/normals.vert)
expect_usage_error("vgpu compile: -o needs a value" compile ${SRC}/shaders/normals.vert -o)
expect_usage_error("vgpu run: one test file at a time" run a.shader_test b.shader_test)
expect_usage_error("vgpu conformance: -j takes a whole number of at least 1, not '0'" conformance -j0)
expect_usage_error("vgpu render: unknown option '--bogus'" render --bogus)
expect_usage_error("vgpu compile: -c makes no SPIR-V" compile -c ${SRC}/shaders/normals.vert --dis)

# --bytecode prints the VM's lowered instructions: handler names, operands, source lines.
execute_process(COMMAND ${VGPU} compile ${SRC}/shaders/normals.vert --bytecode RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "vgpu compile --bytecode failed (${rc}): ${err}")
endif()
foreach(pattern
    "normals\\.vert:4 +FAdd +%[0-9]+ = %[0-9]+, %[0-9]+, n=3 +; OpFAdd"
    "normals\\.vert:4 +FClamp +%[0-9]+ = %[0-9]+, %[0-9]+, %[0-9]+, n=3 +; OpExtInst"
    "normals\\.vert:5 +LoadUniform +%[0-9]+ = gl_ModelViewProjectionMatrix, off=0, n=16"
    "normals\\.vert:5 +MatrixTimesVector +%[0-9]+ = %[0-9]+, %[0-9]+, n=4, rows=4"
    "normals\\.vert:5 +StoreStatic +gl_Position, off=0, %[0-9]+, n=4"
    "function main \\(entry point\\)")
  if(NOT out MATCHES "${pattern}")
    message(FATAL_ERROR "vgpu compile --bytecode: expected '${pattern}' in:\n${out}")
  endif()
endforeach()
# glslparsertest: the unit compiled alone; --check-link also links it alone; a GLSL version
# above 1.20 or a required extension is a skip (77). The result line is piglit's.
function(expect_parser_result code result)
  execute_process(COMMAND ${VGPU} glslparsertest ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  TIMEOUT 60)
  if(NOT rc EQUAL ${code} OR NOT out MATCHES "PIGLIT: {\"result\": \"${result}\" }")
    message(FATAL_ERROR "vgpu glslparsertest ${ARGN}: exit ${rc}, expected ${code} and ${result}:\n${out}${err}")
  endif()
endfunction()
set(unit ${SRC}/shaders/parser_unit.frag)
expect_parser_result(0 pass ${unit} pass 1.20)
expect_parser_result(1 fail ${unit} fail 1.20)
expect_parser_result(1 fail ${unit} pass 1.20 --check-link)
expect_parser_result(0 pass ${unit} fail 1.20 --check-link)
expect_parser_result(77 skip ${unit} pass 1.30)
expect_parser_result(77 skip ${unit} pass 1.20 GL_ARB_gpu_shader5)
expect_parser_result(0 pass ${unit} pass 1.20 !GL_ARB_gpu_shader5)
expect_parser_result(0 pass ${SRC}/bad_input/syntax_error_line3.frag fail)
