# The gnuplot script of `fretwear plot` (gnuplot replaced by a script that
# keeps what it is given) and its stderr.
#   cmake -DCLI=... -DARGS="a|b" -DFAKE=dir -DWORKDIR=dir
#         [-DSCRIPT_HAS="x|y"] [-DSCRIPT_LACKS="x|y"] [-DSTDERR_HAS="x|y"]
#         -P check_plot_script.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND ${CMAKE_COMMAND} -E env
                        "PATH=${FAKE}:$ENV{PATH}"
                        "FRETWEAR_TEST_SCRIPT=${WORKDIR}/script.gp"
                        ${CLI} plot ${args} --out ${WORKDIR}/p
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "plot: status ${rc}\n${out}\n${err}")
endif()
file(READ "${WORKDIR}/script.gp" script)
foreach(what script err)
  string(TOUPPER "${what}" key)
  if(what STREQUAL "err")
    set(key STDERR)
  endif()
  string(REPLACE "|" ";" wants "${${key}_HAS}")
  foreach(want IN LISTS wants)
    string(FIND "${${what}}" "${want}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${what} lacks '${want}':\n${${what}}")
    endif()
  endforeach()
endforeach()
string(REPLACE "|" ";" unwanted "${SCRIPT_LACKS}")
foreach(item IN LISTS unwanted)
  string(FIND "${script}" "${item}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "script has '${item}':\n${script}")
  endif()
endforeach()
