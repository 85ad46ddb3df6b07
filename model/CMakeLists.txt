# The headless core: recordings, geometry, nullspace models, fitting, object meshes. No Qt.
# assimp stays private: only src/mesh_io.cpp includes it.
add_library(nss_model
  src/atomic_file.cpp
  src/constraint_inference.cpp
  src/constraint_check.cpp
  src/constraint_solver.cpp
  src/coordinates.cpp
  src/csv_lines.cpp
  src/fit_job.cpp
  src/json_util.cpp
  src/joint_chain.cpp
  src/least_squares.cpp
  src/mesh_io.cpp
  src/mesh_primitives.cpp
  src/model_selection.cpp
  src/motive_csv_reader.cpp
  src/motive_csv_writer.cpp
  src/nullspace.cpp
  src/object_library_writer.cpp
  src/object_meshes.cpp
  src/path_models.cpp
  src/objects.cpp
  src/pose.cpp
  src/project_format.cpp
  src/product_model.cpp
  src/recording.cpp
  src/relative_poses.cpp
  src/segments.cpp
  src/c3d_reader.cpp
  src/take_io.cpp
  src/marker_bodies.cpp
  src/segment_holds.cpp
  src/segment_stretches.cpp
  src/skill_file.cpp
  src/rotation_manifolds.cpp
  src/subgroup_models.cpp
  src/symmetry.cpp
  src/synth.cpp
  src/synth_sequence.cpp
  src/translation_manifolds.cpp
)
target_include_directories(nss_model
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(nss_model PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE assimp::assimp)
nss_warnings(nss_model)
# Installed as libnullspace-studio-model, NullspaceStudio::model for find_package (packaging/).
set_target_properties(nss_model PROPERTIES OUTPUT_NAME nullspace-studio-model EXPORT_NAME model
                                           VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                           POSITION_INDEPENDENT_CODE ON LIBRARY_OUTPUT_DIRECTORY ${NSS_LIBRARY_DIR})
