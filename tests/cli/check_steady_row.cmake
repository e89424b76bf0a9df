# The entry steady after the last report N: its N (where the run stopped)
# is the end of the block in which the running-in was seen to end, from
# 10 x N_steady (the decade it needs) to 10.5 x (measured 10.05 adaptive,
# 10.12 growing; the end of the ladder's stretch, 1e7, was 17 x).
#   cmake -DCLI=... -DCASE=case.ini [-DGROWING=1] -DWORKDIR=dir
#         -P check_steady_row.cmake
cmake_minimum_required(VERSION 3.25)

set(case ${CASE})
if(GROWING)
  file(READ ${CASE} text)
  string(APPEND text "stepping = growing\n")
  file(WRITE ${WORKDIR}/growing.ini "${text}")
  set(case ${WORKDIR}/growing.ini)
endif()
execute_process(COMMAND ${CLI} run ${case} --json -
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run: status ${rc}\n${err}")
endif()
string(JSON Ns GET "${out}" N_steady)
string(JSON last LENGTH "${out}" history)
math(EXPR last "${last} - 1")
string(JSON state GET "${out}" history ${last} state)
string(JSON N GET "${out}" history ${last} N)
# ratio x 1000 in cmake's integer math, of the whole cycles (N and
# N_steady are about 1e6: the fractions change it by 1e-6)
string(REGEX REPLACE "\\..*" "" N_whole "${N}")
string(REGEX REPLACE "\\..*" "" Ns_whole "${Ns}")
math(EXPR ratio "${N_whole} * 1000 / ${Ns_whole}")
if(NOT state STREQUAL "steady" OR ratio LESS 10000 OR ratio GREATER 10500)
  message(FATAL_ERROR "steady row at N = ${N}, N_steady = ${Ns} "
                      "(ratio ${ratio}/1000), state ${state}")
endif()
