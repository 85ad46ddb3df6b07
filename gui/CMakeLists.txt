# The editor as a library (documents, undo commands, the 3D view, panels, the main window) so tests
# link its classes without starting the application; the executable (../app) starts it.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Svg Concurrent LinguistTools)
find_package(OpenGL REQUIRED)
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgViewer osgGA osgDB osgUtil osgText)

# OpenSceneGraph's find module gives variables: one imported target wraps them.
add_library(nss_osg INTERFACE IMPORTED)
set_target_properties(nss_osg PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${OPENSCENEGRAPH_INCLUDE_DIRS}"
  INTERFACE_LINK_LIBRARIES "${OPENSCENEGRAPH_LIBRARIES};OpenGL::GL")

# Translations: the committed .ts files compiled to .qm and embedded (lupdate is a maintainer step,
# see translations/README.md).
file(GLOB NSS_TS_FILES ${PROJECT_SOURCE_DIR}/translations/*.ts)
set_source_files_properties(${NSS_TS_FILES} PROPERTIES OUTPUT_LOCATION ${CMAKE_CURRENT_BINARY_DIR}/i18n)
qt5_add_translation(NSS_QM_FILES ${NSS_TS_FILES})
set(NSS_I18N_QRC ${CMAKE_CURRENT_BINARY_DIR}/i18n.qrc)
set(_qrc "<RCC><qresource prefix=\"/i18n\">\n")
foreach(qm ${NSS_QM_FILES})
  get_filename_component(_name ${qm} NAME)
  string(APPEND _qrc "  <file alias=\"${_name}\">${qm}</file>\n")
endforeach()
string(APPEND _qrc "</qresource></RCC>\n")
# Written at configure time so AUTORCC sees the .qm entries and runs after lrelease made them.
file(WRITE ${NSS_I18N_QRC}.in "${_qrc}")
configure_file(${NSS_I18N_QRC}.in ${NSS_I18N_QRC} COPYONLY)

add_library(nss_gui STATIC
  document/project_document.cpp
  document/skill_state.cpp
  document/project_file.cpp
  document/fit_runner.cpp
  undo/document_commands.cpp
  viewport/scene_view.cpp
  viewport/manifold_mesh.cpp
  viewport/reach_colours.cpp
  viewport/reach_legend.cpp
  viewport/scene_builder.cpp
  viewport/osg_shapes.cpp
  viewport/robot_drawing.cpp
  viewport/constraint_handles.cpp
  panels/fit_panel.cpp
  panels/candidate_plot.cpp
  panels/constraint_panel.cpp
  panels/constraint_table_model.cpp
  panels/timeline_widget.cpp
  panels/takes_panel.cpp
  viewport/residual_legend.cpp
  panels/demonstrations_panel.cpp
  robot/robot_presets.cpp
  robot/robot_preview.cpp
  robot/reach_mapper.cpp
  robot/robot_panel.cpp
  robot/robot_panel_state.cpp
  window/main_window.cpp
  window/main_window_docks.cpp
  window/main_window_files.cpp
  window/main_window_menus.cpp
  window/main_window_skill.cpp
  window/main_window_reach.cpp
  window/robot_comparison.cpp
  window/view_drag.cpp
  window/wheel_guard.cpp
  window/editor_app.cpp
  window/preferences_dialog.cpp
  ${PROJECT_SOURCE_DIR}/resources/editor.qrc
  ${NSS_I18N_QRC}
  ${NSS_QM_FILES}
)
set_target_properties(nss_gui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(nss_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nss_gui
  PUBLIC nss_model nss_solver Qt5::Widgets Qt5::Concurrent
  PRIVATE Qt5::Svg nss_osg)
target_compile_definitions(nss_gui PRIVATE NSS_VERSION="${PROJECT_VERSION}" NSS_SOURCE_ROBOTS="${PROJECT_SOURCE_DIR}/robots")
nss_warnings(nss_gui)
