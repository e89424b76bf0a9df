# The numbers of docs/paper-reproduction.md (label repro): paper_figures
# --check reruns the paper's four cases and the two extra runs at n = 100 and
# compares every number of the report's table, and every claim's verdict,
# with expected.txt (the n = 200 values; tolerances from the measured
# n = 100 / n = 200 difference, see its header). Regenerate expected.txt
# after a deliberate change of the numerics with
#   paper_figures --write-expected tests/repro/expected.txt
add_test(NAME repro.paper_numbers
  COMMAND paper_figures --check ${CMAKE_CURRENT_SOURCE_DIR}/expected.txt)
set_tests_properties(repro.paper_numbers PROPERTIES LABELS repro
  ENVIRONMENT OPENBLAS_NUM_THREADS=1 TIMEOUT 120)

# The check must be able to fail: the same file with one value moved by
# about three tolerances (the cycles to 1 % of a_inf - a(0), gamma = 0,
# Q_bar = 0.31e-5) must be reported.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/expected.txt FW_REPRO_EXPECTED)
string(REGEX REPLACE "\ng0_q310\\.N1pc +[^ ]+ " "\ng0_q310.N1pc 1.25e+05 "
       FW_REPRO_PERTURBED "${FW_REPRO_EXPECTED}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/perturbed.txt "${FW_REPRO_PERTURBED}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/expected.txt)
add_test(NAME repro.detects_change
  COMMAND paper_figures --check ${CMAKE_CURRENT_BINARY_DIR}/perturbed.txt)
set_tests_properties(repro.detects_change PROPERTIES LABELS repro
  ENVIRONMENT OPENBLAS_NUM_THREADS=1 TIMEOUT 120
  PASS_REGULAR_EXPRESSION "FAIL g0_q310\\.N1pc")
