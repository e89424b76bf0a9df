# Every output path makes its missing directories (as mkdir -p), as
# --csv-dir does: --json, --history (run), --out (stress, fatigue, plot).
#   cmake -DCLI=... -DCASE=case.ini -DPOINTS=points.csv -DWORKDIR=dir
#         -P check_new_dirs.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${WORKDIR}")
function(run_ok)
  execute_process(COMMAND ${CLI} ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}: status ${rc}\n${out}\n${err}")
  endif()
endfunction()
run_ok(run ${CASE} --json ${WORKDIR}/j/a/x.json
       --history ${WORKDIR}/h/b/c/h.csv)
run_ok(stress ${CASE} --N 0 --points ${POINTS} --instants 2
       --out ${WORKDIR}/s/d/s.csv)
run_ok(fatigue ${CASE} --N 0 --points ${POINTS} --instants 2
       --out ${WORKDIR}/f/e/f.csv)
foreach(f j/a/x.json h/b/c/h.csv s/d/s.csv f/e/f.csv)
  if(NOT EXISTS "${WORKDIR}/${f}")
    message(FATAL_ERROR "${WORKDIR}/${f} was not written")
  endif()
endforeach()
file(GLOB_RECURSE left "${WORKDIR}/*tmp-*")
if(left)
  message(FATAL_ERROR "temporary files left: ${left}")
endif()
# A case refused before it runs makes no directory.
execute_process(COMMAND ${CLI} run ${REFUSED} --csv-dir ${WORKDIR}/r/csv
                --json ${WORKDIR}/r/j/x.json
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 1 OR EXISTS "${WORKDIR}/r")
  message(FATAL_ERROR "a refused case (status ${rc}) made ${WORKDIR}/r")
endif()
