# The Debian package (cmake/packaging.cmake), built with cpack from this build and checked.
add_test(NAME package/deb_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(package/deb_test PROPERTIES TIMEOUT ${AG_TEST_TIMEOUT})
