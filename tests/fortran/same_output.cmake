# cmake -DF=<fortran program> -DC=<c program> -P same_output.cmake
# Both print the same case in the same format; the texts must be identical
# (the same doubles through both interfaces, to the last bit).
execute_process(COMMAND ${F} OUTPUT_VARIABLE fout RESULT_VARIABLE frc)
execute_process(COMMAND ${C} OUTPUT_VARIABLE cout RESULT_VARIABLE crc)
if(NOT frc EQUAL 0 OR NOT crc EQUAL 0)
  message(FATAL_ERROR "exit status: Fortran ${frc}, C ${crc}")
endif()
if(NOT fout STREQUAL cout)
  message(FATAL_ERROR "outputs differ:\nFortran:\n${fout}\nC:\n${cout}")
endif()
message(STATUS "identical:\n${fout}")
