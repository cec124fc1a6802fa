# The charts layer: one chart kind a file over the SolutionChart base, and their export to PNG, SVG and CSV.
file(GLOB ascent_charts_sources CONFIGURE_DEPENDS src/*.cpp src/*.hpp include/ascent/charts/*.hpp)
add_library(ascent_charts STATIC ${ascent_charts_sources})
target_include_directories(ascent_charts PUBLIC include)
target_link_libraries(ascent_charts PUBLIC ascent_document Qt6::Widgets Qt6::Charts Qt6::Svg Qt6::Concurrent)
# libdeflate compresses the exported charts' PNG files (src/png_encoder.hpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
target_link_libraries(ascent_charts PRIVATE PkgConfig::LIBDEFLATE)
target_compile_options(ascent_charts PRIVATE -Wall -Wextra)
