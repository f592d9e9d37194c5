cmake_minimum_required(VERSION 3.25)
project(aoplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(AOPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AOPLAN_BUILD_TESTS "Build the tests" ON)
option(AOPLAN_BUILD_BENCHMARKS "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# Subassemblies are bit sets and their sizes are counted all the time: without this, g++ calls a
# library routine for every std::popcount (about 18% of `aoplan count` on the complete 16-part
# product). Every x86-64 processor since 2008 has the instruction.
option(AOPLAN_POPCNT "Use the POPCNT instruction on x86-64" ON)
if(AOPLAN_POPCNT AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-mpopcnt AOPLAN_HAS_MPOPCNT)
  if(AOPLAN_HAS_MPOPCNT)
    add_compile_options(-mpopcnt)
  endif()
endif()
if(AOPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer harnesses (tests/fuzz, docs/FUZZING.md): clang only. Everything is instrumented for
# coverage and the sanitizers; only the harnesses link libFuzzer's own main (tests/fuzz).
option(AOPLAN_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang++ only)" OFF)
if(AOPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AOPLAN_FUZZ needs clang++ (CXX=clang++ cmake ...): libFuzzer is part of clang")
  endif()
  if(AOPLAN_SANITIZE)
    message(FATAL_ERROR "AOPLAN_FUZZ already builds with ASan and UBSan: leave AOPLAN_SANITIZE off")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)

add_library(aoplan
  src/and_or_graph.cpp
  src/cost_model.cpp
  src/diagnosis.cpp
  src/feasibility.cpp
  src/goal_set.cpp
  src/graph_counter.cpp
  src/model.cpp
  src/model_check.cpp
  src/part_set.cpp
  src/parallel_counter.cpp
  src/pieces.cpp
  src/plan.cpp
  src/replace_part.cpp
  src/repair_ranker.cpp
  src/repair_state.cpp
  src/requirement.cpp
  src/search_space.cpp
  src/sequence_search.cpp
  src/solution_tree.cpp
  src/split_enumerator.cpp
  src/suggest.cpp
  src/tree_counter.cpp
  src/tree_enumerator.cpp
  src/tree_ranker.cpp
  src/io/dot_writer.cpp
  src/io/json_reader.cpp
  src/io/json_writer.cpp
  src/io/jsonl_writer.cpp
  src/io/model_loader.cpp
  src/io/text_writer.cpp
)
target_include_directories(aoplan PUBLIC include PRIVATE src)
find_package(Threads REQUIRED)
target_link_libraries(aoplan PUBLIC nlohmann_json::nlohmann_json fmt::fmt PkgConfig::GMPXX Threads::Threads)

# Importing models from interference matrices and part meshes (DESIGN §10): a library of its
# own, so that the core does not depend on FCL and assimp.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)
find_package(assimp REQUIRED)
add_library(aoplan_import
  src/import/csv_matrix.cpp
  src/import/direction_set.cpp
  src/import/inside_test.cpp
  src/import/interference_matrices.cpp
  src/import/mesh_import.cpp
  src/import/mesh_reader.cpp
  src/import/model_writer.cpp
  src/import/pose_file.cpp
  src/import/surface_distance.cpp
  src/import/sweep_raster.cpp
  src/import/triangle_mesh.cpp
)
target_link_libraries(aoplan_import PUBLIC aoplan Eigen3::Eigen PRIVATE fcl assimp::assimp)
target_include_directories(aoplan_import PRIVATE src)  # src/io/json_reader.hpp: read_file
# Geometry in a Debug build is slow: optimise it under the sanitizers (still instrumented), so
# that the sanitizer run of the tests stays short.
if(AOPLAN_SANITIZE)
  target_compile_options(aoplan_import PRIVATE -O2)
endif()

add_executable(aoplan_cli apps/aoplan.cpp apps/import_commands.cpp apps/limits.cpp apps/line_stream.cpp apps/output_file.cpp
               apps/suggest.cpp)
set_target_properties(aoplan_cli PROPERTIES OUTPUT_NAME aoplan)
# `aoplan --version` prints the project's version: one number to change, in project() above.
target_compile_definitions(aoplan_cli PRIVATE AOPLAN_VERSION="${PROJECT_VERSION}")
target_link_libraries(aoplan_cli PRIVATE aoplan aoplan_import CLI11::CLI11)

if(AOPLAN_FUZZ)
  # The fuzz build is for the harnesses alone: the test suite runs in the normal builds, where
  # the harnesses replay their corpus (tests/fuzz/CMakeLists.txt).
  enable_testing()
  add_subdirectory(tests/fuzz)
elseif(AOPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AOPLAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
