# `vgpu compare A.png B.png` as a user runs it, on images `vgpu render` makes: a 4x4 red one and a
# 4x4 one of red 0.25 (64 after rounding, so every pixel's red differs by 191), compared with
# themselves, with each other, with a tolerance that admits the difference, and with a file that
# is not there.
#   cmake -DVGPU=path/to/vgpu -DDATA=tests/tools/data -DOUT=dir -P compare_cli.cmake
file(MAKE_DIRECTORY ${OUT})
foreach(image red:1 dim:0.25)
  string(REPLACE ":" ";" pair ${image})
  list(GET pair 0 name)
  list(GET pair 1 red)
  execute_process(COMMAND ${VGPU} render --frag ${DATA}/colour.frag --size 4x4 "--uniform" "color=${red} 0 0 1"
                          -o ${OUT}/${name}.png RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "vgpu render ${name}: exit ${rc}: ${err}")
  endif()
endforeach()

# Runs vgpu compare with ARGN and checks its exit status and every regular expression of EXPECT.
function(compare status)
  cmake_parse_arguments(C "" "" "ARGS;EXPECT" ${ARGN})
  execute_process(COMMAND ${VGPU} compare ${C_ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL status)
    message(FATAL_ERROR "vgpu compare ${C_ARGS}: exit status ${rc}, not ${status}:\n${out}${err}")
  endif()
  foreach(pattern IN LISTS C_EXPECT)
    if(NOT "${out}${err}" MATCHES "${pattern}")
      message(FATAL_ERROR "vgpu compare ${C_ARGS}: expected '${pattern}' in:\n${out}${err}")
    endif()
  endforeach()
endfunction()

compare(0 ARGS ${OUT}/red.png ${OUT}/red.png EXPECT "differing pixels: 0 of 16" "agree")
compare(1 ARGS ${OUT}/red.png ${OUT}/dim.png --diff ${OUT}/diff.png
        EXPECT "max channel difference: 191 \\(r 191, g 0, b 0, a 0\\)" "differing pixels: 16 of 16"
               "PSNR: 8.53 dB" "differ")  # 10 log10(255^2 / (191^2 / 4)): one channel of four
if(NOT EXISTS ${OUT}/diff.png)
  message(FATAL_ERROR "vgpu compare --diff wrote no ${OUT}/diff.png")
endif()
compare(0 ARGS ${OUT}/red.png ${OUT}/dim.png --tolerance 191 EXPECT "0 beyond the tolerance")
compare(1 ARGS ${OUT}/red.png ${OUT}/dim.png --tolerance 190 EXPECT "16 beyond the tolerance")
compare(2 ARGS ${OUT}/red.png ${OUT}/missing.png EXPECT "missing.png")
