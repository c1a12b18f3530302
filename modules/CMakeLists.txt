# Plugins: each subfolder builds one shared library loaded at run time.
add_subdirectory(imageinvert)
add_subdirectory(anisotropic)
