# The slip zone [c*, a] of every profile CSV has 50 points or more, with
# c* (not at N = infinity, where p_inf is unbounded) and a among them, and
# the scar width is above c* and grows from N = 100 to infinity.
#   cmake -DCLI=... -DCASE=case.ini -DWORKDIR=dir -P check_slip_points.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
file(READ ${CASE} text)
string(REGEX REPLACE "report = [^\n]*" "report = 1e2, inf" text "${text}")
file(WRITE ${WORKDIR}/slip.ini "${text}")
execute_process(COMMAND ${CLI} run ${WORKDIR}/slip.ini --json -
                        --csv-dir ${WORKDIR}/prof
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run: status ${rc}\n${err}")
endif()
string(JSON cs GET "${out}" c_star)
# the JSON has 15 digits, the CSV as many as read back: c* to 11 digits
string(SUBSTRING "${cs}" 0 14 cs_digits)
foreach(k 1 2)
  string(JSON a GET "${out}" history ${k} a)
  string(JSON width GET "${out}" history ${k} scar_width)
  if(k EQUAL 1)
    set(file ${WORKDIR}/prof/slip_N100.csv)
  else()
    set(file ${WORKDIR}/prof/slip_inf.csv)
  endif()
  file(STRINGS ${file} rows)
  set(inside 0)
  set(has_cs 0)
  set(has_a 0)
  foreach(row IN LISTS rows)
    string(REGEX MATCH "^[^,]*" x "${row}")
    if(x STREQUAL "x")
      continue()
    endif()
    string(FIND "${x}" "${cs_digits}" at)
    if(at EQUAL 0)
      set(has_cs 1)
    endif()
    if(x EQUAL a)
      set(has_a 1)
    endif()
    if(x GREATER cs AND NOT x GREATER a)
      math(EXPR inside "${inside} + 1")
    endif()
  endforeach()
  math(EXPR want_cs "2 - ${k}") # c* at N = 100, not at infinity
  if(inside LESS 50 OR NOT has_a OR NOT has_cs EQUAL want_cs)
    message(FATAL_ERROR "${file}: ${inside} points in (c*, a] = "
            "(${cs}, ${a}], c* among them: ${has_cs}, a: ${has_a}")
  endif()
  if(NOT width GREATER cs OR (k EQUAL 2 AND width LESS width_100))
    message(FATAL_ERROR "scar_width ${width} at ${file}: not above c* = "
            "${cs}, or below ${width_100} of N = 100")
  endif()
  set(width_100 ${width})
endforeach()
