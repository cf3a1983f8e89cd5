# SPDX-License-Identifier: MIT
# Configures, builds and runs tests/embed as a parent project of this source
# tree. `cmake -P` with SOURCE (this tree), WORK, GENERATOR, C_COMPILER, CXX_COMPILER.
cmake_minimum_required(VERSION 3.22)
include(${CMAKE_CURRENT_LIST_DIR}/../support/run_checked.cmake)
file(REMOVE_RECURSE ${WORK})
run(${CMAKE_COMMAND} -S ${SOURCE}/tests/embed -B ${WORK} -G ${GENERATOR} -DFPO_SOURCE=${SOURCE} -DCMAKE_BUILD_TYPE=RelWithDebInfo
    -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
run(${CMAKE_COMMAND} --build ${WORK})
run(${WORK}/renderer)
message(STATUS "${run_output}")
