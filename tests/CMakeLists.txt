# Unit tests mirror the modules: tests/<module>/ for each library; tests/support/ holds the
# helpers several of them share (a recording fake device, running a shader_test text).
include(GoogleTest)
foreach(module trace replay capture frontend vm builtins raster device gl shader_test debugger tools samples bad_input soak)
  add_subdirectory(${module})
endforeach()
