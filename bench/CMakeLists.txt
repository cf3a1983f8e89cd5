# SPDX-License-Identifier: MIT
# Benchmarks (Google Benchmark): built with -DFPO_BUILD_BENCH=ON, run by
# scripts/bench, never by ctest.
find_package(benchmark REQUIRED)

function(fpo_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE benchmark::benchmark fpo::warnings)
endfunction()

if(FPO_BUILD_GENERATOR)
  fpo_add_benchmark(bench_fpo bench_fpo.cpp)
  target_link_libraries(bench_fpo PRIVATE fpo_generator_core)
  fpo_add_benchmark(bench_partition bench_partition.cpp)
  target_link_libraries(bench_partition PRIVATE fpo_generator_core)
endif()

fpo_add_benchmark(bench_runtime bench_runtime.cpp)
target_link_libraries(bench_runtime PRIVATE fpo::runtime SQLite::SQLite3)
# It builds its store with the tests' SQLite helper and the real schema.
target_include_directories(bench_runtime PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_runtime PRIVATE
  FPO_SCHEMA_SQL_PATH="${PROJECT_SOURCE_DIR}/data-schema/schema.sql")

# CPU time per small-n set (scripts/bench-small-n): a plain program, not Google Benchmark.
if(FPO_BUILD_GENERATOR)
  add_executable(bench_small_n bench_small_n.cpp)
  target_link_libraries(bench_small_n PRIVATE fpo_generator_core fpo::warnings)
  # FPO passes for instruction counts per move under valgrind (bench/move_loop.cpp).
  add_executable(bench_move_loop move_loop.cpp)
  target_link_libraries(bench_move_loop PRIVATE fpo_generator_core fpo::warnings)
endif()

# The sampler benchmarks' loops for a fixed count, for instruction counts
# under valgrind (see bench/sampler_loop.cpp); no Google Benchmark.
add_executable(bench_sampler_loop sampler_loop.cpp)
target_link_libraries(bench_sampler_loop PRIVATE fpo::runtime SQLite::SQLite3 fpo::warnings)
target_include_directories(bench_sampler_loop PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_sampler_loop PRIVATE
  FPO_SCHEMA_SQL_PATH="${PROJECT_SOURCE_DIR}/data-schema/schema.sql")
