# Deliberately broken plugins for the loader's tests; built outside the plugin folder so the
# tools never pick them up.
set(_dir ${CMAKE_CURRENT_BINARY_DIR})
lucent_add_plugin(test_badabi SOURCES badabi.cpp OUTPUT_DIR ${_dir} NO_INSTALL)
lucent_add_plugin(test_badtag SOURCES badtag.cpp OUTPUT_DIR ${_dir} NO_INSTALL)
lucent_add_plugin(test_throwing SOURCES throwing.cpp OUTPUT_DIR ${_dir} NO_INSTALL)
lucent_add_plugin(test_duplicate SOURCES duplicate.cpp OUTPUT_DIR ${_dir} NO_INSTALL)
lucent_add_plugin(test_datatype SOURCES datatype.cpp OUTPUT_DIR ${_dir} NO_INSTALL)
add_library(test_nosymbol MODULE nosymbol.cpp)
set_target_properties(test_nosymbol PROPERTIES PREFIX "" OUTPUT_NAME "lucent-test_nosymbol"
  LIBRARY_OUTPUT_DIRECTORY ${_dir})
set(LUCENT_TEST_PLUGIN_DIR ${_dir} PARENT_SCOPE)
