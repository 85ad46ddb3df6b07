find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per topic; fixtures are passed in as a compile definition (only files of this repository).
function(nss_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE nss_model nss_synth GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE NSS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             NSS_DEMOS="${PROJECT_SOURCE_DIR}/resources/demos"
                                             NSS_ROBOTS="${PROJECT_SOURCE_DIR}/robots"
                                             NSS_EXE="$<TARGET_FILE:nullspace-studio>")
  nss_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

nss_test(test_pose model/test_pose.cpp)
nss_test(test_kinematics solver/test_kinematics.cpp)
target_link_libraries(test_kinematics PRIVATE nss_solver)
nss_test(test_robot_files solver/test_robot_files.cpp)
target_link_libraries(test_robot_files PRIVATE nss_solver)
nss_test(test_priority solver/test_priority.cpp)
target_link_libraries(test_priority PRIVATE nss_solver)
nss_test(test_reach solver/test_reach.cpp)
target_link_libraries(test_reach PRIVATE nss_solver)
nss_test(test_skill_export solver/test_skill_export.cpp)
target_link_libraries(test_skill_export PRIVATE nss_solver)
# The URDF attached to a robot, as a serial IK uses it: Orocos KDL's IK on a chain urdfdom reads (KDL is a
# test dependency, Debian's liborocos-kdl-dev, like GTest).
find_package(orocos_kdl REQUIRED)
nss_test(test_urdf_attach solver/test_urdf_attach.cpp)
target_include_directories(test_urdf_attach PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(test_urdf_attach PRIVATE nss_solver urdfdom::urdfdom_model ${orocos_kdl_LIBRARIES})
nss_test(test_motive_csv model/test_motive_csv.cpp)
nss_test(test_c3d model/test_c3d.cpp)
nss_test(test_marker_bodies model/test_marker_bodies.cpp)
nss_test(test_manifolds model/test_manifolds.cpp)
nss_test(test_fitting model/test_fitting.cpp)
nss_test(test_detection_variations model/test_detection_variations.cpp)
nss_test(test_segments model/test_segments.cpp)
nss_test(test_files model/test_files.cpp)
nss_test(test_malformed model/test_malformed.cpp)
nss_test(test_mesh model/test_mesh.cpp)
nss_test(test_constraints model/test_constraints.cpp)
nss_test(test_way_back model/test_way_back.cpp)
nss_test(test_joint_chain model/test_joint_chain.cpp)
nss_test(test_cli cli/test_cli.cpp)
add_dependencies(test_cli nullspace-studio)
target_link_libraries(test_cli PRIVATE nss_solver)
target_compile_definitions(test_cli PRIVATE NSS_WITH_EDITOR=$<BOOL:${NSS_BUILD_EDITOR}>)

if(NSS_BUILD_EDITOR)
  # The editor: QtTest suites. Widget and document tests need no display (offscreen platform); the
  # rendering tests need a GL context, so run-tests.sh runs ctest under Xvfb (they skip without one).
  find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
  function(nss_gui_test name)
    add_executable(${name} ${ARGN})
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    target_link_libraries(${name} PRIVATE nss_gui nss_synth Qt5::Test)
    target_compile_definitions(${name} PRIVATE NSS_DEMOS="${PROJECT_SOURCE_DIR}/resources/demos"
                                               NSS_TASKS="${PROJECT_SOURCE_DIR}/resources/tasks"
                                               NSS_OBJECTS="${PROJECT_SOURCE_DIR}/resources/objects"
                                               NSS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/gui)
    nss_warnings(${name})
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LIBGL_ALWAYS_SOFTWARE=1" TIMEOUT 600)
  endfunction()
  nss_gui_test(test_gui_document gui/test_document.cpp)
  nss_gui_test(test_gui_handles gui/test_handles.cpp)
  # No GL for the widget and document suites, also under Xvfb: with a display, Qt's offscreen platform
  # makes GLX contexts that OSG cannot draw in (a crash compiling its text shaders when a test shows the
  # window). An empty DISPLAY keeps them off X, as the sanitizer pass does with env -u DISPLAY.
  set(NSS_NO_GL_ENV "QT_QPA_PLATFORM=offscreen;LIBGL_ALWAYS_SOFTWARE=1;DISPLAY=")
  set_tests_properties(test_gui_document test_gui_handles PROPERTIES ENVIRONMENT "${NSS_NO_GL_ENV}")
  # Saves a project over and over until test_gui_document kills it (atomic saves under SIGKILL).
  add_executable(save_until_killed gui/save_until_killed.cpp)
  target_link_libraries(save_until_killed PRIVATE nss_gui)
  target_include_directories(save_until_killed PRIVATE ${PROJECT_SOURCE_DIR}/gui)
  nss_warnings(save_until_killed)
  target_compile_definitions(test_gui_document PRIVATE NSS_SAVE_HELPER="$<TARGET_FILE:save_until_killed>")
  add_dependencies(test_gui_document save_until_killed)
  nss_gui_test(test_gui_render gui/test_render.cpp)
  # The same rendering tests at a fractional pixel ratio: catches int devicePixelRatio() and unscaled
  # mouse positions (the scene in a quarter of the view, picks missing).
  add_test(NAME test_gui_render_hidpi COMMAND test_gui_render)
  set_tests_properties(test_gui_render_hidpi PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LIBGL_ALWAYS_SOFTWARE=1;QT_SCALE_FACTOR=1.5" TIMEOUT 600)
  # Every visible string translated: no unfinished entry in the committed .ts files.
  add_test(NAME translations_complete
    COMMAND sh -c "! grep -l 'type=\"unfinished\"' ${PROJECT_SOURCE_DIR}/translations/*.ts")

  # The monkey test: seeded random operator actions with the document's invariants checked as it goes.
  # A bounded run in the suite (and the sanitizer pass); `cmake --build build --target monkey_long`
  # runs 10^4 actions (build with -DNSS_SANITIZE=ON to run it under ASan+UBSan).
  add_executable(monkey_editor gui/monkey_editor.cpp)
  target_link_libraries(monkey_editor PRIVATE nss_gui Qt5::Test)
  target_compile_definitions(monkey_editor PRIVATE NSS_DEMOS="${PROJECT_SOURCE_DIR}/resources/demos"
                                                  NSS_OBJECTS="${PROJECT_SOURCE_DIR}/resources/objects")
  target_include_directories(monkey_editor PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/gui)
  nss_warnings(monkey_editor)
  add_test(NAME test_gui_monkey COMMAND monkey_editor --seed 7 --actions 150)
  set_tests_properties(test_gui_monkey PROPERTIES ENVIRONMENT "${NSS_NO_GL_ENV}" TIMEOUT 900)
  add_custom_target(monkey_long
    COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen $<TARGET_FILE:monkey_editor> --seed 11 --actions 10000
    DEPENDS monkey_editor USES_TERMINAL
    COMMENT "10^4 random editor actions, invariants checked")

  # Maintainer tool: the README's screenshots (run under xvfb-run; see docs/).
  add_executable(make_screenshots gui/make_screenshots.cpp)
  set_target_properties(make_screenshots PROPERTIES AUTOMOC ON)
  target_link_libraries(make_screenshots PRIVATE nss_gui Qt5::Test)
  target_compile_definitions(make_screenshots PRIVATE NSS_DEMOS="${PROJECT_SOURCE_DIR}/resources/demos"
                                                     NSS_TASKS="${PROJECT_SOURCE_DIR}/resources/tasks")
  target_include_directories(make_screenshots PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/gui)
  nss_warnings(make_screenshots)
endif()

# The layout's floors (gui -> solver -> model, synth apart, headers under nullspace_studio/).
add_test(NAME layers_hold COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_layers.sh ${PROJECT_SOURCE_DIR})

# Installing: to a prefix and as a .deb (see tests/packaging/test_package.sh).
add_test(NAME package_installs_and_runs
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_package.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(package_installs_and_runs PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

# The headless build (-DNSS_BUILD_EDITOR=OFF), built from scratch: no GUI library linked, a consumer
# project against its install (see tests/packaging/test_headless.sh).
add_test(NAME headless_build_links_no_gui
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_headless.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(headless_build_links_no_gui PROPERTIES TIMEOUT 1500 RUN_SERIAL TRUE)

# The Python module with pip, offline, into venvs and as a wheel (see tests/packaging/test_pip.sh).
if(NSS_BUILD_PYTHON)
  add_test(NAME python_installs_with_pip
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_pip.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(python_installs_with_pip PROPERTIES TIMEOUT 1500 RUN_SERIAL TRUE)
endif()

# The Python module (pytest with Debian's python3-pytest): against the commands, from the build tree.
if(NSS_BUILD_PYTHON)
  add_test(NAME python_module
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;NSS_DEMOS=${PROJECT_SOURCE_DIR}/resources/demos;NSS_ROBOTS=${PROJECT_SOURCE_DIR}/robots;NSS_EXE=$<TARGET_FILE:nullspace-studio>;NSS_CACHE_DIR=${PROJECT_BINARY_DIR}/test-cache")
endif()
