# Test suite: tests/ mirrors core/ and widgets/; ctest names follow the path.
add_library(ag_test_main STATIC support/test_main.cc)
target_include_directories(ag_test_main PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ag_test_main PUBLIC GTest::gtest GTest::gmock Eigen3::Eigen Threads::Threads
                      ag_core_util)
# Test data lives in tests/data (tests/data/CREDITS.md); the skin set is stored compressed and
# unpacked into the build tree at configure time. Nothing outside the repository is read.
set(AG_TEST_BUILD_DATA_DIR "${CMAKE_CURRENT_BINARY_DIR}/data")
file(ARCHIVE_EXTRACT INPUT "${CMAKE_CURRENT_SOURCE_DIR}/data/skin/Skin_NonSkin.tar.xz"
     DESTINATION "${AG_TEST_BUILD_DATA_DIR}/skin")
target_compile_definitions(ag_test_main PUBLIC
  AG_RESOURCE_DIR="${AG_RESOURCE_DIR}" AG_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  AG_TEST_BUILD_DATA_DIR="${AG_TEST_BUILD_DATA_DIR}")

add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(bridge)
if(AG_BUILD_GUI)
  add_subdirectory(package)  # the package holds the GUI
endif()
add_subdirectory(layout)
if(AG_BUILD_GUI)
  add_subdirectory(widgets)
endif()
