# `fretwear plot` makes the two PNGs from a run's CSV outputs (named by
# --out, or after their files), making missing directories.
#   cmake -DCLI=... -DCASE=case.ini -DWORKDIR=dir -P check_plot.cmake
cmake_minimum_required(VERSION 3.25)

get_filename_component(name "${CASE}" NAME_WLE)
file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
execute_process(COMMAND ${CLI} run ${CASE} --history ${WORKDIR}/h.csv
                        --csv-dir ${WORKDIR}/csv
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "run: status ${rc}\n${err}")
endif()
execute_process(COMMAND ${CLI} plot ${WORKDIR}/h.csv
                        ${WORKDIR}/csv/${name}_N0.csv
                        ${WORKDIR}/csv/${name}_N1000.csv --out ${WORKDIR}/p
                        --units si
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "plot: status ${rc}\n${out}\n${err}")
endif()
foreach(png p-history.png p-profiles.png)
  if(NOT EXISTS "${WORKDIR}/${png}" OR NOT out MATCHES "${png}")
    message(FATAL_ERROR "plot made no ${png}:\n${out}")
  endif()
  file(READ "${WORKDIR}/${png}" magic LIMIT 4 HEX)
  if(NOT magic STREQUAL "89504e47")
    message(FATAL_ERROR "${png} is not a PNG (${magic})")
  endif()
endforeach()
file(GLOB left "${WORKDIR}/*tmp-*")
if(left)
  message(FATAL_ERROR "temporary files left: ${left}")
endif()
# Without --out, each plot is named after its files (h.csv: h.png; the
# case's profiles: csv/<case>-profiles.png), so two cases do not collide.
execute_process(COMMAND ${CLI} plot ${WORKDIR}/h.csv
                        ${WORKDIR}/csv/${name}_N0.csv
                        ${WORKDIR}/csv/${name}_N1000.csv --units si
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
foreach(png h.png csv/${name}-profiles.png)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${WORKDIR}/${png}")
    message(FATAL_ERROR "plot without --out made no ${png}: status ${rc}\n"
                        "${out}\n${err}")
  endif()
endforeach()
# --out in a directory that does not exist yet: made, as for every output.
execute_process(COMMAND ${CLI} plot ${WORKDIR}/h.csv --out ${WORKDIR}/new/deep/p
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORKDIR}/new/deep/p-history.png")
  message(FATAL_ERROR "plot --out new/deep/p: status ${rc}\n${out}\n${err}")
endif()
# --out x.png: the plots are x-history.png and x-profiles.png (the .png of
# the prefix not doubled).
execute_process(COMMAND ${CLI} plot ${WORKDIR}/h.csv
                        ${WORKDIR}/csv/${name}_N0.csv --out ${WORKDIR}/x.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORKDIR}/x-history.png" OR
   NOT EXISTS "${WORKDIR}/x-profiles.png" OR EXISTS "${WORKDIR}/x.png-history.png")
  message(FATAL_ERROR "plot --out x.png: status ${rc}\n${out}\n${err}")
endif()
# --out h.csv (any extension): h-history.png, not h.csv-history.png.
execute_process(COMMAND ${CLI} plot ${WORKDIR}/h.csv --out ${WORKDIR}/y.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORKDIR}/y-history.png" OR
   EXISTS "${WORKDIR}/y.csv-history.png")
  message(FATAL_ERROR "plot --out y.csv: status ${rc}\n${out}\n${err}")
endif()
