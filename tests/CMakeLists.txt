find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

add_subdirectory(plugins)

# Core unit tests: no OpenImageIO, so each discovered test starts fast.
file(GLOB LUCENT_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(lucent_unit_tests ${LUCENT_UNIT_TESTS})
target_link_libraries(lucent_unit_tests PRIVATE lucent_core GTest::gtest_main GTest::gmock)
target_compile_definitions(lucent_unit_tests PRIVATE
  LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LUCENT_BINARY_DIR="${CMAKE_BINARY_DIR}"
  LUCENT_TEST_PLUGIN_DIR="${LUCENT_TEST_PLUGIN_DIR}"
  LUCENT_PLUGIN_DIR="${LUCENT_PLUGIN_OUTPUT_DIR}")
add_dependencies(lucent_unit_tests imageinvert test_badabi test_badtag test_throwing
  test_duplicate test_nosymbol test_datatype)
gtest_discover_tests(lucent_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
if(LUCENT_BUILD_EDITOR)
  add_subdirectory(editor)
endif()

# End-to-end tests: the lucent tool on every network in networks/, and in-process renders
# with the built-in processors checked against closed forms.
file(GLOB LUCENT_E2E_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*.cpp)
add_executable(lucent_e2e_tests ${LUCENT_E2E_TESTS})
target_link_libraries(lucent_e2e_tests PRIVATE lucent_processors lucent_imageio lucent_core
  GTest::gtest_main)
target_compile_definitions(lucent_e2e_tests PRIVATE
  LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LUCENT_BINARY_DIR="${CMAKE_BINARY_DIR}"
  LUCENT_CLI="$<TARGET_FILE:lucent>" LUCENT_CMAKE_COMMAND="${CMAKE_COMMAND}"
  LUCENT_TEST_PLUGIN_DIR="${LUCENT_TEST_PLUGIN_DIR}")
add_dependencies(lucent_e2e_tests lucent imageinvert anisotropic test_badabi test_badtag
  test_throwing test_duplicate test_nosymbol test_datatype)
gtest_discover_tests(lucent_e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Stability suite: stiff and extreme cases, each on the GPU path and the CPU reference.
file(GLOB LUCENT_STABILITY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stability/*.cpp)
add_executable(lucent_stability_tests ${LUCENT_STABILITY_TESTS})
target_link_libraries(lucent_stability_tests PRIVATE lucent_processors lucent_core GTest::gtest_main)
target_compile_definitions(lucent_stability_tests PRIVATE LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(lucent_stability_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
