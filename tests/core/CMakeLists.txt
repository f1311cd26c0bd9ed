add_subdirectory(util)
add_subdirectory(geometry)
add_subdirectory(sim)
