# Editor tests. The model tests need no display (QT_QPA_PLATFORM=offscreen); the end-to-end
# test starts the real editor under Xvfb and checks its screenshot.
find_package(Qt6 REQUIRED COMPONENTS Gui Widgets Test)

add_executable(lucent_editor_tests test_editordocument.cpp)
target_link_libraries(lucent_editor_tests PRIVATE
  lucent_processors lucent_editor_model GTest::gtest_main)
target_compile_definitions(lucent_editor_tests PRIVATE LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME editor.model COMMAND lucent_editor_tests)
set_tests_properties(editor.model PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen TIMEOUT 120)

# The widgets driven through QtTest: no QOpenGLWidget is involved (the canvas paints a QImage
# read back from core's own context), so the offscreen platform works here too.
add_executable(lucent_editor_gui_tests test_editorgui.cpp)
set_target_properties(lucent_editor_gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(lucent_editor_gui_tests PRIVATE
  lucent_processors lucent_core lucent_editor_ui Qt6::Test)
target_compile_definitions(lucent_editor_gui_tests PRIVATE LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME editor.gui COMMAND lucent_editor_gui_tests)
set_tests_properties(editor.gui PROPERTIES TIMEOUT 120
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/gui-config")

add_executable(lucent_editor_shotcheck shotcheck.cpp)
target_link_libraries(lucent_editor_shotcheck PRIVATE Qt6::Gui)

find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME editor.e2e
    COMMAND ${CMAKE_COMMAND}
      -DEDITOR=$<TARGET_FILE:lucent-editor>
      -DCHECKER=$<TARGET_FILE:lucent_editor_shotcheck>
      -DNETWORK=${PROJECT_SOURCE_DIR}/networks/showcase.xml
      -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/e2e
      -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e.cmake)
  set_tests_properties(editor.e2e PROPERTIES TIMEOUT 90)
else()
  message(STATUS "xvfb-run not found: the editor's end-to-end test is skipped")
endif()
