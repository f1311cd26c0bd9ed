# All dependencies come from Debian 12 packages (scripts/deps.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d features2d video aruco)
find_package(nlohmann_json 3 REQUIRED)
find_package(dlib REQUIRED)
find_package(Threads REQUIRED)
# The ROS 2 bridge (bridge/): Cyclone DDS and its IDL compiler (cyclonedds-dev, cyclonedds-tools).
find_package(CycloneDDS 0.10 REQUIRED)

if(AG_BUILD_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Charts SerialPort LinguistTools Test)
  # find_package(VTK COMPONENTS ...) fails on Debian 12 over jsoncpp/MPI targets; the plain form works.
  find_package(VTK REQUIRED)
  # The modules the 3-D view uses (and their object factories: OpenGL2 rendering, the interactor
  # styles, fonts), not VTK_LIBRARIES: that is every module Debian ships, Java's and MPI's among
  # them, and an installed binary would need libjvm, found only through the build tree's RPATH.
  set(AG_VTK_MODULES
    VTK::CommonCore VTK::CommonDataModel VTK::CommonMath VTK::FiltersSources VTK::RenderingCore
    VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::GUISupportQt)
endif()

if(AG_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(AG_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
