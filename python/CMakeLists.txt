# The Python module `ascent` (pybind11 over the model and the document layer), built where pybind11 and
# Python's headers are found: the set-up scripts install Debian's pybind11-dev and python3-dev. The package
# is assembled in <build>/python (the tests import it from there) and installed into Python's site folder.
option(ASCENT_PYTHON "Build the Python module (off in the sanitizers' build: Python itself is not)" ON)
if(NOT ASCENT_PYTHON)
  set(ASCENT_PYTHON_MODULE OFF PARENT_SCOPE)
  return()
endif()
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT Python3_Development.Module_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Python module: not built (needs pybind11-dev and python3-dev)")
  set(ASCENT_PYTHON_MODULE OFF PARENT_SCOPE)
  return()
endif()
set(ASCENT_PYTHON_MODULE ON PARENT_SCOPE)

pybind11_add_module(ascent_python MODULE ascent_module.cpp)
target_link_libraries(ascent_python PRIVATE ascent_document)
target_compile_options(ascent_python PRIVATE -Wall -Wextra)
set_target_properties(ascent_python PROPERTIES
  OUTPUT_NAME _ascent
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ascent
  INSTALL_RPATH "")
configure_file(ascent/__init__.py ${CMAKE_CURRENT_BINARY_DIR}/ascent/__init__.py COPYONLY)

# Debian's Python reads packages of /usr from lib/python3/dist-packages and those of /usr/local from
# lib/python3.X/dist-packages; other systems use lib/python3.X/site-packages.
execute_process(COMMAND ${Python3_EXECUTABLE} -c
                        "import sysconfig; print('deb_system' in sysconfig.get_scheme_names())"
                OUTPUT_VARIABLE ascent_python_debian OUTPUT_STRIP_TRAILING_WHITESPACE)
if(ascent_python_debian STREQUAL "True" AND CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(ascent_python_default lib/python3/dist-packages)
elseif(ascent_python_debian STREQUAL "True")
  set(ascent_python_default lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
else()
  set(ascent_python_default lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(ASCENT_PYTHON_INSTALL_DIR ${ascent_python_default}
    CACHE STRING "Where the Python package ascent is installed, relative to the prefix")
install(TARGETS ascent_python LIBRARY DESTINATION ${ASCENT_PYTHON_INSTALL_DIR}/ascent COMPONENT ascent)
install(FILES ascent/__init__.py DESTINATION ${ASCENT_PYTHON_INSTALL_DIR}/ascent COMPONENT ascent)
