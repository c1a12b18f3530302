# lucent_processors: the built-in processors. They know no application.
file(GLOB LUCENT_PROCESSOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(lucent_processors SHARED ${LUCENT_PROCESSOR_SOURCES})
target_link_libraries(lucent_processors PUBLIC lucent_core PRIVATE lucent_imageio)
set_target_properties(lucent_processors PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0
  EXPORT_NAME processors)
add_library(Lucent::processors ALIAS lucent_processors)
