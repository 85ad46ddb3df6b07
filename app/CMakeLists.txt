# The nullspace-studio executable beside the editor, as Tiled keeps its command-line tools: the
# headless commands (commands/) over the core and solver libraries, and the editor (the gui library)
# started when no command is given. A headless build (NSS_BUILD_EDITOR=OFF) has every command but
# render, which says it was not built, and no Qt at all.
add_library(nss_commands STATIC
  commands/cli_common.cpp
  commands/fit_command.cpp
  commands/sample_command.cpp
  commands/distance_command.cpp
  commands/synth_command.cpp
  commands/mesh_fit_command.cpp
  commands/retarget_command.cpp
  commands/solve_command.cpp
  commands/reach_command.cpp
  commands/robot_args.cpp
  commands/sequence_command.cpp
  commands/info_command.cpp
  commands/export_command.cpp
)
target_include_directories(nss_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/commands)
target_link_libraries(nss_commands PUBLIC nss_model nss_solver CLI11::CLI11 PRIVATE nss_synth)
target_compile_definitions(nss_commands PRIVATE NSS_VERSION="${PROJECT_VERSION}")
nss_warnings(nss_commands)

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
