# `fretwear init UNITS` writes a case file that runs as it is.
#   cmake -DCLI=... -DUNITS=si -DWORKDIR=dir -P check_init.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
execute_process(COMMAND ${CLI} init ${UNITS} OUTPUT_FILE ${WORKDIR}/case.ini
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "init ${UNITS}: status ${rc}\n${err}")
endif()
execute_process(COMMAND ${CLI} run ${WORKDIR}/case.ini --json ${WORKDIR}/s.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "\\| case \\| [0-9]")
  message(FATAL_ERROR "the template does not run: status ${rc}\n${out}\n${err}")
endif()
file(READ "${WORKDIR}/s.json" json)
string(JSON units GET "${json}" units)
string(JSON n LENGTH "${json}" history)
if(NOT units STREQUAL UNITS OR NOT n EQUAL 5)
  message(FATAL_ERROR "template: units ${units}, ${n} records (expected 5)")
endif()
