# lucent_core: the framework. It knows no processor.
file(GLOB LUCENT_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/image/metrics.cpp)

add_library(lucent_core SHARED ${LUCENT_CORE_SOURCES})
add_library(Lucent::core ALIAS lucent_core)
target_include_directories(lucent_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/lucent>)
target_compile_definitions(lucent_core PUBLIC GLM_FORCE_CXX17 GLM_ENABLE_EXPERIMENTAL
  PRIVATE LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
          LUCENT_BUILD_PLUGIN_DIR="${LUCENT_PLUGIN_OUTPUT_DIR}"
          LUCENT_BUILD_LIB_DIR="${CMAKE_LIBRARY_OUTPUT_DIRECTORY}"
          LUCENT_INSTALL_PREFIX="${CMAKE_INSTALL_PREFIX}")
# Link order matters: direct gl* calls must bind to libOSMesa, never to glvnd's libOpenGL/libGL
# dispatch stubs, which do nothing while an OSMesa context is current (shared/STACK.md). So
# every consumer gets libOSMesa as a direct dependency ahead of everything GL (no --as-needed
# dropping it), and nothing links libOpenGL directly: GLEW pulls in glvnd one level deeper.
target_link_libraries(lucent_core
  PUBLIC glm::glm "-Wl,--push-state,--no-as-needed" PkgConfig::OSMESA "-Wl,--pop-state"
         GLEW::GLEW OpenGL::EGL
  PRIVATE tinyxml2::tinyxml2 lucent_nifti ZLIB::ZLIB Threads::Threads ${CMAKE_DL_LIBS})
set_target_properties(lucent_core PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0
  EXPORT_NAME core)

# lucent_imageio: PNG/EXR/TIFF through OpenImageIO, kept apart so that only what writes or
# reads images pays OIIO's start-up cost (about 270 shared libraries).
add_library(lucent_imageio SHARED image/imageio.cpp)
target_link_libraries(lucent_imageio PUBLIC lucent_core PRIVATE PkgConfig::OIIO)
set_target_properties(lucent_imageio PROPERTIES EXPORT_NAME imageio)
