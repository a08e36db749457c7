# cli reads argv, runs the commands and prints; the frame loop and the readings it prints come from
# the pipeline, the scene, meshes, images and settings it passes along from the modules below.
articula_module(cli PUBLIC_DEPS articula::common articula::render
                PRIVATE_DEPS articula::pipeline articula::scene articula::io articula::image
                             articula::kinematics articula::canvas CLI11::CLI11 Threads::Threads)
target_compile_definitions(articula_cli PRIVATE ARTICULA_VERSION="${PROJECT_VERSION}")

# The thin executable: main() parses nothing itself, it hands argv to cli::run.
add_executable(articula main/main.cpp)
target_link_libraries(articula PRIVATE articula::cli articula::warnings)
set_target_properties(articula PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# articula's own asset library (the top-level assets/ folder) is always readable by scenes, like a
# system data folder: its path is compiled into this one source file alone, so that every other
# object stays free of the build's paths.
set_source_files_properties(scene_input.cpp PROPERTIES
  COMPILE_DEFINITIONS "ARTICULA_ASSET_DIR=\"${PROJECT_SOURCE_DIR}/assets\"")
