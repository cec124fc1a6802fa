# Every tst_*.cpp here is one widget or export test against ascent_ui, run offscreen.
file(GLOB ui_tests CONFIGURE_DEPENDS tst_*.cpp)
foreach(src IN LISTS ui_tests)
  get_filename_component(name ${src} NAME_WE)
  ascent_add_test(${name} ${src} LIBS ascent_ui)
endforeach()
# The chart export's PNG encoder is private to ascent_ui; its test reads it back with Qt's reader.
target_include_directories(tst_chart_export PRIVATE ${PROJECT_SOURCE_DIR}/ui/src)
