# The Fortran fretting-fatigue example, built and run under ctest.
add_executable(fortran_ruiz ruiz.f90)
target_link_libraries(fortran_ruiz PRIVATE fretwear_fortran)
if(BUILD_TESTING)
  add_test(NAME fortran.ruiz_example COMMAND fortran_ruiz)
  set_tests_properties(fortran.ruiz_example PROPERTIES LABELS fortran
    ENVIRONMENT "OPENBLAS_NUM_THREADS=1"
    PASS_REGULAR_EXPRESSION "1000000\\.")
endif()
