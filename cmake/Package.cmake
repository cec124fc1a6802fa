# `cpack -G DEB` in the build folder makes ascent_<version>_<arch>.deb from the install rules of
# cmake/Install.cmake, with the prefix /usr.
set(CPACK_PACKAGE_NAME ascent)
set(CPACK_PACKAGE_VENDOR "The Ascent developers")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT ${ASCENT_PACKAGE_MAINTAINER})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "calculator and plotter for rocket flight dynamics")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
  "Ascent calculates and plots the powered flight of single- and multi-stage\n"
  "rockets: the mass budget, the Tsiolkovsky rocket equation, thrust and specific\n"
  "impulse, the vertical ascent, the best split of a launch mass between stages,\n"
  "and gravity and drag losses. It accompanies chapter 4 of a Czech university\n"
  "textbook on space-flight mechanics, uses its symbols and equation numbers, and\n"
  "reproduces its worked examples.\n"
  ".\n"
  "The same program prints JSON and text reports and exports charts (PNG, SVG,\n"
  "CSV) from the command line. The interface is in English and Czech.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_RESOURCE_FILE_README ${PROJECT_SOURCE_DIR}/README.md)
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${ASCENT_PACKAGE_MAINTAINER})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
if(ASCENT_HOMEPAGE)
  set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${ASCENT_HOMEPAGE})
endif()
# Depends: dpkg-shlibdeps (package dpkg-dev) names the package of every library the binary links. That
# covers Qt's plug-ins too: on Debian 12 the xcb and offscreen platform plug-ins are in libqt6gui6 and the
# SVG icon engine in libqt6svg6.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Czech for Qt's own dialogs; native Wayland windows instead of XWayland.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n")
# The Python module (import ascent) needs Python 3 and NumPy; the program does not.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "qt6-wayland, python3, python3-numpy")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

set(CPACK_SOURCE_GENERATOR TGZ)
set(CPACK_SOURCE_IGNORE_FILES "/\\\\.git/" "/build[^/]*/" "/out/")

include(CPack)
