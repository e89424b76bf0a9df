pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

# fw_add_unit_test(<module>): tests/unit/test_<module>.c, one program per
# source module, linked against the internal archive (internal headers too).
function(fw_add_unit_test module)
  add_executable(test_${module} unit/test_${module}.c)
  target_include_directories(test_${module} PRIVATE unit)
  target_link_libraries(test_${module} PRIVATE fretwear_internal PkgConfig::CMOCKA)
  add_test(NAME unit.${module} COMMAND test_${module})
  set_tests_properties(unit.${module} PROPERTIES LABELS unit
    ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
endfunction()

file(GLOB FW_UNIT_TESTS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/unit
     ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.c)
foreach(src IN LISTS FW_UNIT_TESTS)
  string(REGEX REPLACE "^test_(.*)\\.c$" "\\1" module ${src})
  fw_add_unit_test(${module})
endforeach()

add_subdirectory(cli)
add_subdirectory(threads)
add_subdirectory(robust)
add_subdirectory(verify)
if(TARGET fretwear_fortran)
  add_subdirectory(fortran)
endif()
include(CheckLanguage)
check_language(CXX)
if(CMAKE_CXX_COMPILER)
  enable_language(CXX)
  add_subdirectory(cpp)
endif()

# Programs outside the source tree against the installed package.
if(TARGET fretwear_fortran)
  set(FW_CONSUMER_FORTRAN ON)
else()
  set(FW_CONSUMER_FORTRAN OFF)
endif()
add_test(NAME consumers.installed
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
          -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/consumers
          -DFORTRAN=${FW_CONSUMER_FORTRAN}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumers/run.cmake)
set_tests_properties(consumers.installed PROPERTIES LABELS consumers)

# The built library against the recorded ABI (abi/README.md).
find_program(ABIDIFF abidiff)
if(ABIDIFF)
  add_test(NAME abi.baseline
    COMMAND ${ABIDIFF}
            --headers-dir1 ${PROJECT_SOURCE_DIR}/include
            --headers-dir2 ${PROJECT_SOURCE_DIR}/include
            ${PROJECT_SOURCE_DIR}/abi/libfretwear.abi $<TARGET_FILE:fretwear>)
  set_tests_properties(abi.baseline PROPERTIES LABELS abi)
endif()

add_subdirectory(repro)
