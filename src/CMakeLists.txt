# One library per module; dependencies point one way (docs/architecture in ../shared/DESIGN.md):
# cli -> render, io, scene, canvas -> kinematics, animation, geometry, image.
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
add_subdirectory(cli)
