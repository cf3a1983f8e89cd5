# SPDX-License-Identifier: MIT
# The extension module fpotiles._core: nanobind over the fpo-tiles runtime.
# The runtime is lib/'s own target, fpo::runtime (static here), built by
# fpo-tiles' CMake as any project that vendors it with add_subdirectory():
# the same sources and flags as every other build of it, and SQLite alone.
cmake_minimum_required(VERSION 3.22)
project(fpotiles_python LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(nanobind CONFIG REQUIRED)

# fpo-tiles: the checkout this folder sits in (pip install ./python), or in an
# sdist the copy it carries (fpo-tiles/: CMakeLists.txt, lib/, cmake/, data/).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fpo-tiles/lib/include/fpo/fpo.h)
  set(FPO_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/fpo-tiles)
elseif(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../lib/include/fpo/fpo.h)
  set(FPO_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
else()
  message(FATAL_ERROR "fpotiles needs the fpo-tiles sources: neither ${CMAKE_CURRENT_SOURCE_DIR}/fpo-tiles "
                      "(an sdist) nor ${CMAKE_CURRENT_SOURCE_DIR}/.. (a checkout) has lib/include/fpo/fpo.h")
endif()
set(BUILD_SHARED_LIBS OFF)
add_subdirectory(${FPO_ROOT} fpo-tiles EXCLUDE_FROM_ALL)

# NOMINSIZE: nanobind would build with -Os, which stops the sampler loops vectorizing.
nanobind_add_module(_core NB_STATIC NOMINSIZE src/core.cpp src/sample.cpp src/sampler_api.cpp)
target_link_libraries(_core PRIVATE fpo::runtime)
# sample.h is specified in IEEE binary32 without contraction: no FMA, no
# fast-math (lib/ compiles the runtime with the same flag).
target_compile_options(_core PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
install(TARGETS _core LIBRARY DESTINATION fpotiles)
# The default store, inside the package: fpotiles/data/default-store.fpo.
if(NOT EXISTS ${FPO_ROOT}/data/default-store.fpo)
  message(FATAL_ERROR "${FPO_ROOT}/data/default-store.fpo is missing: the package ships the default store")
endif()
install(FILES ${FPO_ROOT}/data/default-store.fpo DESTINATION fpotiles/data)
