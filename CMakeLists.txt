cmake_minimum_required(VERSION 3.16)
project(NullspaceStudio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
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

option(NSS_SANITIZE "Build our targets with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# Per-target warnings (and sanitizers when asked), never global flag edits.
function(nss_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(NSS_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

add_subdirectory(model)
add_subdirectory(solver)
add_subdirectory(gui)
add_subdirectory(packaging)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(NSS_BUILD_BENCHMARKS)
  add_subdirectory(tests/benchmarks)
endif()
