# The ActiveGaze core library: no Qt here (DESIGN.md). One target per module, layered:
# util <- geometry <- vision/estimation <- control/sensors/sim/calibration <- pipeline.
add_subdirectory(util)
add_subdirectory(geometry)
add_subdirectory(vision)
add_subdirectory(estimation)
add_subdirectory(control)
add_subdirectory(sensors)
add_subdirectory(sim)
add_subdirectory(pipeline)
