# The widgets layer: the main window, the scenario editor, dialogs and views.
file(GLOB ascent_widgets_sources CONFIGURE_DEPENDS src/*.cpp src/*.hpp include/ascent/widgets/*.hpp)
add_library(ascent_widgets STATIC ${ascent_widgets_sources})
target_include_directories(ascent_widgets PUBLIC include)
target_link_libraries(ascent_widgets PUBLIC ascent_charts Qt6::Widgets)
target_compile_options(ascent_widgets PRIVATE -Wall -Wextra)
# The application icon, for the window (the installed hicolor icons serve the desktop).
qt_add_resources(ascent_widgets "icons" PREFIX "/icons" BASE "${PROJECT_SOURCE_DIR}/resources"
                 FILES "${PROJECT_SOURCE_DIR}/resources/ascent.svg")
