# libFuzzer targets (configured only with LUCENT_FUZZ=ON; scripts/fuzz.sh builds them, as the
# target lucent_fuzz_targets, and runs them).
# One executable per fuzz_*.cpp, linked with libFuzzer's main; the libraries they use are built
# with -fsanitize=fuzzer-no-link,address,undefined by the top-level CMakeLists.txt.
file(GLOB LUCENT_FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
add_custom_target(lucent_fuzz_targets)
foreach(src ${LUCENT_FUZZ_TARGETS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lucent_processors lucent_core lucent_nifti)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(lucent_fuzz_targets ${name})
endforeach()
