cmake_minimum_required(VERSION 3.25)
project(articula VERSION 0.1.0 DESCRIPTION "Key-framed articulated figures rendered off-screen" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ARTICULA_WERROR "Treat compiler warnings as errors" OFF)
option(ARTICULA_BUILD_TESTS "Build the tests" ON)
option(ARTICULA_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(ARTICULA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(ARTICULA_FONT "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH
    "TrueType font for text in images (Debian: fonts-dejavu-core)")

# Warnings live in one INTERFACE target that every articula target links.
add_library(articula_warnings INTERFACE)
add_library(articula::warnings ALIAS articula_warnings)
target_compile_options(articula_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Woverloaded-virtual -Wdouble-promotion
  -Wimplicit-fallthrough -Wmisleading-indentation -Wduplicated-cond -Wlogical-op
  $<$<BOOL:${ARTICULA_WERROR}>:-Werror>
  # GCC 12 reports false out-of-bounds copies inside libstdc++'s string concatenation at -O3
  # (GCC bugs 105329 and 105651, fixed in 13), depending on inlining and on the lengths of the
  # literals (the checkout's path among them): warnings, never errors, there.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-error=array-bounds -Wno-error=stringop-overflow -Wno-error=restrict>)

if(ARTICULA_SANITIZE)
  # Without UBSan's vptr check (the dynamic type behind a polymorphic pointer or reference): it
  # costs a quarter of the sanitizer build's compile time (measured on tests/kinematics), and
  # articula's own code has almost no virtual calls or downcasts for it to check.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(assimp REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(Freetype REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# JPEG textures: libjpeg-turbo's TurboJPEG API (Debian: libturbojpeg0-dev), no CMake package.
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)

# OpenGL: entry points through a glad loader generated at build time (src/render), contexts from
# EGL (GLVND's libEGL; the device and surfaceless platforms) and, where the system still has it,
# OSMesa, which Mesa removed in 25.1.
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_program(ARTICULA_GLAD glad DOC "glad 2 loader generator (Debian: python3-glad)")
if(NOT ARTICULA_GLAD)
  message(FATAL_ERROR "glad (the OpenGL loader generator) was not found; Debian: apt install python3-glad")
endif()
set(ARTICULA_WITH_OSMESA AUTO CACHE STRING
    "The OSMesa back end: AUTO (when pkg-config finds osmesa), ON (required) or OFF")
set_property(CACHE ARTICULA_WITH_OSMESA PROPERTY STRINGS AUTO ON OFF)
if(NOT ARTICULA_WITH_OSMESA MATCHES "^(AUTO|ON|OFF)$")
  message(FATAL_ERROR "ARTICULA_WITH_OSMESA is '${ARTICULA_WITH_OSMESA}'; use AUTO, ON or OFF")
endif()
if(ARTICULA_WITH_OSMESA STREQUAL "OFF")
  set(ARTICULA_OSMESA_FOUND FALSE)
  message(STATUS "OSMesa back end: off (ARTICULA_WITH_OSMESA=OFF); EGL only")
else()
  if(ARTICULA_WITH_OSMESA STREQUAL "ON")
    pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  else()
    pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
  endif()
  set(ARTICULA_OSMESA_FOUND ${OSMESA_FOUND})
  # The file opened at run time: the one pkg-config found (by its soname, which Debian's
  # libosmesa6 installs), else the soname alone, for the loader to find.
  set(osmesa_library "libOSMesa.so.8")
  if(OSMESA_FOUND AND EXISTS "${OSMESA_LIBDIR}/libOSMesa.so.8")
    set(osmesa_library "${OSMESA_LIBDIR}/libOSMesa.so.8")
  endif()
  set(ARTICULA_OSMESA_LIBRARY "${osmesa_library}" CACHE STRING "The OSMesa library that the osmesa back end opens")
  if(OSMESA_FOUND)
    message(STATUS "OSMesa back end: on (osmesa ${OSMESA_VERSION}, ${ARTICULA_OSMESA_LIBRARY} opened when asked for)")
  else()
    message(STATUS "OSMesa back end: left out, pkg-config finds no osmesa (Debian: libosmesa6-dev; "
                   "Mesa 25.1 and later have none); articula renders through EGL only")
  endif()
endif()

add_subdirectory(src)

if(ARTICULA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(ARTICULA_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# libFuzzer targets for the scene and mesh loaders (clang; see fuzz/CMakeLists.txt, scripts/fuzz).
option(ARTICULA_FUZZ "Build the libFuzzer targets in fuzz/ (clang++ only; use the fuzz preset)" OFF)
if(ARTICULA_FUZZ)
  add_subdirectory(fuzz)
endif()
