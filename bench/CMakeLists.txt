# Benchmarks: built with the project, run by hand (not under ctest timing).
add_executable(bench_cycle bench_cycle.c)
target_link_libraries(bench_cycle PRIVATE fretwear LAPACK::LAPACK m)
add_executable(bench_profile bench_profile.c)
target_link_libraries(bench_profile PRIVATE fretwear m)
