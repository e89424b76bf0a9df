# The same points in two spellings (A: commas and decimal points; B:
# semicolons and decimal commas) give byte-identical stress files.
#   cmake -DCLI=... -DCASE=case.ini -DA=a.csv -DB=b.csv -DWORKDIR=dir
#         -P check_same_points.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${WORKDIR}")
foreach(which A B)
  execute_process(COMMAND ${CLI} stress ${CASE} --N 0 --points ${${which}}
                          --out ${WORKDIR}/${which}.csv
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${which}: status ${rc}\n${err}")
  endif()
endforeach()
file(READ ${WORKDIR}/A.csv a)
file(READ ${WORKDIR}/B.csv b)
if(NOT a STREQUAL b OR a STREQUAL "")
  message(FATAL_ERROR "the two spellings differ:\n${a}\n---\n${b}")
endif()
