cmake_minimum_required(VERSION 3.25)
project(Lucent VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LUCENT_ASSERTIONS "Keep assert() active in optimized builds" ON)
option(LUCENT_BUILD_TESTS "Build the test suite" ON)
option(LUCENT_BUILD_EDITOR "Build the Qt editor" ON)
# Hostile-input builds (docs/testing.md): LUCENT_FUZZ instruments everything for libFuzzer and
# adds the targets of tests/fuzz (clang); LUCENT_SANITIZE builds everything with ASan + UBSan.
# scripts/hostile-build.sh configures both in one build tree, so that the sanitizer suite and
# the fuzz targets share one compile of the libraries.
option(LUCENT_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
option(LUCENT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(LUCENT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LUCENT_FUZZ=ON needs clang: configure with "
      "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ (scripts/hostile-build.sh does)")
  endif()
  # The libraries get coverage instrumentation without libFuzzer's main; the targets link it.
  # Test binaries built in the same tree link without it: the sanitizer runtime answers the
  # coverage callbacks with no-ops.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer
    -fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/coverage-ignore.txt)
  add_link_options(-fsanitize=address,undefined)
  set(LUCENT_BUILD_EDITOR OFF)
endif()
if(LUCENT_SANITIZE)
  # Any report aborts (halt_on_error, -fno-sanitize-recover), so ctest sees a failure.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LUCENT_FUZZ OR LUCENT_SANITIZE)
  # Reports need file and line, not full debug information, which doubles the compile time.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(-gline-tables-only)
  else()
    add_compile_options(-g1)
  endif()
endif()

if(LUCENT_ASSERTIONS)
  # Release with assertions: drop NDEBUG from the optimized flags.
  foreach(cfg RELEASE RELWITHDEBINFO MINSIZEREL)
    string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${cfg} "${CMAKE_CXX_FLAGS_${cfg}}")
    string(REPLACE "-DNDEBUG" "" CMAKE_C_FLAGS_${cfg} "${CMAKE_C_FLAGS_${cfg}}")
  endforeach()
endif()

# Every binary and plugin lands in one folder layout inside the build tree, so the
# tools find the shaders and the plugins without installation.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(LUCENT_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/modules)

include(GNUInstallDirs)
# Installed binaries find Lucent's libraries next to them, wherever the prefix is moved.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")
include(cmake/LucentDependencies.cmake)
include(cmake/LucentPlugin.cmake)

add_subdirectory(core)
add_subdirectory(processors)
if(LUCENT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(modules)
add_subdirectory(apps)

file(STRINGS core/plugin.h _abi REGEX "define LUCENT_PLUGIN_ABI_VERSION")
string(REGEX MATCH "[0-9]+" LUCENT_PLUGIN_ABI "${_abi}")
include(cmake/LucentInstall.cmake)

if(LUCENT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
