# Google Benchmark programs for the pure core; whole-render benchmarks are scripts in this folder.
# Build with the release preset; run e.g. build/release/bench/bench_kinematics.
function(articula_bench name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    add_executable(bench_${name} ${name}.cpp)
    target_link_libraries(bench_${name} PRIVATE ${ARG_LIBS} benchmark::benchmark articula::warnings)
  endif()
endfunction()

# The published robot tables and the counting allocator are the tests' (tests/support/); a build
# without tests still needs them here.
if(NOT TARGET articula::test_support)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_BINARY_DIR}/tests/support)
endif()

find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  articula_bench(kinematics LIBS articula::kinematics articula::test_support
                 articula::counting_allocator ${orocos_kdl_LIBRARIES})
  if(TARGET bench_kinematics)
    target_include_directories(bench_kinematics SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  endif()
else()
  message(STATUS "orocos_kdl not found: bench_kinematics is not built (scripts/setup installs liborocos-kdl-dev)")
endif()
articula_bench(animation LIBS articula::animation)
articula_bench(render_stages LIBS articula::pipeline)
articula_bench(urdf_load LIBS articula::pipeline articula::io)
articula_bench(image LIBS articula::image)
if(TARGET bench_urdf_load)  # BM_Ur5SweepStage reads the vendored UR5 from the source tree
  target_compile_definitions(bench_urdf_load PRIVATE ARTICULA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
