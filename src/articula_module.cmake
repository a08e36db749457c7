# articula_module(NAME [PUBLIC_DEPS targets...] [PRIVATE_DEPS targets...])
# One static library per module folder, built from the folder's .cpp files, with the alias
# articula::NAME. Headers are included as "module/header.hpp" relative to src/.
# Every module reuses one precompiled header of Eigen and the standard library (parsed once per
# build instead of once per source file).
add_library(articula_pch STATIC ${CMAKE_CURRENT_LIST_DIR}/pch.cpp)
target_link_libraries(articula_pch PRIVATE Eigen3::Eigen articula::warnings)
target_precompile_headers(articula_pch PRIVATE
  <Eigen/Geometry> <algorithm> <array> <cmath> <cstdint> <filesystem> <optional> <span> <string>
  <string_view> <vector>)

function(articula_module name)
  cmake_parse_arguments(ARG "" "" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(sources)
    add_library(articula_${name} STATIC ${sources})
    target_include_directories(articula_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(articula_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS} articula::warnings)
    target_precompile_headers(articula_${name} REUSE_FROM articula_pch)
  else()
    add_library(articula_${name} INTERFACE)
    target_include_directories(articula_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(articula_${name} INTERFACE ${ARG_PUBLIC_DEPS})
  endif()
  add_library(articula::${name} ALIAS articula_${name})
endfunction()
