# An output path holding a file fretwear did not write there is refused
# before the run and the file left as it was: a file of something else,
# or another kind of fretwear output (a history where a stress table is
# to go); an empty file or an earlier output of the same kind (a stress
# table for a fatigue table) is replaced.
#   cmake -DCLI=... -DCASE=case.ini -DPOINTS=points.csv -DWORKDIR=dir
#         -P check_foreign_output.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
set(notes "Lab notes, pad 3\nkeep these\n")

# option|what the path may hold|the command's arguments
set(cases
  "--json|a JSON summary|run|${CASE}|--json|@"
  "--history|a history CSV|run|${CASE}|--history|@"
  "--out|a stress or fatigue table|stress|${CASE}|--N|0|--points|${POINTS}|--out|@"
  "--out|a stress or fatigue table|fatigue|${CASE}|--N|0|--points|${POINTS}|--out|@")
# the output of the case before (the JSON, the history, the stress table)
# over this case's path: refused, refused, replaced
set(over_previous "" "a fretwear JSON summary, not a history CSV of fretwear"
                  "a fretwear history CSV, not a stress or fatigue table of fretwear" "")
set(k 0)
foreach(c IN LISTS cases)
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 option)
  list(GET parts 1 wanted)
  list(SUBLIST parts 2 -1 args)
  set(target "${WORKDIR}/out${k}.txt")
  string(REPLACE "@" "${target}" args "${args}")
  # 1. a file of something else: refused, kept as it was
  file(WRITE "${target}" "${notes}")
  execute_process(COMMAND ${CLI} ${args}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  file(READ "${target}" now)
  set(say "${option} ${target} holds something other than ${wanted} of fretwear (its first line: 'Lab notes, pad 3'): give it another name, or remove ${target} first (nothing was run)")
  string(FIND "${err}" "${say}" at)
  if(NOT rc EQUAL 1 OR at EQUAL -1 OR NOT now STREQUAL "${notes}")
    message(FATAL_ERROR "${option} over a foreign file: status ${rc}\n${err}\nwanted: ${say}")
  endif()
  # 2. the previous case's output
  list(GET over_previous ${k} refusal)
  if(k GREATER 0)
    math(EXPR prev "${k} - 1")
    file(COPY_FILE "${WORKDIR}/out${prev}.txt" "${target}")
    file(READ "${target}" before)
    execute_process(COMMAND ${CLI} ${args}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    file(READ "${target}" now)
    if(refusal STREQUAL "")
      if(NOT rc EQUAL 0 OR now STREQUAL before)
        message(FATAL_ERROR "${option} over the output before: status ${rc}\n${err}")
      endif()
    else()
      set(say "${option} ${target} holds ${refusal}: give it another name, or remove ${target} first (nothing was run)")
      string(FIND "${err}" "${say}" at)
      if(NOT rc EQUAL 1 OR at EQUAL -1 OR NOT now STREQUAL before)
        message(FATAL_ERROR "${option} over another kind: status ${rc}\n${err}\nwanted: ${say}")
      endif()
    endif()
  endif()
  # 3. an empty file: replaced; 4. then this command's own output: replaced
  file(WRITE "${target}" "")
  foreach(round empty earlier)
    execute_process(COMMAND ${CLI} ${args}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    file(SIZE "${target}" size)
    if(NOT rc EQUAL 0 OR size EQUAL 0)
      message(FATAL_ERROR "${option} over an ${round} file: status ${rc}, ${size} bytes\n${err}")
    endif()
  endforeach()
  math(EXPR k "${k} + 1")
endforeach()

# a binary file of something else is named as such
file(COPY_FILE "${CLI}" "${WORKDIR}/bin.csv")
execute_process(COMMAND ${CLI} run ${CASE} --history ${WORKDIR}/bin.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "bin.csv holds something other than a history CSV of fretwear \\(it is not text\\)")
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

# an output path that is a directory: refused before the run, nothing
# written (not the profiles either)
file(MAKE_DIRECTORY "${WORKDIR}/adir")
foreach(c "--history|run|${CASE}|--history|${WORKDIR}/adir|--csv-dir|${WORKDIR}/dprof"
          "--json|run|${CASE}|--json|${WORKDIR}/adir|--csv-dir|${WORKDIR}/dprof"
          "--out|stress|${CASE}|--N|0|--points|${POINTS}|--out|${WORKDIR}/adir")
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 option)
  list(SUBLIST parts 1 -1 args)
  execute_process(COMMAND ${CLI} ${args}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 1 OR NOT err MATCHES "${option} ${WORKDIR}/adir is a directory: give the name of a file \\(${WORKDIR}/adir/[a-z]+[.][a-z]+, say\\) \\(nothing was run\\)"
     OR EXISTS "${WORKDIR}/dprof")
    message(FATAL_ERROR "${option} a directory: status ${rc}\n${err}")
  endif()
endforeach()

# a file of the user's named as a profile of the case in --csv-dir:
# refused before the run and kept; a profile of an earlier run is replaced
get_filename_component(name "${CASE}" NAME_WLE)
file(MAKE_DIRECTORY "${WORKDIR}/own")
file(WRITE "${WORKDIR}/own/${name}_N0.csv" "${notes}")
execute_process(COMMAND ${CLI} run ${CASE} --csv-dir ${WORKDIR}/own
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ "${WORKDIR}/own/${name}_N0.csv" now)
if(NOT rc EQUAL 1 OR NOT now STREQUAL "${notes}" OR NOT err MATCHES
   "--csv-dir ${WORKDIR}/own: ${WORKDIR}/own/${name}_N0.csv holds something other than a profile CSV of fretwear \\(its first line: 'Lab notes, pad 3'\\): give the run another --csv-dir, or remove ${WORKDIR}/own/${name}_N0.csv first \\(nothing was run\\)")
  message(FATAL_ERROR "a profile name holding notes: status ${rc}\n${err}")
endif()
file(REMOVE "${WORKDIR}/own/${name}_N0.csv")
foreach(round first again)
  execute_process(COMMAND ${CLI} run ${CASE} --csv-dir ${WORKDIR}/own
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "profiles, ${round} run: status ${rc}\n${err}")
  endif()
endforeach()
