# CITATION.cff gives the project's version, and its message names no entry
# the file lacks (preferred-citation).
#   cmake -DCFF=CITATION.cff -DVERSION=x.y.z -P check_citation.cmake
cmake_minimum_required(VERSION 3.25)

file(READ "${CFF}" text)
if(NOT text MATCHES "\nversion: ([^\n]*)\n")
  message(FATAL_ERROR "${CFF} has no version line")
endif()
if(NOT CMAKE_MATCH_1 STREQUAL VERSION)
  message(FATAL_ERROR "${CFF} says version ${CMAKE_MATCH_1}, the project is "
          "${VERSION}: write version: ${VERSION}")
endif()
if(text MATCHES "preferred-citation" AND
   NOT text MATCHES "\npreferred-citation:")
  message(FATAL_ERROR "${CFF} speaks of preferred-citation but has none")
endif()
foreach(key "cff-version: 1.2.0" "\nmessage:" "\ntitle:" "\nauthors:")
  string(FIND "${text}" "${key}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${CFF} lacks '${key}' (required by CFF 1.2)")
  endif()
endforeach()
