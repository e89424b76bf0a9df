# Fortran tests (label fortran): the module against the C API on the same
# case, and errors through ierr.
add_executable(fortran_twin twin.f90)
target_link_libraries(fortran_twin PRIVATE fretwear_fortran)
add_executable(fortran_twin_c twin.c)
target_link_libraries(fortran_twin_c PRIVATE fretwear)
add_test(NAME fortran.twin
  COMMAND ${CMAKE_COMMAND} -DF=$<TARGET_FILE:fortran_twin>
          -DC=$<TARGET_FILE:fortran_twin_c> -P ${CMAKE_CURRENT_SOURCE_DIR}/same_output.cmake)
add_executable(fortran_errors errors.f90)
target_link_libraries(fortran_errors PRIVATE fretwear_fortran)
add_test(NAME fortran.errors COMMAND fortran_errors)
add_executable(fortran_profile profile.f90)
target_link_libraries(fortran_profile PRIVATE fretwear_fortran)
add_test(NAME fortran.profile COMMAND fortran_profile)
set_tests_properties(fortran.twin fortran.errors fortran.profile PROPERTIES LABELS fortran
  ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
add_test(NAME fortran.constants
  COMMAND ${CMAKE_COMMAND} -DHEADER=${PROJECT_SOURCE_DIR}/include/fretwear.h
          -DFORTRAN=${PROJECT_SOURCE_DIR}/fortran/fretwear_c.f90
          -P ${CMAKE_CURRENT_SOURCE_DIR}/constants.cmake)
set_tests_properties(fortran.constants PROPERTIES LABELS fortran)
