# Widget tests (QtTest) run under Xvfb: the 3-D view needs an OpenGL context (Mesa's llvmpipe).
set(CMAKE_AUTOMOC ON)
find_program(AG_XVFB_RUN xvfb-run REQUIRED)
function(ag_add_qtest name)
  set(target widgets_${name})
  add_executable(${target} ${name}.cc)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ag_gui_window Qt5::Test)
  target_compile_definitions(${target} PRIVATE AG_RESOURCE_DIR="${AG_RESOURCE_DIR}"
                                               AG_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  vtk_module_autoinit(TARGETS ${target} MODULES ${AG_VTK_MODULES})
  add_test(NAME widgets/${name}
           COMMAND ${AG_XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:${target}>)
  set_tests_properties(widgets/${name} PROPERTIES ENVIRONMENT "XDG_RUNTIME_DIR=/tmp")
endfunction()

ag_add_qtest(core_bridge_test)
ag_add_qtest(views_test)
ag_add_qtest(main_window_test)
ag_add_qtest(face_model_dialog_test)
ag_add_qtest(device_dialog_test)
ag_add_qtest(calibration_wizard_test)
# Real-time runs: alone, so that other tests do not starve the engine or the event loop.
set_tests_properties(widgets/main_window_test PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)

# The shipped command line: a screenshot after a short run.
add_test(NAME widgets/activegaze_screenshot
         COMMAND ${CMAKE_COMMAND} -DAPP=$<TARGET_FILE:activegaze> -DXVFB_RUN=${AG_XVFB_RUN}
                 -DSCENARIO=${AG_RESOURCE_DIR}/scenarios/look_at_cup.json
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/screenshot_test.png
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_test.cmake)
set_tests_properties(widgets/activegaze_screenshot PROPERTIES RUN_SERIAL TRUE)

# Every user-visible string has a finished translation in every language.
add_test(NAME translations/complete_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../translations/check_translations.sh
                 ${PROJECT_SOURCE_DIR})

# The GUI's command line refuses bad input before a window opens.
add_test(NAME widgets/gui_options_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_options_test.sh $<TARGET_FILE:activegaze>)
