# libFuzzer targets (clang only): configure with the `fuzz` preset, which compiles everything with
# -fsanitize=fuzzer-no-link,address,undefined so that the libraries under test report coverage
# (and without -fsanitize=alignment, whose checks crash clang 14 on Eigen-aligned code); the
# targets themselves link libFuzzer's main. scripts/fuzz builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ARTICULA_FUZZ needs clang++ (libFuzzer): use `cmake --preset fuzz`")
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
  message(WARNING "ARTICULA_FUZZ without -fsanitize=fuzzer-no-link in CMAKE_CXX_FLAGS: the libraries give "
                  "libFuzzer no coverage (use `cmake --preset fuzz`)")
endif()

# articula_fuzzer(NAME LIBS...): fuzz/NAME.cpp -> build/fuzz/fuzz/NAME
function(articula_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} articula::warnings)
  # The sanitizers come with CMAKE_CXX_FLAGS (the preset); this adds libFuzzer and its main.
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE ARTICULA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

articula_fuzzer(fuzz_scene_loader articula::scene)
articula_fuzzer(fuzz_mesh_loader articula::io)
