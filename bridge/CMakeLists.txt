# The ROS 2 bridge over Cyclone DDS (DESIGN.md: network code lives only here, outside core).
# The ROS 2 message types are compiled from bridge/idl with Cyclone's idlc: final extensibility
# and no XTypes type information, as ROS 2's rmw_cyclonedds puts them on the wire (XCDR1, matched
# by type name).
idlc_generate(TARGET ag_ros2_idl
  FILES
    idl/builtin_interfaces.idl idl/std_msgs.idl idl/geometry_msgs.idl idl/sensor_msgs.idl
    idl/visualization_msgs.idl idl/tf2_msgs.idl
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/idl
  DEFAULT_EXTENSIBILITY final
  NO_TYPE_INFO)

# The generated C types once, in one library, for the bridge and for the tests' DDS peer.
add_library(ag_ros2_types STATIC)
target_link_libraries(ag_ros2_types PRIVATE ag_ros2_idl PUBLIC CycloneDDS::ddsc)
target_include_directories(ag_ros2_types PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
set_target_properties(ag_ros2_types PROPERTIES POSITION_INDEPENDENT_CODE ON LINKER_LANGUAGE C)
# The generated code is Cyclone's, not ours: no warnings from it.
set_source_files_properties(
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_interfaces.c ${CMAKE_CURRENT_BINARY_DIR}/std_msgs.c
  ${CMAKE_CURRENT_BINARY_DIR}/geometry_msgs.c ${CMAKE_CURRENT_BINARY_DIR}/sensor_msgs.c
  ${CMAKE_CURRENT_BINARY_DIR}/visualization_msgs.c ${CMAKE_CURRENT_BINARY_DIR}/tf2_msgs.c
  TARGET_DIRECTORY ag_ros2_types PROPERTIES COMPILE_OPTIONS "-w")

add_library(ag_bridge STATIC ros2_bridge.cc ros2_frames.cc ros2_options.cc ros2_publish.cc)
target_include_directories(ag_bridge PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ag_bridge PUBLIC ag_core_pipeline ag_ros2_types PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(ag_bridge PROPERTIES POSITION_INDEPENDENT_CODE ON)
