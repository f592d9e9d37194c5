find_package(benchmark REQUIRED)

# Import time per assembly and per triangle (docs/PERFORMANCE.md).
add_executable(import_bench import_bench.cpp)
target_link_libraries(import_bench PRIVATE aoplan_import benchmark::benchmark)
target_compile_definitions(import_bench PRIVATE AOPLAN_IKEA_DIR="${PROJECT_SOURCE_DIR}/../shared/data/ikea")
