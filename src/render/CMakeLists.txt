articula_module(render PUBLIC_DEPS articula::geometry articula::image articula::common Eigen3::Eigen PRIVATE_DEPS PkgConfig::OSMESA)

# Shaders are embedded at build time (shaders.cpp includes the generated table), so the
# executable needs no source tree and no working directory at run time.
file(GLOB shader_files CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/shaders/*.glsl ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag)
list(SORT shader_files)
set(shader_table ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_shaders.inc)
string(REPLACE ";" "|" shader_list "${shader_files}")
add_custom_command(OUTPUT ${shader_table}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${shader_table} -DINPUTS=${shader_list}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${shader_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders/ into the render library" VERBATIM)
target_sources(articula_render PRIVATE ${shader_table})
target_include_directories(articula_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
