# Two spellings of one input give byte-identical output of
# `fretwear CMD CASE --N N --points POINTS --out ...` (stress or fatigue):
# two case files of the same contact (A, B, with POINTS), or two points
# files of the same points (PA, PB, with CASE: commas and decimal points
# against semicolons and decimal commas, or a byte-order mark).
#   cmake -DCLI=... -DCMD=stress -DA=a.ini -DB=b.ini -DN=inf
#         -DPOINTS=p.csv -DWORKDIR=dir -P check_same_cases.cmake
#   cmake -DCLI=... -DCMD=stress -DCASE=c.ini -DN=0 -DPA=a.csv -DPB=b.csv
#         -DWORKDIR=dir -P check_same_cases.cmake
cmake_minimum_required(VERSION 3.25)

foreach(which A B)
  if(NOT DEFINED ${which})
    set(${which} ${CASE})
  endif()
  if(NOT DEFINED P${which})
    set(P${which} ${POINTS})
  endif()
endforeach()
file(REMOVE_RECURSE "${WORKDIR}")
foreach(which A B)
  execute_process(COMMAND ${CLI} ${CMD} ${${which}} --N ${N}
                          --points ${P${which}} --out ${WORKDIR}/${which}.csv
                          --instants 3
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
