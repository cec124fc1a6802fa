# The command line end to end: runs the real `ascent` executable.
file(GLOB app_tests CONFIGURE_DEPENDS tst_*.cpp)
foreach(src IN LISTS app_tests)
  get_filename_component(name ${src} NAME_WE)
  ascent_add_test(${name} ${src} LIBS Qt6::Gui)
  target_compile_definitions(${name} PRIVATE ASCENT_EXECUTABLE="$<TARGET_FILE:ascent>")
  add_dependencies(${name} ascent)
endforeach()
