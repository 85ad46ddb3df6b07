# The Python module nullspace_studio (pybind11, NumPy arrays in and out): a package folder in the build tree,
# build/python/nullspace_studio (importable with PYTHONPATH=build/python), installed where Debian's python3
# looks (lib/python3/dist-packages) by the python component (python3-nullspace-studio).
pybind11_add_module(nss_python MODULE NO_EXTRAS src/module.cpp src/conversions.cpp src/skill_bindings.cpp src/reach_bindings.cpp)
target_link_libraries(nss_python PRIVATE nss_model nss_solver)
target_compile_definitions(nss_python PRIVATE NSS_VERSION="${PROJECT_VERSION}")
nss_warnings(nss_python)
set(NSS_PY_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/nullspace_studio)
set_target_properties(nss_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${NSS_PY_PACKAGE})
foreach(f __init__.py _core.pyi py.typed)  # the package, its type stubs and PEP 561's marker
  configure_file(nullspace_studio/${f} ${NSS_PY_PACKAGE}/${f} COPYONLY)
endforeach()

set(NSS_PY_DEST lib/python3/dist-packages/nullspace_studio)
# The installed module finds the libraries from its own folder.
file(RELATIVE_PATH _to_libs /${NSS_PY_DEST} /${CMAKE_INSTALL_LIBDIR})
set_target_properties(nss_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_to_libs}")
install(TARGETS nss_python LIBRARY DESTINATION ${NSS_PY_DEST} COMPONENT python)
install(FILES nullspace_studio/__init__.py nullspace_studio/_core.pyi nullspace_studio/py.typed DESTINATION ${NSS_PY_DEST} COMPONENT python)
