# Installation and the .deb: the executable, robots, demo data, desktop entry, AppStream metainfo,
# icon, MIME types and the man page. `cmake --install build --prefix P` works for any P: the
# program finds its data in P/share/nullspace-studio, relative to itself.
set(NSS_APP_ID org.nullspacestudio.NullspaceStudio)
set(NSS_DATA ${CMAKE_INSTALL_DATADIR}/nullspace-studio)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots/ DESTINATION ${NSS_DATA}/robots)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/demos/ DESTINATION ${NSS_DATA}/demos
        PATTERN "*.sh" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/objects/ DESTINATION ${NSS_DATA}/objects)
# The task sequences name their robot by a path relative to the file: ../../../robots from
# resources/tasks/tea in the source tree, ../../robots from DATA/tasks/tea where they are installed.
file(GLOB_RECURSE NSS_TASK_FILES RELATIVE ${PROJECT_SOURCE_DIR}/resources/tasks ${PROJECT_SOURCE_DIR}/resources/tasks/*)
list(FILTER NSS_TASK_FILES EXCLUDE REGEX "\\.py$")  # the layout search is a maintainer's tool
foreach(f ${NSS_TASK_FILES})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/tasks/${f})
  file(READ ${PROJECT_SOURCE_DIR}/resources/tasks/${f} _text)
  string(REPLACE "\"../../../robots/" "\"../../robots/" _text "${_text}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/tasks/${f} "${_text}")
endforeach()
install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tasks/ DESTINATION ${NSS_DATA}/tasks)
install(FILES ${NSS_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${NSS_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/nullspace-studio.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps RENAME ${NSS_APP_ID}.svg)
install(FILES nullspace-studio-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME nullspace-studio.xml)
install(FILES nullspace-studio.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

set(CPACK_PACKAGE_NAME nullspace-studio)
set(CPACK_PACKAGE_VENDOR "Nullspace Studio")
set(CPACK_PACKAGE_CONTACT "Nullspace Studio <team@nullspace-studio.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Learn robot skills from human demonstrations as geometric nullspaces")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # dependencies from dpkg-shlibdeps
# Qt's own translations (standard buttons and dialogs in German and Chinese) and a CJK font for Chinese.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qttranslations5-l10n, fonts-noto-cjk")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://nullspace-studio.org")
set(CPACK_PACKAGE_INSTALL_DIRECTORY nullspace-studio)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
