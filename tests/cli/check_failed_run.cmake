# A run that fails part of the way. 1. Into outputs that hold no earlier
# file: the history holds the rows up to the failure and a last line
# saying so, the profiles so far are written (with the file naming their
# case file), the JSON is not, and the message names what was written and
# not, in words. 2. Into the outputs of an earlier run (a JSON, a history,
# profiles): every earlier file is kept as it was, nothing of the failed
# run is, no temporary file is left, and the message says so.
#   cmake -DCLI=... -DCASE=failing.ini -DWORKDIR=dir -P check_failed_run.cmake
cmake_minimum_required(VERSION 3.25)

function(run_failing)
  execute_process(COMMAND ${CLI} run ${CASE} --json ${WORKDIR}/x.json
                          --history ${WORKDIR}/h.csv --csv-dir ${WORKDIR}/csv
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 1)
    message(FATAL_ERROR "status ${rc}, expected 1\n${err}")
  endif()
  if(err MATCHES "stepping: fw_advance" OR err MATCHES ": fw_")
    message(FATAL_ERROR "C-API wording in the message:\n${err}")
  endif()
  file(GLOB_RECURSE tmp LIST_DIRECTORIES true RELATIVE "${WORKDIR}"
       "${WORKDIR}/*")
  list(FILTER tmp INCLUDE REGEX "tmp-")
  if(tmp)
    message(FATAL_ERROR "temporary files left: ${tmp}")
  endif()
  set(err "${err}" PARENT_SCOPE)
endfunction()

function(expect_in text)
  foreach(want ${ARGN})
    string(FIND "${text}" "${want}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "stderr lacks '${want}':\n${text}")
    endif()
  endforeach()
endfunction()

file(REMOVE_RECURSE "${WORKDIR}")
run_failing()
expect_in("${err}" "the stepping could not go on beyond N = "
          "written: the profiles in ${WORKDIR}/csv up to N = "
          "the history ${WORKDIR}/h.csv with the "
          "rows up to the failure (its last line says the run failed)"
          "not written: the JSON ${WORKDIR}/x.json; the table row")
if(EXISTS "${WORKDIR}/x.json")
  message(FATAL_ERROR "the JSON of a failed run is written")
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
expect_in("${err}" "(${rows} file")
get_filename_component(name "${CASE}" NAME_WLE)
if(NOT EXISTS "${WORKDIR}/csv/${name}_source.txt")
  message(FATAL_ERROR "the profiles kept lack ${name}_source.txt")
endif()

# 2. the same run again: the files of the first are now the earlier run's
file(REMOVE "${WORKDIR}/csv/${name}_N0.csv")
file(WRITE "${WORKDIR}/csv/${name}_N7.csv" "x,p,q,s,w,earlier\n")
file(WRITE "${WORKDIR}/x.json" "{\n\t\"version\":\t\"earlier\"\n}\n")
file(WRITE "${WORKDIR}/h.csv" "N,a,W,earlier\n")
file(GLOB before RELATIVE "${WORKDIR}" "${WORKDIR}/*" "${WORKDIR}/csv/*")
run_failing()
file(GLOB after RELATIVE "${WORKDIR}" "${WORKDIR}/*" "${WORKDIR}/csv/*")
if(NOT before STREQUAL after)
  message(FATAL_ERROR "files before: ${before}\nafter: ${after}")
endif()
foreach(f x.json h.csv csv/${name}_N7.csv)
  file(READ "${WORKDIR}/${f}" text)
  if(NOT text MATCHES "earlier")
    message(FATAL_ERROR "the earlier ${f} was changed")
  endif()
endforeach()
set(files "profile files")
if(rows EQUAL 1)
  set(files "profile file")
endif()
expect_in("${err}" "kept as they were, the files of an earlier run: the JSON ${WORKDIR}/x.json; the history ${WORKDIR}/h.csv; the ${rows} ${files} of ${name} in ${WORKDIR}/csv; not kept, so that the files of these names stay one run's: this run's history and profiles up to N = "
          "(to keep a partial run, give outputs that hold no earlier files); not written: this run's JSON, the table row")
