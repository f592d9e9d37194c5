# The installed package, used as a user would (DESIGN §13): run by ctest in steps that share one
# install prefix (the fixture aoplan_package, tests/CMakeLists.txt).
#   cmake -DSTEP=install|cmake|import|pkg-config|headers -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK=...
#         -DCXX=... -DGENERATOR=... [-DFLAGS="..."] -P package_test.cmake
# FLAGS are the compile and link flags every consumer needs besides the package's: the
# sanitizers, when the library was built with them (a sanitized static library needs their
# run-time libraries at link time).
cmake_minimum_required(VERSION 3.25)
set(prefix "${WORK}/prefix")
separate_arguments(flags UNIX_COMMAND "${FLAGS}")

# Runs a command; fails the test, with its output, unless it succeeds. OUT_VAR gets its output.
function(run out_var)
  execute_process(COMMAND ${ARGN} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    string(JOIN " " line ${ARGN})
    message(FATAL_ERROR "failed (${rc}): ${line}\n${out}\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

function(expect_same what expected actual)
  if(NOT expected STREQUAL actual)
    message(FATAL_ERROR "${what} differ:\n--- expected\n${expected}\n--- got\n${actual}")
  endif()
endfunction()

# Configures and builds the CMake project SRC against the prefix, in BIN.
function(build_consumer src bin)
  file(REMOVE_RECURSE "${bin}")
  string(JOIN " " flag_line ${flags})
  run(ignored "${CMAKE_COMMAND}" -S "${src}" -B "${bin}" -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release
      "-DCMAKE_CXX_COMPILER=${CXX}" "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_CXX_FLAGS=${flag_line}")
  run(ignored "${CMAKE_COMMAND}" --build "${bin}")
endfunction()

# Runs an import_count program on a liaison matrix (CSV text) and compares it with the installed
# tool's `import-matrices`, then `count`.
function(check_import_count program matrix)
  set(csv "${program}.csv")
  file(WRITE "${csv}" "${matrix}")
  run(got "${program}" "${csv}")
  run(ignored "${prefix}/bin/aoplan" import-matrices --liaisons "${csv}" --convention blocked -o "${program}.json")
  run(counts "${prefix}/bin/aoplan" count "${program}.json" --json)
  string(JSON trees GET "${counts}" trees)
  expect_same("${program} and aoplan import-matrices + count" "parts: 4\ntrees: ${trees}\n" "${got}")
endfunction()

if(STEP STREQUAL "install")
  file(REMOVE_RECURSE "${WORK}")
  run(ignored "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
  foreach(f bin/aoplan bin/aoplan-import include/aoplan/aoplan.hpp include/aoplan/version.hpp
            include/aoplan/repair/replace_part.hpp lib/libaoplan.a lib/libaoplan_import.a
            lib/cmake/aoplan/aoplanConfig.cmake lib/cmake/aoplan/aoplanConfigVersion.cmake
            lib/pkgconfig/aoplan.pc lib/pkgconfig/aoplan-import.pc share/aoplan/schemas/model.schema.json)
    if(NOT EXISTS "${prefix}/${f}")
      message(FATAL_ERROR "not installed: ${f}")
    endif()
  endforeach()
  # One version everywhere: the tool's, the CMake package's and pkg-config's.
  include("${prefix}/lib/cmake/aoplan/aoplanConfigVersion.cmake")
  run(tool_version "${prefix}/bin/aoplan" --version)
  expect_same("aoplan --version and the package version" "aoplan ${PACKAGE_VERSION}\n" "${tool_version}")
  set(ENV{PKG_CONFIG_PATH} "${prefix}/lib/pkgconfig")
  run(pc_version pkg-config --modversion aoplan)
  expect_same("pkg-config's version and the package version" "${PACKAGE_VERSION}\n" "${pc_version}")
  file(STRINGS "${prefix}/include/aoplan/version.hpp" header_version REGEX "version = \"")
  string(REGEX REPLACE ".*version = \"([^\"]*)\".*" "\\1\n" header_version "${header_version}")
  expect_same("aoplan/version.hpp and the package version" "${PACKAGE_VERSION}\n" "${header_version}")
  # Private headers stay private: every installed header is one of include/aoplan's, or the
  # version header made by CMake.
  file(GLOB_RECURSE installed RELATIVE "${prefix}/include" "${prefix}/include/*")
  file(GLOB_RECURSE public RELATIVE "${SOURCE_DIR}/include" "${SOURCE_DIR}/include/*")
  list(APPEND public aoplan/version.hpp)
  list(SORT public)
  list(SORT installed)
  expect_same("installed headers" "${public}" "${installed}")

elseif(STEP STREQUAL "cmake")
  # examples/cpp against the prefix, and its output against the installed tool's.
  build_consumer("${SOURCE_DIR}/examples/cpp" "${WORK}/example")
  set(model "${SOURCE_DIR}/examples/satellite.json")
  run(got "${WORK}/example/repair" "${model}" M)
  run(counts "${prefix}/bin/aoplan" replace "${model}" --part M --count)
  run(plan "${prefix}/bin/aoplan" replace "${model}" --part M --limit 1)
  expect_same("examples/cpp/repair and aoplan replace" "${counts}\n${plan}" "${got}")

elseif(STEP STREQUAL "import")
  # aoplan::import against the installed `aoplan import-matrices` (which runs aoplan-import).
  build_consumer("${SOURCE_DIR}/tests/package/import_consumer" "${WORK}/import")
  check_import_count("${WORK}/import/import_count" "0,1,0,0\n1,0,1,0\n0,1,0,1\n0,0,1,0\n")  # a chain

elseif(STEP STREQUAL "pkg-config")
  # One file, compiled and linked with what `pkg-config --cflags --libs aoplan` says.
  set(ENV{PKG_CONFIG_PATH} "${prefix}/lib/pkgconfig")
  run(pc pkg-config --cflags --libs aoplan)
  separate_arguments(pc UNIX_COMMAND "${pc}")
  run(ignored "${CXX}" -std=c++20 ${flags} "${SOURCE_DIR}/tests/package/count.cpp" -o "${WORK}/count" ${pc})
  set(model "${SOURCE_DIR}/examples/four-part.json")
  run(got "${WORK}/count" "${model}")
  run(expected "${prefix}/bin/aoplan" count "${model}")
  expect_same("count (pkg-config) and aoplan count" "${expected}" "${got}")
  # And aoplan-import, whose static library needs FCL and assimp at link time.
  run(pc pkg-config --cflags --libs aoplan-import)
  separate_arguments(pc UNIX_COMMAND "${pc}")
  run(ignored "${CXX}" -std=c++20 ${flags} "${SOURCE_DIR}/tests/package/import_consumer/import_count.cpp"
      -o "${WORK}/import_count" ${pc})
  check_import_count("${WORK}/import_count" "0,1,1,1\n1,0,0,0\n1,0,0,0\n1,0,0,0\n")  # a star

elseif(STEP STREQUAL "headers")
  # Each installed header compiles on its own, from the prefix alone (with the flags of
  # aoplan-import.pc, which add Eigen's): none leans on a header it does not include, or on one
  # that is not installed.
  set(ENV{PKG_CONFIG_PATH} "${prefix}/lib/pkgconfig")
  run(pc pkg-config --cflags aoplan-import)
  separate_arguments(pc UNIX_COMMAND "${pc}")
  file(GLOB_RECURSE headers RELATIVE "${prefix}/include" "${prefix}/include/aoplan/*.hpp")
  set(unit "${WORK}/header.cpp")
  foreach(h ${headers})
    file(WRITE "${unit}" "#include <${h}>\n")
    run(ignored "${CXX}" -std=c++20 -Wall -Wextra -Wpedantic -fsyntax-only ${pc} "${unit}")
  endforeach()
  list(LENGTH headers n)
  message(STATUS "${n} headers compile alone")
else()
  message(FATAL_ERROR "unknown STEP ${STEP}")
endif()
