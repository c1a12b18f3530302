# lucent-editor: a thin Qt6 client of core. The model (document + undo commands) is a separate
# library without widgets, so its tests run under QT_QPA_PLATFORM=offscreen.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets)

add_library(lucent_editor_model STATIC editordocument.cpp editordocument.h)
set_target_properties(lucent_editor_model PROPERTIES AUTOMOC ON)
target_link_libraries(lucent_editor_model PUBLIC lucent_core Qt6::Gui)

# The widgets, as a library so that the GUI tests can drive them; the executable adds main().
# Lucent's libraries (and through them libOSMesa) are linked before Qt on purpose: in the
# process's symbol lookup order OSMesa's gl* must come before those of the libOpenGL that
# Qt6Gui pulls in, or core's direct GL calls would do nothing (see shared/STACK.md).
add_library(lucent_editor_ui STATIC
  mainwindow.cpp mainwindow.h
  graphview.cpp graphview.h
  propertypanel.cpp propertypanel.h
  canvas.cpp canvas.h)
set_target_properties(lucent_editor_ui PROPERTIES AUTOMOC ON)
target_link_libraries(lucent_editor_ui PUBLIC
  PkgConfig::OSMESA lucent_editor_model lucent_core Qt6::Widgets)

add_executable(lucent-editor main.cpp)
target_link_libraries(lucent-editor PRIVATE
  lucent_processors lucent_core PkgConfig::OSMESA lucent_editor_ui Qt6::Widgets)
