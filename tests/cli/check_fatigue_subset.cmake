# fretwear fatigue with some criteria's constants left out: the columns of
# the criteria computed are the same as with every constant given, those
# of the others are empty, and the header is the same.
#   cmake -DCLI=... -DFULL=case.ini -DPART=case.ini -DPOINTS=points.csv
#         -DWORKDIR=dir -DSAME=2,3 -DEMPTY=6,7 -P check_fatigue_subset.cmake
# SAME and EMPTY are comma-separated 0-based column numbers.
cmake_minimum_required(VERSION 3.25)

string(REPLACE "," ";" SAME "${SAME}")
string(REPLACE "," ";" EMPTY "${EMPTY}")

file(MAKE_DIRECTORY "${WORKDIR}")
foreach(which FULL PART)
  execute_process(COMMAND ${CLI} fatigue ${${which}} --N 100 --points
                          ${POINTS} --out ${WORKDIR}/${which}.csv
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${which}: exit status ${rc}\n${err}")
  endif()
  file(STRINGS "${WORKDIR}/${which}.csv" ${which}_lines)
endforeach()
list(LENGTH FULL_lines n)
list(LENGTH PART_lines m)
if(NOT n EQUAL m)
  message(FATAL_ERROR "${n} lines with every constant, ${m} without some")
endif()
list(GET FULL_lines 0 hf)
list(GET PART_lines 0 hp)
if(NOT hf STREQUAL hp)
  message(FATAL_ERROR "headers differ:\n${hf}\n${hp}")
endif()
math(EXPR last "${n} - 1")
foreach(i RANGE 1 ${last})
  list(GET FULL_lines ${i} lf)
  list(GET PART_lines ${i} lp)
  # empty cells: keep them as list entries
  string(REPLACE "," ";_" cf "_${lf}")
  string(REPLACE "," ";_" cp "_${lp}")
  foreach(j IN LISTS SAME)
    list(GET cf ${j} a)
    list(GET cp ${j} b)
    if(NOT a STREQUAL b)
      message(FATAL_ERROR "row ${i} column ${j}: ${a} with every constant, ${b} without some")
    endif()
  endforeach()
  foreach(j IN LISTS EMPTY)
    list(GET cp ${j} b)
    if(NOT b STREQUAL "_")
      message(FATAL_ERROR "row ${i} column ${j}: '${b}', expected empty")
    endif()
  endforeach()
endforeach()
