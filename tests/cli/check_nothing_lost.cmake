# Outputs are checked before the run and appear only when complete.
#   cmake -DCLI=... -DGOOD=case.ini -DREFUSED=case.ini -DWORKDIR=dir
#         -P check_nothing_lost.cmake
# 1. A JSON path under an existing file: refused at once, the CSV
#    directory is not even made. 2. A case refused after the outputs were
#    opened: no file, no temporary file left. 3. A good run: the files and
#    nothing else. 4. A good run into a CSV directory with an earlier run's
#    profiles of the case (to N = inf): only this run's are left (another
#    case's profile and a file not named as a profile kept) with the file
#    naming the case file they came from, said before the run and after
#    it. 5. A table case whose profile table is in the
#    CSV directory, named as a profile of the case: kept (an input).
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

get_filename_component(name "${GOOD}" NAME_WLE)
file(MAKE_DIRECTORY "${WORKDIR}/prof")
foreach(f N0 N1000 N10000 steady inf)
  file(WRITE "${WORKDIR}/prof/${name}_${f}.csv" "x,p,q,s,w,earlier\n")
endforeach()
file(WRITE "${WORKDIR}/prof/other_N10000.csv" "other\n")
file(WRITE "${WORKDIR}/prof/${name}_N1e4.csv" "not a profile name\n")
execute_process(COMMAND ${CLI} run ${GOOD} --csv-dir ${WORKDIR}/prof
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(GLOB left RELATIVE "${WORKDIR}/prof" "${WORKDIR}/prof/*")
list(SORT left)
set(want "other_N10000.csv;${name}_N0.csv;${name}_N100.csv;${name}_N1000.csv;${name}_N1e4.csv;${name}_source.txt")
if(NOT rc EQUAL 0 OR NOT left STREQUAL want)
  message(FATAL_ERROR "earlier profiles: status ${rc}, files: ${left}\n${err}")
endif()
foreach(say "note: ${WORKDIR}/prof holds 5 profile files of an earlier run of ${name} (${name}_N*.csv, ${name}_steady.csv, ${name}_inf.csv);"
            "this run replaces them as one set when it completes; if it fails or is interrupted, they and the earlier JSON and history are kept as they are, and none of this run's results (to keep those too, give this run another --csv-dir, --json and --history)\n"
            "written: the profiles in ${WORKDIR}/prof (3 files), in place of the 5 profile files of ${name} an earlier run had left there\n")
  string(FIND "${err}" "${say}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "stderr lacks '${say}':\n${err}")
  endif()
endforeach()
file(READ "${WORKDIR}/prof/${name}_N1000.csv" n1000)
if(n1000 MATCHES "earlier")
  message(FATAL_ERROR "the earlier N = 1000 profile was not replaced")
endif()

file(MAKE_DIRECTORY "${WORKDIR}/tab/prof")
file(READ "${TABLE_CASE}" text)
get_filename_component(table_dir "${TABLE_CASE}" DIRECTORY)
string(REGEX MATCH "table = ([^\n]*)" m "${text}")
file(COPY_FILE "${table_dir}/${CMAKE_MATCH_1}" "${WORKDIR}/tab/prof/t_N7.csv")
string(REPLACE "table = ${CMAKE_MATCH_1}" "table = prof/t_N7.csv" text "${text}")
file(WRITE "${WORKDIR}/tab/t.ini" "${text}")
file(WRITE "${WORKDIR}/tab/prof/t_N5.csv" "x,p,q,s,w,earlier\n")
execute_process(COMMAND ${CLI} run ${WORKDIR}/tab/t.ini --csv-dir ${WORKDIR}/tab/prof
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORKDIR}/tab/prof/t_N7.csv"
   OR EXISTS "${WORKDIR}/tab/prof/t_N5.csv"
   OR NOT err MATCHES "prof holds 1 profile file of an earlier run of t \\(t_N\\*\\.csv\\); ")
  message(FATAL_ERROR "table in the CSV directory: status ${rc}\n${err}")
endif()
