# Unit tests mirror the modules: tests/<module>/ for each module being built.
include(GoogleTest)
foreach(module frontend vm builtins raster runtime cli)
  if(module IN_LIST VGPU_MODULES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# Whole-program tests of the samples (need the vgpu executable).
if("cli" IN_LIST VGPU_MODULES)
  add_subdirectory(samples)
endif()
