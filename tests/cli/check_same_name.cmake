# Two case files of the same name in different directories. 1. Run into
# one --csv-dir: the second is refused before its run, with the fix, and
# the first one's profiles are kept; the first again replaces its own.
# 2. In one table: the rows are named by the ends of their paths.
#   cmake -DCLI=... -DCASE=case.ini -DWORKDIR=dir -P check_same_name.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}/A" "${WORKDIR}/B")
file(COPY_FILE "${CASE}" "${WORKDIR}/A/case.ini")
file(COPY_FILE "${CASE}" "${WORKDIR}/B/case.ini")

function(run_case dir want_rc)
  execute_process(COMMAND ${CLI} run ${dir}/case.ini --csv-dir shared
                  WORKING_DIRECTORY "${WORKDIR}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL want_rc)
    message(FATAL_ERROR "run ${dir}/case.ini: status ${rc}, expected ${want_rc}\n${err}")
  endif()
  set(err "${err}" PARENT_SCOPE)
endfunction()

run_case(A 0)
file(GLOB a_files RELATIVE "${WORKDIR}/shared" "${WORKDIR}/shared/*")
run_case(B 1)
foreach(want "B/case.ini: shared holds the profiles of another case file of the name case, /"
             "/A/case.ini (as shared/case_source.txt says), which this run would replace: give this case another --csv-dir (or, if that file is this one moved, remove shared/case_source.txt) (nothing was run)")
  string(FIND "${err}" "${want}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "stderr lacks '${want}':\n${err}")
  endif()
endforeach()
file(GLOB after RELATIVE "${WORKDIR}/shared" "${WORKDIR}/shared/*")
if(NOT a_files STREQUAL after)
  message(FATAL_ERROR "shared held ${a_files}, now ${after}")
endif()
run_case(A 0)
if(NOT err MATCHES "in place of the 3 profile files of case an earlier run had left there")
  message(FATAL_ERROR "the rerun of A did not replace its profiles:\n${err}")
endif()

execute_process(COMMAND ${CLI} table A/case.ini B/case.ini
                WORKING_DIRECTORY "${WORKDIR}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "\n\\| A/case \\| [^\n]*\n\\| B/case \\| "
   OR NOT out MATCHES "^\\| case \\| a\\(0\\) \\|")
  message(FATAL_ERROR "table: status ${rc}\n${out}\n${err}")
endif()
