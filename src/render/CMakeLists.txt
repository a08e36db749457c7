articula_module(render PUBLIC_DEPS articula::geometry articula::image articula::common Eigen3::Eigen
  PRIVATE_DEPS OpenGL::EGL meshoptimizer::meshoptimizer)

# The GL entry points come from a glad loader generated into the build tree (never committed):
# each back end fills its pointers through its own get-proc-address, so nothing links libGL,
# libOpenGL or libOSMesa for gl* symbols. render/gl.hpp includes its header, which tests use too.
enable_language(C)
set(glad_dir ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(OUTPUT ${glad_dir}/src/gl.c ${glad_dir}/include/glad/gl.h
  COMMAND ${ARTICULA_GLAD} --quiet --reproducible --api gl:core=3.3 --extensions= --out-path ${glad_dir} c
  COMMENT "Generating the OpenGL 3.3 core loader with glad" VERBATIM)
add_library(articula_gl_loader STATIC ${glad_dir}/src/gl.c)
target_include_directories(articula_gl_loader SYSTEM PUBLIC ${glad_dir}/include)
set_target_properties(articula_gl_loader PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(articula_render PUBLIC articula_gl_loader)

if(ARTICULA_OSMESA_FOUND)
  # Its header only: osmesa_context.cpp opens the library when a context is first asked for.
  target_include_directories(articula_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_link_libraries(articula_render PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(articula_render PRIVATE ARTICULA_WITH_OSMESA=1
    ARTICULA_OSMESA_LIBRARY="${ARTICULA_OSMESA_LIBRARY}")
else()
  get_target_property(render_sources articula_render SOURCES)
  list(FILTER render_sources EXCLUDE REGEX "/osmesa_context\\.cpp$")
  set_property(TARGET articula_render PROPERTY SOURCES ${render_sources})
  target_compile_definitions(articula_render PRIVATE ARTICULA_WITH_OSMESA=0)
endif()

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
