# SPDX-License-Identifier: MIT
# run(COMMAND...) for the `cmake -P` test scripts (consumer/, embed/): runs
# it, fails the script with the command and its output when it exits non-zero,
# and leaves its stdout in run_output.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()
