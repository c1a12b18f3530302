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
  test_duplicate test_nosymbol)
gtest_discover_tests(lucent_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
