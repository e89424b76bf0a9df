# Robustness (label extreme): extreme inputs with GSL's aborting default
# error handler in place.
add_executable(test_extreme_inputs test_extreme_inputs.c)
target_link_libraries(test_extreme_inputs PRIVATE fretwear m)
add_test(NAME extreme.inputs COMMAND test_extreme_inputs)
set_tests_properties(extreme.inputs PROPERTIES LABELS extreme TIMEOUT 300
  ENVIRONMENT "OPENBLAS_NUM_THREADS=1")

# The extreme-case matrix: one row per case with what must happen.
add_executable(test_extreme_matrix test_extreme_matrix.c)
target_include_directories(test_extreme_matrix PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
target_link_libraries(test_extreme_matrix PRIVATE fretwear m)
add_test(NAME extreme.matrix COMMAND test_extreme_matrix)
set_tests_properties(extreme.matrix PROPERTIES LABELS extreme TIMEOUT 300
  ENVIRONMENT "OPENBLAS_NUM_THREADS=1")

# CMocka programs of the robustness suite (public API and the shared test
# headers of tests/unit).
foreach(name failed_step bad_input extreme_advance)
  add_executable(test_${name} test_${name}.c)
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
  target_link_libraries(test_${name} PRIVATE fretwear PkgConfig::CMOCKA m)
  add_test(NAME extreme.${name} COMMAND test_${name})
  set_tests_properties(extreme.${name} PROPERTIES LABELS extreme TIMEOUT 120
    ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
endforeach()
