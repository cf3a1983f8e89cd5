# SPDX-License-Identifier: MIT
# The package test: install the build into a fresh prefix, check the
# installed headers and the default store, build tests/consumer against it
# with find_package and with pkg-config, and run both on real stores and on
# the default store. `cmake -P` with:
#   BUILD_DIR, CONFIG, WORK, SOURCE, LIBDIR, GENERATOR, C_COMPILER, CXX_COMPILER,
#   MAKE_STORE (writes a store with partitions), FPO_EXE (optional),
#   SANITIZE_FLAGS (optional, for sanitizer builds).
cmake_minimum_required(VERSION 3.22)

include(${CMAKE_CURRENT_LIST_DIR}/../support/run_checked.cmake)

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --config ${CONFIG})

# The headers: exactly the public four, and nothing reaching for CGAL or OpenEXR.
file(GLOB_RECURSE headers RELATIVE ${prefix}/include ${prefix}/include/*)
list(SORT headers)
if(NOT headers STREQUAL "fpo/fpo.h;fpo/fpo.hpp;fpo/sample.h;fpo/sample_format.h")
  message(FATAL_ERROR "unexpected installed headers: ${headers}")
endif()
foreach(h ${headers})
  file(STRINGS ${prefix}/include/${h} includes REGEX "^[ \t]*#[ \t]*include")
  foreach(line ${includes})
    if(line MATCHES "CGAL|OpenEXR|Imf|Imath|Iex|boost|sqlite3")
      message(FATAL_ERROR "${h} includes a dependency: ${line}")
    endif()
  endforeach()
endforeach()
foreach(f share/fpotiles/default-store.fpo ${LIBDIR}/cmake/fpotiles/fpotilesConfig.cmake
          ${LIBDIR}/cmake/fpotiles/fpotilesConfigVersion.cmake ${LIBDIR}/pkgconfig/fpotiles.pc)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

# Stores: one written with SQLite (partitions included), one by the generator.
set(stores ${WORK}/made.fpo)
run(${MAKE_STORE} ${WORK}/made.fpo)
if(FPO_EXE)
  run(${FPO_EXE} generate --store ${WORK}/generated.fpo --n 128,256 --seeds 0-1 --quiet)
  list(APPEND stores ${WORK}/generated.fpo)
endif()

# find_package(fpotiles) from the prefix alone.
set(flags)
if(SANITIZE_FLAGS)
  set(flags "-DCMAKE_C_FLAGS=${SANITIZE_FLAGS}" "-DCMAKE_CXX_FLAGS=${SANITIZE_FLAGS}"
            "-DCMAKE_EXE_LINKER_FLAGS=${SANITIZE_FLAGS}")
endif()
run(${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/build -G ${GENERATOR} -DCMAKE_BUILD_TYPE=${CONFIG}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_C_COMPILER=${C_COMPILER}
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${flags})
run(${CMAKE_COMMAND} --build ${WORK}/build --config ${CONFIG})
foreach(exe consumer_c consumer_cpp)
  file(GLOB_RECURSE bin ${WORK}/build/${exe} ${WORK}/build/*/${exe} ${WORK}/build/${exe}.exe)
  list(GET bin 0 bin)
  foreach(store ${stores})
    run(${bin} ${store})
    message(STATUS "${run_output}")
  endforeach()
  # No path: the default store (fpo_store_open_default), whatever FPO_STORE the caller has.
  run(${CMAKE_COMMAND} -E env --unset=FPO_STORE ${bin})
  message(STATUS "${run_output}")
endforeach()

# pkg-config, where there is one: compile the C consumer by hand with its flags.
find_program(PKG_CONFIG pkg-config)
if(PKG_CONFIG)
  set(ENV{PKG_CONFIG_PATH} ${prefix}/${LIBDIR}/pkgconfig)
  run(${PKG_CONFIG} --cflags --libs fpotiles)
  string(STRIP "${run_output}" pc_flags)
  separate_arguments(pc_flags UNIX_COMMAND "${pc_flags}")
  separate_arguments(san UNIX_COMMAND "${SANITIZE_FLAGS}")
  run(${C_COMPILER} ${san} ${SOURCE}/main.c -o ${WORK}/consumer_pc ${pc_flags})
  # A shared build needs the loader to find the library; pkg-config adds no rpath.
  run(${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${prefix}/${LIBDIR} ${WORK}/consumer_pc
      ${WORK}/made.fpo)
  message(STATUS "pkg-config: ${run_output}")
endif()
