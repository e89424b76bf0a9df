# The N axis of `fretwear plot`'s history plot: labels 1e<k> over whole
# decades, at most 6 intervals (N from 1 to 1e12: every 2 decades), so
# that they do not collide. gnuplot is replaced by a script that keeps
# what it is given.
#   cmake -DCLI=... -DHISTORY=h.csv -DFAKE=dir -DWORKDIR=dir
#         -P check_plot_tics.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
execute_process(COMMAND ${CMAKE_COMMAND} -E env
                        "PATH=${FAKE}:$ENV{PATH}"
                        "FRETWEAR_TEST_SCRIPT=${WORKDIR}/script.gp"
                        ${CLI} plot ${HISTORY} --out ${WORKDIR}/p
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "plot: status ${rc}\n${out}\n${err}")
endif()
file(READ "${WORKDIR}/script.gp" script)
foreach(want "set xrange [1e0:1e12]" "set xtics 1e0, 1e2" "set format x '1e%T'")
  string(FIND "${script}" "${want}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the script lacks '${want}':\n${script}")
  endif()
endforeach()
