# One library per module; dependencies point one way (docs/ARCHITECTURE.md):
# cli -> pipeline -> render, io, scene; cli -> canvas; all -> kinematics, animation, geometry, image.
include(articula_module.cmake)
add_subdirectory(common)
add_subdirectory(kinematics)
add_subdirectory(animation)
add_subdirectory(geometry)
add_subdirectory(image)
add_subdirectory(scene)
add_subdirectory(io)
add_subdirectory(canvas)
add_subdirectory(render)
add_subdirectory(pipeline)
add_subdirectory(cli)
