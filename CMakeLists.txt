cmake_minimum_required(VERSION 3.25)
project(aoplan VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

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
# Where `aoplan report` finds three.js (three.min.js, examples/js/controls/OrbitControls.js):
# Debian's libjs-three. Read when a report is written, not compiled in.
set(AOPLAN_THREE_JS_DIR /usr/share/javascript/three CACHE PATH "three.js for the 3D view of aoplan report")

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

# Debian's python3, named by path: a python3 earlier on PATH (pyenv, a virtual environment) may
# lack its packages (pybind11, pytest, jsonschema, dask).
set(AOPLAN_PYTHON /usr/bin/python3 CACHE FILEPATH "Python for the module and the Python tests")

find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)

add_library(aoplan
  src/model/model.cpp
  src/model/part_lookup.cpp
  src/model/part_set.cpp
  src/model/requirement.cpp
  src/model/suggest.cpp
  src/feasibility/feasibility.cpp
  src/feasibility/graph_settings.cpp
  src/feasibility/model_check.cpp
  src/feasibility/pieces.cpp
  src/graph/and_or_graph.cpp
  src/graph/goal_set.cpp
  src/graph/search_space.cpp
  src/graph/split_enumerator.cpp
  src/search/bench_counter.cpp
  src/search/dense_counter.cpp
  src/search/diagnosis.cpp
  src/search/graph_counter.cpp
  src/search/parallel_counter.cpp
  src/search/solution_tree.cpp
  src/search/tree_counter.cpp
  src/search/tree_enumerator.cpp
  src/search/tree_ranker.cpp
  src/plans/cost_model.cpp
  src/plans/plan.cpp
  src/repair/plan_ranking.cpp
  src/repair/repair_ranker.cpp
  src/repair/repair_session.cpp
  src/repair/repair_state.cpp
  src/repair/replace_part.cpp
  src/repair/sequence_search.cpp
  src/io/documents.cpp
  src/io/dot_writer.cpp
  src/io/html_text.cpp
  src/io/json_reader.cpp
  src/io/json_writer.cpp
  src/io/session_json.cpp
  src/io/jsonl_writer.cpp
  src/io/model_loader.cpp
  src/io/state_loader.cpp
  src/io/text_writer.cpp
  src/report/mesh_thinning.cpp
  src/report/report_writer.cpp
)
add_library(aoplan::aoplan ALIAS aoplan)
# The report page's script and style are files of their own (src/report/report.js, .css), compiled
# into the library as string constants; editing one reconfigures. three.js is not compiled in:
# the command reads it where Debian's libjs-three puts it (docs/DECISIONS.md, "The repair report").
set(AOPLAN_REPORT_ASSETS src/report/report.js src/report/report.css src/report/report_assets.hpp.in)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${AOPLAN_REPORT_ASSETS})
file(READ src/report/report.js AOPLAN_REPORT_JS)
file(READ src/report/report.css AOPLAN_REPORT_CSS)
# One string literal each: C++ compilers need only take 65,536 characters (clang's -Wpedantic says
# so past it); split the file in two constants before it gets there.
foreach(asset AOPLAN_REPORT_JS AOPLAN_REPORT_CSS)
  string(LENGTH "${${asset}}" asset_length)
  if(asset_length GREATER 65000)
    message(FATAL_ERROR "${asset} is ${asset_length} characters: too long for one string literal (src/report/report_assets.hpp.in)")
  endif()
endforeach()
configure_file(src/report/report_assets.hpp.in ${PROJECT_BINARY_DIR}/generated/report_assets.hpp @ONLY)
set_source_files_properties(src/report/report_writer.cpp PROPERTIES INCLUDE_DIRECTORIES ${PROJECT_BINARY_DIR}/generated)
# aoplan/version.hpp is made from the project's version: one number to change, in project() above.
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/aoplan/version.hpp @ONLY)
target_include_directories(aoplan PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                         $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> PRIVATE src)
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
add_library(aoplan::import ALIAS aoplan_import)
set_target_properties(aoplan_import PROPERTIES EXPORT_NAME import)
target_link_libraries(aoplan_import PUBLIC aoplan Eigen3::Eigen PRIVATE fcl assimp::assimp)
target_include_directories(aoplan_import PRIVATE src)  # src/io/json_reader.hpp: read_file
# Geometry in a Debug build is slow: optimise it under the sanitizers (still instrumented), so
# that the sanitizer run of the tests stays short.
if(AOPLAN_SANITIZE)
  target_compile_options(aoplan_import PRIVATE -O2)
endif()

# Two programs from one front end (docs/DECISIONS.md, "The C++ package and start-up"): `aoplan`
# does not link the importers, whose shared libraries (FCL, assimp and theirs) took most of its
# start-up; it knows the import commands' options (for --help and checking) and runs
# `aoplan-import`, beside it, to carry them out. The two differ only in apps/import_launcher.cpp against apps/import_commands.cpp.
add_library(aoplan_cli_common OBJECT apps/aoplan.cpp apps/import_options.cpp apps/limits.cpp apps/line_stream.cpp
            apps/output_file.cpp apps/suggest.cpp service/serve_options.cpp service/serve_launcher.cpp)
target_include_directories(aoplan_cli_common PUBLIC service)
target_compile_definitions(aoplan_cli_common PRIVATE AOPLAN_THREE_JS_DIR="${AOPLAN_THREE_JS_DIR}")
target_link_libraries(aoplan_cli_common PUBLIC aoplan CLI11::CLI11)
add_executable(aoplan_cli apps/import_launcher.cpp)
set_target_properties(aoplan_cli PROPERTIES OUTPUT_NAME aoplan)
target_link_libraries(aoplan_cli PRIVATE aoplan_cli_common)
add_executable(aoplan_import_cli apps/import_commands.cpp)
set_target_properties(aoplan_import_cli PROPERTIES OUTPUT_NAME aoplan-import)
target_link_libraries(aoplan_import_cli PRIVATE aoplan_cli_common aoplan_import)
# The service (DESIGN §13, docs/SERVICE.md), a program of its own for the same reason:
# `aoplan serve` runs `aoplan-serve`, which links the HTTP library and SQLite (Debian's
# cpp-httplib, a compiled library whose flags come from its pkg-config file, and sqlite3).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
add_executable(aoplan_serve service/main.cpp service/service.cpp service/store.cpp service/serve_options.cpp)
set_target_properties(aoplan_serve PROPERTIES OUTPUT_NAME aoplan-serve)
target_link_libraries(aoplan_serve PRIVATE aoplan CLI11::CLI11 PkgConfig::HTTPLIB PkgConfig::SQLITE3)
# Whatever builds the tool builds its helpers: `aoplan import-*` and `aoplan serve` need them at run time.
add_dependencies(aoplan_cli aoplan_import_cli aoplan_serve)

# The C++ package (docs/API.md): `cmake --install build --prefix P` installs the tool, the static
# libraries, their headers, a CMake package (find_package(aoplan): aoplan::aoplan, aoplan::import)
# and pkg-config files (aoplan, aoplan-import). Two export sets, so that a user of the core alone
# needs neither FCL nor assimp (cmake/aoplanConfig.cmake.in).
include(CMakePackageConfigHelpers)
set(AOPLAN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/aoplan)
install(TARGETS aoplan_cli aoplan_import_cli aoplan_serve RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS aoplan EXPORT aoplanTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS aoplan_import EXPORT aoplanImportTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/aoplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/aoplan/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aoplan)
install(DIRECTORY schemas/ DESTINATION ${CMAKE_INSTALL_DATADIR}/aoplan/schemas)  # docs/SCHEMAS.md
install(EXPORT aoplanTargets NAMESPACE aoplan:: DESTINATION ${AOPLAN_CMAKE_DIR})
install(EXPORT aoplanImportTargets NAMESPACE aoplan:: DESTINATION ${AOPLAN_CMAKE_DIR})
configure_package_config_file(cmake/aoplanConfig.cmake.in ${PROJECT_BINARY_DIR}/aoplanConfig.cmake
                              INSTALL_DESTINATION ${AOPLAN_CMAKE_DIR})
# 0.x: a new minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/aoplanConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/aoplanConfig.cmake ${PROJECT_BINARY_DIR}/aoplanConfigVersion.cmake
        DESTINATION ${AOPLAN_CMAKE_DIR})
file(RELATIVE_PATH AOPLAN_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" AOPLAN_PC_TO_PREFIX "${AOPLAN_PC_TO_PREFIX}")
foreach(pc aoplan aoplan-import)
  configure_file(cmake/${pc}.pc.in ${PROJECT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()

# The Python module (python/): on when Debian's pybind11 is there. Not in the sanitizer and fuzz
# builds: an instrumented extension needs the sanitizers' runtimes preloaded into python3
# (docs/DECISIONS.md, "The Python module").
if(AOPLAN_SANITIZE OR AOPLAN_FUZZ)
  message(STATUS "The Python module and its tests are left out of sanitizer and fuzz builds (docs/DECISIONS.md, \"The Python module\")")
else()
  set(Python_EXECUTABLE ${AOPLAN_PYTHON})
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
endif()
if(pybind11_FOUND)
  option(AOPLAN_BUILD_PYTHON "Build the Python module (python/)" ON)
else()
  option(AOPLAN_BUILD_PYTHON "Build the Python module (python/)" OFF)
endif()
if(AOPLAN_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "AOPLAN_BUILD_PYTHON needs Debian's pybind11-dev and python3-dev (scripts/install-deps), and no sanitizers")
  endif()
  set_target_properties(aoplan PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into a shared module
  add_subdirectory(python)
endif()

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
