# An output path holding a file fretwear did not write is refused before
# the run and the file left as it was; an earlier output (also of another
# command), or an empty file, is replaced.
#   cmake -DCLI=... -DCASE=case.ini -DPOINTS=points.csv -DWORKDIR=dir
#         -P check_foreign_output.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
set(notes "Lab notes, pad 3\nkeep these\n")

# option|the command's arguments
set(cases
  "--json|run|${CASE}|--json|@"
  "--history|run|${CASE}|--history|@"
  "--out|stress|${CASE}|--N|0|--points|${POINTS}|--out|@"
  "--out|fatigue|${CASE}|--N|0|--points|${POINTS}|--out|@")
set(k 0)
foreach(c IN LISTS cases)
  math(EXPR k "${k} + 1")
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 option)
  list(SUBLIST parts 1 -1 args)
  set(target "${WORKDIR}/out${k}.txt")
  string(REPLACE "@" "${target}" args "${args}")
  # 1. a file of something else: refused, kept as it was
  file(WRITE "${target}" "${notes}")
  execute_process(COMMAND ${CLI} ${args}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  file(READ "${target}" now)
  set(say "${option} ${target} holds something other than an output of fretwear (its first line: 'Lab notes, pad 3'): give it another name, or remove ${target} first (nothing was run)")
  string(FIND "${err}" "${say}" at)
  if(NOT rc EQUAL 1 OR at EQUAL -1 OR NOT now STREQUAL "${notes}")
    message(FATAL_ERROR "${option} over a foreign file: status ${rc}\n${err}\nwanted: ${say}")
  endif()
  # 2. an empty file: replaced; 3. then this command's output; 4. the
  # previous command's (a history for the JSON, ...)
  file(WRITE "${target}" "")
  foreach(round empty earlier other)
    if(round STREQUAL "other")
      if(k EQUAL 1)
        continue()
      endif()
      file(COPY_FILE "${WORKDIR}/out${k_prev}.txt" "${target}")
    endif()
    execute_process(COMMAND ${CLI} ${args}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    file(SIZE "${target}" size)
    if(NOT rc EQUAL 0 OR size EQUAL 0)
      message(FATAL_ERROR "${option} over an ${round} file: status ${rc}, ${size} bytes\n${err}")
    endif()
  endforeach()
  set(k_prev ${k})
endforeach()

# a binary file of something else is named as such
file(COPY_FILE "${CLI}" "${WORKDIR}/bin.csv")
execute_process(COMMAND ${CLI} run ${CASE} --history ${WORKDIR}/bin.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "bin.csv holds something other than an output of fretwear \\(it is not text\\)")
  message(FATAL_ERROR "binary file: status ${rc}\n${err}")
endif()

# plot: a PNG name holding text is refused (before gnuplot is run)
execute_process(COMMAND ${CLI} run ${CASE} --history ${WORKDIR}/h.csv
                RESULT_VARIABLE rc ERROR_VARIABLE err)
file(WRITE "${WORKDIR}/p-history.png" "${notes}")
execute_process(COMMAND ${CLI} plot ${WORKDIR}/h.csv --out ${WORKDIR}/p
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ "${WORKDIR}/p-history.png" now)
if(rc EQUAL 0 OR NOT now STREQUAL "${notes}" OR NOT err MATCHES
   "the plot ${WORKDIR}/p-history.png holds something other than a PNG image \\(its first line: 'Lab notes, pad 3'\\): name the plots with --out PREFIX, or remove")
  message(FATAL_ERROR "plot over a foreign file: status ${rc}\n${err}")
endif()
