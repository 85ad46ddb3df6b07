cmake_minimum_required(VERSION 3.16)
project(NullspaceStudio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Libraries go to the multiarch folder (lib/x86_64-linux-gnu on Debian) whatever the prefix, as Debian's
# packages and cross-compiling pkg-config expect; GNUInstallDirs does that only for the prefix /usr.
if(CMAKE_LIBRARY_ARCHITECTURE AND NOT DEFINED CMAKE_INSTALL_LIBDIR)
  set(CMAKE_INSTALL_LIBDIR lib/${CMAKE_LIBRARY_ARCHITECTURE} CACHE PATH "Object code libraries (lib/MULTIARCH)")
endif()
include(GNUInstallDirs)
include(CTest)
option(NSS_BUILD_BENCHMARKS "Build the benchmark executables" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.0 REQUIRED)
find_package(assimp 5 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(fcl REQUIRED)
find_package(NLopt 2.6 REQUIRED)
find_package(tinyxml2 REQUIRED)

option(NSS_SANITIZE "Build our targets with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NSS_FUZZ "Build the libFuzzer targets (clang; the core only)" OFF)
option(NSS_BUILD_EDITOR "Build the editor (Qt5 Widgets, OpenSceneGraph) and the render command" ON)
option(NSS_BUILD_PYTHON "Build the Python module nullspace_studio (pybind11)" ON)
# The core and solver are shared libraries by default: an installed package links them without
# bringing assimp, urdfdom, FCL or NLopt into its own link line.
option(BUILD_SHARED_LIBS "Build nss_model and nss_solver as shared libraries" ON)
# Both libraries are built into one folder (the .deb's dpkg-shlibdeps looks there), and installed
# programs and modules find them beside themselves, whatever the prefix.
set(NSS_LIBRARY_DIR ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Per-target warnings (and sanitizers when asked), never global flag edits.
function(nss_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(NSS_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(NSS_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
    # The headless executable is built here too: it needs the sanitizers' runtime like the fuzzers.
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

if(NSS_BUILD_PYTHON)
  # Debian's interpreter, the one python3-numpy and the .deb's module directory are for (not a pyenv one).
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 REQUIRED CONFIG)
  math(EXPR NSS_PYTHON_NEXT_MINOR "${Python3_VERSION_MINOR} + 1")
endif()

add_subdirectory(model)
add_subdirectory(solver)
if(NSS_BUILD_EDITOR)
  add_subdirectory(gui)  # the editor, as a library
endif()
add_subdirectory(app)    # the executable: the commands over the libraries, and the editor when built
if(NSS_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(packaging)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(NSS_BUILD_BENCHMARKS)
  add_subdirectory(tests/benchmarks)
endif()
if(NSS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
