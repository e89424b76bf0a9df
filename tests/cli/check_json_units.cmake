# The JSON's output_units: a unit for every number of the JSON (but the
# inputs, which carry their own), in the case's system.
#   cmake -DCLI=... -DCASE=case.ini -DLENGTH=m -DAREA=m^2 -DSTRESS=Pa
#         -P check_json_units.cmake
cmake_minimum_required(VERSION 3.25)

execute_process(COMMAND ${CLI} run ${CASE} --json -
                RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run: status ${rc}\n${err}")
endif()
# every number (or null: a value that does not exist) of the object at
# path has a unit at upath
function(every_number_has_unit path upath)
  string(JSON n LENGTH "${json}" ${path})
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    string(JSON name MEMBER "${json}" ${path} ${i})
    string(JSON type TYPE "${json}" ${path} ${name})
    if(type STREQUAL "NUMBER" OR type STREQUAL "NULL")
      string(JSON unit ERROR_VARIABLE e GET "${json}" output_units ${upath}
             ${name})
      if(e OR unit STREQUAL "")
        message(FATAL_ERROR "${path} ${name}: no unit in output_units (${e})")
      endif()
    endif()
  endforeach()
endfunction()
every_number_has_unit("" "")
every_number_has_unit("history;0" "history")
every_number_has_unit("derived" "derived")
foreach(check "a0;${LENGTH}" "W_inf;${AREA}" "history;p_max;${STRESS}"
              "history;scar_width;${LENGTH}" "history;N;cycles")
  list(POP_BACK check want)
  string(JSON unit GET "${json}" output_units ${check})
  if(NOT unit STREQUAL want)
    message(FATAL_ERROR "output_units ${check} = '${unit}', expected '${want}'")
  endif()
endforeach()
