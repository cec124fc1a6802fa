qt_add_executable(ascent main.cpp command_line.cpp command_line.hpp headless.cpp headless.hpp)
target_link_libraries(ascent PRIVATE ascent_ui)
target_compile_options(ascent PRIVATE -Wall -Wextra)
set_target_properties(ascent PROPERTIES WIN32_EXECUTABLE ON MACOSX_BUNDLE ON)
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_link_options(ascent PRIVATE "LINKER:-z,now")
endif()

# Headless exports load Qt's offscreen platform from a folder that holds only a link to it (see main.cpp):
# qt-plugins/platforms beside the program in the build tree, <libdir>/ascent/qt-plugins once installed
# (cmake/Install.cmake).
include(GNUInstallDirs)
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND NOT TARGET Qt6::QOffscreenIntegrationPlugin)
  find_package(Qt6QOffscreenIntegrationPlugin QUIET CONFIG HINTS ${Qt6Gui_DIR}) # Debian loads no plugin
endif()
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND TARGET Qt6::QOffscreenIntegrationPlugin)
  get_target_property(ascent_offscreen_plugin Qt6::QOffscreenIntegrationPlugin LOCATION)
  set(ASCENT_OFFSCREEN_PLUGIN ${ascent_offscreen_plugin} CACHE INTERNAL "Qt's offscreen platform plugin")
  set(ASCENT_OFFSCREEN_LINK ${CMAKE_CURRENT_BINARY_DIR}/qt-plugins/platforms/libqoffscreen.so
      CACHE INTERNAL "the link to Qt's offscreen platform plugin beside the program")
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/qt-plugins/platforms)
  file(CREATE_LINK ${ascent_offscreen_plugin} ${ASCENT_OFFSCREEN_LINK} SYMBOLIC)
  set(ASCENT_QT_PLUGINS_DIR ${CMAKE_INSTALL_LIBDIR}/ascent/qt-plugins
      CACHE INTERNAL "where the installed program finds that link's folder")
  file(RELATIVE_PATH ascent_plugins_from_bin /${CMAKE_INSTALL_BINDIR} /${ASCENT_QT_PLUGINS_DIR})
  target_compile_definitions(ascent PRIVATE ASCENT_QT_PLUGINS_FROM_BIN="${ascent_plugins_from_bin}")
else()
  unset(ASCENT_OFFSCREEN_LINK CACHE)
endif()
