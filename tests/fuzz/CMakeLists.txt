# libFuzzer targets (clang; configure with -DFRETWEAR_FUZZ=ON, see the "fuzz"
# preset): the INI case-file reader and the parameter setters, with the
# example case files as seed corpus.
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)
add_executable(fuzz_case_file fuzz_case_file.c
               ${PROJECT_SOURCE_DIR}/apps/fretwear/byte_order_mark.c
               ${PROJECT_SOURCE_DIR}/apps/fretwear/case_file.c
               ${PROJECT_SOURCE_DIR}/apps/fretwear/decimal_comma.c
               ${PROJECT_SOURCE_DIR}/apps/fretwear/indented_key.c
               ${PROJECT_SOURCE_DIR}/apps/fretwear/keys.c
               ${PROJECT_SOURCE_DIR}/apps/fretwear/number_format.c
               ${PROJECT_SOURCE_DIR}/apps/fretwear/profile_fix.c
               ${PROJECT_SOURCE_DIR}/apps/fretwear/profile_input.c
               ${PROJECT_SOURCE_DIR}/apps/fretwear/smooth_advice.c
               ${PROJECT_SOURCE_DIR}/apps/fretwear/table_hint.c
               ${PROJECT_SOURCE_DIR}/apps/fretwear/table_length.c
               ${PROJECT_SOURCE_DIR}/apps/fretwear/sort_doubles.c
               ${PROJECT_SOURCE_DIR}/apps/fretwear/table_spike.c
               ${PROJECT_SOURCE_DIR}/apps/fretwear/unit_suffix.c)
target_include_directories(fuzz_case_file PRIVATE ${PROJECT_SOURCE_DIR}/apps/fretwear)
target_compile_definitions(fuzz_case_file PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(fuzz_case_file PRIVATE fretwear PkgConfig::INIH GSL::gsl m)
add_executable(fuzz_params fuzz_params.c)
target_link_libraries(fuzz_params PRIVATE fretwear m)
foreach(t fuzz_case_file fuzz_params)
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
