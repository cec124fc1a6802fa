# The installed tree and the .deb, checked from ctest after the full build. The validators are Debian
# packages listed in scripts/common.sh; a missing one fails the test and names its package.
find_program(ASCENT_DESKTOP_FILE_VALIDATE desktop-file-validate)
find_program(ASCENT_APPSTREAMCLI appstreamcli)
find_program(ASCENT_UPDATE_MIME_DATABASE update-mime-database)
find_program(ASCENT_GROFF groff)
find_program(ASCENT_MAN man)
find_program(ASCENT_DPKG_DEB dpkg-deb)

set(ascent_check_args
  -DBUILD_DIR=${PROJECT_BINARY_DIR}
  -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DDESKTOP_FILE_VALIDATE=${ASCENT_DESKTOP_FILE_VALIDATE}
  -DAPPSTREAMCLI=${ASCENT_APPSTREAMCLI}
  -DUPDATE_MIME_DATABASE=${ASCENT_UPDATE_MIME_DATABASE}
  -DGROFF=${ASCENT_GROFF}
  -DMAN=${ASCENT_MAN}
  -DDPKG_DEB=${ASCENT_DPKG_DEB}
  -DCPACK=${CMAKE_CPACK_COMMAND})

# cmake --install into a DESTDIR, then every installed file checked by its own validator.
add_test(NAME install_tree
  COMMAND ${CMAKE_COMMAND} ${ascent_check_args} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_tree
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
# cpack -G DEB into a scratch folder, then the package's control fields, contents and binary.
add_test(NAME deb_package
  COMMAND ${CMAKE_COMMAND} ${ascent_check_args} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/deb_package
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.cmake)
set_tests_properties(install_tree deb_package PROPERTIES
  LABELS install TIMEOUT 600 ENVIRONMENT "LC_ALL=C.UTF-8;QT_QPA_PLATFORM=offscreen")
