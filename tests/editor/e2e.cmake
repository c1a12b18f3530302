# End-to-end test of lucent-editor under Xvfb: open a network, render it, grab the window,
# then check that the canvas shows an image, the graph shows nodes, and the network's
# processors were loaded. Variables: EDITOR, CHECKER, NETWORK, OUT_DIR.
file(MAKE_DIRECTORY "${OUT_DIR}")
set(shot "${OUT_DIR}/editor-e2e.png")
file(REMOVE "${shot}")
# A private settings folder: the test must not touch the user's recent files.
set(ENV{XDG_CONFIG_HOME} "${OUT_DIR}/config")
execute_process(
  COMMAND xvfb-run -a -s "-screen 0 1280x800x24"
          "${EDITOR}" "${NETWORK}" --screenshot "${shot}" --quit-after-render
  WORKING_DIRECTORY "${OUT_DIR}"
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc TIMEOUT 60)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "lucent-editor exited with '${rc}'\n${err}")
endif()
if(NOT EXISTS "${shot}")
  message(FATAL_ERROR "no screenshot was written")
endif()
foreach(name raycaster writer)
  if(NOT out MATCHES "processors:[^\n]* ${name}")
    message(FATAL_ERROR "the editor did not list processor '${name}'")
  endif()
endforeach()
if(out MATCHES "\nerror ")
  message(FATAL_ERROR "the evaluation reported errors")
endif()
if(NOT out MATCHES "canvas-image-rect ([0-9]+) ([0-9]+) ([0-9]+) ([0-9]+)")
  message(FATAL_ERROR "no canvas geometry in the output")
endif()
set(canvas ${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${CMAKE_MATCH_3} ${CMAKE_MATCH_4})
if(NOT out MATCHES "graph-rect ([0-9]+) ([0-9]+) ([0-9]+) ([0-9]+)")
  message(FATAL_ERROR "no graph geometry in the output")
endif()
set(graph ${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${CMAKE_MATCH_3} ${CMAKE_MATCH_4})
execute_process(COMMAND "${CHECKER}" "${shot}" canvas ${canvas} graph ${graph}
  OUTPUT_VARIABLE check ERROR_VARIABLE check_err RESULT_VARIABLE check_rc)
message("${check}${check_err}")
if(NOT check_rc EQUAL 0)
  message(FATAL_ERROR "screenshot check failed")
endif()
