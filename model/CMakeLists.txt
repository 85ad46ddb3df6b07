# The headless core, by stage of the data path (see README.md here): io/ reads and writes takes,
# meshes, skills and projects; manifolds/ are the nullspace models; fitting/ turns a take into a
# fitted nullspace; constraints/ maps nullspaces to the operator's constraints and back. No Qt.
# assimp stays private: only src/io/mesh_io.cpp includes it.
add_library(nss_model
  src/pose.cpp
  # io: takes (Motive CSV, C3D), meshes, object libraries' JSON, skill and project files, atomic writes
  src/io/atomic_file.cpp
  src/io/c3d_reader.cpp
  src/io/csv_lines.cpp
  src/io/json_util.cpp
  src/io/mesh_io.cpp
  src/io/motive_csv_reader.cpp
  src/io/motive_csv_writer.cpp
  src/io/project_format.cpp
  src/io/recording.cpp
  src/io/skill_file.cpp
  src/io/take_io.cpp
  # manifolds: the nullspace models (translation x rotation products, subgroups, paths), their charts and chains
  src/manifolds/coordinates.cpp
  src/manifolds/joint_chain.cpp
  src/manifolds/least_squares.cpp
  src/manifolds/nullspace.cpp
  src/manifolds/path_models.cpp
  src/manifolds/product_model.cpp
  src/manifolds/rotation_manifolds.cpp
  src/manifolds/subgroup_models.cpp
  src/manifolds/translation_manifolds.cpp
  # fitting: relative poses, finding the demonstrations, model selection, the whole fit job
  src/fitting/fit_job.cpp
  src/fitting/marker_bodies.cpp
  src/fitting/model_selection.cpp
  src/fitting/relative_poses.cpp
  src/fitting/segment_consensus.cpp
  src/fitting/segment_holds.cpp
  src/fitting/segment_stretches.cpp
  src/fitting/segments.cpp
  src/fitting/symmetry.cpp
  # constraints: objects and their geometries, inference from a nullspace, the nullspace rebuilt from them
  src/constraints/constraint_check.cpp
  src/constraints/constraint_inference.cpp
  src/constraints/constraint_solver.cpp
  src/constraints/mesh_primitives.cpp
  src/constraints/objects.cpp
  src/constraints/proposed_geometries.cpp
)
target_include_directories(nss_model
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(nss_model PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE assimp::assimp)
# One ABI whatever a consumer's flags (-march=native, ASan): Eigen aligns to 16 bytes and allocates with
# plain malloc/free, in the libraries and in everything built against them (nullspace_studio/eigen_abi.h).
target_compile_definitions(nss_model PUBLIC EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MALLOC_ALREADY_ALIGNED=1)
nss_warnings(nss_model)
# Installed as libnullspace-studio-model, NullspaceStudio::model for find_package (packaging/).
set_target_properties(nss_model PROPERTIES OUTPUT_NAME nullspace-studio-model EXPORT_NAME model
                                           VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                           POSITION_INDEPENDENT_CODE ON LIBRARY_OUTPUT_DIRECTORY ${NSS_LIBRARY_DIR})

# The demo generator (synthetic takes with known truth, the paper's object meshes and library): the
# `synth` command, the bundled demos and the tests use it; nothing in the core does, and it is not
# installed as a library (its headers stay out of the -dev package).
add_library(nss_synth STATIC
  src/synth/bundled_objects.cpp
  src/synth/object_meshes.cpp
  src/synth/synth.cpp
  src/synth/synth_sequence.cpp
)
target_include_directories(nss_synth PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(nss_synth PUBLIC nss_model)
set_target_properties(nss_synth PROPERTIES POSITION_INDEPENDENT_CODE ON)
nss_warnings(nss_synth)
