# What the tests (and the benchmarks) share: headers included as "support/xxx.hpp".
# eigen_compare.hpp also needs GoogleTest, which every test links and the benchmarks do not use;
# paths.hpp reads the test_paths.txt that tests/CMakeLists.txt writes beside the tests.
add_library(articula_test_support INTERFACE)
add_library(articula::test_support ALIAS articula_test_support)
target_include_directories(articula_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(articula_test_support INTERFACE articula::kinematics)

# The counting operator new and delete (support/counting_allocator.hpp): an object library, so that
# its replacements land in every program that links it, and in each program once.
add_library(articula_counting_allocator OBJECT counting_allocator.cpp)
add_library(articula::counting_allocator ALIAS articula_counting_allocator)
target_link_libraries(articula_counting_allocator PUBLIC articula::test_support PRIVATE articula::warnings)
