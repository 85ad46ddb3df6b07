# The nullspace-studio executable: the headless commands, and the editor when no command is given.
add_library(nss_commands STATIC
  commands/cli_common.cpp
  commands/fit_command.cpp
  commands/sample_command.cpp
  commands/distance_command.cpp
  commands/synth_command.cpp
  commands/mesh_fit_command.cpp
  commands/retarget_command.cpp
  commands/solve_command.cpp
  commands/sequence_command.cpp
  commands/info_command.cpp
  commands/export_command.cpp
)
target_include_directories(nss_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/commands)
target_link_libraries(nss_commands PUBLIC nss_model nss_solver CLI11::CLI11)
target_compile_definitions(nss_commands PRIVATE NSS_VERSION="${PROJECT_VERSION}")
nss_warnings(nss_commands)

# Headless (NSS_BUILD_EDITOR=OFF): the same commands, render saying it was not built, no Qt at all.
if(NSS_BUILD_EDITOR)
  add_executable(nullspace-studio main.cpp render_command.cpp)
  target_link_libraries(nullspace-studio PRIVATE nss_commands nss_gui)
  target_compile_definitions(nullspace-studio PRIVATE NSS_WITH_EDITOR=1)
else()
  add_executable(nullspace-studio main.cpp render_absent.cpp)
  target_link_libraries(nullspace-studio PRIVATE nss_commands)
  target_compile_definitions(nullspace-studio PRIVATE NSS_WITH_EDITOR=0)
endif()
target_compile_definitions(nullspace-studio PRIVATE NSS_VERSION="${PROJECT_VERSION}")
nss_warnings(nullspace-studio)
install(TARGETS nullspace-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT app)
