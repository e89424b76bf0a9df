# cmake -DLIB=<libfretwear.so> -DOBJDUMP=<objdump> -P no_globals.cmake
# The library has no writable global state: no symbol of its own in .data or
# .bss (read-only tables after relocation live in .data.rel.ro and are fine).
# The toolchain's own (crtstuff) symbols are ignored.
execute_process(COMMAND ${OBJDUMP} -t ${LIB} OUTPUT_VARIABLE table RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "objdump failed on ${LIB}")
endif()
string(REPLACE "\n" ";" lines "${table}")
set(found "")
foreach(line IN LISTS lines)
  if(line MATCHES "[ \t]\\.(data|bss)[ \t]" AND
     NOT line MATCHES "[ \t](completed\\.[0-9]+|__dso_handle|__TMC_END__)$")
    string(APPEND found "${line}\n")
  endif()
endforeach()
if(found)
  message(FATAL_ERROR "writable globals in ${LIB}:\n${found}")
endif()
message(STATUS "no writable globals in ${LIB}")
