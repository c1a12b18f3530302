file(GLOB LUCENT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(lucent ${LUCENT_CLI_SOURCES})
target_link_libraries(lucent PRIVATE lucent_processors lucent_imageio lucent_core)
