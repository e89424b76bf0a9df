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
# A case refused makes no directory and says only why: refused for a bad
# key as it is read, or by the library once its outputs are opened (nu
# missing, Q_star = mu P, Kw too large), CASE so changed.
file(READ "${CASE}" text)
string(REGEX REPLACE "\nnu = [^\n]*" "" no_nu "${text}")
string(REGEX REPLACE "Q_star = [^\n]*" "Q_star = 3e5" full_slip "${text}")
string(REGEX REPLACE "Kw = [^\n]*" "Kw = 2.5e-5" big_kw "${text}")
file(MAKE_DIRECTORY "${WORKDIR}/cases")
foreach(c no_nu full_slip big_kw)
  file(WRITE "${WORKDIR}/cases/${c}.ini" "${${c}}")
endforeach()
foreach(c ${REFUSED} ${WORKDIR}/cases/no_nu.ini ${WORKDIR}/cases/full_slip.ini
        ${WORKDIR}/cases/big_kw.ini)
  execute_process(COMMAND ${CLI} run ${c} --csv-dir ${WORKDIR}/r/csv
                  --json ${WORKDIR}/r/j/x.json --history ${WORKDIR}/r/h/h.csv
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 1 OR EXISTS "${WORKDIR}/r")
    message(FATAL_ERROR "a refused case ${c} (status ${rc}) made "
            "${WORKDIR}/r\n${err}")
  endif()
  if(err MATCHES "written:")
    message(FATAL_ERROR "the refusal of ${c} lists files written:\n${err}")
  endif()
endforeach()
