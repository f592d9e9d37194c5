find_package(benchmark REQUIRED)

# Import time per assembly and per triangle (docs/PERFORMANCE.md).
add_executable(import_bench import_bench.cpp)
target_link_libraries(import_bench PRIVATE aoplan_import benchmark::benchmark)
target_compile_definitions(import_bench PRIVATE AOPLAN_IKEA_DIR="${PROJECT_SOURCE_DIR}/../shared/data/ikea")

# Best and k-best plans against enumerating every plan (docs/PERFORMANCE.md).
add_executable(best_plan_bench best_plan_bench.cpp)
target_link_libraries(best_plan_bench PRIVATE aoplan benchmark::benchmark)

# Graph generation, counting and repair queries, the IKEA pieces, and the literal transcription
# of the paper's SOLVE-ASSEMBLY as a baseline (docs/PERFORMANCE.md, bench/run). The IKEA folder
# can be moved with the environment variable AOPLAN_IKEA_DIR.
add_executable(graph_bench graph_bench.cpp paper_solve_assembly.cpp count_bound.cpp)
target_link_libraries(graph_bench PRIVATE aoplan aoplan_import benchmark::benchmark)
target_compile_definitions(graph_bench PRIVATE AOPLAN_IKEA_DIR="${PROJECT_SOURCE_DIR}/../shared/data/ikea")

# The load client of bench/service_bench.py: `done` events from C++ threads, so that the
# clients cost little beside the server (docs/PERFORMANCE.md, "Service").
add_executable(service_load service_load.cpp)
target_link_libraries(service_load PRIVATE nlohmann_json::nlohmann_json PkgConfig::HTTPLIB Threads::Threads)

# The service's replan after a seizure, in-process, against a fresh replan of the same state
# (docs/PERFORMANCE.md, "Service"); runs under callgrind as it is.
add_executable(replan_bench replan_bench.cpp)
target_link_libraries(replan_bench PRIVATE aoplan)
target_compile_definitions(replan_bench PRIVATE AOPLAN_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# The pipe's own bound for bench/stream: lines written from one buffer, nothing spent making them.
add_executable(pipe_bound pipe_bound.cpp)
