# Every tst_*.cpp here tests the charts layer, offscreen: what is drawn, exported and written.
file(GLOB chart_tests CONFIGURE_DEPENDS tst_*.cpp)
foreach(src IN LISTS chart_tests)
  get_filename_component(name ${src} NAME_WE)
  ascent_add_test(${name} ${src} LIBS ascent_charts)
endforeach()
# The chart export's PNG encoder is private to ascent_charts; its test reads it back with Qt's reader.
target_include_directories(tst_chart_export PRIVATE ${PROJECT_SOURCE_DIR}/ui/charts/src)
# The colour bar of a sweep is a chart's own item (src/colour_bar.hpp).
target_include_directories(tst_overlays PRIVATE ${PROJECT_SOURCE_DIR}/ui/charts/src)
