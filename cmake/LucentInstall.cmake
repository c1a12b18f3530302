# cmake --install: libraries, headers, shaders, tools, plugins and a CMake package, so that
# plugins build out of tree with find_package(Lucent) and lucent_add_plugin().
# The layout is relocatable: tools find shaders and plugins relative to liblucent_core.
include(CMakePackageConfigHelpers)

install(TARGETS lucent_core lucent_imageio lucent_processors EXPORT LucentTargets
  LIBRARY DESTINATION lib
  INCLUDES DESTINATION include/lucent)
install(DIRECTORY core/ DESTINATION include/lucent/core FILES_MATCHING PATTERN "*.h")
install(DIRECTORY processors/ DESTINATION include/lucent/processors FILES_MATCHING PATTERN "*.h")
install(DIRECTORY shaders/ DESTINATION share/lucent/shaders)
install(TARGETS lucent RUNTIME DESTINATION bin)
if(TARGET lucent-editor)
  install(TARGETS lucent-editor RUNTIME DESTINATION bin)
endif()

install(EXPORT LucentTargets NAMESPACE Lucent:: DESTINATION lib/cmake/Lucent)
configure_package_config_file(cmake/LucentConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/LucentConfig.cmake INSTALL_DESTINATION lib/cmake/Lucent)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/LucentConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/LucentConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/LucentConfigVersion.cmake cmake/LucentPlugin.cmake
  DESTINATION lib/cmake/Lucent)
