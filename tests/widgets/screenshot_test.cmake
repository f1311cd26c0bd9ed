# activegaze --scenario F --screenshot OUT --quit-after 3 writes a real screenshot of the window.
file(REMOVE ${OUT})
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" ${APP} --scenario ${SCENARIO}
                        --screenshot ${OUT} --quit-after 3 --language de
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "activegaze exited with ${rc}")
endif()
if(NOT EXISTS ${OUT})
  message(FATAL_ERROR "no screenshot at ${OUT}")
endif()
file(SIZE ${OUT} size)
# A 1500x950 window with images, plots and the 3-D view compresses to well over 100 kB; an empty
# or black grab is a few kB.
if(size LESS 100000)
  message(FATAL_ERROR "screenshot is only ${size} bytes: the views were not rendered")
endif()
# A bad option is a clear error, not a window.
execute_process(COMMAND ${XVFB_RUN} -a ${APP} --language xx --quit-after 1
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "unknown language")
  message(FATAL_ERROR "--language xx: rc ${rc}, '${err}'")
endif()
