# Robots and (to come) the constraint solver. urdfdom stays private: only src/urdf_loader.cpp includes it.
add_library(nss_solver
  src/ik.cpp
  src/kinematics.cpp
  src/urdf_loader.cpp
)
target_include_directories(nss_solver PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(nss_solver PUBLIC nss_model PRIVATE urdfdom::urdfdom_model)
nss_warnings(nss_solver)
