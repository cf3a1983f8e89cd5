# SPDX-License-Identifier: MIT
# A runtime-only build where the generator's and the tests' dependencies
# cannot be found: a copy of the runtime's sources (top CMakeLists.txt,
# lib/, cmake/, data/) configured with -DFPO_BUILD_GENERATOR=OFF and CGAL,
# OpenEXR, Imath, Boost, GoogleTest and Google Benchmark disabled for
# find_package, built and installed to a fresh prefix. The copy's store is
# then removed, so tests/consumer, built against the prefix and run without
# a path, can only open the installed default store; with that removed too,
# it gets FPO_NOT_FOUND. `cmake -P` with:
#   SOURCE (this tree), WORK, GENERATOR, C_COMPILER, CXX_COMPILER, LAUNCHER (optional).
cmake_minimum_required(VERSION 3.22)
include(${CMAKE_CURRENT_LIST_DIR}/../support/run_checked.cmake)

file(REMOVE_RECURSE ${WORK})
set(src ${WORK}/src)
set(prefix ${WORK}/prefix)
file(MAKE_DIRECTORY ${src})
file(COPY ${SOURCE}/CMakeLists.txt ${SOURCE}/lib ${SOURCE}/cmake ${SOURCE}/data DESTINATION ${src})

set(hidden CGAL OpenEXR Imath Boost GTest GoogleTest benchmark)
set(disable)
foreach(package ${hidden})
  list(APPEND disable -DCMAKE_DISABLE_FIND_PACKAGE_${package}=ON)
endforeach()
set(launch)
if(LAUNCHER)
  set(launch -DCMAKE_C_COMPILER_LAUNCHER=${LAUNCHER} -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run(${CMAKE_COMMAND} -S ${src} -B ${WORK}/build -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
    -DFPO_BUILD_GENERATOR=OFF -DFPO_BUILD_TESTS=OFF -DFPO_BUILD_BENCH=OFF -DCMAKE_INSTALL_PREFIX=${prefix}
    -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${launch} ${disable})
file(STRINGS ${WORK}/build/CMakeCache.txt entries REGEX "^(CGAL|OpenEXR|Imath|Boost|GTest|benchmark)_DIR:")
foreach(entry ${entries})
  if(NOT entry MATCHES "-NOTFOUND$")
    message(FATAL_ERROR "the runtime-only build looked for and found ${entry}")
  endif()
endforeach()
run(${CMAKE_COMMAND} --build ${WORK}/build)
run(${CMAKE_COMMAND} --install ${WORK}/build)
if(NOT EXISTS ${prefix}/share/fpotiles/default-store.fpo)
  message(FATAL_ERROR "the default store is not installed to ${prefix}/share/fpotiles")
endif()
file(REMOVE_RECURSE ${src}/data)

run(${CMAKE_COMMAND} -S ${SOURCE}/tests/consumer -B ${WORK}/consumer -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
run(${CMAKE_COMMAND} --build ${WORK}/consumer)
foreach(exe consumer_c consumer_cpp)
  run(${CMAKE_COMMAND} -E env --unset=FPO_STORE ${WORK}/consumer/${exe})
  message(STATUS "${run_output}")
  if(NOT run_output MATCHES "${prefix}/share/fpotiles/default-store.fpo")
    message(FATAL_ERROR "${exe} did not open the installed store: ${run_output}")
  endif()
endforeach()

# Without any store: FPO_NOT_FOUND, and a message naming the places looked at.
file(REMOVE ${prefix}/share/fpotiles/default-store.fpo)
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=FPO_STORE ${WORK}/consumer/consumer_c
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "not found: the default store is missing.*${prefix}/share/fpotiles")
  message(FATAL_ERROR "consumer_c without a default store: exit ${rc}, ${err}")
endif()
message(STATUS "no store: ${err}")
