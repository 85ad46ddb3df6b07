# Benchmarks: separate executables (not part of ctest), each prints its figures beside a baseline.
foreach(b bench_motive_parse bench_model_selection bench_c3d_read)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE nss_model nss_synth)
  nss_warnings(${b})
endforeach()

# IK beside Orocos KDL (a benchmark-only dependency: Debian liborocos-kdl-dev, optional).
add_executable(bench_ik bench_ik.cpp)
target_link_libraries(bench_ik PRIVATE nss_solver)
target_compile_definitions(bench_ik PRIVATE NSS_ROBOTS="${PROJECT_SOURCE_DIR}/robots")
nss_warnings(bench_ik)
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  target_include_directories(bench_ik PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(bench_ik PRIVATE ${orocos_kdl_LIBRARIES})
  target_compile_definitions(bench_ik PRIVATE NSS_WITH_KDL)
endif()

# Skill-constrained solving with collision: feasible solutions per second (goal >= 2000/s on the UR5).
add_executable(bench_skill_solve bench_skill_solve.cpp)
target_link_libraries(bench_skill_solve PRIVATE nss_solver)
target_compile_definitions(bench_skill_solve PRIVATE NSS_ROBOTS="${PROJECT_SOURCE_DIR}/robots"
                                                     NSS_DEMOS="${PROJECT_SOURCE_DIR}/resources/demos")
nss_warnings(bench_skill_solve)

# The grasp on a real iCub model (its URDF passed in: not ours to ship), sampling beside the nullspace search,
# within reach as the oracle of bench_reach judges it (reach_oracle.h).
add_executable(bench_icub_grasp bench_icub_grasp.cpp)
target_link_libraries(bench_icub_grasp PRIVATE nss_solver NLopt::nlopt)
target_compile_definitions(bench_icub_grasp PRIVATE NSS_DEMOS="${PROJECT_SOURCE_DIR}/resources/demos")
nss_warnings(bench_icub_grasp)

# The editor's response to a constraint edit (goal < 50 ms).
if(TARGET nss_gui)
  add_executable(bench_edit bench_edit.cpp)
  target_link_libraries(bench_edit PRIVATE nss_gui)
  target_compile_definitions(bench_edit PRIVATE NSS_DEMOS="${PROJECT_SOURCE_DIR}/resources/demos")
  nss_warnings(bench_edit)
endif()

# The reach map (issue 27): poses judged per second on the UR5 and the real iCub (its URDF passed in),
# beside the solve path one by one, graded by an oracle that is not the solver (reach_oracle.h, NLopt's BOBYQA).
add_executable(bench_reach bench_reach.cpp)
target_link_libraries(bench_reach PRIVATE nss_solver NLopt::nlopt)
target_compile_definitions(bench_reach PRIVATE NSS_ROBOTS="${PROJECT_SOURCE_DIR}/robots" NSS_DEMOS="${PROJECT_SOURCE_DIR}/resources/demos")
nss_warnings(bench_reach)
