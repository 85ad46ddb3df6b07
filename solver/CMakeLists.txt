# Robots and the solver, by stage (see README.md here): kinematics/ loads robots and solves IK,
# collision/ checks links against each other and the scene, skills/ solves a skill's poses and task
# sequences, export/ hands a skill to robot software (URDF, TSR, MoveIt). urdfdom, FCL, NLopt and
# tinyxml2 stay private: only kinematics/urdf_loader.cpp and robot_files.cpp, the collision files,
# skills/priority_solver.cpp and export/skill_export.cpp include them.
add_library(nss_solver
  src/kinematics/ik.cpp
  src/kinematics/kinematics.cpp
  src/kinematics/robot_files.cpp
  src/kinematics/urdf_loader.cpp
  src/collision/collision.cpp
  src/collision/collision_matrix.cpp
  src/collision/fcl_shapes.cpp
  src/skills/priority_solver.cpp
  src/skills/robot_setup.cpp
  src/skills/skill_solver.cpp
  src/skills/reach_map.cpp
  src/skills/task_sequence.cpp
  src/export/skill_export.cpp
  src/export/skill_export_regions.cpp
  src/export/task_space_region.cpp
  src/export/orientation_box.cpp
)
target_include_directories(nss_solver
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(nss_solver PUBLIC nss_model PRIVATE urdfdom::urdfdom_model fcl NLopt::nlopt tinyxml2::tinyxml2)
nss_warnings(nss_solver)
# Installed as libnullspace-studio-solver, NullspaceStudio::solver for find_package (packaging/).
set_target_properties(nss_solver PROPERTIES OUTPUT_NAME nullspace-studio-solver EXPORT_NAME solver
                                            VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                            POSITION_INDEPENDENT_CODE ON LIBRARY_OUTPUT_DIRECTORY ${NSS_LIBRARY_DIR})
if(NSS_SANITIZE)
  # Sanitized code runs several times slower: the solver's wall-clock budgets stretch to match (time_budget.h).
  target_compile_definitions(nss_solver PRIVATE NSS_TIME_BUDGET_SCALE=8)
endif()
