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
add_subdirectory(modules)
add_subdirectory(apps)

file(STRINGS core/plugin.h _abi REGEX "define LUCENT_PLUGIN_ABI_VERSION")
string(REGEX MATCH "[0-9]+" LUCENT_PLUGIN_ABI "${_abi}")
include(cmake/LucentInstall.cmake)

if(LUCENT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
