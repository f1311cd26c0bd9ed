# Qt widgets and the CoreBridge arrive with the GUI issue; Qt 5.15 and VTK 9.1 are already found by
# cmake/dependencies.cmake so the environment is verified from the first build.
