# libFuzzer harnesses for every parser (fuzz/README.md). Configured by AG_BUILD_FUZZERS (preset
# "fuzz"); the libraries are already built with -fsanitize=fuzzer-no-link for coverage feedback.

# ag_add_fuzzer(NAME SOURCES ... DEPS ...): one libFuzzer binary build-fuzz/fuzz/NAME.
function(ag_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_property(GLOBAL APPEND PROPERTY AG_FUZZERS ${name})
endfunction()

ag_add_fuzzer(fuzz_scenario SOURCES fuzz_scenario.cc DEPS ag_core_sim)
ag_add_fuzzer(fuzz_camera_yaml SOURCES fuzz_camera_yaml.cc DEPS ag_core_geometry)
ag_add_fuzzer(fuzz_head_kinematics SOURCES fuzz_head_kinematics.cc DEPS ag_core_geometry)
ag_add_fuzzer(fuzz_face_model SOURCES fuzz_face_model.cc DEPS ag_core_vision)
ag_add_fuzzer(fuzz_skin_chart SOURCES fuzz_skin_chart.cc DEPS ag_core_vision)
ag_add_fuzzer(fuzz_telemetry SOURCES fuzz_telemetry.cc DEPS ag_core_sensors)
ag_add_fuzzer(fuzz_gaze_csv SOURCES fuzz_gaze_csv.cc DEPS ag_core_sensors)
ag_add_fuzzer(fuzz_recording_manifest SOURCES fuzz_recording_manifest.cc DEPS ag_core_sensors)
ag_add_fuzzer(fuzz_image_header SOURCES fuzz_image_header.cc DEPS ag_core_util)
ag_add_fuzzer(fuzz_strict_number SOURCES fuzz_strict_number.cc DEPS ag_core_util)
# The CLI's option parser is not in a library: compile it into the harness.
ag_add_fuzzer(fuzz_cli_options
  SOURCES fuzz_cli_options.cc ${PROJECT_SOURCE_DIR}/app/cli/command_line.cc
  DEPS ag_core_util Eigen3::Eigen)
ag_add_fuzzer(fuzz_bounded_text SOURCES fuzz_bounded_text.cc DEPS ag_core_util)
ag_add_fuzzer(fuzz_dynamixel SOURCES fuzz_dynamixel.cc DEPS ag_core_dynamixel)
ag_add_fuzzer(fuzz_visca SOURCES fuzz_visca.cc DEPS ag_core_visca)
ag_add_fuzzer(fuzz_head_yaml SOURCES fuzz_head_yaml.cc DEPS ag_core_pipeline)
ag_add_fuzzer(fuzz_board_spec SOURCES fuzz_board_spec.cc DEPS ag_core_calibration)
ag_add_fuzzer(fuzz_joint_readings SOURCES fuzz_joint_readings.cc DEPS ag_core_calibration)

# All harnesses: cmake --build --preset fuzz --target ag_fuzzers (what scripts/fuzz builds).
get_property(ag_fuzzers GLOBAL PROPERTY AG_FUZZERS)
add_custom_target(ag_fuzzers DEPENDS ${ag_fuzzers})

# A one-off tool that wrote the face model and image seeds (fuzz/README.md); not a fuzzer, not
# built by default: cmake --build --preset fuzz --target fuzz_make_seeds
add_executable(fuzz_make_seeds EXCLUDE_FROM_ALL make_seeds.cc)
target_include_directories(fuzz_make_seeds PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_make_seeds PRIVATE ag_core_vision opencv_imgcodecs)
