add_subdirectory(lucent)
if(LUCENT_BUILD_EDITOR)
  add_subdirectory(editor)
endif()
