# The layout rules, run on the real tree, and on a fixture that breaks them to show the check can fail.
add_test(NAME layout/core_has_no_qt
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layout.sh ${PROJECT_SOURCE_DIR})
add_test(NAME layout/check_detects_qt_in_core
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layout.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/core_with_qt)
set_tests_properties(layout/check_detects_qt_in_core PROPERTIES
  PASS_REGULAR_EXPRESSION "core/ must not include Qt headers.*bad.h")
