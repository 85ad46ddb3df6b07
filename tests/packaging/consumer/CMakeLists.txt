# A project of a lab's own, built against an installed Nullspace Studio (find_package), as the
# packaging tests build it: reads a skill, samples it, solves one pose for a robot.
cmake_minimum_required(VERSION 3.16)
project(nss_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(NullspaceStudio 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE NullspaceStudio::solver NullspaceStudio::model)
