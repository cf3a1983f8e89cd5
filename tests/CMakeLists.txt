# SPDX-License-Identifier: MIT
# One folder per part, one binary per folder, each with its own ctest label and
# test-name prefix: `ctest -L runtime` runs the runtime's tests. Shared
# builders and brute-force references live in support/ (include "support/...").
find_package(GTest REQUIRED)
include(GoogleTest)
include(GNUInstallDirs)

# fpo_test(NAME LABEL SOURCES... LIBS ...): a GoogleTest binary of one part.
function(fpo_test name label)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main fpo::warnings)
  target_compile_definitions(${name} PRIVATE
    FPO_SCHEMA_SQL_PATH="${PROJECT_SOURCE_DIR}/data-schema/schema.sql"
    FPO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    FPO_EXE_PATH="$<$<BOOL:${FPO_BUILD_GENERATOR}>:$<TARGET_FILE:fpo>>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${label}." PROPERTIES LABELS ${label})
endfunction()

# The damaged-store corpus (support/damaged_corpus.h): a library for the
# runtime's and the CLI's corpus tests, and the command
# `fpo_damaged_corpus OUTDIR [--count N] [--seed S]` for the Python tests
# ($FPO_BUILD_DIR/tests/fpo_damaged_corpus).
add_library(fpo_damaged_corpus_lib STATIC support/damaged_corpus.cpp)
target_include_directories(fpo_damaged_corpus_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fpo_damaged_corpus_lib PUBLIC SQLite::SQLite3 PRIVATE fpo::warnings)
target_compile_definitions(fpo_damaged_corpus_lib PRIVATE
  FPO_SCHEMA_SQL_PATH="${PROJECT_SOURCE_DIR}/data-schema/schema.sql")
add_executable(fpo_damaged_corpus support/damaged_corpus_main.cpp)
target_link_libraries(fpo_damaged_corpus PRIVATE fpo_damaged_corpus_lib fpo::warnings)

# The runtime library: no CGAL.
fpo_test(fpo_runtime_tests runtime
  SOURCES
    runtime/test_measure.cpp
    runtime/test_shift.cpp
    runtime/test_runtime.cpp
    runtime/test_runtime_cache.cpp
    runtime/test_runtime_damaged.cpp
    runtime/test_runtime_hash.cpp
    runtime/test_runtime_partition.cpp
    runtime/test_runtime_threads.cpp
    runtime/test_runtime_tile.cpp
    runtime/test_runtime_writer.cpp
    runtime/test_schema.cpp
    runtime/test_sample_spec.cpp
    runtime/test_sampler.cpp
    runtime/test_sampler_strata.cpp
    runtime/test_sampler_xor.cpp
    runtime/test_sampler_screen.cpp
    runtime/test_api_names.cpp
    runtime/test_api_promises.cpp
    runtime/test_sample_fold.cpp
    runtime/test_sample_table_fuzz.cpp
    runtime/test_damaged_corpus.cpp
    runtime/test_tile_estimator.cpp
    runtime/test_adapters.cpp
    runtime/test_default_store.cpp
    runtime/sample_c99.c
  LIBS fpo::runtime fpo_damaged_corpus_lib SQLite::SQLite3 Threads::Threads)
# The shipped store, which test_default_store.cpp checks.
target_compile_definitions(fpo_runtime_tests PRIVATE
  FPO_DEFAULT_STORE_FILE="${PROJECT_SOURCE_DIR}/data/default-store.fpo")
# The sampler header must build as C99 too (runtime/sample_c99.c).
set_target_properties(fpo_runtime_tests PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF)

# Every renamed name of fpo.h and fpo.hpp: its old name still compiles and
# warns, naming the new one (runtime/deprecated_names.{c,cpp}; GCC and Clang
# word the warning "... is deprecated: use NEW"). Case 0 uses the new names
# only and must compile with every warning an error.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  set(old_c_names "fpo_set_stored_seed" "subset_count" "subset_count" "seed_count")
  set(old_cxx_names "stored_seed" "subset_count" "subset_count" "seed_index" "subset_count" "seed_count"
      "subset_count" "seed_count")
  set(api_include -I${PROJECT_SOURCE_DIR}/lib/include)
  foreach(language c cxx)
    if(language STREQUAL "c")
      set(compile ${CMAKE_C_COMPILER} -std=c99 -Wall -Wextra -Wpedantic)
      set(names ${old_c_names})
    else()
      set(compile ${CMAKE_CXX_COMPILER} -std=c++17 -Wall -Wextra -Wpedantic)
      set(names ${old_cxx_names})
    endif()
    set(source ${CMAKE_CURRENT_SOURCE_DIR}/runtime/deprecated_names.$<IF:$<STREQUAL:${language},c>,c,cpp>)
    add_test(NAME runtime.DeprecatedNames.${language}_new_names_only
             COMMAND ${compile} -fsyntax-only -Werror ${api_include} -DFPO_OLD_NAME=0 ${source})
    set_tests_properties(runtime.DeprecatedNames.${language}_new_names_only PROPERTIES LABELS runtime)
    set(case 0)
    foreach(new_name IN LISTS names)
      math(EXPR case "${case} + 1")
      set(test runtime.DeprecatedNames.${language}_old_name_${case}_warns_use_${new_name})
      add_test(NAME ${test} COMMAND ${compile} -fsyntax-only ${api_include} -DFPO_OLD_NAME=${case} ${source})
      set_tests_properties(${test} PROPERTIES LABELS runtime
                           PASS_REGULAR_EXPRESSION "deprecated[^\n]*use ${new_name}"
                           FAIL_REGULAR_EXPRESSION "error")
    endforeach()
  endforeach()
endif()

# ThreadSanitizer (scripts/test-sanitize) runs only the tests where threads or
# another connection share a store; a binary of their files alone spares the
# TSan build compiling every other test file (names: runtime_tsan.*).
if(FPO_SANITIZE STREQUAL "thread")
  fpo_test(fpo_runtime_thread_tests runtime_tsan
    SOURCES
      runtime/test_runtime_threads.cpp
      runtime/test_runtime_writer.cpp
      runtime/test_runtime.cpp
      runtime/test_sampler.cpp
    LIBS fpo::runtime SQLite::SQLite3 Threads::Threads)
endif()

# The estimator demo: unbiasedness and MSE of trajectory splitting. FPO sets
# come from the fpo generator when it is built.
fpo_test(fpo_estimator_tests estimator
  SOURCES estimator/test_estimator.cpp
  LIBS fpo::runtime SQLite::SQLite3)

# The installed package, as a renderer's project sees it (consumer/).
add_executable(fpo_make_test_store support/make_test_store.cpp)
target_link_libraries(fpo_make_test_store PRIVATE SQLite::SQLite3 fpo::warnings)
target_include_directories(fpo_make_test_store PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fpo_make_test_store PRIVATE
  FPO_SCHEMA_SQL_PATH="${PROJECT_SOURCE_DIR}/data-schema/schema.sql")
add_test(NAME package.consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR} -DCONFIG=$<CONFIG> -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer-work -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR} -DC_COMPILER=${CMAKE_C_COMPILER}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DMAKE_STORE=$<TARGET_FILE:fpo_make_test_store>
    -DFPO_EXE=$<$<BOOL:${FPO_BUILD_GENERATOR}>:$<TARGET_FILE:fpo>>
    "-DSANITIZE_FLAGS=${FPO_SANITIZE_FLAGS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(package.consumer PROPERTIES TIMEOUT 300 LABELS package)
if(NOT FPO_INSTALL)
  set_tests_properties(package.consumer PROPERTIES DISABLED ON)
endif()

# fpo-tiles vendored by a parent project with add_subdirectory() (embed/).
add_test(NAME package.embedded
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/embed-work
    -DGENERATOR=${CMAKE_GENERATOR} -DC_COMPILER=${CMAKE_C_COMPILER} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/embed/run.cmake)
set_tests_properties(package.embedded PROPERTIES TIMEOUT 300 LABELS package)

# A runtime-only build where the generator's and the tests' dependencies are
# hidden from find_package, installed to a fresh prefix with the default
# store, which tests/consumer then opens with no path (package/).
add_test(NAME package.runtime_only_build
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/runtime-only-work
    -DGENERATOR=${CMAKE_GENERATOR} -DC_COMPILER=${CMAKE_C_COMPILER} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -P ${CMAKE_CURRENT_SOURCE_DIR}/package/runtime_only.cmake)
set_tests_properties(package.runtime_only_build PROPERTIES TIMEOUT 600 LABELS package)

# The Python package from its sdist alone, in a fresh venv (package/python_sdist.sh; skipped
# without PyPI).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME package.python_sdist
    COMMAND ${CMAKE_COMMAND} -E env PYTHON=${Python3_EXECUTABLE}
            ${CMAKE_CURRENT_SOURCE_DIR}/package/python_sdist.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(package.python_sdist PROPERTIES LABELS package SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()

# The runtime renderers link must not reach CGAL or OpenEXR (licences, weight).
get_target_property(fpo_runtime_links fpo_runtime LINK_LIBRARIES)
get_target_property(fpo_runtime_interface fpo_runtime INTERFACE_LINK_LIBRARIES)
foreach(dependency IN LISTS fpo_runtime_links fpo_runtime_interface)
  if(dependency MATCHES "CGAL|OpenEXR|Imath|gmp|mpfr|fpo_cgal|fpo_analysis|fpo_generator|fpo_measures|fpo_baselines")
    message(FATAL_ERROR "fpo_runtime links ${dependency}: the runtime depends on SQLite alone")
  endif()
endforeach()
add_test(NAME package.runtime_links_sqlite_only
  COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:fpo_runtime> -P ${CMAKE_CURRENT_SOURCE_DIR}/embed/check_runtime_deps.cmake)
set_tests_properties(package.runtime_links_sqlite_only PROPERTIES LABELS package)

if(FPO_BUILD_GENERATOR)
  # The generator's parts, linked as the command links them.
  fpo_test(fpo_generator_tests generator
    SOURCES
      generator/test_lists.cpp
      generator/test_fpo.cpp
      generator/test_flat_triangulation.cpp
      generator/test_small_n.cpp
      generator/test_small_n_engine.cpp
      generator/test_strip_pass.cpp
      generator/test_store.cpp
      generator/test_batch_jobs.cpp
      generator/test_batch_progress.cpp
      generator/test_partition.cpp
      generator/test_stratified.cpp
      generator/test_nested_order.cpp
      generator/test_torus_grid.cpp
    LIBS fpo_generator_core fpo_analysis fpo::runtime SQLite::SQLite3)

  # The fpo command, run as a user runs it.
  fpo_test(fpo_cli_tests cli
    SOURCES
      cli/test_analysis_cli.cpp
      cli/test_cli.cpp
      cli/test_batch_cli.cpp
      cli/test_merge_cli.cpp
      cli/test_partition_cli.cpp
      cli/test_render_bench_cli.cpp
      cli/test_render_screen_cli.cpp
      cli/test_small_n_cli.cpp
      cli/test_stratification_cli.cpp
      cli/test_progressive_cli.cpp
      cli/test_export_table_cli.cpp
      cli/test_store_promises_cli.cpp
      cli/test_cli_errors_cli.cpp
      cli/test_cli_reference_cli.cpp
      cli/test_damaged_corpus_cli.cpp
    LIBS fpo_generator_core fpo_analysis fpo::runtime fpo_damaged_corpus_lib SQLite::SQLite3)
  add_dependencies(fpo_cli_tests fpo)

  # Baselines, spectra, the zone plate, EXR I/O.
  fpo_test(fpo_analysis_tests analysis
    SOURCES
      analysis/test_baselines.cpp
      analysis/test_exr.cpp
      analysis/test_nets.cpp
      analysis/test_render_bench.cpp
      analysis/test_render_screen.cpp
      analysis/test_spectrum.cpp
      analysis/test_zoneplate.cpp
    LIBS fpo_analysis fpo_generator_core fpo::runtime)

  # scripts/dask-generate on a LocalCluster against one process; installs
  # dask from PyPI into the project's venv (build/venv) the first time, skips without it.
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME dask.local_cluster_equals_single_process
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dask/run.sh $<TARGET_FILE:fpo> ${PROJECT_SOURCE_DIR}
              ${CMAKE_CURRENT_BINARY_DIR}/dask-work ${PROJECT_BINARY_DIR})
    set_tests_properties(dask.local_cluster_equals_single_process PROPERTIES
      LABELS dask SKIP_RETURN_CODE 77 TIMEOUT 600)
    # The tracked default store is what scripts/make-default-store makes with this fpo, set for set.
    add_test(NAME package.default_store_reproducible
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/regenerate_default_store.sh $<TARGET_FILE:fpo>
              ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/default-store-work)
    set_tests_properties(package.default_store_reproducible PROPERTIES LABELS package TIMEOUT 600)
  endif()
endif()

# The Python package's test helpers (pytest runs from scripts/test-python).
add_subdirectory(python)

# Every README example (label readme): the programs against the installed package, the
# generator's examples against the default store.
add_subdirectory(readme)
