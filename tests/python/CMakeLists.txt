# Python's unittest over what scripts use: the schemas against every file the program reads and writes,
# the Python module, and the notebook's code (those two where the module is built). Each test_*.py is one
# ctest test.
if(NOT Python3_Interpreter_FOUND)
  return()
endif()
set(python_tests test_schemas)
if(ASCENT_PYTHON_MODULE)
  list(APPEND python_tests test_module test_notebook)
endif()
foreach(name IN LISTS python_tests)
  add_test(NAME python_${name}
           COMMAND ${Python3_EXECUTABLE} -m unittest -v ${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_${name} PROPERTIES
    LABELS python
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ASCENT_EXECUTABLE=$<TARGET_FILE:ascent>;ASCENT_SOURCE_DIR=${PROJECT_SOURCE_DIR};QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8;MPLBACKEND=Agg")
endforeach()
