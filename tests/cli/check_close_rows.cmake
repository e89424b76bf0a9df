# `fretwear table REF.ini CASE.ini` and the numbers of CASE's row within
# relative tolerances of REF's: the half-widths (a(0), c*, every a(N),
# a_inf) to A_PPM, the worn areas to W_PPM (parts per million). For the
# same contact given in a form that is not exact (a noisy measured trace).
# The error estimates and the units are not compared.
#   cmake -DCLI=... -DREF=ref.ini -DCASE=case.ini -DA_PPM=1000 -DW_PPM=50000
#         -P check_close_rows.cmake
cmake_minimum_required(VERSION 3.25)

execute_process(COMMAND ${CLI} table ${REF} ${CASE}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit status ${rc}\n${out}\n${err}")
endif()

# A table cell (%#.5g: 0.0023235, 2.0611e-13) as digits D and exponent E,
# the number being D x 10^E.
function(decimal cell digits exponent)
  string(STRIP "${cell}" cell)
  if(NOT cell MATCHES "^([0-9]+)\\.([0-9]*)(e([+-][0-9]+))?$")
    message(FATAL_ERROR "not a number of the table: '${cell}'")
  endif()
  set(e 0)
  if(CMAKE_MATCH_4)
    math(EXPR e "${CMAKE_MATCH_4}")
  endif()
  string(LENGTH "${CMAKE_MATCH_2}" frac)
  string(REGEX REPLACE "^0+([0-9])" "\\1" d "${CMAKE_MATCH_1}${CMAKE_MATCH_2}")
  math(EXPR e "${e} - ${frac}")
  set(${digits} ${d} PARENT_SCOPE)
  set(${exponent} ${e} PARENT_SCOPE)
endfunction()

string(REPLACE "\n" ";" lines "${out}")
foreach(k 0 2 3)
  list(GET lines ${k} line)
  string(REPLACE "|" ";" line "${line}")
  list(APPEND table "${line}")
  if(k EQUAL 0)
    list(LENGTH line n)
  endif()
endforeach()
math(EXPR last "${n} - 5") # the cells before err a, err W and units
foreach(i RANGE 2 ${last})
  math(EXPR ir "${n} + ${i}")
  math(EXPR iv "2 * ${n} + ${i}")
  list(GET table ${i} name)
  list(GET table ${ir} r)
  list(GET table ${iv} v)
  decimal("${r}" dr er)
  decimal("${v}" dv ev)
  # the two on one exponent (theirs differ by one at most here)
  while(er GREATER ev)
    math(EXPR dr "${dr} * 10")
    math(EXPR er "${er} - 1")
  endwhile()
  while(ev GREATER er)
    math(EXPR dv "${dv} * 10")
    math(EXPR ev "${ev} - 1")
  endwhile()
  if(name MATCHES "W")
    set(ppm ${W_PPM})
  else()
    set(ppm ${A_PPM})
  endif()
  math(EXPR diff "${dv} - ${dr}")
  if(diff LESS 0)
    math(EXPR diff "-${diff}")
  endif()
  math(EXPR lhs "${diff} * 1000000")
  math(EXPR rhs "${ppm} * ${dr}")
  if(lhs GREATER rhs)
    message(FATAL_ERROR "${name}:${v} differs from${r} by more than "
                        "${ppm} ppm:\n${out}")
  endif()
endforeach()
