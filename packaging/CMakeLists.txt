# Installation and the .deb packages (CPack components), made to pass lintian (tests/packaging/test_lintian.sh):
#   app     nullspace-studio: the executable, robots, demo data; with the editor also the desktop entry,
#           AppStream metainfo, icon and MIME types; the man page, the licence
#   model   libnullspace-studio-model0: the shared core library (packages are named after the sonames)
#   solver  libnullspace-studio-solver0: the shared solver library
#   dev     nullspace-studio-dev: public headers, the CMake package (find_package(NullspaceStudio)),
#           pkg-config file
#   python  python3-nullspace-studio: the nullspace_studio module (python/)
# Binaries are stripped; a build with debug information (RelWithDebInfo) also makes -dbgsym packages (.ddeb);
# every package carries the licence and the changelog, compressed as policy asks, as is the man page.
# `cmake --install build --prefix P` works for any P: the program finds its data in
# P/share/nullspace-studio, and its libraries in P/lib/<multiarch>, relative to itself.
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
# The man page and the changelog gzipped without a timestamp (gzip -n), as Debian policy asks.
set(NSS_DOC_DIR ${CMAKE_CURRENT_BINARY_DIR}/doc)
configure_file(changelog.in ${NSS_DOC_DIR}/changelog @ONLY)
add_custom_command(OUTPUT ${NSS_DOC_DIR}/changelog.gz ${NSS_DOC_DIR}/nullspace-studio.1.gz
  COMMAND sh -c "gzip -9n -c '${NSS_DOC_DIR}/changelog' > '${NSS_DOC_DIR}/changelog.gz'"
  COMMAND sh -c "gzip -9n -c '${CMAKE_CURRENT_SOURCE_DIR}/nullspace-studio.1' > '${NSS_DOC_DIR}/nullspace-studio.1.gz'"
  DEPENDS ${NSS_DOC_DIR}/changelog nullspace-studio.1 VERBATIM)
add_custom_target(nss_package_docs ALL DEPENDS ${NSS_DOC_DIR}/changelog.gz ${NSS_DOC_DIR}/nullspace-studio.1.gz)
install(FILES ${NSS_DOC_DIR}/nullspace-studio.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT app)
# The licence (machine-readable copyright) and the changelog, where Debian puts them, in every package.
set(NSS_PKG_app nullspace-studio)
set(NSS_PKG_model libnullspace-studio-model${PROJECT_VERSION_MAJOR})
set(NSS_PKG_solver libnullspace-studio-solver${PROJECT_VERSION_MAJOR})
set(NSS_PKG_dev nullspace-studio-dev)
set(NSS_PKG_python python3-nullspace-studio)
foreach(c app model solver dev python)
  install(FILES copyright ${NSS_DOC_DIR}/changelog.gz DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${NSS_PKG_${c}} COMPONENT ${c})
endforeach()

# The libraries, and what a consumer project needs to build against them: public headers (no
# assimp, urdfdom, FCL or NLopt type in any), the CMake package and a pkg-config file.
foreach(c model solver)  # one package per library, as their sonames differ
  install(TARGETS nss_${c} EXPORT NullspaceStudioTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT ${c} NAMELINK_COMPONENT dev
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
endforeach()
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
# No CPACK_PACKAGE_DESCRIPTION_SUMMARY: CPack would put it before every package's own synopsis below.
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL app model solver dev)
if(NSS_BUILD_PYTHON)
  list(APPEND CPACK_COMPONENTS_ALL python)
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://nullspace-studio.org")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # dependencies from dpkg-shlibdeps
# Stripped binaries; where the build has debug information, it goes into PACKAGE-dbgsym (.ddeb).
if(CMAKE_BUILD_TYPE MATCHES "^(RelWithDebInfo|Debug)$")
  set(CPACK_DEBIAN_DEBUGINFO_PACKAGE ON)
else()
  set(CPACK_STRIP_FILES ON)
endif()
set(_exact "(= ${PROJECT_VERSION})")
set(_libs "${NSS_PKG_model} ${_exact}, ${NSS_PKG_solver} ${_exact}")
foreach(c app model solver dev python)
  string(TOUPPER ${c} C)
  set(CPACK_DEBIAN_${C}_PACKAGE_NAME ${NSS_PKG_${c}})
endforeach()
# Descriptions: a synopsis, then lines of at most 79 characters and empty lines between paragraphs
# (CPack indents each by one space and makes empty ones " .", as the control file wants).
set(CPACK_DEBIAN_APP_PACKAGE_DEPENDS "${_libs}")
if(NSS_BUILD_EDITOR)
  set(_holds "This package holds the editor (Qt 5, OpenSceneGraph) and the headless
commands: info, fit, sample, distance, mesh-fit, solve, sequence, export
and render.")
else()
  set(_holds "This package holds the headless commands (a build without the editor):
info, fit, sample, distance, mesh-fit, solve, sequence and export.")
endif()
set(CPACK_DEBIAN_APP_DESCRIPTION "Learn robot skills from human demonstrations as geometric nullspaces
Nullspace Studio reads motion-capture takes (OptiTrack Motive CSV, C3D) and
the CAD or mesh objects the demonstrator handled, fits the relative poses of
a constrained geometry in a fixed one to a nullspace model (translation and
rotation manifolds, coupled subgroups, with model selection), infers the
geometric constraints the operator inspects and edits, and solves sampled
poses for a 6-DoF arm or the iCub with collisions and task priorities.

${_holds}")
# Qt's own translations (standard buttons and dialogs in German and Chinese) and a CJK font for Chinese.
if(NSS_BUILD_EDITOR)
  set(CPACK_DEBIAN_APP_PACKAGE_RECOMMENDS "qttranslations5-l10n, fonts-noto-cjk")
endif()
set(CPACK_DEBIAN_MODEL_PACKAGE_SECTION libs)
set(CPACK_DEBIAN_MODEL_DESCRIPTION "Nullspace Studio core library
Reading motion-capture takes and objects, fitting skills from demonstrations
as geometric nullspaces, segment detection and geometric constraints.

This package holds the shared library libnullspace-studio-model.")
set(CPACK_DEBIAN_SOLVER_PACKAGE_SECTION libs)
set(CPACK_DEBIAN_SOLVER_PACKAGE_DEPENDS "${NSS_PKG_model} ${_exact}")
set(CPACK_DEBIAN_SOLVER_DESCRIPTION "Nullspace Studio solver library
Robots from URDF, inverse kinematics with task priorities, collision checks,
solving a skill's poses and sequences of skills, and exports for planners.

This package holds the shared library libnullspace-studio-solver.")
# Library packages activate dpkg's ldconfig trigger (lintian: lacks-ldconfig-trigger).
foreach(C MODEL SOLVER)
  set(CPACK_DEBIAN_${C}_PACKAGE_CONTROL_EXTRA ${CMAKE_CURRENT_SOURCE_DIR}/triggers)
endforeach()
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "${_libs}, libeigen3-dev, nlohmann-json3-dev")
set(CPACK_DEBIAN_DEV_DESCRIPTION "Nullspace Studio development files
Headers, the CMake package NullspaceStudio and a pkg-config file for building
C++ programs against the Nullspace Studio core and solver libraries.")
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "${_libs}, python3-numpy, python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${NSS_PYTHON_NEXT_MINOR})")
set(CPACK_DEBIAN_PYTHON_DESCRIPTION "Nullspace Studio for Python
The module nullspace_studio: read takes, fit skills, sample and project poses,
edit constraints and solve them for robots, with NumPy arrays in and out.")
# Our own libraries are found by dpkg-shlibdeps in the lib packages' staging trees (the app and the
# Python module link them), and those packages declare them in their shlibs files.
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${NSS_LIBRARY_DIR})  # one directory (CMake 3.25 joins a list wrongly)
# What CPack 3.25 does against policy (ldconfig scripts, the -dbgsym packages' md5sums) is mended after it.
set(CPACK_POST_BUILD_SCRIPTS ${CMAKE_CURRENT_SOURCE_DIR}/finish_packages.cmake)
set(CPACK_PACKAGE_INSTALL_DIRECTORY nullspace-studio)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
