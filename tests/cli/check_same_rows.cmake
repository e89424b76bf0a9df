# `fretwear table REF.ini CASE.ini...` and every case's row, after its
# name, is the reference's to the table's 5 digits (the cases are the same
# contact given in different forms).
#   cmake -DCLI=... -DCASES="ref.ini,a.ini,b.ini" -P check_same_rows.cmake
cmake_minimum_required(VERSION 3.25)

string(REPLACE "," ";" cases "${CASES}")
execute_process(COMMAND ${CLI} table ${cases}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit status ${rc}\n${err}")
endif()
string(REPLACE "\n" ";" lines "${out}")
list(LENGTH cases n)
math(EXPR last "${n} + 1")
set(ref "")
foreach(i RANGE 2 ${last})
  list(GET lines ${i} line)
  string(REGEX REPLACE "^\\| [^|]* \\|" "" row "${line}")
  if(i EQUAL 2)
    set(ref "${row}")
  elseif(NOT row STREQUAL ref)
    message(FATAL_ERROR "row ${i} differs from the reference:\n${out}")
  endif()
endforeach()
