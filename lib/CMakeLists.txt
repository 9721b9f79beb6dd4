# One static library per module; dependencies between them follow the data flow in DESIGN.md.
add_subdirectory(core)
add_subdirectory(mesh)
add_subdirectory(camera)
add_subdirectory(scene)
add_subdirectory(image)
add_subdirectory(gpu)
add_subdirectory(render)
add_subdirectory(report)
