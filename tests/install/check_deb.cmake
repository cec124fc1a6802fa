# deb_package: cpack -G DEB of the build into a scratch folder, then the .deb's control fields and contents,
# and the program unpacked from it (with dpkg-deb -x, never installed) run on the examples. Run by ctest as
#   cmake -DBUILD_DIR=… -DWORK_DIR=… -DCPACK=… -DDPKG_DEB=… -P check_deb.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/common.cmake)

ascent_require_tool("${DPKG_DEB}" dpkg)
find_program(dpkg_shlibdeps dpkg-shlibdeps)
ascent_require_tool("${dpkg_shlibdeps}" dpkg-dev)

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
ascent_run("cpack -G DEB"
           COMMAND "${CPACK}" -G DEB --config "${BUILD_DIR}/CPackConfig.cmake" -B "${WORK_DIR}")
file(GLOB debs "${WORK_DIR}/ascent_${VERSION}_*.deb")
list(LENGTH debs count)
if(NOT count EQUAL 1)
  file(GLOB made "${WORK_DIR}/*")
  message(FATAL_ERROR "cpack made no single ascent_${VERSION}_<arch>.deb, but: ${made}")
endif()
list(GET debs 0 deb)

# Control fields: the name, version and section, and the Qt 6 run-time packages the program needs.
ascent_run("dpkg-deb -f" OUTPUT control COMMAND "${DPKG_DEB}" -f "${deb}")
foreach(pattern "\nPackage: ascent\n" "\nVersion: ${VERSION}\n" "\nSection: science\n"
        "\nMaintainer: [^\n]+<[^\n]+@[^\n]+>\n" "\nDescription: [^\n]+\n [^\n]")
  if(NOT "\n${control}" MATCHES "${pattern}")
    message(FATAL_ERROR "the .deb's control has no match for '${pattern}':\n${control}")
  endif()
endforeach()
string(REGEX MATCH "\nDepends: [^\n]*" depends "\n${control}")
foreach(package libqt6widgets6 libqt6charts6 libqt6gui6 libqt6core6 libqt6svg6 libc6 libstdc[+][+]6)
  if(NOT depends MATCHES "[ ,]${package}( |,|$)")
    message(FATAL_ERROR "the .deb does not depend on ${package}:${depends}")
  endif()
endforeach()

# Contents: the program and its desktop integration, owned by root.
ascent_run("dpkg-deb -c" OUTPUT contents COMMAND "${DPKG_DEB}" -c "${deb}")
foreach(path usr/bin/ascent usr/share/applications/${APPSTREAM_ID}.desktop
        usr/share/metainfo/${APPSTREAM_ID}.metainfo.xml usr/share/mime/packages/ascent.xml
        usr/share/icons/hicolor/scalable/apps/${APPSTREAM_ID}.svg
        usr/share/icons/hicolor/48x48/apps/${APPSTREAM_ID}.png
        usr/share/man/man1/ascent.1 usr/share/ascent/examples/example-4.1.ascent.json
        usr/share/doc/ascent/copyright usr/share/doc/ascent/changelog
        usr/share/ascent/schema/scenario.schema.json)
  string(REPLACE "." "[.]" pattern "${path}")
  if(NOT contents MATCHES " [.]/${pattern}(\n|[.]gz\n)")
    message(FATAL_ERROR "the .deb does not hold ${path}:\n${contents}")
  endif()
endforeach()
string(REPLACE "\n" ";" entries "${contents}")
foreach(entry IN LISTS entries)
  if(entry AND NOT entry MATCHES "^[^ ]+ root/root ")
    message(FATAL_ERROR "the .deb holds a file not owned by root: ${entry}")
  endif()
endforeach()

# The program from the package runs (its libraries are the system's).
ascent_run("dpkg-deb -x" COMMAND "${DPKG_DEB}" -x "${deb}" "${WORK_DIR}/root")
file(GLOB examples "${WORK_DIR}/root/usr/share/ascent/examples/*.json")
ascent_check_program("${WORK_DIR}/root/usr/bin/ascent" ${examples})
ascent_check_python_module("${WORK_DIR}/root/usr")

message(STATUS "${deb} checked")
