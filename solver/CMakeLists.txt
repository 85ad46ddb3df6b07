# Robots and the solver. urdfdom, FCL and NLopt stay private: only urdf_loader.cpp, collision.cpp and
# priority_solver.cpp include them.
add_library(nss_solver
  src/collision.cpp
  src/ik.cpp
  src/kinematics.cpp
  src/priority_solver.cpp
  src/skill_solver.cpp
  src/task_sequence.cpp
  src/urdf_loader.cpp
)
target_include_directories(nss_solver PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(nss_solver PUBLIC nss_model PRIVATE urdfdom::urdfdom_model fcl NLopt::nlopt)
nss_warnings(nss_solver)
