# An OMPL program of its own that plans with FDIT* from an installed fdit (README.md here):
#   cmake -S examples/ompl-user -B build-example -DCMAKE_PREFIX_PATH=<fdit install prefix>
#   cmake --build build-example && build-example/ompl-user out.fdtrace
cmake_minimum_required(VERSION 3.22)
project(ompl-user LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(fdit 0.1 REQUIRED)
add_executable(ompl-user main.cpp)
target_link_libraries(ompl-user PRIVATE fdit::planners fdit::trace)
