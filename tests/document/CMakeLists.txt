# Every tst_*.cpp here tests the document layer (no widgets, no charts).
file(GLOB document_tests CONFIGURE_DEPENDS tst_*.cpp)
foreach(src IN LISTS document_tests)
  get_filename_component(name ${src} NAME_WE)
  ascent_add_test(${name} ${src} LIBS ascent_document)
endforeach()
