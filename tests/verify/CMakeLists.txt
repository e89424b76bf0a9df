# Verification through the public API (label verify): every term, estimate
# and output of the model checked against something computed here
# independently (tests/verify/fw_verify.h), so that the tests hold whatever
# the internals become.
foreach(name third_body physics orders_exits running_in estimates)
  add_executable(test_verify_${name} test_${name}.c)
  target_include_directories(test_verify_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
  target_link_libraries(test_verify_${name} PRIVATE fretwear PkgConfig::CMOCKA m)
  add_test(NAME verify.${name} COMMAND test_verify_${name})
  set_tests_properties(verify.${name} PROPERTIES LABELS verify TIMEOUT 120
    ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
endforeach()

# The estimate / true error table (a measurement of minutes, not a test):
# build/tests/verify/estimate_table [max_n].
add_executable(estimate_table estimate_table.c)
target_link_libraries(estimate_table PRIVATE fretwear m)

# The reference of test_running_in.c (minutes): build/tests/verify/running_in_reference.
add_executable(running_in_reference running_in_reference.c)
target_link_libraries(running_in_reference PRIVATE fretwear m)
