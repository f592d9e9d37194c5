find_package(GTest REQUIRED)

add_library(aoplan_test_support STATIC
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
aoplan_test(tree_counter_test tree_counter_test.cpp)
aoplan_test(replace_part_test replace_part_test.cpp)
aoplan_test(model_loader_test io/model_loader_test.cpp)
aoplan_test(cli_test cli_test.cpp)
target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_test aoplan_cli)
