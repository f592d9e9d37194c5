# Fuzz harnesses of the readers (docs/FUZZING.md). Each <name>_fuzzer.cpp defines
# LLVMFuzzerTestOneInput and is built two ways:
#   - in the fuzz build (-DAOPLAN_FUZZ=ON, clang), as <name>_fuzzer with libFuzzer's main, for
#     scripts/fuzz;
#   - in the normal builds, as <name>_fuzz_replay with replay_main.cpp, and ctest replays the
#     regression corpus corpus/<name>/ (the seeds and every finding, minimised).
set(AOPLAN_FUZZ_HARNESSES json model resources state csv mesh)
set(AOPLAN_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

function(aoplan_fuzz_harness name)
  if(AOPLAN_FUZZ)
    set(target ${name}_fuzzer)
    add_executable(${target} ${name}_fuzzer.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    # -runs=0: execute the corpus once, no fuzzing.
    add_test(NAME fuzz_corpus_${name} COMMAND ${target} -runs=0 ${AOPLAN_FUZZ_CORPUS}/${name})
  else()
    set(target ${name}_fuzz_replay)
    add_executable(${target} ${name}_fuzzer.cpp replay_main.cpp)
    add_test(NAME fuzz_corpus_${name} COMMAND ${target} ${AOPLAN_FUZZ_CORPUS}/${name})
  endif()
  set_tests_properties(fuzz_corpus_${name} PROPERTIES TIMEOUT 300)
  if(name STREQUAL "state")
    target_compile_definitions(${target} PRIVATE AOPLAN_FUZZ_STATE_MODEL="${PROJECT_SOURCE_DIR}/examples/satellite.json")
  endif()
  if(name STREQUAL "mesh")
    # The replay reads each input whole as well, through assimp's child process. It takes a
    # second; the timeout catches a reader that hangs again (the child's alarm is 120 s).
    set_tests_properties(fuzz_corpus_${name} PROPERTIES ENVIRONMENT AOPLAN_FUZZ_MESH_CHILD=1 TIMEOUT 60)
  endif()
  if(name STREQUAL "csv" OR name STREQUAL "mesh")
    target_link_libraries(${target} PRIVATE aoplan_import)
  else()
    target_link_libraries(${target} PRIVATE aoplan)
  endif()
  # src/: the private readers' headers (io/json_reader.hpp, import/mesh_reader_detail.hpp).
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

foreach(name IN LISTS AOPLAN_FUZZ_HARNESSES)
  aoplan_fuzz_harness(${name})
endforeach()
