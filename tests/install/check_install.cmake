# install_tree: `cmake --install` of the build into a DESTDIR with the prefix /usr, then each installed file
# checked the way a distribution would check it. Run by ctest as
#   cmake -DBUILD_DIR=… -DSOURCE_DIR=… -DWORK_DIR=… -D<TOOL>=… -P check_install.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/common.cmake)

ascent_require_tool("${DESKTOP_FILE_VALIDATE}" desktop-file-utils)
ascent_require_tool("${APPSTREAMCLI}" appstream)
ascent_require_tool("${UPDATE_MIME_DATABASE}" shared-mime-info)
ascent_require_tool("${GROFF}" groff-base)
ascent_require_tool("${MAN}" man-db)

file(REMOVE_RECURSE "${WORK_DIR}")
set(dest "${WORK_DIR}/destdir")
set(usr "${dest}/usr")
ascent_run("cmake --install" COMMAND ${CMAKE_COMMAND} -E env "DESTDIR=${dest}"
           ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix /usr --component ascent)

# Everything under the prefix, nothing elsewhere.
file(GLOB_RECURSE installed LIST_DIRECTORIES false RELATIVE "${dest}" "${dest}/*")
foreach(f IN LISTS installed)
  if(NOT f MATCHES "^usr/")
    message(FATAL_ERROR "installed outside the prefix: ${f}")
  endif()
endforeach()

set(metainfo "${usr}/share/metainfo/${APPSTREAM_ID}.metainfo.xml")
set(desktop "${usr}/share/applications/${APPSTREAM_ID}.desktop")
set(mime "${usr}/share/mime/packages/ascent.xml")
set(manual "${usr}/share/man/man1/ascent.1.gz")
if(NOT EXISTS "${manual}")
  set(manual "${usr}/share/man/man1/ascent.1") # built without gzip
endif()
foreach(f "${usr}/bin/ascent" "${desktop}" "${metainfo}" "${mime}" "${manual}"
        "${usr}/share/icons/hicolor/scalable/apps/${APPSTREAM_ID}.svg"
        "${usr}/share/doc/ascent/README.md" "${usr}/share/doc/ascent/scenario-format.md" "${usr}/share/doc/ascent/LICENSE"
        "${usr}/share/doc/ascent/copyright" "${usr}/share/doc/ascent/changelog.gz")
  ascent_expect_file("${f}")
endforeach()

# The program needs no RPATH: its own libraries are static, Qt's are the system's.
file(READ_ELF "${usr}/bin/ascent" RPATH rpath RUNPATH runpath CAPTURE_ERROR elf_error)
if(elf_error OR rpath OR runpath)
  message(FATAL_ERROR "usr/bin/ascent: an RPATH '${rpath}' or RUNPATH '${runpath}' (${elf_error})")
endif()

# No path of this machine in what was installed as text.
foreach(f "${desktop}" "${metainfo}" "${mime}")
  file(READ "${f}" text)
  foreach(path "${BUILD_DIR}" "${SOURCE_DIR}")
    string(FIND "${text}" "${path}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${f} names the build machine's path ${path}")
    endif()
  endforeach()
endforeach()

# Icons: the SVG and a PNG of each hicolor size, square and of the size its folder says.
file(READ "${usr}/share/icons/hicolor/scalable/apps/${APPSTREAM_ID}.svg" svg)
if(NOT svg MATCHES "<svg[^>]*viewBox=\"0 0 256 256\"")
  message(FATAL_ERROR "ascent.svg: no square 256 × 256 viewBox")
endif()
foreach(size IN LISTS ICON_SIZES)
  set(png "${usr}/share/icons/hicolor/${size}x${size}/apps/${APPSTREAM_ID}.png")
  ascent_expect_file("${png}")
  ascent_png_size("${png}" w h)
  if(NOT w EQUAL size OR NOT h EQUAL size)
    message(FATAL_ERROR "${png}: ${w} × ${h} px, not ${size} × ${size}")
  endif()
endforeach()

# The launcher: valid, and it names the icon, the program and the scenario type that were installed.
ascent_run("desktop-file-validate" OUTPUT out COMMAND "${DESKTOP_FILE_VALIDATE}" "${desktop}")
if(out MATCHES "(error|warning):")
  message(FATAL_ERROR "desktop-file-validate:\n${out}")
endif()
file(READ "${desktop}" text)
foreach(pattern "Exec=ascent %f" "Icon=${APPSTREAM_ID}\n" "MimeType=application/x-ascent-scenario[+]json;"
        "Categories=Education;Science;Physics;" "Name\\[cs\\]=." "GenericName\\[cs\\]=." "Comment\\[cs\\]=.")
  if(NOT text MATCHES "\n${pattern}")
    message(FATAL_ERROR "${APPSTREAM_ID}.desktop has no line matching '${pattern}'")
  endif()
endforeach()

# The AppStream metainfo: valid on its own and together with the desktop file and icons of the tree.
ascent_run("appstreamcli validate --no-net" OUTPUT out
           COMMAND "${APPSTREAMCLI}" validate --no-net --explain "${metainfo}")
ascent_run("appstreamcli validate-tree --no-net" OUTPUT out
           COMMAND "${APPSTREAMCLI}" validate-tree --no-net "${usr}")
file(READ "${metainfo}" text)
foreach(pattern "<id>${APPSTREAM_ID}</id>" "<release version=\"${VERSION}\"" "<screenshot type=\"default\">"
        "<content_rating type=\"oars-1[.]1\"" "<name xml:lang=\"cs\">" "<summary xml:lang=\"cs\">"
        "<launchable type=\"desktop-id\">${APPSTREAM_ID}[.]desktop</launchable>"
        "<mediatype>application/x-ascent-scenario[+]json</mediatype>")
  if(NOT text MATCHES "${pattern}")
    message(FATAL_ERROR "${metainfo} lacks ${pattern}")
  endif()
endforeach()

# The MIME type: the database compiled from the installed package alone maps *.ascent.json to it, under
# application/json.
file(MAKE_DIRECTORY "${WORK_DIR}/mime/packages")
file(COPY "${mime}" DESTINATION "${WORK_DIR}/mime/packages")
ascent_run("update-mime-database" COMMAND "${UPDATE_MIME_DATABASE}" "${WORK_DIR}/mime")
file(STRINGS "${WORK_DIR}/mime/globs2" globs)
if(NOT "50:application/x-ascent-scenario+json:*.ascent.json" IN_LIST globs)
  message(FATAL_ERROR "mime globs2 has no *.ascent.json:\n${globs}")
endif()
file(STRINGS "${WORK_DIR}/mime/subclasses" parents)
if(NOT "application/x-ascent-scenario+json application/json" IN_LIST parents)
  message(FATAL_ERROR "the scenario type is not a sub-class of application/json")
endif()

# The manual page: man renders it without a warning from groff, and OPTIONS has an entry for every option
# --help lists (rendered in ASCII, so that an option's hyphens are plain hyphens).
ascent_run("man -l" OUTPUT rendered ERROR warnings
           COMMAND ${CMAKE_COMMAND} -E env MANWIDTH=80 MANPAGER=cat PAGER=cat
                   "${MAN}" --warnings=all -E ascii -l "${manual}")
if(NOT warnings STREQUAL "")
  message(FATAL_ERROR "man -l ${manual} warns:\n${warnings}")
endif()
foreach(section NAME SYNOPSIS DESCRIPTION OPTIONS "EXIT STATUS" FILES EXAMPLES)
  if(NOT rendered MATCHES "\n${section}\n")
    message(FATAL_ERROR "the manual page has no section ${section}")
  endif()
endforeach()
ascent_run("ascent --help" OUTPUT help COMMAND "${usr}/bin/ascent" --help)
string(REGEX MATCHALL "--[a-z][a-z-]*" options "${help}")
list(REMOVE_DUPLICATES options)
list(LENGTH options count)
if(count LESS 10)
  message(FATAL_ERROR "ascent --help lists only ${count} options:\n${help}")
endif()
string(FIND "${rendered}" "\nOPTIONS\n" begin)
string(FIND "${rendered}" "\nEXIT STATUS\n" end)
math(EXPR length "${end} - ${begin}")
string(SUBSTRING "${rendered}" ${begin} ${length} option_section)
foreach(option IN LISTS options)
  if(NOT option_section MATCHES "\n       (-[a-zA-Z], )?${option}[ ,\n]")
    message(FATAL_ERROR "the manual page has no entry for ${option} in OPTIONS:\n${option_section}")
  endif()
endforeach()

# The examples: installed, and each one a scenario the installed program reads and solves.
file(GLOB examples "${usr}/share/ascent/examples/*.json")
foreach(id 4.1 4.2 4.3)
  if(NOT "${usr}/share/ascent/examples/example-${id}.ascent.json" IN_LIST examples)
    message(FATAL_ERROR "example-${id}.ascent.json is not installed")
  endif()
endforeach()
file(GLOB source_examples RELATIVE "${SOURCE_DIR}/examples" "${SOURCE_DIR}/examples/*.json")
foreach(name IN LISTS source_examples)
  # Named so that a file manager opens them in Ascent: the MIME type's glob is *.ascent.json.
  if(NOT name MATCHES "[.]ascent[.]json$")
    message(FATAL_ERROR "examples/${name}: not named *.ascent.json, the scenario type's glob")
  endif()
  ascent_expect_file("${usr}/share/ascent/examples/${name}")
endforeach()
ascent_check_program("${usr}/bin/ascent" ${examples})
foreach(schema scenario report export-data)
  ascent_expect_file("${usr}/share/ascent/schema/${schema}.schema.json")
endforeach()
ascent_expect_file("${usr}/share/ascent/examples/notebook.ipynb")
ascent_check_python_module("${usr}")

message(STATUS "install tree of ${VERSION} checked: ${usr}")
