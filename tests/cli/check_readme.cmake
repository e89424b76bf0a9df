# The README documents what the CLI offers: every command of
# `fretwear --help`, every key of `fretwear run --help` and every column of
# the CSV files of run, stress and fatigue, each named in backquotes.
#   cmake -DCLI=... -DREADME=README.md -DCASE=case.ini -DPOINTS=p.csv
#         -DWORKDIR=dir -P check_readme.cmake
cmake_minimum_required(VERSION 3.25)

file(READ "${README}" readme)
file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
set(missing "")
function(need what)
  string(FIND "${readme}" "`${what}`" at)
  if(at EQUAL -1)
    set(missing "${missing} ${what}" PARENT_SCOPE)
  endif()
endfunction()

# The items of a help text (ARGS: the CLI's arguments) that match PATTERN,
# stripped, into OUT; at least LEAST of them.
function(help_items args pattern least out)
  execute_process(COMMAND ${CLI} ${args} OUTPUT_VARIABLE help
                  RESULT_VARIABLE rc)
  string(REGEX MATCHALL "${pattern}" items "${help}")
  list(LENGTH items n)
  if(NOT rc EQUAL 0 OR n LESS least)
    message(FATAL_ERROR "fretwear ${args}: status ${rc}, ${n} items")
  endif()
  list(TRANSFORM items STRIP)
  set(${out} "${items}" PARENT_SCOPE)
endfunction()

help_items("--help" "\n(init|run|table|plot|stress|fatigue) " 6 cmds)
foreach(c IN LISTS cmds)
  string(FIND "${readme}" "fretwear ${c}" at)
  if(at EQUAL -1)
    set(missing "${missing} command:${c}")
  endif()
endforeach()

help_items("run;--help" "\n  [A-Za-z_]+ " 40 keys)
foreach(k IN LISTS keys)
  need("${k}")
endforeach()

# The headers of the CSV files, as the commands write them.
execute_process(COMMAND ${CLI} run ${CASE} --history ${WORKDIR}/h.csv
                        --csv-dir ${WORKDIR}/csv
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
execute_process(COMMAND ${CLI} stress ${CASE} --N 0 --points ${POINTS}
                        --out ${WORKDIR}/s.csv --instants 2
                RESULT_VARIABLE rc2 OUTPUT_QUIET ERROR_VARIABLE err2)
execute_process(COMMAND ${CLI} fatigue ${CASE} --N 0 --points ${POINTS}
                        --out ${WORKDIR}/f.csv --instants 2
                RESULT_VARIABLE rc3 OUTPUT_QUIET ERROR_VARIABLE err3)
if(NOT rc EQUAL 0 OR NOT rc2 EQUAL 0 OR NOT rc3 EQUAL 0)
  message(FATAL_ERROR "run, stress, fatigue: ${rc} ${rc2} ${rc3}\n"
                      "${err}${err2}${err3}")
endif()
get_filename_component(name "${CASE}" NAME_WLE)
set(n_columns 0)
foreach(f h.csv csv/${name}_N0.csv s.csv f.csv)
  file(STRINGS "${WORKDIR}/${f}" header LIMIT_COUNT 1)
  string(REPLACE "," ";" columns "${header}")
  foreach(col IN LISTS columns)
    need("${col}")
    math(EXPR n_columns "${n_columns} + 1")
  endforeach()
endforeach()
if(n_columns LESS 40)
  message(FATAL_ERROR "only ${n_columns} columns in the headers")
endif()
if(missing)
  message(FATAL_ERROR "not in the README (in backquotes):${missing}")
endif()
