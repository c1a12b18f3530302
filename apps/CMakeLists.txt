add_subdirectory(lucent)
