# The editor (issue 5) will live here; for now only the command-line front end.
add_subdirectory(app)
