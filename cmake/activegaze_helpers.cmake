# ag_add_core_library(NAME SOURCES ... DEPS ...)
# One target per core module (ag_core_<name>); headers are included by full path from the repo root.
function(ag_add_core_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(ag_core_${name} STATIC ${ARG_SOURCES})
  target_include_directories(ag_core_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(ag_core_${name} PUBLIC ${ARG_DEPS})
  set_target_properties(ag_core_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# ag_add_gtest(PATH SOURCES ... DEPS ...): one test binary per test path, named after its path
# (core/geometry/head_kinematics_test), linked with the shared test main that fixes the seed.
function(ag_add_gtest test_path)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  string(REPLACE "/" "_" target ${test_path})
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ag_test_main ${ARG_DEPS})
  add_test(NAME ${test_path} COMMAND ${target})
  set_tests_properties(${test_path} PROPERTIES TIMEOUT ${AG_TEST_TIMEOUT})
endfunction()
