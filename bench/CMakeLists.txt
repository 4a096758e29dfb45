# Benchmarks (Google Benchmark): built with the project, not run by the tests. Run them with
#   build/release/bench/kanegen_bench --benchmark_min_time=0.5
find_package(benchmark REQUIRED)
add_executable(kanegen_bench bench_eval.cpp)
target_link_libraries(kanegen_bench PRIVATE kanegen_runtime kanegen_models benchmark::benchmark kanegen_warnings)
target_include_directories(kanegen_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(kanegen_bench PRIVATE KANEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
