# The Fortran fretting-fatigue example, built and run under ctest.
add_executable(fortran_ruiz ruiz.f90)
target_link_libraries(fortran_ruiz PRIVATE fretwear_fortran)
if(BUILD_TESTING)
  add_test(NAME fortran.ruiz_example COMMAND fortran_ruiz)
  # the row of N = 1e5, whose maximum sits at c*, marked so
  set_tests_properties(fortran.ruiz_example PROPERTIES LABELS fortran
    ENVIRONMENT "OPENBLAS_NUM_THREADS=1"
    PASS_REGULAR_EXPRESSION " 100000\\.[ 0-9.E+-]*  at c\\*\n")
endif()

# The SWT map of a fatigue code over the load cycle at each report N.
add_executable(fortran_swt_map swt_map.f90)
target_link_libraries(fortran_swt_map PRIVATE fretwear_fortran)
if(BUILD_TESTING)
  add_test(NAME fortran.swt_map_example COMMAND fortran_swt_map)
  # the row of N = 1e6, whose hot spot sits at c*, marked so
  set_tests_properties(fortran.swt_map_example PROPERTIES LABELS fortran
    ENVIRONMENT "OPENBLAS_NUM_THREADS=1"
    PASS_REGULAR_EXPRESSION "1000000\\.[ 0-9.E+-]*  at c\\*\n")
endif()
