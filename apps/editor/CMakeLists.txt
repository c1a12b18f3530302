# lucent-editor: a thin Qt6 client of core. The model (document + undo commands) is a separate
# library without widgets, so its tests run under QT_QPA_PLATFORM=offscreen.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets)

add_library(lucent_editor_model STATIC editordocument.cpp editordocument.h)
set_target_properties(lucent_editor_model PROPERTIES AUTOMOC ON)
target_link_libraries(lucent_editor_model PUBLIC lucent_core Qt6::Gui)
