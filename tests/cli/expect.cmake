# Run the CLI once and check its exit status and output.
#   cmake -DCLI=... -DARGS="a|b|c" -DRC=1 [-DSTDOUT_HAS="x|y"]
#         [-DSTDERR_HAS="x|y"] [-DSTDERR_LACKS="x|y"] [-DSTDOUT_LACKS="x|y"]
#         [-DSTDERR_EMPTY=1]
#         -P expect.cmake
# ARGS, STDOUT_HAS, STDERR_HAS and the *_LACKS are '|'-separated; the
# *_HAS entries are literal substrings that must all occur, the *_LACKS
# entries substrings that must not.
cmake_minimum_required(VERSION 3.25)

string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND ${CLI} ${args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)

if(NOT rc STREQUAL RC)
  message(FATAL_ERROR "exit status ${rc}, expected ${RC}\n"
                      "stdout:\n${out}\nstderr:\n${err}")
endif()

function(expect_substrings text what list)
  string(REPLACE "|" ";" items "${list}")
  foreach(item IN LISTS items)
    string(FIND "${text}" "${item}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${what} lacks '${item}':\n${text}")
    endif()
  endforeach()
endfunction()

function(expect_no_substrings text what list)
  string(REPLACE "|" ";" items "${list}")
  foreach(item IN LISTS items)
    string(FIND "${text}" "${item}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${what} has '${item}':\n${text}")
    endif()
  endforeach()
endfunction()

expect_substrings("${out}" "stdout" "${STDOUT_HAS}")
expect_substrings("${err}" "stderr" "${STDERR_HAS}")
expect_no_substrings("${err}" "stderr" "${STDERR_LACKS}")
expect_no_substrings("${out}" "stdout" "${STDOUT_LACKS}")
if(STDERR_EMPTY AND NOT err STREQUAL "")
  message(FATAL_ERROR "stderr not empty:\n${err}")
endif()
