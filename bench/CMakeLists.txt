# Benchmarks (Google Benchmark): built with the project, not run by the tests. Run them with
#   build/release/bench/kanegen_bench --benchmark_min_time=0.5
# or all of them, written up in bench/RESULTS.md, with bench/report --build build/release.
find_package(benchmark REQUIRED)
if(KANEGEN_BUILD_TESTS)
  # The top level enables testing only after adding this folder; the tests here need it now.
  enable_testing()
endif()

add_executable(kanegen_bench bench_eval.cpp)
target_link_libraries(kanegen_bench PRIVATE kanegen_runtime kanegen_models benchmark::benchmark kanegen_warnings)
target_include_directories(kanegen_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(kanegen_bench PRIVATE KANEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The stiff variants' generated code (models/stiff/) comes with kanegen_models (runtime/CMakeLists.txt).

# Rigid chains against MuJoCo, DART and Simbody (each optional); ctest bench:peers-check. Not in a
# sanitizer build: the peers' headers do not compile warning-free under it (Simbody: -Warray-bounds)
# and their libraries are not instrumented.
if(NOT KANEGEN_SANITIZE)
  add_subdirectory(peers)
endif()

# Not in a sanitizer build: its timings mean nothing, and the peers' libraries are not
# instrumented (LeakSanitizer would report their static allocations as ours).
if(KANEGEN_BUILD_TESTS AND NOT KANEGEN_SANITIZE)
  # The test command only proves that every benchmark builds and runs: one short pass of each case
  # (1 ms minimum; the peers' executable first checks that every peer agrees with ours).
  add_test(NAME bench:smoke
           COMMAND sh -c "\"$0\" --benchmark_min_time=0.001 && \"$1\" --benchmark_min_time=0.001"
                   $<TARGET_FILE:kanegen_bench> $<TARGET_FILE:kanegen_bench_peers>)
  set_tests_properties(bench:smoke PROPERTIES TIMEOUT 120)
endif()
