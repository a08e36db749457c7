include(GoogleTest)

add_subdirectory(support)

# One precompiled header for every test executable: GoogleTest and Eigen are parsed once per build
# instead of once per test file (about a third of a test file's compile time, twice in CI: the
# release and the sanitizer builds).
add_library(articula_test_pch STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/pch.cpp)
target_link_libraries(articula_test_pch PRIVATE GTest::gtest GTest::gmock Eigen3::Eigen articula::warnings)
target_precompile_headers(articula_test_pch PRIVATE
  <gtest/gtest.h> <gmock/gmock.h> <Eigen/Geometry> <Eigen/Dense>
  <algorithm> <cmath> <filesystem> <fstream> <string> <vector>)

# articula_test(MODULE [RUNS_ARTICULA] [LIBS targets...] [LABELS more...]): one test executable
# per folder tests/MODULE/, built from its .cpp files, every test labelled MODULE (so `ctest -L
# MODULE` runs that module alone) and LABELS (`gl`: the tests that need an OSMesa context, so that
# `ctest -LE gl` runs every test that needs none). RUNS_ARTICULA: end-to-end tests that run the
# real executable (built before them).
# Tests find the repository, the build tree and the executable through support/paths.hpp, which
# reads test_paths.txt (written below) beside the test executables: no path is compiled into a
# test, so their objects are the same in every checkout and a compiler cache shares them.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_paths.txt
  CONTENT "${PROJECT_SOURCE_DIR}\n${PROJECT_BINARY_DIR}\n$<TARGET_FILE:articula>\n")

function(articula_test module)
  cmake_parse_arguments(ARG "RUNS_ARTICULA" "" "LIBS;LABELS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${module} ${sources})
  target_precompile_headers(test_${module} REUSE_FROM articula_test_pch)
  target_link_libraries(test_${module} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main articula::warnings)
  target_include_directories(test_${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_${module} PRIVATE articula::test_support)
  if(ARG_RUNS_ARTICULA)
    add_dependencies(test_${module} articula)
  endif()
  gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60 TEST_LIST test_${module}_TESTS
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR} PROPERTIES LABELS ${module})
  # gtest_discover_tests (CMake 3.25) turns a list in PROPERTIES into separate words, so a second
  # label would be lost: this file, which ctest includes after the discovered tests, adds them.
  if(ARG_LABELS)
    set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/test_${module}_labels.cmake)
    file(WRITE ${labels_file} "set_tests_properties(\${test_${module}_TESTS} PROPERTIES LABELS \"${module};${ARG_LABELS}\")\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
  endif()
endfunction()

articula_test(kinematics LIBS articula::kinematics)
target_link_libraries(test_kinematics PRIVATE articula::counting_allocator)  # allocation_test.cpp
articula_test(animation LIBS articula::animation)
articula_test(geometry LIBS articula::geometry)
articula_test(image LIBS articula::image)
articula_test(scene LIBS articula::scene)
# urdfdom, the reference URDF parser, only as the independent side of urdf_fk_test.cpp.
find_package(urdfdom REQUIRED)
target_include_directories(test_scene SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(test_scene PRIVATE ${urdfdom_LIBRARIES})
articula_test(io LIBS articula::io)
# OpenEXR's own reader, as the independent side of exr_test.cpp.
target_link_libraries(test_io PRIVATE OpenEXR::OpenEXR)
articula_test(canvas LIBS articula::canvas)
articula_test(render LIBS articula::render LABELS gl)
articula_test(pipeline LIBS articula::pipeline)
target_link_libraries(test_pipeline PRIVATE nlohmann_json::nlohmann_json)  # reading sidecars back
# The command line end to end: tests/commands on what fails or answers before a GL context is made
# (usage, pose, the bad corpus of scenes and command lines, no context to be had), tests/cli on the
# runs that make one; both are labelled cli.
articula_test(commands RUNS_ARTICULA LIBS articula::cli articula::render LABELS cli)
articula_test(cli RUNS_ARTICULA LIBS articula::io articula::image articula::render LABELS gl)
target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json OpenEXR::OpenEXR)  # passes_test.cpp reads back
articula_test(golden RUNS_ARTICULA LIBS articula::pipeline LABELS gl)
