# SPDX-License-Identifier: GPL-3.0-or-later
# The offline generator `fpo`. Its sources live in rooms under src/, one job
# each; an include names its room ("partition/greedy.h"), relative to src/.
find_package(CGAL REQUIRED)
find_package(OpenEXR REQUIRED)

# The schema and its migrations are compiled in, so the fpo binary can create
# and upgrade stores wherever it runs.
set(FPO_SCHEMA_DIR ${PROJECT_SOURCE_DIR}/data-schema)
file(GLOB FPO_MIGRATIONS CONFIGURE_DEPENDS ${FPO_SCHEMA_DIR}/migrations/v*.sql)
set(FPO_SCHEMA_CPP ${CMAKE_CURRENT_BINARY_DIR}/schema_sql.cpp)
add_custom_command(
  OUTPUT ${FPO_SCHEMA_CPP}
  COMMAND ${CMAKE_COMMAND} -DSCHEMA=${FPO_SCHEMA_DIR}/schema.sql -DMIGRATIONS_DIR=${FPO_SCHEMA_DIR}/migrations
          -DOUT=${FPO_SCHEMA_CPP} -P ${PROJECT_SOURCE_DIR}/cmake/embed_schema.cmake
  DEPENDS ${FPO_SCHEMA_DIR}/schema.sql ${FPO_MIGRATIONS} ${PROJECT_SOURCE_DIR}/cmake/embed_schema.cmake
  COMMENT "Embedding the store schema")

# CGAL's headers are not ours to warn about: taken as system headers, so our
# own code keeps every warning. Release builds keep CGAL's checks off.
add_library(fpo_cgal INTERFACE)
target_link_libraries(fpo_cgal INTERFACE CGAL::CGAL)
get_target_property(fpo_cgal_includes CGAL::CGAL INTERFACE_INCLUDE_DIRECTORIES)
if(fpo_cgal_includes)
  target_include_directories(fpo_cgal SYSTEM INTERFACE ${fpo_cgal_includes})
endif()
target_compile_definitions(fpo_cgal INTERFACE $<$<NOT:$<CONFIG:Debug>>:CGAL_NDEBUG>)

# torus/: the torus core (points, distance, the point grid, random starts,
# spatial orders) that the optimizer, the partitioners and the analysis share.
add_library(fpo_torus STATIC
  src/torus/point_grid.cpp
  src/torus/random_points.cpp
  src/torus/spatial_order.cpp)
target_include_directories(fpo_torus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fpo_torus PUBLIC fpo::runtime fpo_shared_internal PRIVATE fpo::warnings)

# measures/: measuring sets (spectra, zone plates and their quadrature,
# stratification and irregularity, EXR output, a nested order's prefix
# statistics), for the set methods, the store, the analysis and the commands
# alike; it reaches none of them.
add_library(fpo_measures STATIC
  src/measures/exr_image.cpp
  src/measures/irregularity.cpp
  src/measures/prefix_stats.cpp
  src/measures/quadrature.cpp
  src/measures/spectrum.cpp
  src/measures/stratification.cpp
  src/measures/zoneplate.cpp)
target_link_libraries(fpo_measures
  PUBLIC fpo_torus fpo::runtime
  PRIVATE OpenEXR::OpenEXR fpo::warnings)

# methods/baselines/: the comparison sets (jittered, Sobol-Owen, pmj02,
# multi-jittered, Lloyd, ...) that `fpo generate` makes as set methods and
# the render benchmark samples with.
add_library(fpo_baselines STATIC
  src/methods/baselines/baselines.cpp
  src/methods/baselines/lloyd.cpp
  src/methods/baselines/pmj02.cpp
  src/methods/baselines/stratified_sets.cpp)
target_link_libraries(fpo_baselines
  PUBLIC fpo_torus fpo_measures fpo::runtime
  PRIVATE fpo_cgal fpo::warnings)

# analysis/: the render benchmark. It links the measures, the baselines, the
# torus core and the runtime, never fpo_generator_core (which links it).
add_library(fpo_analysis STATIC
  src/analysis/disc_square_area.cpp
  src/analysis/render_bench.cpp
  src/analysis/render_integrands.cpp
  src/analysis/render_library_sampler.cpp
  src/analysis/render_sampler.cpp
  src/analysis/render_screen.cpp
  src/analysis/render_screen_keys.cpp)
target_link_libraries(fpo_analysis
  PUBLIC fpo_measures fpo_baselines fpo_torus fpo::runtime
  PRIVATE fpo::warnings)

# Everything but main(), so tests link the same code the command runs.
add_library(fpo_generator_core STATIC
  src/batch/jobs.cpp
  src/batch/job_group.cpp
  src/batch/jobs_file.cpp
  src/batch/progress.cpp
  src/cmd/cli.cpp
  src/cmd/export.cpp
  src/cmd/export_table.cpp
  src/cmd/generate.cpp
  src/cmd/merge.cpp
  src/cmd/order.cpp
  src/cmd/partition.cpp
  src/cmd/prefixes.cpp
  src/cmd/render_bench.cpp
  src/cmd/screen_keys.cpp
  src/cmd/spectrum.cpp
  src/cmd/stats.cpp
  src/cmd/stratification.cpp
  src/cmd/upgrade.cpp
  src/cmd/zoneplate.cpp
  src/methods/set_method.cpp
  src/methods/stratified_fpo.cpp
  src/optimizer/farthest_point_optimizer.cpp
  src/optimizer/restarts.cpp
  src/optimizer/tiled_optimizer.cpp
  src/optimizer/flat_optimizer.cpp
  src/optimizer/fpo_engine.cpp
  src/optimizer/strip_pass.cpp
  src/triangulation/torus_predicates.cpp
  src/triangulation/torus_triangulation.cpp
  src/optimizer/optimize.cpp
  src/order/lattice_start.cpp
  src/order/level_build.cpp
  src/order/nested_order.cpp
  src/order/order_records.cpp
  src/order/prefix_quality.cpp
  src/order/progressive_relax.cpp
  src/partition/conflict_repair.cpp
  src/partition/greedy.cpp
  src/partition/neighbour_lists.cpp
  src/partition/options.cpp
  src/partition/partition.cpp
  src/partition/records.cpp
  src/partition/refine.cpp
  src/partition/spacing_polish.cpp
  src/partition/subset_labelling.cpp
  src/store/analysis_records.cpp
  src/store/merge.cpp
  src/store/render_bench_records.cpp
  src/store/sqlite_statement.cpp
  src/store/store.cpp
  src/store/stratification_records.cpp
  src/util/int_list.cpp
  src/util/json_reader.cpp
  src/util/json_writer.cpp
  src/util/npy_writer.cpp
  ${FPO_SCHEMA_CPP})
target_link_libraries(fpo_generator_core
  PUBLIC fpo_torus fpo_measures fpo::runtime SQLite::SQLite3 Threads::Threads
  PRIVATE fpo_analysis fpo_baselines fpo_cgal fpo_shared_internal fpo::warnings)

add_executable(fpo src/cmd/main.cpp)
target_link_libraries(fpo PRIVATE fpo_generator_core fpo::warnings)
if(FPO_INSTALL)
  install(TARGETS fpo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
