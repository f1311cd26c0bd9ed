# ActiveGaze: operator software for active stereo vision heads.
cmake_minimum_required(VERSION 3.22)
# VTK's CMake config needs the C language enabled (DEVELOPERS.md).
project(activegaze VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AG_BUILD_TESTS "Build the test suite" ON)
option(AG_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(AG_BUILD_GUI "Build the Qt GUI (widgets/, app/activegaze)" ON)
option(AG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AG_TSAN "Build with ThreadSanitizer" OFF)
option(AG_BUILD_FUZZERS "Build the libFuzzer harnesses in fuzz/ (clang only)" OFF)
# A hang guard per test, not a speed bound: sanitizer builds run several times slower. Under
# full load the slowest Release tests (attention_scenarios, calibrate_scenario: about 100 s on a
# free machine) took 208-323 s, and 300 s timed one out on a machine loaded further: three times
# the slowest loaded run.
if(AG_SANITIZE OR AG_TSAN)
  set(AG_TEST_TIMEOUT 1800 CACHE STRING "ctest timeout per test (s)")
else()
  set(AG_TEST_TIMEOUT 900 CACHE STRING "ctest timeout per test (s)")
endif()

if(AG_SANITIZE)
  # float-cast-overflow: a NaN or huge double cast to an integer (pixel indices) is a report.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()
if(AG_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(AG_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "AG_BUILD_FUZZERS needs clang (libFuzzer): cmake --preset fuzz")
  endif()
  # Coverage feedback from every library, not only the harnesses.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

include(cmake/dependencies.cmake)
include(cmake/activegaze_helpers.cmake)

# Where the shipped resources live; the CLI and tests find defaults here.
set(AG_RESOURCE_DIR "${CMAKE_SOURCE_DIR}/resources")

add_subdirectory(core)
add_subdirectory(bridge)
if(AG_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

include(cmake/packaging.cmake)

if(AG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AG_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(AG_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
