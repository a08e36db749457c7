add_library(articula_common INTERFACE)
add_library(articula::common ALIAS articula_common)
target_include_directories(articula_common INTERFACE ${PROJECT_SOURCE_DIR}/src)
