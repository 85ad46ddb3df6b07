# Robots and the solver. urdfdom, FCL, NLopt and tinyxml2 stay private: only urdf_loader.cpp, the collision
# files (fcl_shapes, collision, collision_matrix), priority_solver.cpp and robot_files.cpp include them.
add_library(nss_solver
  src/collision.cpp
  src/collision_matrix.cpp
  src/fcl_shapes.cpp
  src/ik.cpp
  src/kinematics.cpp
  src/priority_solver.cpp
  src/robot_files.cpp
  src/robot_setup.cpp
  src/skill_export.cpp
  src/skill_export_regions.cpp
  src/skill_solver.cpp
  src/task_sequence.cpp
  src/urdf_loader.cpp
)
target_include_directories(nss_solver PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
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
