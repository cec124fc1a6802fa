# The document layer: QtCore and QtGui only (no Widgets, no Charts).
file(GLOB ascent_document_sources CONFIGURE_DEPENDS src/*.cpp src/*.hpp include/ascent/document/*.hpp)
add_library(ascent_document STATIC ${ascent_document_sources})
target_include_directories(ascent_document PUBLIC include)
target_link_libraries(ascent_document PUBLIC ascent_model Qt6::Gui Qt6::Concurrent)
target_compile_options(ascent_document PRIVATE -Wall -Wextra)
target_compile_definitions(ascent_document PUBLIC QT_NO_KEYWORDS ASCENT_VERSION="${PROJECT_VERSION}")
