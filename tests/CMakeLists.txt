include(GoogleTest)

# articula_test(MODULE [LIBS targets...]): one test executable per folder tests/MODULE/, built from
# its .cpp files, every test labelled MODULE so `ctest -L MODULE` runs that module alone.
# ARTICULA_SOURCE_DIR and ARTICULA_BINARY_DIR let tests find files in the repository and write
# into the build tree.
function(articula_test module)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${module} ${sources})
  target_link_libraries(test_${module} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main articula::warnings)
  target_include_directories(test_${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${module} PRIVATE
    ARTICULA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ARTICULA_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(module STREQUAL "cli")  # end-to-end tests run the real executable
    target_compile_definitions(test_${module} PRIVATE ARTICULA_EXE="$<TARGET_FILE:articula>")
    add_dependencies(test_${module} articula)
  endif()
  # A list inside PROPERTIES would be flattened into separate arguments: escape its separators.
  set(labels ${module} ${ARG_LABELS})
  string(REPLACE ";" "\\;" labels "${labels}")
  gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR} PROPERTIES LABELS "${labels}")
endfunction()

articula_test(kinematics LIBS articula::kinematics)
articula_test(animation LIBS articula::animation)
articula_test(geometry LIBS articula::geometry)
articula_test(image LIBS articula::image)
articula_test(scene LIBS articula::scene)
articula_test(io LIBS articula::io)
articula_test(canvas LIBS articula::canvas)
articula_test(render LIBS articula::render LABELS gl)
articula_test(cli LIBS articula::cli articula::io articula::image LABELS gl)
articula_test(golden LIBS articula::cli articula::io articula::image LABELS gl)
