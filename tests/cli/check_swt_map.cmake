# examples/swt_map.gp maps the CSV of fretwear fatigue named by the
# gnuplot variable file (the PNG named after it), and refuses to run
# without it; cbmax caps the colour bar (a map of another PNG), and a
# cbmax <= 0 is refused.
#   cmake -DCLI=... -DGNUPLOT=... -DSCRIPT=swt_map.gp -DCASE=case.ini
#         -DPOINTS=grid.csv -DWORKDIR=dir -P check_swt_map.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
execute_process(COMMAND ${CLI} fatigue ${CASE} --N 0 --points ${POINTS}
                        --instants 2 --out ${WORKDIR}/map.csv
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fatigue: status ${rc}\n${err}")
endif()
execute_process(COMMAND ${GNUPLOT} -e "file='${WORKDIR}/map.csv'" ${SCRIPT}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
file(READ "${WORKDIR}/map.png" magic LIMIT 4 HEX)
if(NOT rc EQUAL 0 OR NOT magic STREQUAL "89504e47")
  message(FATAL_ERROR "swt_map.gp: status ${rc}, no map.png\n${err}")
endif()
file(READ "${WORKDIR}/map.png" full HEX)
# the largest SWT of the map is 0.0147 MPa: a cap of 0.005 MPa changes it
execute_process(COMMAND ${GNUPLOT} -e "file='${WORKDIR}/map.csv'; cbmax=0.005"
                        ${SCRIPT}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
file(READ "${WORKDIR}/map.png" capped HEX)
if(NOT rc EQUAL 0 OR capped STREQUAL full)
  message(FATAL_ERROR "swt_map.gp with cbmax: status ${rc}, the same map\n${err}")
endif()
execute_process(COMMAND ${GNUPLOT} -e "file='${WORKDIR}/map.csv'; cbmax=0"
                        ${SCRIPT}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "cbmax must be > 0")
  message(FATAL_ERROR "swt_map.gp with cbmax=0: status ${rc}\n${err}")
endif()
execute_process(COMMAND ${GNUPLOT} ${SCRIPT}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "give the CSV")
  message(FATAL_ERROR "swt_map.gp without file: status ${rc}\n${err}")
endif()
