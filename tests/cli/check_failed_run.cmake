# A run that fails part of the way: the history holds the rows up to the
# failure and a last line saying so, the profiles so far are written, the
# JSON is not (an earlier file of its name, of another run, is removed),
# and the message names what was written, removed and not, in words.
#   cmake -DCLI=... -DCASE=failing.ini -DWORKDIR=dir -P check_failed_run.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${WORKDIR}")
file(WRITE "${WORKDIR}/h.csv" "old\n")
file(WRITE "${WORKDIR}/x.json" "old\n")
execute_process(COMMAND ${CLI} run ${CASE} --json ${WORKDIR}/x.json
                        --history ${WORKDIR}/h.csv --csv-dir ${WORKDIR}/csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "status ${rc}, expected 1\n${err}")
endif()
foreach(want "the stepping could not go on beyond N = "
             "written: the profiles in ${WORKDIR}/csv up to N = "
             "the history ${WORKDIR}/h.csv with the "
             "rows up to the failure (its last line says the run failed)"
             "removed, as of an earlier run: its JSON ${WORKDIR}/x.json; not written: the JSON ${WORKDIR}/x.json; the table row")
  string(FIND "${err}" "${want}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "stderr lacks '${want}':\n${err}")
  endif()
endforeach()
if(err MATCHES "stepping: fw_advance" OR err MATCHES ": fw_")
  message(FATAL_ERROR "C-API wording in the message:\n${err}")
endif()
if(EXISTS "${WORKDIR}/x.json")
  message(FATAL_ERROR "the earlier JSON is kept beside this run's files")
endif()
file(STRINGS "${WORKDIR}/h.csv" lines)
list(LENGTH lines n)
list(GET lines 0 header)
math(EXPR last "${n} - 1")
list(GET lines ${last} tail)
math(EXPR rows "${n} - 2")
if(NOT header MATCHES "^N,a,W," OR NOT tail MATCHES "^# the run failed after N = "
   OR rows LESS 1)
  message(FATAL_ERROR "history: ${n} lines, header '${header}', last '${tail}'")
endif()
file(GLOB csvs "${WORKDIR}/csv/*.csv")
list(LENGTH csvs n_csv)
if(NOT n_csv EQUAL rows)
  message(FATAL_ERROR "${n_csv} profile CSVs for ${rows} history rows")
endif()
string(FIND "${err}" "(${rows} file" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the message does not count ${rows} files:\n${err}")
endif()
