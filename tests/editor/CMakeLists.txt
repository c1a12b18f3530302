# Editor tests. The model tests need no display (QT_QPA_PLATFORM=offscreen); the end-to-end
# test starts the real editor under Xvfb and checks its screenshot.
find_package(Qt6 REQUIRED COMPONENTS Gui)

add_executable(lucent_editor_tests test_editordocument.cpp)
target_link_libraries(lucent_editor_tests PRIVATE
  PkgConfig::OSMESA lucent_editor_model lucent_processors GTest::gtest_main)
target_compile_definitions(lucent_editor_tests PRIVATE LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME editor.model COMMAND lucent_editor_tests)
set_tests_properties(editor.model PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen TIMEOUT 120)
