# The widgets layer: the main window, the scenario editor, dialogs and views.
file(GLOB ascent_widgets_sources CONFIGURE_DEPENDS src/*.cpp src/*.hpp include/ascent/widgets/*.hpp)
add_library(ascent_widgets STATIC ${ascent_widgets_sources})
target_include_directories(ascent_widgets PUBLIC include)
target_link_libraries(ascent_widgets PUBLIC ascent_charts Qt6::Widgets)
target_compile_options(ascent_widgets PRIVATE -Wall -Wextra)
# The application icon, for the window (the installed hicolor icons serve the desktop).
qt_add_resources(ascent_widgets "icons" PREFIX "/icons" BASE "${PROJECT_SOURCE_DIR}/resources"
                 FILES "${PROJECT_SOURCE_DIR}/resources/ascent.svg")
# The shipped example scenarios, for the Examples menu (installed as files too, cmake/Install.cmake), and
# their folder in the source tree, where the Open dialog starts in a build that is not installed.
file(GLOB ascent_example_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/examples/*.json")
qt_add_resources(ascent_widgets "examples" PREFIX "/examples" BASE "${PROJECT_SOURCE_DIR}/examples"
                 FILES ${ascent_example_files})
target_compile_definitions(ascent_widgets PRIVATE ASCENT_SOURCE_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
