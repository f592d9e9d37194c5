# A consumer of aoplan::import from an installed aoplan (package_test.cmake): the component is
# asked for, so the package must find Eigen, FCL and assimp, which the static library links.
cmake_minimum_required(VERSION 3.25)
project(aoplan_import_consumer LANGUAGES CXX)

find_package(aoplan 0.1 CONFIG REQUIRED COMPONENTS import)

add_executable(import_count import_count.cpp)
target_compile_features(import_count PRIVATE cxx_std_20)
target_link_libraries(import_count PRIVATE aoplan::import)
