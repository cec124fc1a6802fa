# Install rules (`cmake --install <build> [--prefix /usr]`): the program, its desktop integration
# (launcher, MIME type, AppStream metainfo, icons), the manual page, the example scenarios and the documents.
# Everything belongs to the component "ascent"; cmake/Package.cmake turns it into a .deb.
include(GNUInstallDirs)

# The project has no public home yet (ASCENT_APPSTREAM_ID, CMakeLists.txt). Set these once it has one;
# nothing else needs to change.
set(ASCENT_HOMEPAGE "" CACHE STRING "Homepage in the AppStream metainfo and the .deb (none when empty)")
set(ASCENT_SCREENSHOT_URL "https://example.org/ascent/screenshot-example-4.2.png"
    CACHE STRING "Public URL of docs/screenshot-example-4.2.png, for the AppStream metainfo")
set(ASCENT_PACKAGE_MAINTAINER "The Ascent developers <ascent@example.org>"
    CACHE STRING "Maintainer of the .deb and its changelog (Name <address>)")

set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

add_subdirectory(resources)

set(ascent_generated ${PROJECT_BINARY_DIR}/resources)
set(ascent_datadir ${CMAKE_INSTALL_DATADIR})
set(ascent_docdir ${CMAKE_INSTALL_DATAROOTDIR}/doc/ascent) # lower case, unlike CMAKE_INSTALL_DOCDIR

# Its libraries are static and Qt's are the system's: the installed program needs no RPATH (Qt's standard
# project set-up would give it $ORIGIN/../lib).
set_target_properties(ascent PROPERTIES INSTALL_RPATH "")
install(TARGETS ascent RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT ascent
                       BUNDLE DESTINATION . COMPONENT ascent)

# The launcher and the icon are named after the AppStream id, as AppStream and the desktop's window
# matching (QGuiApplication::setDesktopFileName) want it.
install(FILES ${ascent_generated}/${ASCENT_APPSTREAM_ID}.desktop DESTINATION ${ascent_datadir}/applications
        COMPONENT ascent)
install(FILES resources/ascent.xml DESTINATION ${ascent_datadir}/mime/packages COMPONENT ascent)
install(FILES ${ascent_generated}/${ASCENT_APPSTREAM_ID}.metainfo.xml
        DESTINATION ${ascent_datadir}/metainfo COMPONENT ascent)
install(FILES resources/ascent.svg DESTINATION ${ascent_datadir}/icons/hicolor/scalable/apps
        RENAME ${ASCENT_APPSTREAM_ID}.svg COMPONENT ascent)
foreach(size IN LISTS ASCENT_ICON_SIZES)
  install(FILES ${ascent_generated}/icons/${size}x${size}/apps/ascent.png
          DESTINATION ${ascent_datadir}/icons/hicolor/${size}x${size}/apps RENAME ${ASCENT_APPSTREAM_ID}.png
          COMPONENT ascent)
endforeach()
install(FILES ${ASCENT_MANUAL_FILE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT ascent)

# Every scenario in examples/, with any notes on where its numbers come from; read at install time, so a
# new example needs no change here.
install(DIRECTORY examples/ DESTINATION ${ascent_datadir}/ascent/examples COMPONENT ascent
        FILES_MATCHING PATTERN "*.json" PATTERN "*.md" PATTERN "*.ipynb")
# The JSON Schemas of the scenario file, the report and the flight data (docs/scenario-format.md).
install(DIRECTORY resources/schema/ DESTINATION ${ascent_datadir}/ascent/schema COMPONENT ascent
        FILES_MATCHING PATTERN "*.schema.json")

install(FILES README.md docs/scenario-format.md docs/architecture.md docs/performance.md LICENSE
              resources/copyright ${ASCENT_CHANGELOG_FILE}
        DESTINATION ${ascent_docdir} COMPONENT ascent)

# What tests/install checks for, read by its scripts when they run (tests/ is configured before this file).
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/ascent-install-facts.cmake @ONLY CONTENT [[
set(VERSION "@PROJECT_VERSION@")
set(APPSTREAM_ID "@ASCENT_APPSTREAM_ID@")
set(ICON_SIZES "@ASCENT_ICON_SIZES@")
set(PYTHON "@Python3_EXECUTABLE@")
set(PYTHON_MODULE "@ASCENT_PYTHON_MODULE@")
set(PYTHON_DIR "@ASCENT_PYTHON_INSTALL_DIR@")
]])
