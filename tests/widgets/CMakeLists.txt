# Every tst_*.cpp here drives the real widgets (QTest clicks and keys) offscreen and checks what is shown.
file(GLOB widget_tests CONFIGURE_DEPENDS tst_*.cpp)
foreach(src IN LISTS widget_tests)
  get_filename_component(name ${src} NAME_WE)
  ascent_add_test(${name} ${src} LIBS ascent_widgets)
endforeach()
