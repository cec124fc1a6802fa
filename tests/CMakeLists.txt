# ascent_add_test(<name> <source> LIBS <libs...>) registers one QtTest executable with ctest,
# run offscreen so that widget tests need no display.
function(ascent_add_test name source)
  cmake_parse_arguments(arg "" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} Qt6::Test Qt6::Xml)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}
                                             ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  target_compile_definitions(${name} PRIVATE
    ASCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ASCENT_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8")
endfunction()

add_subdirectory(model)
add_subdirectory(document)
add_subdirectory(charts)
add_subdirectory(widgets)
add_subdirectory(layers)
add_subdirectory(app)
add_subdirectory(bench)
add_subdirectory(fuzz)
add_subdirectory(i18n)
add_subdirectory(install)
add_subdirectory(python)
