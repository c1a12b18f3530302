# lucent_add_plugin(NAME SOURCES ... [SHADER_DIR dir] [OUTPUT_DIR dir] [NO_INSTALL])
# Builds a Lucent plugin: a MODULE library lucent-NAME.so linked against Lucent's core, with
# the plugin ABI tag of the headers it compiles against. SHADER_DIR is copied next to the
# library as shaders/NAME (in the build folder and when installed), and the plugin receives
# LUCENT_PLUGIN_SHADER_DIR="shaders/NAME", a path relative to its own file that
# PluginContext::addShaderPath resolves. Installs into lib/lucent/plugins.
function(lucent_add_plugin name)
  cmake_parse_arguments(ARG "NO_INSTALL" "SHADER_DIR;OUTPUT_DIR" "SOURCES" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  if(TARGET lucent_core)
    target_link_libraries(${name} PRIVATE lucent_core)
  else()
    target_link_libraries(${name} PRIVATE Lucent::core)
  endif()
  if(NOT ARG_OUTPUT_DIR)
    if(LUCENT_PLUGIN_OUTPUT_DIR)
      set(ARG_OUTPUT_DIR ${LUCENT_PLUGIN_OUTPUT_DIR})
    else()
      set(ARG_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
    endif()
  endif()
  set_target_properties(${name} PROPERTIES PREFIX "" OUTPUT_NAME "lucent-${name}"
    LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIR} CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON
    INSTALL_RPATH "$ORIGIN/../..")
  if(NOT DEFINED LUCENT_PLUGIN_INSTALL_DIR)
    set(LUCENT_PLUGIN_INSTALL_DIR lib/lucent/plugins)
  endif()
  if(ARG_SHADER_DIR)
    get_filename_component(_dir "${ARG_SHADER_DIR}" ABSOLUTE)
    target_compile_definitions(${name} PRIVATE LUCENT_PLUGIN_SHADER_DIR="shaders/${name}")
    file(GLOB_RECURSE _shaders CONFIGURE_DEPENDS "${_dir}/*")
    set(_stamp ${CMAKE_CURRENT_BINARY_DIR}/${name}-shaders.stamp)
    add_custom_command(OUTPUT ${_stamp}
      COMMAND ${CMAKE_COMMAND} -E copy_directory ${_dir} ${ARG_OUTPUT_DIR}/shaders/${name}
      COMMAND ${CMAKE_COMMAND} -E touch ${_stamp}
      DEPENDS ${_shaders}
      COMMENT "Copying shaders of plugin ${name}")
    add_custom_target(${name}_shaders DEPENDS ${_stamp})
    add_dependencies(${name} ${name}_shaders)
    if(NOT ARG_NO_INSTALL)
      install(DIRECTORY ${_dir}/ DESTINATION ${LUCENT_PLUGIN_INSTALL_DIR}/shaders/${name})
    endif()
  endif()
  if(NOT ARG_NO_INSTALL)
    install(TARGETS ${name} LIBRARY DESTINATION ${LUCENT_PLUGIN_INSTALL_DIR})
  endif()
endfunction()
