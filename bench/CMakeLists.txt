# Benchmarks: built with the project, run by hand (not under ctest timing).
add_library(bench_clock STATIC dgesv_clock.c)
target_link_libraries(bench_clock PUBLIC LAPACK::LAPACK)

add_executable(bench_cycle bench_cycle.c)
target_link_libraries(bench_cycle PRIVATE fretwear bench_clock m)
add_executable(bench_fatigue bench_fatigue.c)
target_link_libraries(bench_fatigue PRIVATE fretwear bench_clock m)
add_executable(bench_profile bench_profile.c)
target_link_libraries(bench_profile PRIVATE fretwear m)

# The work-precision benchmark (docs/work-precision.md):
#   cmake --build build --target work_precision_report
# runs it (about 10 minutes) and redraws docs/figures/work_precision.png.
# The smoke run (n = 50, seconds) is a ctest test with label bench.
add_executable(work_precision work_precision.c wp_report.c)
target_link_libraries(work_precision PRIVATE fretwear bench_clock m)

set(WP_DATA ${CMAKE_CURRENT_BINARY_DIR}/wp_data)
set(WP_DOCS ${PROJECT_SOURCE_DIR}/docs)
find_program(GNUPLOT_EXECUTABLE gnuplot)
if(GNUPLOT_EXECUTABLE)
  add_custom_target(work_precision_report
    COMMAND ${CMAKE_COMMAND} -E make_directory ${WP_DOCS}/figures
    COMMAND ${CMAKE_COMMAND} -E env OPENBLAS_NUM_THREADS=1
            $<TARGET_FILE:work_precision> ${WP_DATA}
    COMMAND ${CMAKE_COMMAND} -E copy ${WP_DATA}/work-precision.md
            ${WP_DOCS}/work-precision.md
    COMMAND ${GNUPLOT_EXECUTABLE} -e "data='${WP_DATA}'"
            -e "out='${WP_DOCS}/figures/work_precision.png'"
            ${CMAKE_CURRENT_SOURCE_DIR}/work_precision.gp
    DEPENDS work_precision
    COMMENT "Running the work-precision benchmark (about 10 minutes)"
    VERBATIM)
else()
  add_custom_target(work_precision_report
    COMMAND ${CMAKE_COMMAND} -E echo
            "work_precision_report: gnuplot not found (apt-get install gnuplot-nox)"
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
endif()

if(BUILD_TESTING)
  add_test(NAME bench.work_precision_smoke
           COMMAND ${CMAKE_COMMAND} -E env OPENBLAS_NUM_THREADS=1
                   $<TARGET_FILE:work_precision> --smoke ${WP_DATA}_smoke)
  set_tests_properties(bench.work_precision_smoke PROPERTIES LABELS bench)
endif()

# The integrator's targets (README, "Cost"): bench_advance [nodes] [rtol].
add_executable(bench_advance bench_advance.c)
target_link_libraries(bench_advance PRIVATE fretwear bench_clock m)
