set(SPV_HEADER /usr/include/spirv/unified1/spirv.hpp)
foreach(hdr ${SPIRV-Headers_INCLUDE_DIRS} /usr/include)
  if(EXISTS ${hdr}/spirv/unified1/spirv.hpp)
    set(SPV_HEADER ${hdr}/spirv/unified1/spirv.hpp)
    break()
  endif()
endforeach()

# Opcode and capability names come from the SPIR-V header so that every
# "unsupported: OpX" message names the instruction exactly as the spec does.
set(VM_GEN ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${VM_GEN})
file(STRINGS ${SPV_HEADER} spv_lines REGEX "^    (Op|Capability)[A-Za-z0-9_]+ = [0-9]+,$")
set(op_rows "")
set(cap_rows "")
foreach(line IN LISTS spv_lines)
  if(line MATCHES "^    (Op[A-Za-z0-9_]+) = ([0-9]+),$")
    string(APPEND op_rows "{${CMAKE_MATCH_2}u, \"${CMAKE_MATCH_1}\"},\n")
  elseif(line MATCHES "^    Capability([A-Za-z0-9_]+) = ([0-9]+),$")
    string(APPEND cap_rows "{${CMAKE_MATCH_2}u, \"${CMAKE_MATCH_1}\"},\n")
  endif()
endforeach()
file(CONFIGURE OUTPUT ${VM_GEN}/spv_names.inc CONTENT
  "// Generated from ${SPV_HEADER}\nstatic const NameRow kOpNames[] = {\n${op_rows}};\nstatic const NameRow kCapNames[] = {\n${cap_rows}};\n")

# The handlers again for AVX2 and for AVX-512 (see src/handlers.h): each family file is
# included by a generated file that includes the library headers first (their inline
# functions stay baseline code) and then switches the target for internal.h's helpers (in a
# namespace of their own) and the family's handlers (GCC's target pragma; clang's attribute
# push, since clang ignores that pragma). The AVX-512 build asks for 512-bit vectors (GCC
# prefers 256 by default); no build enables FMA.
set(VM_ISA_SOURCES "")
set(VM_GCC_TARGET_avx2 "avx2")
set(VM_CLANG_TARGET_avx2 "avx2")
set(VM_GCC_TARGET_avx512 "avx2,avx512f,avx512vl,avx512bw,avx512dq,prefer-vector-width=512")
set(VM_CLANG_TARGET_avx512 "avx2,avx512f,avx512vl,avx512bw,avx512dq")
foreach(isa avx2 avx512)
  foreach(family arith composite memory glsl derivative image)
    file(CONFIGURE OUTPUT ${VM_GEN}/${isa}_ops_${family}.cpp CONTENT
      "// Generated: vm/src/ops_${family}.cpp's handlers compiled for ${isa}.\n#define VGPU_HANDLERS_ONLY\n#define VGPU_HANDLERS_ISA ${isa}\n#include <spirv/unified1/GLSL.std.450.h>\n#include <spirv/unified1/spirv.hpp>\n#include <algorithm>\n#include <cmath>\n#include <limits>\n#include <map>\n#include <tuple>\n#include <unordered_map>\n#include <unordered_set>\n#include <xmmintrin.h>\n#include \"handlers.h\"\n#include \"vgpu/vm.h\"\n#if defined(__clang__)\n#pragma clang attribute push (__attribute__((target(\"${VM_CLANG_TARGET_${isa}}\"))), apply_to = function)\n#else\n#pragma GCC target(\"${VM_GCC_TARGET_${isa}}\")\n#endif\n#include \"internal.h\"\n#pragma GCC diagnostic ignored \"-Wunused-function\"\n#include \"ops_${family}.cpp\"\n#if defined(__clang__)\n#pragma clang attribute pop\n#endif\n")
    list(APPEND VM_ISA_SOURCES ${VM_GEN}/${isa}_ops_${family}.cpp)
  endforeach()
endforeach()

add_library(vgpu_vm
  src/names.cpp
  src/loader.cpp
  src/lower_cfg.cpp
  src/program.cpp
  src/executor.cpp
  src/ops_arith.cpp
  src/ops_composite.cpp
  src/ops_memory.cpp
  src/ops_glsl.cpp
  src/ops_derivative.cpp
  src/ops_image.cpp
  src/handlers.cpp
  src/bytecode.cpp
  src/debug.cpp
  src/verify.cpp
  src/trace.cpp
  ${VM_ISA_SOURCES}
)
target_include_directories(vgpu_vm PUBLIC include PRIVATE src ${VM_GEN})
target_link_libraries(vgpu_vm PUBLIC vgpu_types PRIVATE SPIRV-Tools-static)
# Registers are one array of 32-bit words read as float, int or uint by handlers.
# No FMA contraction anywhere: every build of the handlers rounds each operation.
target_compile_options(vgpu_vm PRIVATE -fno-strict-aliasing -fno-math-errno -ffp-contract=off
                       $<$<NOT:$<CONFIG:Debug>>:-O3>)
vgpu_target(vgpu_vm)
