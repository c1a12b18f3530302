# Third-party dependencies, all from Debian 12 packages (see scripts/install-deps.sh).
find_package(PkgConfig REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(GLEW REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(tinyxml2 CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

# NIfTI-1 through Debian's libnifti2-dev (niftiio).
find_path(NIFTI_INCLUDE_DIR nifti1_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(NIFTI_IO_LIBRARY niftiio REQUIRED)
find_library(NIFTI_ZNZ_LIBRARY znz REQUIRED)
add_library(lucent_nifti INTERFACE)
target_include_directories(lucent_nifti SYSTEM INTERFACE ${NIFTI_INCLUDE_DIR})
target_link_libraries(lucent_nifti INTERFACE ${NIFTI_IO_LIBRARY} ${NIFTI_ZNZ_LIBRARY} ZLIB::ZLIB m)

# OpenImageIO through pkg-config: Debian's exported CMake targets name /usr/include/opencv4
# and /usr/bin/iconvert (from openimageio-tools, which pulls in Qt5), and fail without them.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
