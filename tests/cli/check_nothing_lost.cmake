# Outputs are checked before the run and appear only when complete.
#   cmake -DCLI=... -DGOOD=case.ini -DREFUSED=case.ini -DWORKDIR=dir
#         -P check_nothing_lost.cmake
# 1. A JSON path under an existing file: refused at once, the CSV
#    directory is not even made. 2. A case refused after the outputs were
#    opened: no file, no temporary file left. 3. A good run: the files and
#    nothing else.
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}/out")

execute_process(COMMAND ${CLI} run ${GOOD} --json ${GOOD}/nodir/x.json
                        --csv-dir ${WORKDIR}/csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "nodir/x.json: cannot make the directory"
   OR NOT err MATCHES "nothing was run" OR EXISTS "${WORKDIR}/csv")
  message(FATAL_ERROR "missing directory: status ${rc}\n${out}\n${err}")
endif()

execute_process(COMMAND ${CLI} run ${REFUSED} --json ${WORKDIR}/out/x.json
                        --history ${WORKDIR}/out/h.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(GLOB left "${WORKDIR}/out/*")
if(NOT rc EQUAL 1 OR left)
  message(FATAL_ERROR "refused case: status ${rc}, left: ${left}\n${err}")
endif()

execute_process(COMMAND ${CLI} run ${GOOD} --json ${WORKDIR}/out/x.json
                        --history ${WORKDIR}/out/h.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(GLOB left RELATIVE "${WORKDIR}/out" "${WORKDIR}/out/*")
list(SORT left)
if(NOT rc EQUAL 0 OR NOT left STREQUAL "h.csv;x.json")
  message(FATAL_ERROR "good run: status ${rc}, files: ${left}\n${err}")
endif()
