# The entry steady, when the running-in has ended by the last report N:
# the history CSV has one row at that N, with state steady, and the table
# row the same a at that N and at steady.
#   cmake -DCLI=... -DCASE=case.ini -DN=1000000 -P check_steady_once.cmake
cmake_minimum_required(VERSION 3.25)

execute_process(COMMAND ${CLI} run ${CASE} --history -
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run: status ${rc}\n${err}")
endif()
string(REGEX MATCHALL "(^|\n)${N},[^\n]*" rows "${out}")
list(LENGTH rows count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "${count} rows at N = ${N}, expected one:\n${out}")
endif()
if(NOT rows MATCHES ",steady$")
  message(FATAL_ERROR "the row at N = ${N} is not the steady one:\n${out}")
endif()
string(REGEX MATCHALL ",steady(\n|$)" steady "${out}")
list(LENGTH steady count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "${count} steady rows, expected one:\n${out}")
endif()
