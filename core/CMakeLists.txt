# The ActiveGaze core library: no Qt here (DESIGN.md). One target per module, layered:
# util <- serial, geometry <- vision/estimation <- control/sensors/sim/calibration <- pipeline;
# the device drivers (dynamixel, visca) sit on control and serial.
add_subdirectory(util)
add_subdirectory(serial)
add_subdirectory(geometry)
add_subdirectory(vision)
add_subdirectory(estimation)
add_subdirectory(control)
add_subdirectory(dynamixel)
add_subdirectory(visca)
add_subdirectory(sensors)
add_subdirectory(sim)
add_subdirectory(calibration)
add_subdirectory(pipeline)
