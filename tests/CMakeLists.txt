find_package(GTest REQUIRED)
if(AOPLAN_SANITIZE)
  add_compile_definitions(AOPLAN_SANITIZED=1)  # tests/support/scale.hpp
endif()

add_library(aoplan_test_support STATIC
  support/cli_fixture.cpp
  support/products.cpp
)
target_include_directories(aoplan_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aoplan_test_support PUBLIC aoplan)
target_compile_definitions(aoplan_test_support PUBLIC
  AOPLAN_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  AOPLAN_CLI="$<TARGET_FILE:aoplan_cli>")

function(aoplan_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE aoplan_test_support GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

include(GoogleTest)
aoplan_test(tree_counter_test search/tree_counter_test.cpp)
target_link_libraries(tree_counter_test PRIVATE aoplan_reference)
aoplan_test(replace_part_test repair/replace_part_test.cpp)
aoplan_test(model_loader_test io/model_loader_test.cpp)
aoplan_test(suggest_test model/suggest_test.cpp)
aoplan_test(cli_test apps/cli_test.cpp)
target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE AOPLAN_VERSION="${PROJECT_VERSION}")  # what --version prints
add_dependencies(cli_test aoplan_cli)

# The brute-force reference: plain subset loops written from DESIGN §3-§4 (and §9 costs, §11 set-up, §12 stock and
# consumables), sharing nothing with the engine but the model loader.
add_library(aoplan_reference STATIC reference/brute_force.cpp reference/cost_reference.cpp reference/random_model.cpp)
target_link_libraries(aoplan_reference PUBLIC aoplan)
target_include_directories(aoplan_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
aoplan_test(reference_test reference/reference_test.cpp)
target_link_libraries(reference_test PRIVATE aoplan_reference)
aoplan_test(cost_reference_test reference/cost_reference_test.cpp)
target_link_libraries(cost_reference_test PRIVATE aoplan_reference)
aoplan_test(engine_vs_reference_test engine_vs_reference_test.cpp)
target_link_libraries(engine_vs_reference_test PRIVATE aoplan_reference)
# DESIGN §12 (types, stock, consumables, single-use attachments) against the reference.
aoplan_test(stock_vs_reference_test stock_vs_reference_test.cpp)
target_link_libraries(stock_vs_reference_test PRIVATE aoplan_reference)
aoplan_test(physical_examples_test physical_examples_test.cpp)
target_link_libraries(physical_examples_test PRIVATE aoplan_reference)
# The direct JSON-lines writer against the nlohmann-based one, on random products too.
aoplan_test(jsonl_writer_test io/jsonl_writer_test.cpp)
target_link_libraries(jsonl_writer_test PRIVATE aoplan_reference nlohmann_json::nlohmann_json)
# The answer text of aoplan serve against the nlohmann document it replaces, on random repairs.
aoplan_test(repair_answer_writer_test io/repair_answer_writer_test.cpp)
target_link_libraries(repair_answer_writer_test PRIVATE aoplan_reference nlohmann_json::nlohmann_json)
aoplan_test(part_set_test model/part_set_test.cpp)
aoplan_test(feasibility_test feasibility/feasibility_test.cpp)
aoplan_test(physical_setup_test feasibility/physical_setup_test.cpp)
aoplan_test(docs_test apps/docs_test.cpp)
# g++ 12 warns falsely (-Wmaybe-uninitialized) inside libstdc++'s std::regex when the sanitizers
# instrument it; the Markdown is read with regexes here, so this file alone goes without that
# warning.
if(AOPLAN_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(apps/docs_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
aoplan_test(tree_enumerator_test search/tree_enumerator_test.cpp)
target_link_libraries(tree_enumerator_test PRIVATE aoplan_reference)

# Importing models from matrices and meshes (aoplan_import).
function(aoplan_import_test name)
  aoplan_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE aoplan_import)
  target_compile_definitions(${name} PRIVATE AOPLAN_IKEA_DIR="${PROJECT_SOURCE_DIR}/../shared/data/ikea")
endfunction()
aoplan_import_test(mesh_import_test import/mesh_import_test.cpp)
aoplan_import_test(random_boxes_test import/random_boxes_test.cpp)
aoplan_import_test(overlap_test import/overlap_test.cpp)
aoplan_import_test(pose_file_test import/pose_file_test.cpp)
aoplan_import_test(interference_matrices_test import/interference_matrices_test.cpp)
aoplan_import_test(model_writer_test import/model_writer_test.cpp)
aoplan_import_test(ikea_import_test import/ikea_import_test.cpp)
aoplan_import_test(import_cli_test import/import_cli_test.cpp)
add_dependencies(import_cli_test aoplan_cli)
aoplan_test(best_plans_test plans/best_plans_test.cpp)
aoplan_test(tree_ranker_test search/tree_ranker_test.cpp)
target_link_libraries(tree_ranker_test PRIVATE aoplan_reference)
aoplan_test(best_plans_vs_reference_test best_plans_vs_reference_test.cpp)
target_link_libraries(best_plans_vs_reference_test PRIVATE aoplan_reference)
aoplan_test(repair_state_test repair/repair_state_test.cpp)
aoplan_test(repair_session_test repair/repair_session_test.cpp)
target_link_libraries(repair_state_test PRIVATE aoplan_reference)
target_link_libraries(repair_session_test PRIVATE aoplan_reference)
aoplan_test(split_enumerator_test graph/split_enumerator_test.cpp)
aoplan_test(and_or_graph_test graph/and_or_graph_test.cpp)
target_link_libraries(and_or_graph_test PRIVATE aoplan_reference)
target_link_libraries(split_enumerator_test PRIVATE aoplan_reference)
aoplan_test(limits_test apps/limits_test.cpp)
add_dependencies(limits_test aoplan_cli)
target_link_libraries(limits_test PRIVATE nlohmann_json::nlohmann_json)
aoplan_test(threads_test search/threads_test.cpp)
target_link_libraries(threads_test PRIVATE aoplan_reference)
target_include_directories(threads_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
# The dense pass against the depth-first one; src/: its private header (search/dense_counter.hpp).
aoplan_test(dense_counter_test search/dense_counter_test.cpp)
target_link_libraries(dense_counter_test PRIVATE aoplan_reference)
target_include_directories(dense_counter_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
aoplan_test(paper_solve_assembly_test paper_solve_assembly_test.cpp ${PROJECT_SOURCE_DIR}/bench/paper_solve_assembly.cpp)
# The files the command line writes, and standard output that fails.
aoplan_test(output_file_test apps/output_file_test.cpp)
add_dependencies(output_file_test aoplan_cli)
aoplan_test(bench_counter_test search/bench_counter_test.cpp)
target_link_libraries(bench_counter_test PRIVATE aoplan_reference)
aoplan_test(graph_counter_test search/graph_counter_test.cpp)
target_link_libraries(graph_counter_test PRIVATE aoplan_reference)
aoplan_test(huge_pages_test search/huge_pages_test.cpp)
target_include_directories(huge_pages_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
aoplan_test(schedule_test plans/schedule_test.cpp)
target_link_libraries(schedule_test PRIVATE aoplan_reference)

# The JSON Schemas of schemas/ against the loaders and every document and line the command line
# writes (tests/schemas/validate.py). Debian's python3 (AOPLAN_PYTHON) with python3-jsonschema.
set(schema_test ${AOPLAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schemas/validate.py)
set(schema_dir ${PROJECT_SOURCE_DIR}/schemas)
add_test(NAME schemas_are_complete COMMAND ${schema_test} schemas ${schema_dir} ${PROJECT_SOURCE_DIR})
add_test(NAME schemas_hold_inputs COMMAND ${schema_test} inputs ${schema_dir} $<TARGET_FILE:aoplan_cli>
         ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/../shared/data/models ${CMAKE_CURRENT_BINARY_DIR}/schemas_inputs)
add_test(NAME schemas_hold_outputs COMMAND ${schema_test} outputs ${schema_dir} $<TARGET_FILE:aoplan_cli>
         ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_BINARY_DIR}/schemas_outputs)
set_tests_properties(schemas_are_complete schemas_hold_inputs schemas_hold_outputs PROPERTIES TIMEOUT 600)

# Includes between the stage folders of include/aoplan and src run one way (tests/layout).
add_test(NAME layout_includes_run_one_way COMMAND ${AOPLAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_layers.py ${PROJECT_SOURCE_DIR})

# The fuzz harnesses replay their regression corpus (tests/fuzz; docs/FUZZING.md).
add_subdirectory(fuzz)

# The installed package (tests/package/package_test.cmake): installed to a prefix of the test's
# own, then used from there by a separate CMake project (examples/cpp), by one that asks for the
# import component, by a one-file program built with pkg-config, and header by header. Consumers
# of a sanitized build link the sanitizers too, as its static libraries need.
set(aoplan_package_work ${CMAKE_CURRENT_BINARY_DIR}/package)
set(aoplan_package_flags "")
if(AOPLAN_SANITIZE)
  set(aoplan_package_flags "-fsanitize=address,undefined")
endif()
foreach(step install cmake import pkg-config headers)
  add_test(NAME package_${step}
           COMMAND ${CMAKE_COMMAND} -DSTEP=${step} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK=${aoplan_package_work} -DCXX=${CMAKE_CXX_COMPILER} -DGENERATOR=${CMAKE_GENERATOR}
                   -DFLAGS=${aoplan_package_flags} -P ${CMAKE_CURRENT_SOURCE_DIR}/package/package_test.cmake)
  set_tests_properties(package_${step} PROPERTIES TIMEOUT 600)
  if(step STREQUAL "install")
    set_tests_properties(package_install PROPERTIES FIXTURES_SETUP aoplan_package)
  else()
    set_tests_properties(package_${step} PROPERTIES FIXTURES_REQUIRED aoplan_package)
  endif()
endforeach()

# The Python module against the tool (python/tests, Debian's python3-pytest): the same JSON on
# the examples and random models, errors, limits and Ctrl-C; and the Dask fleet example on a
# 2-worker LocalCluster (python3-distributed). Not in the sanitizer build (CMakeLists.txt).
if(AOPLAN_BUILD_PYTHON)
  foreach(suite against_cli errors_and_interrupts fleet docs client)
    add_test(NAME python_${suite}
             COMMAND ${AOPLAN_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests/test_${suite}.py)
    set_tests_properties(python_${suite} PROPERTIES TIMEOUT 900
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;AOPLAN_CLI=$<TARGET_FILE:aoplan_cli>;AOPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()

# aoplan serve (DESIGN §13, docs/SERVICE.md): the service against the CLI, durability under
# SIGKILL, bad input, tokens and concurrent repairs (tests/service/, Debian's python3-pytest).
add_test(NAME service_pytest COMMAND ${AOPLAN_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/service)
set_tests_properties(service_pytest PROPERTIES ENVIRONMENT "AOPLAN_BUILD_DIR=${PROJECT_BINARY_DIR}" TIMEOUT 900)
# The repair report: its data against the plan, the schedule and the reference; `aoplan report`.
aoplan_test(report_writer_test report/report_writer_test.cpp)
target_link_libraries(report_writer_test PRIVATE aoplan_reference nlohmann_json::nlohmann_json)
add_dependencies(report_writer_test aoplan_cli)
# The same reports opened in headless Chromium (tests/browser): skipped (77) without chromium.
add_test(NAME report_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_browser_test $<TARGET_FILE:aoplan_cli>
                 ${PROJECT_SOURCE_DIR}/../shared/data/ikea ${CMAKE_CURRENT_BINARY_DIR}/report_browser)
set_tests_properties(report_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
