# Everything a person sees: file format, reports, words for the model's codes, the window and its charts.
file(GLOB ascent_ui_sources CONFIGURE_DEPENDS src/*.cpp src/*/*.cpp include/ascent/ui/*.hpp include/ascent/ui/*/*.hpp)
add_library(ascent_ui STATIC ${ascent_ui_sources})
target_include_directories(ascent_ui PUBLIC include)
target_link_libraries(ascent_ui PUBLIC ascent_model Qt6::Widgets Qt6::Concurrent Qt6::Charts Qt6::Svg)
# libdeflate compresses the exported charts' PNG files (src/png_encoder.hpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
target_link_libraries(ascent_ui PRIVATE PkgConfig::LIBDEFLATE)
target_compile_options(ascent_ui PRIVATE -Wall -Wextra)
target_compile_definitions(ascent_ui PUBLIC QT_NO_KEYWORDS ASCENT_VERSION="${PROJECT_VERSION}")

# The application icon, for the window (the installed hicolor icons serve the desktop).
qt_add_resources(ascent_ui "icons" PREFIX "/icons" BASE "${PROJECT_SOURCE_DIR}/resources"
                 FILES "${PROJECT_SOURCE_DIR}/resources/ascent.svg")
