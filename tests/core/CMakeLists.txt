add_subdirectory(util)
add_subdirectory(geometry)
add_subdirectory(sim)
add_subdirectory(control)
