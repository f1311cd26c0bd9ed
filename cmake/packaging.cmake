# Installing and packaging: `cpack -G DEB` in the build tree (./scripts/package) builds
# activegaze_<version>_amd64.deb: the GUI and the CLI, the resources (found by the installed
# binaries beside their bin/: core/util/resource_dir.h), the desktop entry, the icon, the man
# pages, the documentation. The Debian dependencies are the shared libraries' packages
# (dpkg-shlibdeps) and dlib's landmark model (libdlib-data). tests/package checks the package.
include(GNUInstallDirs)

install(TARGETS activegaze-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(AG_BUILD_GUI)
  install(TARGETS activegaze RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES packaging/activegaze.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES packaging/activegaze.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
install(DIRECTORY resources/ DESTINATION ${CMAKE_INSTALL_DATADIR}/activegaze/resources)

# Man pages, compressed as Debian wants them (-n: no time stamp, so the package is reproducible).
set(AG_MAN_PAGES activegaze-cli)
if(AG_BUILD_GUI)
  list(APPEND AG_MAN_PAGES activegaze)
endif()
set(AG_MAN_OUTPUTS)
foreach(page ${AG_MAN_PAGES})
  set(out ${CMAKE_BINARY_DIR}/man/${page}.1.gz)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
    COMMAND gzip -9 -n -c ${PROJECT_SOURCE_DIR}/packaging/${page}.1 > ${out}
    DEPENDS ${PROJECT_SOURCE_DIR}/packaging/${page}.1 VERBATIM)
  list(APPEND AG_MAN_OUTPUTS ${out})
endforeach()
add_custom_target(ag_man_pages ALL DEPENDS ${AG_MAN_OUTPUTS})
install(FILES ${AG_MAN_OUTPUTS} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/changelog.gz
  COMMAND gzip -9 -n -c ${PROJECT_SOURCE_DIR}/packaging/changelog > ${CMAKE_BINARY_DIR}/changelog.gz
  DEPENDS ${PROJECT_SOURCE_DIR}/packaging/changelog VERBATIM)
add_custom_target(ag_changelog ALL DEPENDS ${CMAKE_BINARY_DIR}/changelog.gz)
install(FILES README.md packaging/copyright ${CMAKE_BINARY_DIR}/changelog.gz
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs FILES_MATCHING PATTERN "*.md")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME activegaze)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "the ActiveGaze developers")
set(CPACK_PACKAGE_CONTACT "the ActiveGaze developers <activegaze@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "operator software for active stereo vision heads")
# The long description (CPack puts the summary above it as the first line).
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "ActiveGaze runs a stereo camera head on a pan/tilt platform with vergence
and zoom: it finds a person, tracks the face in 3-D, measures head pose and
eye gaze, and when the gaze is steady traces the gaze line with the head to
find the object looked at. It has a built-in simulator, drivers for Dynamixel
servos, VISCA zoom cameras and V4L2 cameras, camera, zoom and head
calibration, and ROS 2 topics over Cyclone DDS. This package holds the GUI
(activegaze) and the command-line tool (activegaze-cli).")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # activegaze_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libdlib-data")  # the 68-landmark model, read at run time
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-dejavu-core, fonts-ipafont-gothic")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "xvfb")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
include(CPack)
