# The fretwear command-line tool: case files (INI, libinih) in; profiles
# and a history (CSV), a summary (JSON, cJSON) and plots (gnuplot, run as
# a program) out; GSL's weighted line fit for the smoothing of measured
# profiles.
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)

add_executable(fretwear_cli main.c byte_order_mark.c case_file.c decimal_comma.c derived.c fatigue_section.c indented_key.c init.c interrupt.c keys.c number_format.c output.c output_clash.c output_foreign.c
  plausibility.c plot.c profile_fix.c profile_input.c profile_set.c profile_staging.c run.c run_outputs.c stress_cmd.c summary.c
  option_nearest.c smooth_advice.c table_hint.c table_length.c table_spike.c table_names.c sort_doubles.c unit_suffix.c)
set_target_properties(fretwear_cli PROPERTIES OUTPUT_NAME fretwear
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# POSIX: sigaction, clock_gettime, isatty, setenv, execv, mkdir, mkstemp, popen, strcasecmp.
target_compile_definitions(fretwear_cli PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(fretwear_cli PRIVATE
  fretwear PkgConfig::INIH PkgConfig::CJSON GSL::gsl m)

install(TARGETS fretwear_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
