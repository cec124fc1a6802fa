# Every tst_*.cpp here is one model test: it links the Qt-free model and QtTest only.
file(GLOB model_tests CONFIGURE_DEPENDS tst_*.cpp)
foreach(src IN LISTS model_tests)
  get_filename_component(name ${src} NAME_WE)
  ascent_add_test(${name} ${src} LIBS ascent_model)
endforeach()

# The model layer must not see Qt: compiling a Qt include with the model's flags has to fail.
add_test(NAME model_rejects_qt_include
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only
          -I${PROJECT_SOURCE_DIR}/model/include ${CMAKE_CURRENT_SOURCE_DIR}/qt_include_probe.cpp)
set_tests_properties(model_rejects_qt_include PROPERTIES WILL_FAIL TRUE)
