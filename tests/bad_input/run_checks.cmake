# Runs one bad input through the normal build and checks that it fails cleanly: `vgpu run` (for
# .shader_test) or `vgpu compile` (for .vert/.frag) exits with status 1, within the time limit, and
# prints every "# expect: REGEX" line of the file's head. "# env: NAME=VALUE" lines set the
# environment (VGPU_MAX_MEMORY) first.
#   cmake -DVGPU=path/to/vgpu -DINPUT=file -P run_checks.cmake
file(STRINGS ${INPUT} header LIMIT_COUNT 6)
set(expects "")
foreach(line IN LISTS header)
  if(line MATCHES "^# expect: (.*)$")
    list(APPEND expects "${CMAKE_MATCH_1}")
  elseif(line MATCHES "^# env: ([A-Z_]+)=(.*)$")
    set(ENV{${CMAKE_MATCH_1}} "${CMAKE_MATCH_2}")
  endif()
endforeach()
if(INPUT MATCHES "\\.shader_test$")
  set(command ${VGPU} run ${INPUT})
else()
  set(command ${VGPU} compile ${INPUT})
endif()
get_filename_component(dir ${INPUT} DIRECTORY)
execute_process(COMMAND ${command} WORKING_DIRECTORY ${dir} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err TIMEOUT 300)
set(all "${out}${err}")
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "${command}: exit status '${rc}', not 1:\n${all}")
endif()
foreach(pattern IN LISTS expects)
  if(NOT all MATCHES "${pattern}")
    message(FATAL_ERROR "${command}: expected '${pattern}' in:\n${all}")
  endif()
endforeach()
