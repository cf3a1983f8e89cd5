# SPDX-License-Identifier: MIT
# fpo_runtime: the library renderers link. SQLite is its only dependency.
include(GNUInstallDirs)

# fpo.h holds the version (the top-level project reads its numbers); its
# string must say the same.
file(STRINGS include/fpo/fpo.h fpo_version_line REGEX "^#define FPO_VERSION_STRING ")
string(REGEX MATCH "\"([^\"]*)\"" _ "${fpo_version_line}")
if(NOT CMAKE_MATCH_1 STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "fpo.h says version ${CMAKE_MATCH_1}, the project ${PROJECT_VERSION}")
endif()

add_library(fpo_runtime
  src/cache.cpp
  src/catalog.cpp
  src/decode.cpp
  src/default_store.cpp
  src/errors.cpp
  src/hash.cpp
  src/lookup.cpp
  src/measure.cpp
  src/sample_table.cpp
  src/sample_table_screen.cpp
  src/sample_strata.cpp
  src/sampler.cpp
  src/set.cpp
  src/shift.cpp
  src/store.cpp
  src/tile.cpp)
add_library(fpo::runtime ALIAS fpo_runtime)

# Where fpo_store_open_default() looks (fpo.h): the installed store, where
# the install rules put it (none when this build installs nothing), and the
# checkout's tracked file.
set(FPO_DEFAULT_STORE_SOURCE ${PROJECT_SOURCE_DIR}/data/default-store.fpo)
set(fpo_installed_store "")
if(FPO_INSTALL)
  set(fpo_installed_store ${CMAKE_INSTALL_FULL_DATADIR}/fpotiles/default-store.fpo)
endif()
set_property(SOURCE src/default_store.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  "FPO_INSTALLED_STORE_PATH=\"${fpo_installed_store}\"" "FPO_SOURCE_STORE_PATH=\"${FPO_DEFAULT_STORE_SOURCE}\"")

# The internal headers the generator shares with the runtime (src/shared/: a
# store path as an SQLite file: URI, the BLOB codecs, the store's identity
# check, the toroidal distance), so that neither keeps a copy. Build tree
# only: never installed or exported.
add_library(fpo_shared_internal INTERFACE)
target_include_directories(fpo_shared_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src/shared)

target_include_directories(fpo_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# fpo.hpp is C++17, so consumers need it too.
target_compile_features(fpo_runtime PUBLIC cxx_std_17)
target_link_libraries(fpo_runtime PRIVATE SQLite::SQLite3 Threads::Threads)
# The warnings are build-only: taken as options, not linked, so the exported
# targets (install and build tree) never name fpo_warnings.
target_compile_options(fpo_runtime PRIVATE $<TARGET_PROPERTY:fpo_warnings,INTERFACE_COMPILE_OPTIONS>)
# fpo/sample.h is specified in IEEE binary32 arithmetic without contraction:
# no FMA where a target has one (every build of the runtime, Python's too).
target_compile_options(fpo_runtime PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
# Only the FPO_API functions of fpo.h are exported from a shared build.
set_target_properties(fpo_runtime PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME runtime
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

get_target_property(fpo_runtime_type fpo_runtime TYPE)
if(fpo_runtime_type STREQUAL "SHARED_LIBRARY")
  target_compile_definitions(fpo_runtime PUBLIC FPO_SHARED PRIVATE FPO_BUILDING_LIBRARY)
endif()

if(FPO_INSTALL)
  include(${PROJECT_SOURCE_DIR}/cmake/fpotilesPackage.cmake)
endif()
