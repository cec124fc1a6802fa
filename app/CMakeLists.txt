qt_add_executable(ascent main.cpp command_line.cpp command_line.hpp headless.cpp headless.hpp)
target_link_libraries(ascent PRIVATE ascent_widgets)
target_compile_options(ascent PRIVATE -Wall -Wextra)
set_target_properties(ascent PROPERTIES WIN32_EXECUTABLE ON MACOSX_BUNDLE ON)
