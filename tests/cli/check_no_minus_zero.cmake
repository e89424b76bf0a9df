# The profile CSVs write 0, never -0 (q outside the contact is a sign
# times 0).
#   cmake -DCLI=... -DCASE=case.ini -DWORKDIR=dir -P check_no_minus_zero.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${WORKDIR}")
execute_process(COMMAND ${CLI} run ${CASE} --csv-dir ${WORKDIR}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
file(GLOB csvs "${WORKDIR}/*.csv")
if(NOT rc EQUAL 0 OR NOT csvs)
  message(FATAL_ERROR "status ${rc}, profiles: ${csvs}\n${err}")
endif()
foreach(csv ${csvs})
  file(STRINGS "${csv}" bad REGEX "(^|,)-0(,|$)")
  if(bad)
    list(GET bad 0 line)
    message(FATAL_ERROR "${csv} writes -0: ${line}")
  endif()
endforeach()
