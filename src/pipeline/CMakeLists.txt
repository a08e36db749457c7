# The frame pipeline: a scene's stage, the renderer set up from it, the frame loop and the PNG
# encoder. Its headers expose scene, render, io and geometry types, so it links them PUBLIC: a
# test or benchmark links articula::pipeline alone.
articula_module(pipeline PUBLIC_DEPS articula::scene articula::render articula::io articula::geometry articula::image
                articula::kinematics articula::common PRIVATE_DEPS Threads::Threads)
target_compile_definitions(articula_pipeline PRIVATE ARTICULA_VERSION="${PROJECT_VERSION}")
