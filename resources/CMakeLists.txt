# Desktop integration files made at build time from their one source here: the hicolor PNGs from
# ascent.svg, the manual page, the changelog and the AppStream metainfo with the version filled in.
# cmake/Install.cmake installs them.

set(ascent_icon_sizes 16 32 48 64 128 256)

# render_icon draws the SVG with Qt's own renderer, so no extra package is needed to build the icons.
add_executable(ascent_render_icon render_icon.cpp)
target_link_libraries(ascent_render_icon PRIVATE Qt6::Svg Qt6::Gui)

set(ascent_icon_pngs)
foreach(size IN LISTS ascent_icon_sizes)
  list(APPEND ascent_icon_pngs ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}/apps/ascent.png)
endforeach()
add_custom_command(
  OUTPUT ${ascent_icon_pngs}
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
          $<TARGET_FILE:ascent_render_icon> ${CMAKE_CURRENT_SOURCE_DIR}/ascent.svg
          ${CMAKE_CURRENT_BINARY_DIR}/icons ${ascent_icon_sizes}
  DEPENDS ascent_render_icon ${CMAKE_CURRENT_SOURCE_DIR}/ascent.svg
  COMMENT "Rendering the application icon in ${ascent_icon_sizes} px"
  VERBATIM)

# The manual page, compressed as Debian wants it when gzip is there (it always is on Debian).
configure_file(ascent.1.in ${CMAKE_CURRENT_BINARY_DIR}/ascent.1 @ONLY)
find_program(ASCENT_GZIP gzip)
if(ASCENT_GZIP)
  set(ascent_manual ${CMAKE_CURRENT_BINARY_DIR}/man/ascent.1.gz)
  add_custom_command(
    OUTPUT ${ascent_manual}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_BINARY_DIR}/ascent.1
            ${CMAKE_CURRENT_BINARY_DIR}/man/ascent.1
    COMMAND ${ASCENT_GZIP} -9nf ${CMAKE_CURRENT_BINARY_DIR}/man/ascent.1
    DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/ascent.1
    COMMENT "Compressing the manual page"
    VERBATIM)
else()
  set(ascent_manual ${CMAKE_CURRENT_BINARY_DIR}/ascent.1)
endif()
set(ASCENT_MANUAL_FILE ${ascent_manual} PARENT_SCOPE)

# The release history in Debian's format, which a native .deb keeps as share/doc/ascent/changelog.gz.
configure_file(changelog.in ${CMAKE_CURRENT_BINARY_DIR}/changelog @ONLY)
if(ASCENT_GZIP)
  set(ascent_changelog ${CMAKE_CURRENT_BINARY_DIR}/doc/changelog.gz)
  add_custom_command(
    OUTPUT ${ascent_changelog}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_BINARY_DIR}/changelog
            ${CMAKE_CURRENT_BINARY_DIR}/doc/changelog
    COMMAND ${ASCENT_GZIP} -9nf ${CMAKE_CURRENT_BINARY_DIR}/doc/changelog
    DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/changelog
    COMMENT "Compressing the changelog"
    VERBATIM)
else()
  set(ascent_changelog ${CMAKE_CURRENT_BINARY_DIR}/changelog)
endif()
set(ASCENT_CHANGELOG_FILE ${ascent_changelog} PARENT_SCOPE)
set(ASCENT_ICON_SIZES ${ascent_icon_sizes} PARENT_SCOPE)

# The AppStream metainfo is named after its component id; there is a homepage line only when one is set.
if(ASCENT_HOMEPAGE)
  set(ASCENT_METAINFO_URLS "  <url type=\"homepage\">${ASCENT_HOMEPAGE}</url>")
else()
  set(ASCENT_METAINFO_URLS "")
endif()
configure_file(ascent.metainfo.xml.in ${CMAKE_CURRENT_BINARY_DIR}/${ASCENT_APPSTREAM_ID}.metainfo.xml @ONLY)
# The launcher too: its file and its icon are named after the id.
configure_file(ascent.desktop.in ${CMAKE_CURRENT_BINARY_DIR}/${ASCENT_APPSTREAM_ID}.desktop @ONLY)

add_custom_target(ascent_desktop_files ALL DEPENDS ${ascent_icon_pngs} ${ascent_manual} ${ascent_changelog})

# `cmake --build <dir> --target screenshot` redraws the README's and the metainfo's screenshot.
add_custom_target(screenshot
  COMMAND $<TARGET_FILE:ascent> --example 4.2 --language en --size 1600x900
          --screenshot ${PROJECT_SOURCE_DIR}/docs/screenshot-example-4.2.png
  DEPENDS ascent
  COMMENT "Drawing docs/screenshot-example-4.2.png"
  VERBATIM)
