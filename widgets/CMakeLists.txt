# Qt widgets: the views, panels and the CoreBridge. Only this layer (and app/) links Qt.
set(CMAKE_AUTOMOC ON)
add_library(ag_widgets STATIC
  attention_plot.cc
  background_job.cc
  behaviour_panel.cc
  calibration_capture_page.cc
  calibration_job.cc
  calibration_results.cc
  calibration_steps.cc
  calibration_wizard.cc
  core_bridge.cc
  coverage_bars.cc
  device_dialog.cc
  face_model_dialog.cc
  image_view.cc
  log_panel.cc
  motor_panel.cc
  ncc_plot.cc
  parameter_panel.cc
  scene_view.cc
  session_controller.cc
  sigma_plot.cc
  time_chart.cc
  stereo_view.cc)
target_include_directories(ag_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ag_widgets PUBLIC
  ag_core_pipeline ag_core_calibration ag_bridge Qt5::Widgets Qt5::Charts ${AG_VTK_MODULES})
vtk_module_autoinit(TARGETS ag_widgets MODULES ${AG_VTK_MODULES})

# Translations: translations/activegaze_<lang>.ts -> .qm (lrelease, at build time) -> embedded in
# the binary under :/translations/ (widgets/language.cc loads them).
set(AG_LANGUAGES de ja sv)
set(AG_TS_FILES)
foreach(lang ${AG_LANGUAGES})
  list(APPEND AG_TS_FILES ${PROJECT_SOURCE_DIR}/translations/activegaze_${lang}.ts)
endforeach()
set_source_files_properties(${AG_TS_FILES} PROPERTIES OUTPUT_LOCATION ${CMAKE_CURRENT_BINARY_DIR})
qt5_add_translation(AG_QM_FILES ${AG_TS_FILES})
set(AG_QRC ${CMAKE_CURRENT_BINARY_DIR}/translations.qrc)
set(AG_QRC_TEXT "<RCC><qresource prefix=\"/translations\">\n")
foreach(lang ${AG_LANGUAGES})
  string(APPEND AG_QRC_TEXT
    "<file alias=\"activegaze_${lang}.qm\">${CMAKE_CURRENT_BINARY_DIR}/activegaze_${lang}.qm</file>\n")
endforeach()
string(APPEND AG_QRC_TEXT "</qresource></RCC>\n")
# Written at configure time (not file(GENERATE)), so that qt5_add_resources can read it and make
# the embedded resources depend on the .qm files: an edited .ts then reaches the binary in an
# incremental build (with file(GENERATE) the qrc did not exist yet and rcc never ran again).
file(CONFIGURE OUTPUT ${AG_QRC} CONTENT "${AG_QRC_TEXT}" @ONLY)
qt5_add_resources(AG_QM_RCC ${AG_QRC})
add_custom_target(ag_translations DEPENDS ${AG_QM_FILES})
target_sources(ag_widgets PRIVATE language.cc ${AG_QM_RCC})
add_dependencies(ag_widgets ag_translations)
