# Two case files of the same contact (A and B) give byte-identical output
# of `fretwear CMD A|B --N N --points POINTS --out ...` (stress or fatigue).
#   cmake -DCLI=... -DCMD=stress -DA=a.ini -DB=b.ini -DN=inf
#         -DPOINTS=p.csv -DWORKDIR=dir -P check_same_cases.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${WORKDIR}")
foreach(which A B)
  execute_process(COMMAND ${CLI} ${CMD} ${${which}} --N ${N}
                          --points ${POINTS} --out ${WORKDIR}/${which}.csv
                          --instants 3
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${which}: status ${rc}\n${err}")
  endif()
endforeach()
file(READ ${WORKDIR}/A.csv a)
file(READ ${WORKDIR}/B.csv b)
if(NOT a STREQUAL b OR a STREQUAL "")
  message(FATAL_ERROR "the two cases differ:\n${a}\n---\n${b}")
endif()
