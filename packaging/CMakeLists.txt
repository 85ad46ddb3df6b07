# Installation and the .deb packages (CPack components):
#   app     nullspace-studio: the executable, robots, demo data; with the editor also the desktop entry,
#           AppStream metainfo, icon and MIME types; the man page, the licence
#   lib     libnullspace-studio0: the shared core and solver libraries
#   dev     nullspace-studio-dev: public headers, the CMake package (find_package(NullspaceStudio)),
#           pkg-config file
#   python  python3-nullspace-studio: the nullspace_studio module (python/)
# `cmake --install build --prefix P` works for any P: the program finds its data in
# P/share/nullspace-studio, and its libraries in P/lib, relative to itself.
set(NSS_APP_ID org.nullspacestudio.NullspaceStudio)
set(NSS_DATA ${CMAKE_INSTALL_DATADIR}/nullspace-studio)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots/ DESTINATION ${NSS_DATA}/robots COMPONENT app PATTERN "*.py" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/demos/ DESTINATION ${NSS_DATA}/demos COMPONENT app
        PATTERN "*.sh" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/objects/ DESTINATION ${NSS_DATA}/objects COMPONENT app)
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
install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tasks/ DESTINATION ${NSS_DATA}/tasks COMPONENT app)
if(NSS_BUILD_EDITOR)  # the desktop integration of the editor
  install(FILES ${NSS_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT app)
  install(FILES ${NSS_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo COMPONENT app)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/nullspace-studio.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps RENAME ${NSS_APP_ID}.svg COMPONENT app)
  install(FILES nullspace-studio-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
          RENAME nullspace-studio.xml COMPONENT app)
endif()
install(FILES nullspace-studio.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT app)
# The licence, where Debian puts it (machine-readable copyright), in every package.
foreach(c app lib dev python)
  set(_pkg nullspace-studio)
  if(c STREQUAL "lib")
    set(_pkg libnullspace-studio${PROJECT_VERSION_MAJOR})
  elseif(c STREQUAL "dev")
    set(_pkg nullspace-studio-dev)
  elseif(c STREQUAL "python")
    set(_pkg python3-nullspace-studio)
  endif()
  install(FILES copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${_pkg} COMPONENT ${c})
endforeach()

# The libraries, and what a consumer project needs to build against them: public headers (no
# assimp, urdfdom, FCL or NLopt type in any), the CMake package and a pkg-config file.
install(TARGETS nss_model nss_solver EXPORT NullspaceStudioTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT lib NAMELINK_COMPONENT dev
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
# Under our own name (include/nullspace_studio/, by stage): /usr/include/nss is Mozilla NSS's. The demo
# generator's headers (synth/) are not installed: it is not part of the libraries.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/model/include/nullspace_studio ${PROJECT_SOURCE_DIR}/solver/include/nullspace_studio
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev PATTERN synth EXCLUDE)
set(NSS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/NullspaceStudio)
install(EXPORT NullspaceStudioTargets NAMESPACE NullspaceStudio:: DESTINATION ${NSS_CMAKE_DIR} COMPONENT dev)
include(CMakePackageConfigHelpers)
configure_package_config_file(NullspaceStudioConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/NullspaceStudioConfig.cmake
                              INSTALL_DESTINATION ${NSS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/NullspaceStudioConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/NullspaceStudioConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/NullspaceStudioConfigVersion.cmake
        DESTINATION ${NSS_CMAKE_DIR} COMPONENT dev)
# Relocatable: the prefix is found from where the file lies (pkg-config's pcfiledir), as for the CMake package.
file(RELATIVE_PATH NSS_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
configure_file(nullspace-studio.pc.in ${CMAKE_CURRENT_BINARY_DIR}/nullspace-studio.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/nullspace-studio.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)

set(CPACK_PACKAGE_NAME nullspace-studio)
set(CPACK_PACKAGE_VENDOR "Nullspace Studio")
set(CPACK_PACKAGE_CONTACT "Nullspace Studio <team@nullspace-studio.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Learn robot skills from human demonstrations as geometric nullspaces")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL app lib dev)
if(NSS_BUILD_PYTHON)
  list(APPEND CPACK_COMPONENTS_ALL python)
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://nullspace-studio.org")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # dependencies from dpkg-shlibdeps
set(_lib libnullspace-studio${PROJECT_VERSION_MAJOR})
set(_exact "(= ${PROJECT_VERSION})")
set(CPACK_DEBIAN_APP_PACKAGE_NAME nullspace-studio)
set(CPACK_DEBIAN_APP_PACKAGE_DEPENDS "${_lib} ${_exact}")
# Qt's own translations (standard buttons and dialogs in German and Chinese) and a CJK font for Chinese.
if(NSS_BUILD_EDITOR)
  set(CPACK_DEBIAN_APP_PACKAGE_RECOMMENDS "qttranslations5-l10n, fonts-noto-cjk")
endif()
set(CPACK_DEBIAN_LIB_PACKAGE_NAME ${_lib})
set(CPACK_DEBIAN_LIB_PACKAGE_SECTION libs)
set(CPACK_DEBIAN_LIB_DESCRIPTION "Nullspace Studio core and solver libraries\n Fitting skills from demonstrations, constraints, and robot solving (shared libraries).")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME nullspace-studio-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "${_lib} ${_exact}, libeigen3-dev, nlohmann-json3-dev")
set(CPACK_DEBIAN_DEV_DESCRIPTION "Nullspace Studio development files\n Headers, the CMake package NullspaceStudio and a pkg-config file for the core and solver libraries.")
set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-nullspace-studio)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "${_lib} ${_exact}, python3-numpy, python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${NSS_PYTHON_NEXT_MINOR})")
set(CPACK_DEBIAN_PYTHON_DESCRIPTION "Nullspace Studio for Python\n The module nullspace_studio: read takes, fit skills, sample, project, edit constraints, solve.")
# Our own libraries are found by dpkg-shlibdeps in the lib package's staging tree (the app and the
# Python module link them), and that package declares them in its shlibs file.
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${NSS_LIBRARY_DIR})  # one directory (CMake 3.25 joins a list wrongly)
set(CPACK_PACKAGE_INSTALL_DIRECTORY nullspace-studio)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
