# A program that uses an installed aoplan (docs/API.md). Build it against an install prefix:
#   cmake --install build --prefix /tmp/aoplan/prefix
#   cmake -S examples/cpp -B /tmp/aoplan/example -DCMAKE_PREFIX_PATH=/tmp/aoplan/prefix
#   cmake --build /tmp/aoplan/example
#   /tmp/aoplan/example/repair examples/satellite.json M
cmake_minimum_required(VERSION 3.25)
project(aoplan_example LANGUAGES CXX)

find_package(aoplan 0.1 CONFIG REQUIRED)

add_executable(repair repair.cpp)
target_compile_features(repair PRIVATE cxx_std_20)
target_link_libraries(repair PRIVATE aoplan::aoplan)
