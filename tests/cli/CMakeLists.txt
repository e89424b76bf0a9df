# Tests of the fretwear command-line tool (label cli), driven by cmake -P
# scripts: check_run.cmake runs a case and checks its JSON and CSV output,
# expect.cmake checks exit status and messages.
set(CLI $<TARGET_FILE:fretwear_cli>)
set(DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(WORK ${CMAKE_CURRENT_BINARY_DIR})

# cli_run(<case> <units> <sigma ON|OFF> [<mesh ON|OFF>]): a run of
# tests/cli/<case>.ini.
function(cli_run case units sigma)
  set(mesh OFF)
  if(ARGC GREATER 3)
    set(mesh ${ARGV3})
  endif()
  add_test(NAME cli.run.${case}
    COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DCASE=${DIR}/${case}.ini
            -DWORKDIR=${WORK}/run_${case} -DREPORTS=100|1000
            -DUNITS=${units} -DSIGMA=${sigma} -DMESH=${mesh}
            -P ${DIR}/check_run.cmake)
  set_tests_properties(cli.run.${case} PROPERTIES LABELS cli
    ENVIRONMENT OPENBLAS_NUM_THREADS=1)
endfunction()

cli_run(small_g0 dimensionless ON)
cli_run(small_g05 dimensionless ON)
cli_run(small_nomu dimensionless OFF)
cli_run(small_si si ON)
cli_run(small_mesh dimensionless OFF ON)
cli_run(small_growing dimensionless ON)
cli_run(small_table dimensionless ON)
# Without OPENBLAS_NUM_THREADS the CLI sets it and starts itself again.
set_tests_properties(cli.run.small_si PROPERTIES
  ENVIRONMENT "" ENVIRONMENT_MODIFICATION OPENBLAS_NUM_THREADS=unset:)

# cli_expect(<name> <rc> <args> [STDOUT <substrings>] [STDERR <substrings>]
#            [NOT_STDERR <substrings>] [NOT_STDOUT <substrings>]): args
# and substrings are '|'-separated; NOT_STDERR's must not be on stderr,
# NOT_STDOUT's not on stdout.
function(cli_expect name rc args)
  cmake_parse_arguments(X "" "STDOUT;STDERR;NOT_STDERR;NOT_STDOUT" "" ${ARGN})
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} "-DARGS=${args}" -DRC=${rc}
            "-DSTDOUT_HAS=${X_STDOUT}" "-DSTDERR_HAS=${X_STDERR}"
            "-DSTDERR_LACKS=${X_NOT_STDERR}" "-DSTDOUT_LACKS=${X_NOT_STDOUT}"
            -P ${DIR}/expect.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli
    ENVIRONMENT OPENBLAS_NUM_THREADS=1)
endfunction()

# Refused case files: status 1, "fretwear: <file>: <what>" naming the problem.
function(cli_refused case what)
  set(file ${DIR}/refused/${case}.ini)
  cli_expect(refused.${case} 1 "run|${file}" STDERR "fretwear: ${file}: ${what}")
endfunction()

cli_expect(report_none 1 "run|${DIR}/refused/report_none.ini"
  STDERR "report = '': empty or overlong entry (an entry is a cycle count, logspace(FROM, TO, COUNT), steady or inf: report = 1e3, 1e4, 1e5, steady)")
cli_refused(p_in_n_per_mm "line 8: Q_star = 180000 must be < mu P = 300 (Q_star >= mu P is gross slip: no stick zone); Q_star is 600 times mu P: P is in N per metre of contact length, as Q_star (a force in N divided by the contact's length): if P is in N/mm, write P = 600000")
# A smoothing cutoff too short for a table whose x unit slipped: the unit
# fix first, the spacing in the table's unit.
cli_refused(smooth_x_m "for the size of a contact pad, x looks like mm (write x_unit = mm) in [profile], which would explain this: line 20: [profile] smooth = 0.0001: too short for the spacing of the points (0.1 m on average;")
cli_refused(p_force "line 8: Q_star = 180000 must be < mu P = 10000 (Q_star >= mu P is gross slip: no stick zone); Q_star is 18 times mu P: P is in N per metre of contact length, as Q_star (a force in N divided by the contact's length)")
cli_refused(q_gt_p "line 5: Q_bar = 7e-06 must be <= P_bar = 6.31e-06")
cli_refused(missing_kappa "kappa_bar is missing (gamma > 0 needs the third-body compression compliance): add to [case] a line such as kappa_bar = 1.1")
cli_refused(missing_mu_si "mu is missing|: add to [case] a line such as mu = 0.5")
cli_refused(missing_several "nu is missing (Poisson's ratio): add to [case] a line such as nu = 0.3; also Q_star is missing (tangential load amplitude): add to [case] Q_star = 1.8e5; also mu is missing (SI cases need the friction coefficient): add to [case] mu = 0.5; also Kw is missing (wear coefficient): add to [case] Kw = 5.5e-13 (fretwear run --help lists every key)")
cli_refused(missing_and_report "nu is missing (Poisson's ratio): add to [case] a line such as nu = 0.3; also Q_star is missing (tangential load amplitude): add to [case] Q_star = 1.8e5; also [solver] report is missing: add for example report = 1e3, 1e4, 1e5, 1e6 (fretwear run --help lists every key)")
cli_refused(typo_key "line 6: unknown key 'Kw_barr' in [case]")
cli_refused(number "line 4: P_bar = '0.631e-5x': not a number")
cli_refused(nan "line 6: Kw_bar = 'nan': not a finite number")
cli_refused(inf "line 7: d_bar = 'inf': not a finite number")
cli_refused(section "line 10: unknown section [solvr] (the sections are [case], [solver], [profile] and [fatigue])")
cli_expect(refused.section_case 1 "run|${DIR}/refused/section_case.ini"
  STDERR "line 10: unknown section [Solver] (section names are lower case)" NOT_STDERR "section before it")
# A case file whose first section is [Case]: a case file all the same.
cli_expect(refused.section_case_first 1 "run|${DIR}/refused/section_case_first.ini"
  STDERR "line 2: unknown section [Case] (section names are lower case)" NOT_STDERR "section before it")
cli_refused(section_empty "line 14: unknown section [fatigue2]")
cli_refused(report_limit "line 12: report entry 1e16: beyond the largest cycle count, 1e15 (for the end of the running-in write steady, for the asymptotic state inf)")
cli_expect(refused.fatigue_in_run 1 "run|${DIR}/refused/fatigue_key.ini"
  STDERR "fretwear: ${DIR}/refused/fatigue_key.ini: line 18: unknown key 'k_findly' in [fatigue] (did you mean k_findley? its keys: nu, k_findley, k_fs, sigma_y, L)")
cli_refused(outside "line 2: key 'nodes' outside a section, and no [case], [solver], [profile] or [fatigue] section before it: a case file's keys go under [case] and [solver]")
# A profilometer export with sections of its own given as the case file.
cli_refused(export_header "line 2: unknown section [Header] (the sections are [case], [solver], [profile] and [fatigue]), and no [case], [solver], [profile] or [fatigue] section before it: a case file's keys go under [case] and [solver] (fretwear init si > case.ini writes one); a table of points (a profilometer export) is named by [profile] table = FILE in a case file")
cli_refused(units_key "line 9: E is a key of SI cases, and this case is dimensionless: add units = si to [case]")
cli_refused(units "line 3: units = 'imperial'")
cli_refused(profile "line 3: profile = 'hertz'")
cli_refused(report "line 12: report entry 1e2: the list must be ascending")
cli_refused(report_empty "line 12: report = '1e2,, 1e3': empty")
cli_refused(no_report "[solver] report is missing: add for example report = ")
cli_refused(nodes "line 11: nodes = 60.5")
cli_refused(duplicate "line 9: P_bar given twice (first on line 4)")
# A filtered trace that still falls: its f named as the filter's.
cli_refused(smooth_no_monotone "[profile] table = ../small_pad_trace_noisy.txt, line 332: profile table: point 8 has f = 0.007279 um, below f = 0.007494 um of point 7 (f must not decrease from the centre outwards); these f are the filtered ones of smooth, not the file's: monotone = yes in [profile] fits the nearest non-decreasing f after the filter")
# A value written with its unit: the number in the key's SI unit.
cli_refused(value_with_unit "line 7: R = '50 mm': not a number (write the number alone, in m: 50 mm is R = 0.05)")
cli_refused(kw_with_unit "line 11: Kw = '2.75e-4 mm^3/(N m)': not a number (write the number alone, in 1/Pa: a measured k = 2.75e-4 mm^3/(N m) is Kw = 5.5e-13 (Kw = 2e-9 k))")
cli_refused(fatigue_twice "line 19: k_fs given twice (first on line 18)")
cli_refused(syntax "line 9: expected [section] or key = value")
cli_refused(edge_element "the edge element (4.92 of a(0)) is as long as the contact at nodes = 60: raise nodes")
cli_refused(stepping "line 12: stepping = 'fast': expected adaptive or growing")
cli_refused(mesh_error "line 12: mesh_error = 'maybe': expected yes or no")
cli_refused(rtol "line 12: rtol = 0: rtol must be >= 1e-12 and <= 0.5")
cli_refused(dn_ratio "line 13: dN_ratio = -0.1: must be > 0")
cli_refused(bound "line 8: gamma = 1.5: gamma must be >= 0 and < 1")
# Tabulated profiles ([profile]).
cli_refused(table_no_section "line 3: profile = table needs [profile] table = FILE")
cli_refused(table_with_d "line 8: d_bar = 0.002 is set, and so is a general profile")
cli_refused(table_csv "${DIR}/refused/bad_table.csv, line 4: column 2 ('0.5e-6 7') of the line '0.002, 0.5e-6 7': not a number")
cli_refused(table_order "[profile]: profile table: point 3 has x = 0.002 R, not above x = 0.004 R of point 2")
cli_refused(profile_section "line 11: [profile] needs profile = table")
cli_expect(refused.no_file 1 "run|${DIR}/no_such_case.ini"
  STDERR "fretwear: ${DIR}/no_such_case.ini: cannot open")

# Usage errors: status 2 with the usage text.
cli_expect(usage.none 2 "" STDERR "usage: fretwear run")
cli_expect(usage.command 2 "walk" STDERR "unknown command 'walk'")
cli_expect(usage.run_no_file 2 "run" STDERR "run needs a case file")
cli_expect(usage.option 2 "run|${DIR}/small_g0.ini|--jsn|x"
  STDERR "unknown option --jsn")
cli_expect(usage.option_value 2 "run|${DIR}/small_g0.ini|--json"
  STDERR "--json needs a file name")
cli_expect(usage.two_files 2 "run|${DIR}/small_g0.ini|${DIR}/small_g05.ini"
  STDERR "run takes one case file")
cli_expect(usage.table_none 2 "table" STDERR "table needs case files")

cli_expect(version 0 "--version" STDOUT "fretwear ${PROJECT_VERSION} (library ")
add_test(NAME cli.citation
  COMMAND ${CMAKE_COMMAND} -DCFF=${PROJECT_SOURCE_DIR}/CITATION.cff
          -DVERSION=${PROJECT_VERSION} -P ${DIR}/check_citation.cmake)
set_tests_properties(cli.citation PROPERTIES LABELS cli)
cli_expect(help 0 "--help" STDOUT "usage: fretwear run|OPENBLAS_NUM_THREADS")
# p_max is said to be mesh-dependent where it is given.
cli_expect(p_max_note 0 "run|${DIR}/small_nomu.ini|--json|-"
  STDOUT "\"notes\":|the largest nodal pressure: mesh-dependent once the peak at the stick-slip boundary c* forms")
# With inf: the profile of inf does not integrate to the load, and the
# inf entry's errors are of no stepping; said in the notes, only then.
cli_expect(inf_notes 0 "run|${DIR}/small_report.ini|--json|-"
  STDOUT "\"inf_profile\":\t\"the profile CSV of inf samples p_inf at points that leave out x = +-c*, where p_inf is infinite|integrating its p column does not give the load P back|\"inf_errors\":\t\"the history entry of inf is the closed-form state")
cli_expect(inf_notes_only_with_inf 0 "run|${DIR}/small_nomu.ini|--json|-"
  NOT_STDOUT "inf_profile|inf_errors")
cli_expect(p_max_help 0 "run|--help"
  STDOUT "(p_max, the largest nodal pressure, is mesh-dependent")
cli_expect(json_stdout 0 "run|${DIR}/small_nomu.ini|--json|-"
  STDOUT "\"case\":|\"history\":|\"W_removed_inf\":")
cli_expect(table 0 "table|${DIR}/small_g0.ini|${DIR}/small_g05.ini"
  STDOUT "| case | a(0) | c* | a(100) | (1-gamma)W(100) | a(1e3) |\
|| small_g0 | || small_g05 | ")
# An inline table with d on a knot gives the closed form's numbers.
cli_expect(table_profile 0 "table|${DIR}/small_g0.ini|${DIR}/small_table.ini"
  STDOUT "| small_g0 | 0.0050006 | 0.0028710 | 0.0050175 | 1.3062e-11 |\
|| small_table | 0.0050006 | 0.0028710 | 0.0050175 | 1.3062e-11 |")
# A refused case among others: the others are still tabulated, status 1.
cli_expect(table_refused 1
  "table|${DIR}/small_g0.ini|${DIR}/refused/typo_key.ini"
  STDOUT "| small_g0 | " STDERR "unknown key 'Kw_barr'")

# Messages in words (bounds, the unit system's fix, what kind of file).
cli_refused(negative_load "line 7: P = -500000: P must be > 0")
cli_refused(units_missing "line 3: E is a key of SI cases, and this case is dimensionless (units is not given): add units = si to [case]")
cli_refused(dimless_in_si "line 7: P_bar is a key of dimensionless cases, and this case has units = si: give the SI keys")
cli_refused(empty "no [case] or [solver] keys: this is not a fretwear case file (fretwear init si > case.ini writes one)")
cli_refused(binary "not a text file")
# A file saved as UTF-16 (Excel's "Unicode text", a byte-order mark FF FE
# or FE FF): the case file, a profile table, a points file and a CSV to
# plot are refused with the fix.
cli_refused(utf16 "UTF-16 text: save it as UTF-8 (in Excel \"CSV UTF-8\", in a text editor the encoding UTF-8)")
cli_expect(refused.table_utf16 1 "run|${DIR}/refused/table_utf16.ini"
  STDERR "${DIR}/refused/table_utf16.txt: UTF-16 text: save it as UTF-8 (in Excel \"CSV UTF-8\", in a text editor the encoding UTF-8)")
cli_expect(fatigue.points_utf16 1
  "fatigue|${DIR}/small_fatigue.ini|--N|0|--points|${DIR}/points_utf16.csv|--out|-"
  STDERR "fretwear: ${DIR}/points_utf16.csv: UTF-16 text: save it as UTF-8 (in Excel \"CSV UTF-8\", in a text editor the encoding UTF-8)")
cli_expect(plot_utf16 1 "plot|${DIR}/plot/history_utf16.csv"
  STDERR "fretwear: plot: ${DIR}/plot/history_utf16.csv: UTF-16 text: save it as UTF-8 (in Excel \"CSV UTF-8\", in a text editor the encoding UTF-8)")
# Report lists.
cli_refused(report_logspace "line 15: report entry 'logspace(1, 10, 26)': entries 1 and 2 both round to 1 cycles")
cli_refused(report_order "line 15: report entry 1e3: steady and inf come last")
cli_refused(report_word "line 15: report entry 'often': not a number (expected a cycle count, logspace(FROM, TO, COUNT), steady or inf)")
# Profile files: the bad point by its file line, the columns, the units.
cli_refused(table_line "[profile] table = table_line.txt, line 6: profile table: point 4 has x = 0.002 m, not above x = 0.0025 m of point 3")
cli_refused(table_line_mm "[profile] table = table_line.txt, line 6: profile table: point 4 has x = 0.002 mm = 2e-06 m, not above x = 0.0025 mm = 2.5e-06 m of point 3")
# A refused table case speaks of the table: its span, the end of its flat
# centre (no d), and the likely unit of x and of f, each on its own.
cli_expect(refused.table_mm 1 "run|${DIR}/refused/table_mm.ini"
  STDERR "the stretch from the end of the table's flat centre to a(0) is|: raise nodes to 87 or more|the profile table spans x = 0 to 3.2 m and f = 0 to 14.4 m above its centre, flat (f = f(0)) up to x = 2 m|for the size of a contact pad, x looks like mm (write x_unit = mm) and f like um (write f_unit = um) in [profile]")
cli_expect(refused.table_f_unit 1 "run|${DIR}/refused/table_f_unit.ini"
  STDERR "the profile table spans x = 0 to 3.2 mm = 0.0032 m and f = 0 to 14.4 m above its centre, flat (f = f(0)) up to x = 2 mm = 0.002 m|for the size of a contact pad, f looks like um (write f_unit = um) in [profile]")
# Measured traces: refused with the way out named, and with symmetrize or
# monotone the numbers of the closed form (a full trace of the same pad;
# noise on the flat whose isotonic fit is the true f = 0).
cli_refused(table_noisy "[profile] table = ../small_pad_noisy.txt, line 6: profile table: point 3 has f = -0.3 um, below f = 0.3 um of point 2 (f must not decrease from the centre outwards)|a measured trace with noise: filter the trace with smooth = CUTOFF in [profile], the cutoff wavelength in the unit of x, 10 to 30 times the spacing of the points (here 0.1 mm: smooth = 2.5)|, with monotone = yes (which alone makes the noise into steps)")
cli_refused(table_full "[profile] table = ../small_pad_full.txt, lines 5 to 69: f falls from 11.2 um = 1.12e-05 m at x = -3.2 mm = -0.0032 m to -2 um = -2e-06 m at x = -2.1 mm = -0.0021 m and rises again to 17.6 um = 1.76e-05 m at x = 3.2 mm = 0.0032 m: a trace across the whole pad; symmetrize = yes in [profile] folds it about its middle")
cli_refused(table_sym_order "[profile] table = table_line.txt, line 6: point 4 has x = 0.002 m, not above x = 0.0025 m of point 3 (symmetrize = yes needs x increasing, or decreasing, across the trace)")
cli_refused(table_sym_order_mm "[profile] table = table_line_mm.txt, line 6: point 4 has x = 2 mm = 0.002 m, not above x = 2.5 mm = 0.0025 m of point 3 (symmetrize = yes needs x increasing, or decreasing, across the trace)")
# A trace from right to left (x falling throughout) is read in reverse
# order, said in a note; one whose x falls at first and then rises is
# refused at that point; a first point off the centre in the file's unit.
cli_expect(table_reversed_note 0 "table|${DIR}/small_si_reversed.ini"
  STDERR "fretwear: ${DIR}/small_si_reversed.ini: note: [profile] table = ${DIR}/small_pad_reversed.txt: x falls from point to point (a trace from right to left): its points are read in reverse order")
cli_expect(table_no_reversed_note 0 "table|${DIR}/small_si_full.ini"
  NOT_STDERR "note:")
cli_refused(table_fall_order "[profile] table = table_fall.txt, line 6: point 4 has x = 0.0018 m, not below x = 0.0015 m of point 3 (x falls from point 1 to point 2: x must fall from point to point, a trace from right to left, or rise from point to point)")
cli_refused(table_off_centre "[profile] table = table_off_centre.txt, line 2: profile table: point 1 has x = 0.01 mm = 1e-05 m; the table must start at the centre, x = 0 (the profile is symmetric); a trace across the whole pad: symmetrize = yes in [profile] folds it about its middle; a half trace from the pad's centre: its x must be 0 there (subtract the centre's x from every x of the file: there is no key for an offset)")
# A bad point of a trace across the pad makes the folded table fall: the
# refusal names the point as the likelier cause, not monotone (which does
# not remove it).
cli_refused(table_full_spike "[profile] table = table_full_spike.txt, line 49: profile table: point 12 has f = 0 um, below f = 0.5 um of point 11 (f must not decrease from the centre outwards); the likelier cause, a single bad point of the file: [profile] table = table_full_spike.txt, line 48: the point x = 1 mm = 0.001 m, f = 2 um = 2e-06 m stands 0.9 um = 9e-07 m above the median of the points around it (lines 46 to 50)|delete it or make it a comment (# at its start)\n")
cli_refused(table_missing "line 14: [profile] table = no_such_table.txt: cannot open ${DIR}/refused/no_such_table.txt: No such file or directory")
# An empty cell of a tab-separated table (two tabs in a row) is empty, not
# the next column's: in the column read as f, refused at its line; in an
# unused column, the case is the same (cli.table_traces).
cli_expect(refused.table_empty_cell 1 "run|${DIR}/refused/table_empty_cell.ini"
  STDERR "small_pad_empty_cell.txt, line 9: column 2 ('') of the line '0.4<tab><tab>0': empty entry: give that cell a number, or make the line a comment (# at its start)")
add_test(NAME cli.table_traces
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI}
          -DCASES=${DIR}/small_si.ini,${DIR}/small_si_table.ini,${DIR}/small_si_semicolon.ini,${DIR}/small_si_tab_comma.ini,${DIR}/small_si_full.ini,${DIR}/small_si_noisy.ini,${DIR}/small_si_bom.ini,${DIR}/small_si_excel.ini,${DIR}/small_si_micro.ini,${DIR}/small_si_reversed.ini,${DIR}/small_si_empty_cell.ini
          -P ${DIR}/check_same_rows.cmake)
# The same contact as the closed form, an inline table, a profilometer
# export, a full tilted trace, a noisy one, one saved as "CSV UTF-8"
# (byte-order marks, no header), one as Excel saves a CSV (rows of commas
# only below the points), one with x_unit and f_unit in micro signs (µm),
# one traced right to left: each row equal
# to the first
# (cli_expect's substrings could match in another row).
add_test(NAME cli.table_same_inline
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI}
          -DCASES=${DIR}/small_g0.ini,${DIR}/small_table.ini
          -P ${DIR}/check_same_rows.cmake)
set_tests_properties(cli.table_traces cli.table_same_inline PROPERTIES
  LABELS cli ENVIRONMENT OPENBLAS_NUM_THREADS=1)
cli_refused(table_empty "line 14: [profile] table = table_empty.txt: the file has no points")
cli_refused(columns "line 15: columns = '1': expected two different column numbers")
cli_refused(x_unit_dimless "line 12: [profile] x_unit and f_unit need units = si")
# A profilometer export (tabs, three columns, mm and um, a header) gives
# the numbers of the closed form (d is a knot); units and profile words in
# capitals.
cli_expect(table_profilometer 0 "table|${DIR}/small_si.ini|${DIR}/small_si_table.ini"
  STDOUT "| small_si | 0.0023244 | 0.0021789 | 0.0023264 | 2.1419e-13 | 0.0023348 | 2.1767e-12 | 0.0023948 | 5.4396e-11 |\
|| small_si_table | 0.0023244 | 0.0021789 | 0.0023264 | 2.1419e-13 | 0.0023348 | 2.1767e-12 | 0.0023948 | 5.4396e-11 |")
# The table's added columns: the largest error estimates and the units.
cli_expect(table_units 0 "table|${DIR}/small_si.ini|${DIR}/small_g0.ini|${DIR}/small_mesh.ini"
  STDOUT "| a_inf | (1-gamma)W_inf | err a | err (1-gamma)W | units |\
| lengths m, W m^2, err: stepping only, n = 60, not the mesh's error (mesh_error = yes adds it) ||\
| lengths R, W R^2, err: stepping only, n = 60, not the mesh's error (mesh_error = yes adds it) ||\
| lengths R, W R^2, err: stepping + mesh, n = 60 |")
# Warnings also under the table (case and line) and in the JSON, not only
# on stderr; none: no list, an empty array.
cli_expect(table_warnings 0 "table|${DIR}/small_si.ini|${DIR}/slips/R_mm.ini"
  STDOUT "|\n\nwarnings:\n- R_mm: line 5: R = 50 m is above 1 m, more than a fretting contact's radius; if R is in mm, it is R = 0.05 (m)\n"
  STDERR "R_mm.ini: warning: line 5: R = 50 m is above 1 m")
cli_expect(table_no_warnings 0 "table|${DIR}/small_si.ini" NOT_STDOUT "warnings:")
cli_expect(json_warnings 0 "run|${DIR}/slips/R_mm.ini|--json|-"
  STDOUT "\"warnings\":\t[\"line 5: R = 50 m is above 1 m, more than a fretting contact's radius; if R is in mm, it is R = 0.05 (m)\"]")
cli_expect(json_no_warnings 0 "run|${DIR}/small_si.ini|--json|-"
  STDOUT "\"warnings\":\t[]")
# The report list among the inputs, as read (logspace expanded).
cli_expect(json_report 0 "run|${DIR}/small_report.ini|--json|-"
  STDOUT "\"report\":\t{|\"value\":\t[100, 1000, 10000, 100000, \"steady\", \"inf\"],|\"unit\":\t\"cycles\"")
# nodes = auto says the n it chose, on stderr and in the units cell.
cli_expect(nodes_auto_said 0 "table|${DIR}/small_auto.ini"
  STDOUT "err: stepping + mesh, nodes = auto: n = 77 (mesh_tol = 0.01 at N = 1e3) |"
  STDERR "small_auto.ini: nodes = auto chose n = 77 (mesh_tol = 0.01 at N = 1e3)")
# ...and says before the search (one library call) what it does, also
# off a terminal without --progress.
cli_expect(nodes_auto_progress 0 "run|${DIR}/small_auto.ini"
  STDERR "fretwear: ${DIR}/small_auto.ini: nodes = auto: choosing n from mesh_tol = 0.01 at N = 1e3; this runs the case about 2 to 3 times before the run itself (Ctrl-C ends the program at once)...\nfretwear: ${DIR}/small_auto.ini: nodes = auto chose n = 77")
# Help of table and fatigue; the nearest option.
cli_expect(table_help 0 "table|--help"
  STDOUT "usage: fretwear table CASE.ini|err a, err (1-gamma)W|W in m^2 (volume per metre of contact|length, one side: m^3/m)|warnings:")
cli_expect(fatigue_help_units 0 "fatigue|--help"
  STDOUT "swt in Pa (stress x strain), findley in Pa, fatemi_socie a|dimensionless (shear) strain, ruiz (F2 = sigma_xx q s) in Pa^2 m")
cli_expect(usage.option_nearest 2 "run|${DIR}/small_g0.ini|--jsn|x"
  STDERR "unknown option --jsn (did you mean --json?)\nusage: fretwear run CASE.ini"
  NOT_STDERR "fretwear table|fretwear plot")
# An option cut short: the one it begins.
cli_expect(usage.option_prefix 2 "run|x.ini|--hist|h.csv"
  STDERR "unknown option --hist (did you mean --history?)")
cli_expect(usage.plot_option_nearest 2 "plot|x.csv|--ot|p"
  STDERR "unknown option --ot (did you mean --out?)\nusage: fretwear plot FILE.csv"
  NOT_STDERR "fretwear table|fretwear run")
cli_expect(output.proc 1 "run|${DIR}/small_g0.ini|--json|/proc/x.json"
  STDERR "/proc/x.json: the file cannot be written: the directory /proc takes no new files (a system directory such as /proc or /sys) (nothing was run)"
  NOT_STDERR "No such file")
# /sys as /proc, also to root (whom its permissions refuse), and a
# directory to be made in either; where sysfs is mounted (a container may
# have a plain, writable /sys).
if(EXISTS /sys/kernel)
  cli_expect(output.sys 1 "run|${DIR}/small_g0.ini|--json|/sys/x.json"
    STDERR "/sys/x.json: the file cannot be written: the directory /sys takes no new files (a system directory such as /proc or /sys) (nothing was run)"
    NOT_STDERR "permission")
  cli_expect(output.sys_dir 1 "run|${DIR}/small_g0.ini|--csv-dir|/sys/prof"
    STDERR "/sys/prof: cannot make the directory: a system directory such as /proc or /sys takes no new files (nothing was run)")
endif()
cli_expect(output.proc_parent 1 "run|${DIR}/small_g0.ini|--json|/proc/x/y.json"
  STDERR "/proc/x/y.json: cannot make the directory /proc/x: a system directory such as /proc or /sys takes no new files (nothing was run)")
cli_expect(usage.fatigue_option_nearest 2 "fatigue|x.ini|--pionts|p.csv"
  STDERR "fretwear fatigue: unknown option --pionts (did you mean --points?)")
cli_refused(table_comma "${DIR}/refused/table_comma.txt, line 2: column 2 ('000 0') of the line '0,000 0,000': not a number (the numbers seem to have decimal commas, as 3,217: write decimal points, 3.217")
# A tab-separated table with decimal commas (a format read as such): the
# hint is about the cell that is no number, not about decimal points.
cli_expect(refused.table_tab_dash 1 "run|${DIR}/refused/table_tab_dash.ini"
  STDERR "${DIR}/refused/table_tab_dash.txt, line 4: column 2 ('--') of the line '3,200<tab>--': not a number; the file's decimal commas are read as such (3,217 is 3.217): give that cell a number, or make the line a comment (# at its start)"
  NOT_STDERR "decimal points")
# The same cell in a file of decimal points: no word of decimal commas;
# in one of decimal commas, on a line without a comma: that hint.
cli_expect(refused.table_tab_point_dash 1 "run|${DIR}/refused/table_tab_point_dash.ini"
  STDERR "${DIR}/refused/table_tab_point_dash.txt, line 4: column 2 ('--') of the line '0.400<tab>--': not a number: give that cell a number, or make the line a comment (# at its start)\n"
  NOT_STDERR "decimal comma")
cli_expect(refused.table_tab_comma_dash 1 "run|${DIR}/refused/table_tab_comma_dash.ini"
  STDERR "${DIR}/refused/table_tab_comma_dash.txt, line 4: column 1 ('--') of the line '--<tab>0,004': not a number; the file's decimal commas are read as such (3,217 is 3.217)")
# A cell of a decimal point in a file of decimal commas: refused, the
# point may be a thousands separator.
cli_refused(table_mixed "${DIR}/refused/table_mixed.txt, line 13: column 3 ('0.0') of the line '1,0;1;0.0' has a decimal point, and the file's other numbers have decimal commas (line 4: '0,1;1;0'): a point there is ambiguous (in some languages 1.234 is 1234): write 0,0, with a decimal comma as the others")
# Statistics below the data are skipped, as header lines are (the numbers
# of small_si_semicolon.ini), and said in a note; a line that is no point
# between points is refused, with the fix.
cli_expect(table_footer 0 "run|${DIR}/small_si_footer.ini"
  STDOUT "| small_si_footer | 0.0023244 | 0.0021789 | 0.0023264 | 2.1419e-13 |"
  STDERR "fretwear: ${DIR}/small_si_footer.ini: note: [profile] table = ${DIR}/small_pad_footer.txt: lines 38 to 40, after the last point, are no points (the first: 'Statistics'): skipped, as the header lines before the first point are"
  NOT_STDERR "warning")
cli_refused(table_footer_between "${DIR}/refused/table_footer_between.txt, line 20: the line 'Statistics' is no point (it does not start with a number), and points follow it (line 21 is one): make it a comment line (# at its start), or delete it")

# Help, init, progress.
cli_expect(help_commands 0 "--help"
  STDOUT "fretwear init si|dimensionless|fretwear plot FILE.csv|dw/dN = 2 Kw |s| p per cycle|Kw = 2 k|Kw = 2e-9 k with k in mm^3/(N m)|Q_star     SI|[N/m]|(default 200)")
cli_expect(run_help 0 "run|--help"
  STDOUT "--history FILE|--progress|Q_star|[N/m]|Kw |[1/Pa]|(default 200)|logspace(FROM, TO, COUNT)|W in m^2|x_unit|symmetrize|isotonic regression|smooth |ISO 16610-21")
cli_expect(run_help_one_run 0 "run|--help"
  STDOUT "is answered at once and stops the run at the end of its stretch of|a second one stops it at once, keeping\nnone of its files.|are replaced only when this run completes|a case file of the same name from elsewhere is refused.")
cli_expect(init_help 0 "init|--help" STDOUT "usage: fretwear init si|dimensionless")
cli_expect(plot_help 0 "plot|--help" STDOUT "PREFIX-history.png|gives DIR/h.png, DIR/case_N0.csv, ... give DIR/case-profiles.png|--units si|dimensionless|--p-max P|99th percentile|--x-range XMIN:XMAX: the x range of the profile plot|The legend names each profile by its N")
cli_expect(usage.plot_units 2 "plot|--units|imperial" STDERR "--units needs si or dimensionless")
cli_expect(usage.plot_p_max 2 "plot|--p-max|-1" STDERR "--p-max needs a pressure > 0")
cli_expect(usage.init_units 2 "init|imperial" STDERR "init 'imperial': expected si or dimensionless")
cli_expect(usage.history_value 2 "run|${DIR}/small_g0.ini|--history"
  STDERR "--history needs a file name")
# A wrong call of one command: that command's usage, not every one's.
cli_expect(usage.run_two_files 2 "run|a.ini|b.ini"
  STDERR "fretwear: run takes one case file (use `fretwear table` for several)\nusage: fretwear run CASE.ini [--json FILE]"
  NOT_STDERR "fretwear table CASE.ini...")
cli_expect(usage.init_none 2 "init"
  STDERR "fretwear: init needs one unit system: si or dimensionless\nusage: fretwear init si"
  NOT_STDERR "fretwear run CASE.ini")
cli_expect(usage.table_option 2 "table|--json|x"
  STDERR "usage: fretwear table CASE.ini... [--strict]\n"
  NOT_STDERR "fretwear run CASE.ini")
cli_expect(usage.help_strict 0 "--help"
  STDOUT "fretwear stress CASE.ini --N N --points POINTS.csv --out OUT.csv\n             [--instants M] [--progress] [--strict]\n       fretwear fatigue CASE.ini --N N --points POINTS.csv --out OUT.csv\n             [--instants M] [--progress] [--strict]\n")
cli_expect(usage.both_stdout 2 "run|${DIR}/small_g0.ini|--json|-|--history|-"
  STDERR "fretwear: run: --json - and --history -: only one output can go to stdout|give the other a file name|usage: fretwear run CASE.ini"
  NOT_STDERR "fretwear table")
cli_expect(usage.plot_none 2 "plot" STDERR "plot needs CSV files")
cli_expect(plot_not_csv 1 "plot|${DIR}/small_g0.ini"
  STDERR "small_g0.ini: not a fretwear history CSV (--history) or profile CSV (--csv-dir)")
cli_expect(progress 0 "run|${DIR}/small_si.ini|--progress"
  STDERR "fretwear: small_si: N = 3 of 1000, a = |fretwear: small_si: N = 1000 of 1000, a = 0.0023348 m, ")
cli_refused(unit_in_value "line 11: Kw = '5.5e-13 1/Pa': not a number (write the number alone, in 1/Pa; a comment after it starts with ' ;')")
cli_expect(history_stdout 0 "run|${DIR}/small_nomu.ini|--history|-"
  STDOUT "N,a,W,W_removed,p_max,wear_depth,scar_width,a_err,W_err,W_removed_err,p_max_err,err_kind,state|,time,report")

# The README documents every command, every key and every column of the
# CSV files (as the commands write them), each in backquotes.
add_test(NAME cli.readme_documents
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DREADME=${PROJECT_SOURCE_DIR}/README.md
          -DCASE=${DIR}/small_si_fatigue.ini -DPOINTS=${DIR}/cycle_points_si.csv
          -DWORKDIR=${WORK}/readme_documents -P ${DIR}/check_readme.cmake)
set_tests_properties(cli.readme_documents PROPERTIES LABELS cli
  ENVIRONMENT OPENBLAS_NUM_THREADS=1)
foreach(units si dimensionless)
  add_test(NAME cli.init.${units}
    COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DUNITS=${units}
            -DWORKDIR=${WORK}/init_${units} -P ${DIR}/check_init.cmake)
  set_tests_properties(cli.init.${units} PROPERTIES LABELS cli
    ENVIRONMENT OPENBLAS_NUM_THREADS=1)
endforeach()
add_test(NAME cli.outputs
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DCASE=${DIR}/small_report.ini
          -DWORKDIR=${WORK}/outputs -DVERSION=${PROJECT_VERSION}
          -P ${DIR}/check_outputs.cmake)
add_test(NAME cli.no_minus_zero
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DCASE=${DIR}/small_si.ini
          -DWORKDIR=${WORK}/no_minus_zero -P ${DIR}/check_no_minus_zero.cmake)
set_tests_properties(cli.no_minus_zero PROPERTIES LABELS cli
  ENVIRONMENT OPENBLAS_NUM_THREADS=1)
add_test(NAME cli.nothing_lost
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DGOOD=${DIR}/small_g0.ini
          -DREFUSED=${DIR}/refused/edge_element.ini
          -DTABLE_CASE=${DIR}/small_si_table.ini
          -DWORKDIR=${WORK}/nothing_lost -P ${DIR}/check_nothing_lost.cmake)
add_test(NAME cli.foreign_output
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DCASE=${DIR}/small_fatigue.ini
          -DPOINTS=${DIR}/cycle_points.csv
          -DWORKDIR=${WORK}/foreign_output -P ${DIR}/check_foreign_output.cmake)
add_test(NAME cli.same_name
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DCASE=${DIR}/small_g0.ini
          -DWORKDIR=${WORK}/same_name -P ${DIR}/check_same_name.cmake)
add_test(NAME cli.failed_run
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DCASE=${DIR}/refused/table_staircase.ini
          -DWORKDIR=${WORK}/failed_run -P ${DIR}/check_failed_run.cmake)
set_tests_properties(cli.outputs cli.nothing_lost cli.foreign_output cli.same_name cli.failed_run PROPERTIES LABELS cli
  ENVIRONMENT OPENBLAS_NUM_THREADS=1)
find_program(GNUPLOT gnuplot)
if(GNUPLOT)
  add_test(NAME cli.plot
    COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DCASE=${DIR}/small_si.ini
            -DWORKDIR=${WORK}/plot -P ${DIR}/check_plot.cmake)
  add_test(NAME cli.swt_map
    COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DGNUPLOT=${GNUPLOT}
            -DSCRIPT=${PROJECT_SOURCE_DIR}/examples/swt_map.gp
            -DCASE=${DIR}/small_si.ini -DPOINTS=${DIR}/grid_small_si.csv
            -DWORKDIR=${WORK}/swt_map -P ${DIR}/check_swt_map.cmake)
  set_tests_properties(cli.plot cli.swt_map PROPERTIES LABELS cli
    ENVIRONMENT OPENBLAS_NUM_THREADS=1)
endif()
cli_refused(report_twice "line 15: report entry steady: given twice")
cli_refused(report_inf_steady "line 15: report entry steady: after inf; the order is steady, inf (write steady, inf)")
cli_refused(logspace_range "line 15: report entry 'logspace(1e3, 1e2, 3)': needs 1 <= FROM < TO and a whole COUNT from 2 to 10000")
cli_refused(logspace_syntax "line 15: report entry 'logspace(1e2; 1e3)': expected logspace(FROM, TO, COUNT)")
cli_refused(x_unit_word "line 15: x_unit = 'cm': expected m, mm or um")
cli_refused(columns_missing "${DIR}/refused/table_line.txt, line 3: 2 columns, column 3 is needed (columns are separated by commas, semicolons, tabs or blanks)")
cli_expect(usage.plot_out 2 "plot|--out" STDERR "--out needs a prefix")
cli_expect(usage.plot_option 2 "plot|--png" STDERR "unknown option --png")
# fretwear stress: the CSV contract (header, one row per point and instant).
function(cli_cycle name rows header args)
  cmake_parse_arguments(X "CENTER" "" "" ${ARGN})
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} "-DARGS=${args}"
            -DOUT=${WORK}/${name}.csv -DROWS=${rows} "-DHEADER=${header}"
            -DCENTER=${X_CENTER} -P ${DIR}/check_cycle.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli
    ENVIRONMENT OPENBLAS_NUM_THREADS=1)
endfunction()
set(STRESS_HEADER "x,z,branch,Q,sxx,szz,sxz,syy")
cli_cycle(stress.n0 168 ${STRESS_HEADER}
  "stress|${DIR}/small_fatigue.ini|--N|0|--points|${DIR}/cycle_points.csv|--out|${WORK}/stress.n0.csv"
  CENTER)
cli_cycle(stress.worn 40 ${STRESS_HEADER}
  "stress|${DIR}/small_fatigue.ini|--N=300|--points|${DIR}/cycle_points.csv|--out|${WORK}/stress.worn.csv|--instants|5"
  CENTER)
cli_cycle(stress.inf 16 ${STRESS_HEADER}
  "stress|${DIR}/small_fatigue.ini|--N|inf|--points|${DIR}/cycle_points.csv|--out|${WORK}/stress.inf.csv|--instants|2"
  CENTER)
cli_cycle(stress.si 18 ${STRESS_HEADER}
  "stress|${DIR}/small_si.ini|--N|100|--points|${DIR}/cycle_points_si.csv|--out|${WORK}/stress.si.csv|--instants|3"
  CENTER)
cli_expect(stress.no_N 2
  "stress|${DIR}/small_fatigue.ini|--points|${DIR}/cycle_points.csv|--out|${WORK}/x.csv"
  STDERR "--N is needed")
cli_expect(stress.instants 2
  "stress|${DIR}/small_fatigue.ini|--N|0|--points|${DIR}/cycle_points.csv|--out|${WORK}/x.csv|--instants|1"
  STDERR "--instants 1: a whole number from 2 to 100000")
cli_expect(stress.header 1
  "stress|${DIR}/small_fatigue.ini|--N|0|--points|${DIR}/bad_points.csv|--out|${WORK}/x.csv"
  STDERR "line 1: the header must be x,z")
cli_expect(stress.header_words 1
  "stress|${DIR}/small_fatigue.ini|--N|0|--points|${DIR}/bad_points.csv|--out|${WORK}/x.csv"
  STDERR "line 1: the header must be x,z (x and z separated by a comma, a semicolon, blanks or a tab; the column x first; no unit in the header: x and z are in the case's length unit, R)")
# A European CSV (';' and decimal commas) gives the same rows as the
# points with decimal points.
add_test(NAME cli.stress.points_semicolon
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DCMD=stress -DN=0
          -DCASE=${DIR}/small_fatigue.ini
          -DPA=${DIR}/cycle_points_si.csv -DPB=${DIR}/cycle_points_semicolon.csv
          -DWORKDIR=${WORK}/points_semicolon -P ${DIR}/check_same_cases.cmake)
# A points file saved as "CSV UTF-8" (a byte-order mark before its
# header x,z) gives the same rows.
add_test(NAME cli.stress.points_bom
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DCMD=stress -DN=0
          -DCASE=${DIR}/small_fatigue.ini
          -DPA=${DIR}/cycle_points_si.csv -DPB=${DIR}/cycle_points_bom.csv
          -DWORKDIR=${WORK}/points_bom -P ${DIR}/check_same_cases.cmake)
set_tests_properties(cli.stress.points_semicolon cli.stress.points_bom
  PROPERTIES LABELS cli ENVIRONMENT OPENBLAS_NUM_THREADS=1)
cli_expect(refused.table_comma_blank 1 "run|${DIR}/refused/table_comma.ini"
  STDERR "${DIR}/refused/table_comma.txt, line 2: column 2 ('000 0') of the line '0,000 0,000': not a number|or by semicolons or tabs with decimal commas")
# Points within 3 mesh elements of +-c* (where the stresses are singular
# and the mesh does not resolve them): warned of, the CSV's columns
# unchanged.
# The band is 3 elements either side, not the one element at c*: points
# 2e-5 R outside and 5e-5 R inside c* are warned of (the element at c* is
# 1.3e-5 R), points 2e-4 R and 1.5e-4 R away are not.
cli_expect(fatigue.near_cstar_band 0
  "fatigue|${DIR}/small_fatigue.ini|--N|100|--points|${DIR}/cstar_band_points.csv|--out|-"
  STDERR "cstar_band_points.csv: point 1 (x = 0.00400947 R, z = 0 R), point 2 (x = -0.00393947 R, z = 0 R) are within 3 mesh elements"
  NOT_STDERR "point 3|point 4")
cli_expect(fatigue.near_cstar 0
  "fatigue|${DIR}/small_fatigue.ini|--N|100|--points|${DIR}/cstar_points.csv|--out|-"
  STDERR "warning: ${DIR}/cstar_points.csv: point 1 (x = 0.0039895 R, z = 0 R), point 2 (x = -0.00399 R, z = 1e-05 R) are within 3 mesh elements of the stick-slip boundary x = +-c* = +-0.00398947 R at the surface (7.59e-05 R inside it, 0.00011 R outside), where the stresses are singular and the mesh does not resolve them: the values there change with the mesh (more nodes) and are no limit; read them farther from c*, or use the point and line methods ([fatigue] L)\n"
  STDOUT "x,z,swt,swt_angle_deg,findley,findley_angle_deg,fatemi_socie,fatemi_socie_angle_deg,ruiz,swt_point,findley_point,fatemi_socie_point,swt_line,findley_line,fatemi_socie_line\n")
# Before any wear (N = 0) the stresses at c* are bounded: no warning.
cli_expect(fatigue.near_cstar_unworn 0
  "fatigue|${DIR}/small_fatigue.ini|--N|0|--points|${DIR}/cstar_points.csv|--out|-"
  NOT_STDERR "mesh elements of the stick-slip boundary"
  STDOUT "x,z,swt,")
# A line that is no point below the points: refused, with the fix (only a
# profile table skips an instrument's statistics there).
cli_expect(stress.end_line 1
  "stress|${DIR}/small_fatigue.ini|--N|0|--points|${DIR}/end_points.csv|--out|${WORK}/x.csv"
  STDERR "end_points.csv, line 5: the line 'End' is no point (it does not start with a number): make it a comment line (# at its start), or delete it")
cli_expect(stress.negative_z 1
  "stress|${DIR}/small_fatigue.ini|--N|0|--points|${DIR}/neg_points.csv|--out|${WORK}/x.csv"
  STDERR "neg_points.csv, line 3: z = -0.002: the depth z must be >= 0")
# A point line of more columns than the header's x,z is refused, by its
# line (a third column would not be read); empty cells at the end of a
# line (a spreadsheet's "0,0,") are no columns, and lines of commas only
# (",,", as Excel writes below the data) are blank lines.
foreach(cmd stress fatigue)
  cli_expect(${cmd}.extra_column 1
    "${cmd}|${DIR}/small_fatigue.ini|--N|0|--points|${DIR}/extra_column_points.csv|--out|${WORK}/x.csv"
    STDERR "extra_column_points.csv, line 4: 3 columns in the line '0.001,0.0005,3.1e8', where a point has 2 (the columns of the header): remove the others")
endforeach()
cli_expect(fatigue.trailing_comma 0
  "fatigue|${DIR}/small_fatigue.ini|--N|0|--points|${DIR}/trailing_comma_points.csv|--out|-"
  STDOUT "\n0.001,0.0005,")
cli_cycle(stress.blanks 16 ${STRESS_HEADER}
  "stress|${DIR}/small_fatigue.ini|--N|0|--points|${DIR}/cycle_points_blanks.csv|--out|${WORK}/stress.blanks.csv|--instants|2"
  CENTER)
# The points file is read twice (its header, then its points): a pipe or a
# device is refused by name, not read as an empty file.
cli_expect(fatigue.points_device 1
  "fatigue|${DIR}/small_fatigue.ini|--N|0|--points|/dev/null|--out|-"
  STDERR "fretwear: --points /dev/null: --points must be a regular file, not a pipe or a device such as /dev/stdin: write the points to a file and give its name")
add_test(NAME cli.fatigue.points_pipe
  COMMAND sh -c "printf 'x,z\\n0.001,0\\n' | \"$0\" fatigue \"$1\" --N 0 --points /dev/stdin --out - 2>&1"
          ${CLI} ${DIR}/small_fatigue.ini)
set_tests_properties(cli.fatigue.points_pipe PROPERTIES LABELS cli
  ENVIRONMENT OPENBLAS_NUM_THREADS=1
  PASS_REGULAR_EXPRESSION "--points /dev/stdin: --points must be a regular file")
cli_expect(stress.no_points 1
  "stress|${DIR}/small_fatigue.ini|--N|0|--points|${DIR}/no_such_points.csv|--out|${WORK}/x.csv"
  STDERR "no_such_points.csv: cannot open: No such file or directory")
# An output path under an existing file: the level that cannot be made is
# named, before anything is run (a missing directory is made).
cli_expect(stress.out_dir 1
  "stress|${DIR}/small_fatigue.ini|--N|0|--points|${DIR}/cycle_points.csv|--out|${DIR}/small_g0.ini/b/x.csv"
  STDERR "small_g0.ini/b/x.csv: cannot make the directory ${DIR}/small_g0.ini/b: Not a directory (nothing was run)")
cli_expect(json_dir_file 1 "run|${DIR}/small_nomu.ini|--json|${DIR}/small_g0.ini/b/x.json"
  STDERR "small_g0.ini/b/x.json: cannot make the directory ${DIR}/small_g0.ini/b: Not a directory (nothing was run)")
add_test(NAME cli.new_dirs
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DCASE=${DIR}/small_si.ini
          -DPOINTS=${DIR}/cycle_points_si.csv -DWORKDIR=${WORK}/new_dirs
          -DREFUSED=${DIR}/refused/typo_key.ini
          -P ${DIR}/check_new_dirs.cmake)
set_tests_properties(cli.new_dirs PROPERTIES LABELS cli
  ENVIRONMENT OPENBLAS_NUM_THREADS=1)
cli_expect(stress.N_limit 2
  "stress|${DIR}/small_fatigue.ini|--N|1e20|--points|${DIR}/cycle_points.csv|--out|${WORK}/x.csv"
  STDERR "--N 1e20: at most 1e15 cycles")
cli_expect(stress.no_nu 1
  "stress|${DIR}/small_g0.ini|--N|0|--points|${DIR}/cycle_points.csv|--out|${WORK}/x.csv"
  STDERR "[fatigue] nu is missing|Poisson's ratio: add to [fatigue] a line such as nu = 0.3")

# fretwear fatigue: one row per point, the columns of the contract.
set(FATIGUE_HEADER "x,z,swt,swt_angle_deg,findley,findley_angle_deg,fatemi_socie,fatemi_socie_angle_deg")
cli_cycle(fatigue.worn 4 ${FATIGUE_HEADER}
  "fatigue|${DIR}/small_fatigue.ini|--N|300|--points|${DIR}/cycle_points.csv|--out|${WORK}/fatigue.worn.csv")
cli_cycle(fatigue.si 3 ${FATIGUE_HEADER}
  "fatigue|${DIR}/small_si_fatigue.ini|--N|100|--points|${DIR}/cycle_points_si.csv|--out|${WORK}/fatigue.si.csv")
# Only the criteria whose constants are given: SWT needs none; the
# columns of the others stay, empty; the rest as with every constant.
cli_cycle(fatigue.swt_only 3 ${FATIGUE_HEADER}
  "fatigue|${DIR}/small_si.ini|--N|100|--points|${DIR}/cycle_points_si.csv|--out|${WORK}/fatigue.swt_only.csv")
add_test(NAME cli.fatigue.subset
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DFULL=${DIR}/small_si_fatigue.ini
          -DPART=${DIR}/small_si_findley.ini
          -DPOINTS=${DIR}/cycle_points_si.csv -DWORKDIR=${WORK}/fatigue_subset
          -DSAME=0,1,2,3,4,5,8,9,10,12,13 -DEMPTY=6,7,11,14
          -P ${DIR}/check_fatigue_subset.cmake)
set_tests_properties(cli.fatigue.subset PROPERTIES LABELS cli
  ENVIRONMENT OPENBLAS_NUM_THREADS=1)
cli_expect(fatigue.swt_empty 0
  "fatigue|${DIR}/small_si.ini|--N|0|--points|${DIR}/cycle_points_si.csv|--out|-"
  STDOUT "\n0,0,0,0,,,,,0\n")
cli_expect(fatigue.sigma_y_mpa 0
  "fatigue|${DIR}/small_si_mpa.ini|--N|0|--points|${DIR}/cycle_points_si.csv|--out|${WORK}/fatigue.mpa.csv"
  STDERR "warning: line 21: [fatigue] sigma_y = 800 Pa is below 100000 Pa: in an SI case sigma_y is in Pa (800 MPa is sigma_y = 8e8)")
cli_expect(fatigue.half_fs 1
  "fatigue|${DIR}/refused/fatigue_half.ini|--N|0|--points|${DIR}/cycle_points_si.csv|--out|${WORK}/x.csv"
  STDERR "line 20: [fatigue] k_fs = 0.5 is given without sigma_y (Fatemi-Socie needs both")
cli_expect(fatigue.key 1
  "fatigue|${DIR}/refused/fatigue_key.ini|--N|0|--points|${DIR}/cycle_points.csv|--out|${WORK}/x.csv"
  STDERR "unknown key 'k_findly' in [fatigue]")

# Help of the fatigue commands.
cli_expect(help_stress 0 "stress|--help"
  STDOUT "usage: fretwear stress CASE.ini|x,z,branch,Q,sxx,szz,sxz,syy|tension positive")
cli_expect(help_fatigue 0 "fatigue|--help"
  STDOUT "usage: fretwear fatigue CASE.ini|k_findley (Findley), k_fs and sigma_y (Fatemi-Socie|its cells are|swt_angle_deg")
# stress and fatigue refuse a table case in the table's words too.
cli_expect(stress.table_hint 1
  "stress|${DIR}/refused/table_mm.ini|--N|0|--points|${DIR}/cycle_points_si.csv|--out|${WORK}/x.csv"
  STDERR "for the size of a contact pad, x looks like mm (write x_unit = mm) and f like um (write f_unit = um) in [profile]")

# Messages in the keys of the user's unit system: an SI case's third body
# is named by kt (Pa), not by the dimensionless kt_bar (which is named
# only as the way out: a dimensionless case with kt_bar = 0).
cli_expect(fatigue.third_body_si 1
  "fatigue|${DIR}/small_si_third_body.ini|--N|0|--points|${DIR}/cycle_points_si.csv|--out|${WORK}/x.csv"
  STDERR "line 14: kt = 3.18e+11 Pa with gamma = 0.5 (line 12): stress and fatigue cannot be computed with a third body that yields in shear. kt is the debris layer's shear modulus (Pa)" NOT_STDERR "superposition|kt_bar is")

# Every message about a key of the file names its line: the checks across
# keys (Q_star against mu P), the mesh's (nodes), those of [fatigue]; a
# value the library writes at full precision is written as in the file.
cli_refused(q_star_mu_p "line 8: Q_star = 300000 must be < mu P = 300000 (Q_star >= mu P is gross slip: no stick zone)")
cli_refused(nu_written "line 4: nu = 0.6: nu must be > -1 and < 0.5")
cli_refused(q_ratio_tiny "line 5: Q*/(mu P) = 1.58e-05 is below 1e-04: the asymptotic state loses its accuracy there")
# A decimal comma: the fix in the message, for every numeric key.
cli_refused(decimal_comma "line 5: R = '0,05': not a number (write 0.05: the decimal separator is a point)")
cli_expect(fatigue.decimal_comma 1
  "fatigue|${DIR}/refused/fatigue_comma.ini|--N|0|--points|${DIR}/cycle_points_si.csv|--out|${WORK}/x.csv"
  STDERR "line 19: [fatigue] L = '1,5e-4': not a finite number (write 1.5e-4: the decimal separator is a point)")
cli_refused(mu_bound "line 9: mu = 2000: mu must be > 0 and <= 1000")
cli_expect(run_help_mu 0 "run|--help" STDOUT "friction coefficient, > 0 and <= 1000")
cli_refused(nodes_mesh "line 16: nodes = 16 is too few for this case: the slip zone is 0.0626 of a(0) wide, the rounded edge a(0) - d 0.14 of a(0): raise nodes to 17 or more")
# nodes = auto: n chosen for mesh_tol at the last report N (77 for 1 % at
# N = 1e3), with the mesh error in every estimate; its refusals.
cli_expect(nodes_auto 0 "run|${DIR}/small_auto.ini|--json|-"
  STDOUT "\"mesh_tol\":|\"error_kind\":|\"total\"|\"nodes\":|77,")
cli_expect(stress.nodes_auto_progress 0
  "stress|${DIR}/small_auto_fatigue.ini|--N|100|--points|${DIR}/cycle_points.csv|--out|${WORK}/stress.auto.csv|--instants|2"
  STDERR "fretwear: ${DIR}/small_auto_fatigue.ini: nodes = auto: choosing n from mesh_tol = 0.01 at N = 100; this runs the case about 2 to 3 times before the run itself (Ctrl-C ends the program at once)...")
cli_refused(mesh_tol_alone "line 12: mesh_tol is the tolerance of nodes = auto: add nodes = auto, or leave mesh_tol out")
cli_refused(auto_steady "line 11: nodes = auto chooses the mesh at the last report N")
cli_refused(mesh_tol_range "line 12: mesh_tol = 2: must be < 1")
foreach(key L sigma_y k_findley)
  cli_expect(fatigue.line_${key} 1
    "fatigue|${DIR}/refused/fatigue_${key}.ini|--N|0|--points|${DIR}/cycle_points_si.csv|--out|${WORK}/x.csv"
    STDERR "fretwear: ${DIR}/refused/fatigue_${key}.ini: line 19: [fatigue] ${key} = ")
  # run and table check [fatigue] as fatigue does, before the run
  cli_expect(run.fatigue_${key} 1 "run|${DIR}/refused/fatigue_${key}.ini"
    STDERR "fretwear: ${DIR}/refused/fatigue_${key}.ini: line 19: [fatigue] ${key} = "
    NOT_STDOUT "case")
endforeach()
cli_expect(run.fatigue_nu 1 "run|${DIR}/refused/fatigue_nu.ini"
  STDERR "line 18: [fatigue] nu = 0.7: nu must be > -1 and < 0.5 (Poisson's ratio)")
cli_expect(fatigue.nu_bound 1
  "fatigue|${DIR}/refused/fatigue_nu.ini|--N|1e3|--points|${DIR}/cycle_points.csv|--out|${WORK}/x.csv"
  STDERR "line 18: [fatigue] nu = 0.7: nu must be > -1 and < 0.5 (Poisson's ratio)")
cli_expect(run.fatigue_half 1 "run|${DIR}/refused/fatigue_half.ini"
  STDERR "fretwear: ${DIR}/refused/fatigue_half.ini: line 20: [fatigue] k_fs = 0.5 is given without sigma_y (Fatemi-Socie needs both; leave both out for SWT and Findley only)")
cli_expect(table.fatigue_half 1 "table|${DIR}/refused/fatigue_half.ini|${DIR}/small_g0.ini"
  STDOUT "| small_g0 | "
  STDERR "fretwear: ${DIR}/refused/fatigue_half.ini: line 20: [fatigue] k_fs = 0.5 is given without sigma_y")
cli_expect(stress.fatigue_half 1
  "stress|${DIR}/refused/fatigue_half.ini|--N|0|--points|${DIR}/cycle_points_si.csv|--out|${WORK}/x.csv"
  STDERR "line 20: [fatigue] k_fs = 0.5 is given without sigma_y")
# A binary file as the profile table: not a text file, not "no points".
cli_refused(table_binary "${DIR}/refused/table_binary.png: not a text file (a table of points is text")
# steady reached by the last report N: one row, state steady.
add_test(NAME cli.steady_once
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DCASE=${DIR}/small_steady_once.ini
          -DN=1000000 -P ${DIR}/check_steady_once.cmake)
set_tests_properties(cli.steady_once PROPERTIES LABELS cli
  ENVIRONMENT OPENBLAS_NUM_THREADS=1)
# The JSON says the unit of every output number, in both unit systems
# (nodes = auto adds mesh_tol).
foreach(case_units "small_si|m|m^2|Pa" "small_auto|R|R^2|pi E*/2")
  string(REPLACE "|" ";" cu "${case_units}")
  list(GET cu 0 case)
  list(GET cu 1 length)
  list(GET cu 2 area)
  list(GET cu 3 stress)
  add_test(NAME cli.json_units.${case}
    COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DCASE=${DIR}/${case}.ini
            -DLENGTH=${length} -DAREA=${area} "-DSTRESS=${stress}"
            -P ${DIR}/check_json_units.cmake)
  set_tests_properties(cli.json_units.${case} PROPERTIES LABELS cli
    ENVIRONMENT OPENBLAS_NUM_THREADS=1)
endforeach()
# Every table cell 5 significant digits and no point left after them
# (N_steady = 21765, not 21765.).
cli_expect(table.N_steady_digits 0 "run|${DIR}/small_si_fast_wear.ini"
  STDOUT " 21765 " NOT_STDOUT "21765.")
# steady after the last report N: at about 10 x N_steady, both steppings.
foreach(growing 0 1)
  add_test(NAME cli.steady_row.${growing}
    COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DCASE=${DIR}/small_steady_after.ini
            -DGROWING=${growing} -DWORKDIR=${WORK}
            -P ${DIR}/check_steady_row.cmake)
  set_tests_properties(cli.steady_row.${growing} PROPERTIES LABELS cli
    ENVIRONMENT OPENBLAS_NUM_THREADS=1)
endforeach()
# Measured traces: a full one without symmetrize is told so (also with
# monotone = yes, which alone would flatten its falling half).
cli_refused(table_full0 "[profile] table = ../small_pad_full0.txt, lines 5 to 69: f falls from 11.2 um = 1.12e-05 m at x = 0 mm = 0 m to -2 um = -2e-06 m at x = 1.1 mm = 0.0011 m and rises again to 17.6 um = 1.76e-05 m at x = 6.4 mm = 0.0064 m: a trace across the whole pad; symmetrize = yes in [profile] folds it about its middle")
cli_refused(table_full0_monotone "[profile] table = ../small_pad_full0.txt, lines 5 to 69: f falls from|symmetrize = yes in [profile] folds it about its middle (monotone = yes alone would flatten its falling half)")
# A noisy trace: without smooth the isotonic fit is a staircase the
# stepping gives up on, and the message names the cause and the key...
cli_refused(table_staircase "the stepping could not go on beyond N = |monotone = yes made the noise of the trace into steps (up to 0.1085 um = 1.085e-07 m), which the stepping cannot follow: filter the trace with smooth = 0.25 in [profile] (the cutoff wavelength in the unit of x: at least 10 times the spacing of the points, 0.1 mm, to filter their noise, and at most 3 times the slip zone's width a(0) - c*, 0.472 mm, not to change the contact)|the table's most suspicious point is at |, line 13: x = -3.12 mm, f = 12.6735 um, 0.235 um above the mean of its two neighbours (an outlier of a trace can stop the stepping: check that point)|m above its centre\n")
# ...and proposes a cutoff within both rules: at least 10 times the
# spacing of the points, at most 3 times the slip zone's width (a thinner
# slip zone caps it: smooth = 0.2, which draws no warning); or, where the
# slip zone is too thin for the spacing, says that none is and what to do;
# before a(0) is known, both rules in words.
# The longest run-failure message, every hint in full to its end.
cli_refused(table_staircase_long "the stepping could not go on beyond N = |filter the trace with smooth = 120 in [profile]|the profile table spans x = 0 to 2000 um = 0.002 m and f = 0 to 25.03 um = 2.503e-05 m above its centre\n")
cli_expect(refused.table_staircase_capped 1 "run|${DIR}/refused/table_staircase_capped.ini"
  STDERR "which the stepping cannot follow: filter the trace with smooth = 0.2 in [profile] (the cutoff wavelength in the unit of x: at least 10 times the spacing of the points, 0.1 mm, to filter their noise, and at most 3 times the slip zone's width a(0) - c*, 0.2 mm, not to change the contact)")
cli_expect(slip.smooth_proposed 0 "run|${DIR}/slips/smooth_proposed.ini"
  NOT_STDERR "warning")
cli_expect(refused.table_staircase_coarse 1 "run|${DIR}/refused/table_staircase_coarse.ini"
  STDERR "which the stepping cannot follow: no cutoff is both at least 10 times the spacing of the points (0.1 mm), to filter their noise, and at most 3 times the slip zone's width a(0) - c* (0.0859 mm), not to change the contact: give a finer trace (points at most 0.0085 mm apart), or smooth the trace in the profilometer's software and give it without smooth")
cli_expect(refused.table_staircase_initial 1 "run|${DIR}/refused/table_staircase_initial.ini"
  STDERR "which the contact solution at N = 0 cannot follow: filter the trace with smooth = CUTOFF in [profile], the cutoff wavelength in the unit of x, 10 to 30 times the spacing of the points (here 0.01 mm: smooth = 0.25) and at most 3 times the slip zone's width a(0) - c* (a wider cutoff is warned of once a(0) is known)")
# A table that ends short is said to, with units, and no unit is blamed.
cli_expect(refused.table_short 1 "run|${DIR}/refused/table_short.ini"
  STDERR "fretwear: ${DIR}/refused/table_short.ini: the table may be truncated, or only a part of the trace: it ends at x = 0.025 mm = 2.5e-05 m from its centre, and the case needs x up to 28.66 mm = 0.02866 m (1.05 a_inf; a_inf = 27.3 mm = 0.0273 m, the contact's final half-width estimated from the table as given, continued past its end with its last slope): give the trace over the whole contact and beyond; the profile table spans"
  NOT_STDERR "looks like|ends at x = 2.5e-05,")
# ...and one that the contact widens little past: 2 a_inf - a(0) < 1.05 a_inf.
cli_expect(refused.table_short_thin 1 "run|${DIR}/refused/table_short_thin.ini"
  STDERR "table_short_thin.ini: the table may be truncated, or only a part of the trace: it ends at x = 2.4 mm = 0.0024 m from its centre, and the case needs x up to 2.465 mm = 0.002465 m (1.03 a_inf, that is 2 a_inf - a(0), below 1.05 a_inf when the contact widens little; a_inf = 2.394 mm = 0.002394 m, the contact's final half-width estimated from the table as given, continued past its end with its last slope): give the trace over the whole contact and beyond"
  NOT_STDERR "the profile table ends at")
cli_refused(smooth_short "line 18: [profile] smooth = 0.015: too short for the spacing of the points (0.01 mm on average; each point needs 2 others within the cutoff)")
# ...and with smooth = 0.25 (mm) the trace gives the pad's contact: a(N)
# within 1e-3 and W(N) within 5e-2 of the closed form (measured at n = 60:
# 6.9e-4 (c*) and 3.7e-2 (W(100)); the noise itself, 0.05 um on a rise of
# 1 um at a(0), is what is left; unfiltered, at n = 60, W(1e4) is 56 % off,
# and with smooth = 0.8 the filter's own error makes W 26 % too large).
add_test(NAME cli.table_smooth
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DREF=${DIR}/small_si.ini
          -DCASE=${DIR}/small_si_smooth.ini -DA_PPM=1000 -DW_PPM=50000
          -P ${DIR}/check_close_rows.cmake)
set_tests_properties(cli.table_smooth PROPERTIES LABELS cli
  ENVIRONMENT OPENBLAS_NUM_THREADS=1)
# Unit slips: a warning on stderr with the value in the unit it looks like
# (the run goes on), and the unit of P named when the mesh cannot resolve
# a very narrow contact.
function(cli_slip name rc what)
  set(file ${DIR}/slips/${name}.ini)
  cli_expect(slip.${name} ${rc} "run|${file}" STDERR "fretwear: ${file}: ${what}")
endfunction()
cli_slip(R_mm 0 "warning: line 5: R = 50 m is above 1 m, more than a fretting contact's radius; if R is in mm, it is R = 0.05 (m)")
cli_slip(Q_Nmm_runs 0 "warning: line 9: Q*/(mu P) = 0.00063 is tiny: a thin slip zone that hardly wears; if Q_star is in N/mm, it is Q_star = 100000 (N per metre of contact length, like P = 200000 N/m)")
# d = 2 meant as mm: warned of, and named first in the mesh's refusal
# (not P: the contact is wide, not narrow).
cli_expect(slip.d_mm 1 "run|${DIR}/slips/d_mm.ini"
  STDERR "warning: line 6: d = 2 m is above 0.1 m, more than any contact pad's flat half-width (the contact would be 4 m wide); if d is in mm, it is d = 0.002 (m)|d_mm.ini: line 6: d looks like mm given as m (the warning above), which would explain this: line 16: nodes = 60 is too few for this case"
  NOT_STDERR "unit of P")
# d = 0.5 meant as mm: warned of; the mesh resolves its rounded edge at the
# given nodes = 60, so it runs.
cli_expect(slip.d_half_mm 0 "run|${DIR}/slips/d_half_mm.ini"
  STDERR "warning: line 6: d = 0.5 m is above 0.1 m, more than any contact pad's flat half-width (the contact would be 1 m wide); if d is in mm, it is d = 0.0005 (m)"
  NOT_STDERR "unit of P")
# d = 0.5 meant as mm, and a stepping that gives up: d named first, and no
# name of the C API in the message.
cli_expect(slip.d_mm_stepping 1 "run|${DIR}/slips/d_mm_stepping.ini"
  STDERR "d_mm_stepping.ini: line 7: d looks like mm given as m (the warning above), which would explain this: the stepping could not go on beyond N = 0 (the blocks of cycles it needed became too short); in the library's words: 31 blocks in a row rejected at N = 0"
  NOT_STDERR "fw_|FW_")
# Q_star in N/mm with P in N/m: the thin slip zone and the unit of Q_star,
# before the advice on nodes.
cli_slip(Q_Nmm 1 "Q*/(mu P) = 0.0006 is tiny, a thin slip zone: check the unit of Q_star (line 8), N per metre of contact length like P: Q_star = 180 N/m (180 N/mm would be Q_star = 180000), which would explain this: line 16: nodes = 60 is too few for this case: ")
cli_slip(R_small 0 "warning: line 5: R = 5e-05 m is below 0.1 mm, the smallest radius of a contact pad (R is in m: 5 mm is R = 0.005)")
cli_slip(E_GPa 1 "warning: line 3: E = 210 Pa is below 1e8 Pa, the modulus of soft polymers (E is in Pa, 1e8 to 1.2e12 Pa from soft polymers to diamond: 210 GPa is E = 2.1e+11, 210 MPa is E = 2.1e+08)")
# E = 71.7e6: only the kPa reading gives a modulus, as a number in Pa.
cli_expect(slip.E_kPa 0 "run|${DIR}/slips/E_kPa.ini"
  STDERR "E_kPa.ini: warning: line 3: E = 7.17e+07 Pa is below 1e8 Pa, the modulus of soft polymers (E is in Pa, 1e8 to 1.2e12 Pa from soft polymers to diamond: 7.17e+07 kPa is E = 7.17e+10)"
  NOT_STDERR "e+07e|MPa is E|GPa is E")
# No reading gives a modulus: no fix offered, the refusal names the units.
cli_expect(slip.E_none 1 "run|${DIR}/slips/E_none.ini"
  STDERR "E_none.ini: warning: line 3: E = 0.001 Pa is below 1e8 Pa, the modulus of soft polymers (E is in Pa, 1e8 to 1.2e12 Pa from soft polymers to diamond)|E = 0.001 Pa (line 3) give P_bar = 2 P / (pi R E*) = 1.39038e+10 (E* = E / (2 (1 - nu^2))), and it must be > 0 and <= 1: check their units"
  NOT_STDERR "looks like")
cli_slip(Kw_k 0 "warning: line 10: Kw = 1e-05 1/Pa is above the wear coefficients of metals, ceramics and polymers (1e-20 to 1e-10 1/Pa); Kw = 2 k, k the specific wear rate in m^3/(N m) = 1/Pa, and k in mm^3/(N m) is Kw = 2e-9 k: if 1e-05 is k in mm^3/(N m), it is Kw = 2e-14")
# The refusals they cause speak of the SI keys, the fix first.
cli_expect(slip.E_GPa_refusal 1 "run|${DIR}/slips/E_GPa.ini"
  STDERR "E_GPa.ini: line 3: E = 210 Pa looks like GPa or MPa (the warning above): E is in Pa: 210 GPa is E = 2.1e+11, 210 MPa is E = 2.1e+08. The values P = 600000 N/m (line 7), R = 0.05 m (line 5), E = 210 Pa (line 3) give P_bar = 2 P / (pi R E*) = 66208.5, and it must be > 0 and <= 1"
  NOT_STDERR "SI values give")
cli_expect(slip.Kw_k_refusal 1 "run|${DIR}/slips/Kw_k_refused.ini"
  STDERR "Kw_k_refused.ini: line 11: Kw = 3e-05 1/Pa looks like a specific wear rate k in mm^3/(N m) (the warning above): Kw = 2 k with k in m^3/(N m) = 1/Pa; if 3e-05 is k in mm^3/(N m), it is Kw = 6e-14. The values Kw = 3e-05 1/Pa (line 11), mu = 0.5 (line 10), E = 2.1e+11 Pa (line 4) give Kw_bar = pi mu E* Kw / 2 = "
  NOT_STDERR "SI values give")
cli_slip(Kw_small 0 "warning: line 10: Kw = 1e-22 1/Pa is below the wear coefficients")
cli_slip(P_large 0 "warning: line 5: the contact reaches a(0) - d = 0.0181946 m over the rounded edge, more than 0.3 R = 0.015 m")
cli_slip(a_wide 0 "warning: line 7: the contact half-width a(0) = 0.105046 m is above 0.1 m, wider than any contact pad: check the units of R (m) and of P (N per metre of contact length, P = 1e+08 N/m)")
cli_slip(a_wide_d 0 "warning: line 7: the contact half-width a(0) = 0.119518 m is above 0.1 m, wider than any contact pad: check the units of R (m) and d (m; if d = 0.1 is in mm, it is d = 0.0001) and of P (N per metre of contact length, P = 1e+08 N/m)")
# P and Q_star in N/mm on a flat pad: a(0) is about d, the mean pressure
# 1.4e-6 E; warned of before the run, a refusal with --strict.
cli_slip(P_Nmm_flat 0 "warning: line 8: the mean contact pressure P/(2 a(0)) = 9.98e+04 Pa (a(0) = 0.00100223 m) is below 1e-5 E = 7.17e+05 Pa, a light load for its contact: P and Q_star are in N per metre of contact length (P = 200 N/m); if they are in N/mm, multiply them by 1000: P = 200000, Q_star = 70000 (line 9); if they are forces in N on a pad of length t along the contact, divide them by t in m (P = 200 N on t = 0.01 m is P = 20000 N/m)")
cli_expect(slip.P_Nmm_flat_strict 1 "run|--strict|${DIR}/slips/P_Nmm_flat.ini"
  STDERR "P_Nmm_flat.ini: warning: line 8: the mean contact pressure P/(2 a(0)) = 9.98e+04 Pa|--strict: the warning above is a refusal: fix the value it names, or run without --strict to accept it (nothing was run)")
# P and Q_star in N/mm: their units first, then the advice on nodes.
cli_slip(P_Nmm 1 "P = 600 N/m (line 7) is a light load for its contact (a mean pressure of about 1.5e+05 Pa): check the unit of P, N per metre of contact length (600 N/mm would be P = 600000), and of Q_star (line 8): 180 N/mm would be Q_star = 180000, which would explain this: line 16: nodes = 20 is too few for this case: ")
# The R that looks like mm is named, not P.
cli_expect(slip.d_mm_not_P 1 "run|${DIR}/slips/d_mm.ini" NOT_STDERR "unit of P")
cli_expect(slip.table_mm 1 "run|${DIR}/refused/table_mm.ini"
  STDERR "warning: line 14: [profile] the table spans x = 0 to 3.2 m and f = 0 to 14.4 m above its centre: for the size of a contact pad, x looks like mm (write x_unit = mm) and f like um (write f_unit = um) in [profile]"
  NOT_STDERR "unit of P")
# One bad point in a table file: warned of before the run, with its line,
# its values and how far off it is; with --strict a refusal.
# A spike far above the noise of a fine measured trace, if well within the
# rise (0.13 of it): warned of; the same trace without it is not.
cli_expect(slip.table_trace_spike 0 "run|${DIR}/slips/table_trace_spike.ini"
  STDERR "table_trace_spike.txt, line 254: the point x = 2.5 mm = 0.0025 m, f = 4.5 um = 4.5e-06 m stands 1.894 um = 1.894e-06 m above the median|0.131 times the table's rise without it|474 times the trace's noise (0.004 um = 4e-09 m: 9 of 10 of its points stand off less)")
cli_expect(slip.table_trace_clean 0 "run|${DIR}/slips/table_trace_clean.ini"
  NOT_STDERR "warning")
cli_slip(table_spike 0 "warning: line 15: [profile] table = ${DIR}/slips/table_spike.txt, line 14: the point x = 1 mm = 0.001 m, f = 20 um = 2e-05 m stands 20 um = 2e-05 m above the median of the points around it (lines 12 to 16), f = 0 um = 0 m: 1.39 times the table's rise without it (14.4 um = 1.44e-05 m, from its lowest f to its highest). A single bad point changes the contact and the wear, and smooth and monotone do not remove it: check that line of the file, and if it is no measurement, delete it or make it a comment (# at its start)")
cli_expect(slip.table_spike_strict 1 "run|--strict|${DIR}/slips/table_spike.ini"
  STDERR "table_spike.txt, line 14: the point x = 1 mm|--strict: the warning above is a refusal")
# Conservative: no hint on the shipped examples nor on the SI test cases.
cli_expect(slip.none 0
  "table|${PROJECT_SOURCE_DIR}/examples/si_steel.ini|${PROJECT_SOURCE_DIR}/examples/pad_measured.ini|${PROJECT_SOURCE_DIR}/examples/fatigue_punch_si.ini|${PROJECT_SOURCE_DIR}/examples/fatigue_hertz_si.ini|${DIR}/small_si.ini|${DIR}/small_si_table.ini|${DIR}/small_si_full.ini|${DIR}/small_si_noisy.ini|${DIR}/small_si_smooth.ini"
  STDOUT "| si_steel |" NOT_STDERR "warning")
# The gnuplot script `fretwear plot` writes (gnuplot replaced by a script
# that keeps what it is given) contains each of SCRIPT; stderr each of
# STDERR (check_plot_script.cmake).
function(cli_plot_script name args)
  cmake_parse_arguments(X "" "SCRIPT;NOT_SCRIPT;STDERR" "" ${ARGN})
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DFAKE=${DIR}/fake_gnuplot
            "-DARGS=${args}" -DWORKDIR=${WORK}/${name}
            "-DSCRIPT_HAS=${X_SCRIPT}" "-DSCRIPT_LACKS=${X_NOT_SCRIPT}"
            "-DSTDERR_HAS=${X_STDERR}"
            -P ${DIR}/check_plot_script.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()
# The history plot's N axis: labels 1e<k> over whole decades, at most 6
# intervals (N from 1 to 1e12: every 2 decades), so they do not collide.
cli_plot_script(plot_tics "${DIR}/history_wide.csv"
  SCRIPT "set xrange [1e0:1e12]|set xtics 1e0, 1e2|set format x '1e%T'")
# stress and fatigue show run's progress line (here forced off a terminal).
cli_expect(fatigue.progress 0
  "fatigue|${DIR}/small_si_fatigue.ini|--N|1000|--points|${DIR}/cycle_points_si.csv|--out|${WORK}/fatigue.progress.csv|--progress"
  STDERR "fretwear: small_si_fatigue: N = 3 of 1000, a = |fretwear: small_si_fatigue: N = 1000 of 1000, a = 0.0023348 m, ")
cli_expect(stress.progress 0
  "stress|${DIR}/small_fatigue.ini|--N|300|--points|${DIR}/cycle_points.csv|--out|${WORK}/stress.progress.csv|--instants|2|--progress"
  STDERR "fretwear: small_fatigue: N = 3 of 300, a = |fretwear: small_fatigue: N = 300 of 300, a = ")
cli_expect(help_fatigue_progress 0 "fatigue|--help" STDOUT "[--progress]|--progress shows it also off a terminal|about 15 times the time")
# A report entry the run cannot reach names the line of report.
cli_refused(steady_not_reached "line 16: report entry steady: the running-in had not ended by N = 1e15")

# A first hour with the README: what a newcomer hit.
# The outputs the README quotes for its first case, against a fresh run.
add_test(NAME cli.readme_first_case
  COMMAND sh ${DIR}/check_readme_first_case.sh ${CLI}
          ${PROJECT_SOURCE_DIR}/README.md ${WORK}/readme_first_case)
set_tests_properties(cli.readme_first_case PROPERTIES LABELS cli
  ENVIRONMENT OPENBLAS_NUM_THREADS=1)
# Kw = 0: nothing wears, so the limit is the unworn state: a_inf = a(0),
# W_inf = 0 in the table and the JSON; inf (run) and --N inf (stress,
# fatigue) are refused with the way out.
cli_expect(no_wear.table 0 "run|${DIR}/small_kw0.ini"
  STDOUT "| small_kw0 | 0.0023244 | 0.0021789 || 0.0023244 | 0 | 0 | 0 | lengths m"
  NOT_STDOUT "0.0000|e+00")
cli_expect(no_wear.json 0 "run|${DIR}/small_kw0.ini|--json|-"
  STDOUT "\"W_inf\":\t0,|\"W_removed_inf\":\t0,")
cli_refused(kw0_inf "line 15: report entry inf: Kw = 0, nothing wears: the state at every N, also as N -> infinity, is the unworn one of N = 0 (a_inf = a(0), W_inf = 0); leave inf out of report")
cli_expect(no_wear.stress_inf 1
  "stress|${DIR}/small_kw0.ini|--N|inf|--points|${DIR}/cycle_points_si.csv|--out|${WORK}/x.csv"
  STDERR "--N inf: Kw = 0, nothing wears: |give --N 0")
# Unit slips found by the contact a run makes, by [fatigue] L and by the
# fatigue points; the smoothing cutoff against the slip zone.
cli_slip(P_Nmm_hertz 0 "warning: line 8: the contact half-width a(0) = 1.81946e-05 m (18.2 um) is below 100 um, narrower than fretting tests make (0.1 to 2 mm): P and Q_star are in N per metre of contact length; if they are in N/mm, multiply them by 1000: P = 600000, Q_star = 180000 (line 9); if they are forces in N on a pad of length t along the contact, divide them by t in m (P = 600 N on t = 0.01 m is P = 60000 N/m)")
cli_slip(P_force_al 0 "warning: line 9: the contact half-width a(0) = 5.62566e-05 m (56.3 um) is below 100 um, narrower than fretting tests make (0.1 to 2 mm): P and Q_star are in N per metre of contact length;")
cli_slip(P_Nmm_ti 0 "warning: line 9: the contact half-width a(0) = 2.3")
cli_expect(slip.P_Nmm_ti_fix 0 "run|${DIR}/slips/P_Nmm_ti.ini"
  STDERR "multiply them by 1000: P = 543000, Q_star = 120000 (line 10)")
cli_slip(coarse_mesh 0 "warning: line 16: nodes = 30 is a coarse mesh: W(N) may be several % off (against nodes = 400: 8 to 11 % at 20 to 30 nodes, 3 to 5 % at 50, 1 to 2 % at 80), and the err columns hold the stepping's error only: add mesh_error = yes to [solver] to see the mesh's, or choose nodes = auto (or 200, the default)")
cli_expect(slip.coarse_mesh_estimated 0 "run|${DIR}/slips/coarse_mesh_estimated.ini"
  NOT_STDERR "coarse mesh")
cli_slip(P_huge 0 "warning: line 7: the mean contact pressure P/(2 a(0)) = ")
cli_expect(slip.P_huge_words 0 "run|${DIR}/slips/P_huge.ini"
  STDERR "Pa is above E/20 = 1.05e+10 Pa, more than an elastic contact carries: check the unit of P (N per metre of contact length, P = 6e+09 N/m) and of E (Pa, line 3)")
cli_slip(smooth_wide 0 "warning: line 19: [profile] smooth = 0.8 mm is 4.8 times the slip zone's width a(0) - c* = 0.168 mm = 0.000168 m: a cutoff that wide changes the contact (on si_steel.ini's pad, 5.5 times it made W(1e6) 26 % too large, 1.7 times 1.7 %); give a shorter cutoff, at most smooth = 0.5 (3 times the slip zone's width) and as short as the noise of the trace allows\n")
cli_slip(smooth_coarse 0 "warning: line 19: [profile] smooth = 0.2 mm is 6.8 times the slip zone's width a(0) - c* = 0.0292 mm = 2.92e-05 m: a cutoff that wide changes the contact (on si_steel.ini's pad, 5.5 times it made W(1e6) 26 % too large, 1.7 times 1.7 %); no cutoff is both at least 10 times the spacing of the points (0.1 mm), to filter their noise, and at most 3 times the slip zone's width a(0) - c* (0.0877 mm), not to change the contact: give a finer trace (points at most 0.0087 mm apart), or smooth the trace in the profilometer's software and give it without smooth\n")
cli_slip(third_body_g0 0 "warning: line 12: kappa and kt are given with gamma = 0 (line 11): ignored, the third body's moduli act only with gamma > 0")
cli_expect(slip.fatigue_L_mm 0
  "fatigue|${DIR}/slips/fatigue_L_mm.ini|--N|0|--points|${DIR}/cycle_points_si.csv|--out|${WORK}/fatigue.L_mm.csv|--instants|2"
  STDERR "warning: line 19: [fatigue] L = 0.1 m is 43 times the contact half-width a(0) = 0.00232 m: a critical distance is a fraction of the contact; if L is in mm, it is L = 0.0001 (m)")
cli_expect(slip.far_points 0
  "stress|${DIR}/small_si.ini|--N|0|--points|${DIR}/far_points.csv|--out|${WORK}/stress.far.csv|--instants|2"
  STDERR "warning: ${DIR}/far_points.csv: every point is farther than 10 a(0) from the contact (the nearest 0.5 m, a(0) = 0.00232 m): points far from the contact: check their unit (x and z in m")
# ...never on the examples' fatigue grids.
cli_expect(slip.none_fatigue 0
  "fatigue|${PROJECT_SOURCE_DIR}/examples/fatigue_hertz_si.ini|--N|0|--points|${PROJECT_SOURCE_DIR}/examples/fatigue_grid_hertz.csv|--out|${WORK}/fatigue.none.csv|--instants|2"
  NOT_STDERR "warning")
# --csv-dir makes every level of a new path (as mkdir -p), and names the
# level it cannot make.
cli_expect(csv_dir_deep 0 "run|${DIR}/small_nomu.ini|--csv-dir|${WORK}/csv_deep/a/b/c"
  STDOUT "| small_nomu |")
cli_expect(csv_dir_deep_file 1 "run|${DIR}/small_nomu.ini|--csv-dir|${DIR}/small_g0.ini/b/c"
  STDERR "small_g0.ini/b/c: cannot make the directory ${DIR}/small_g0.ini/b: Not a directory (nothing was run)")
# --csv-dir naming an existing file.
cli_expect(csv_dir_file 1 "run|${DIR}/small_g0.ini|--csv-dir|${DIR}/small_g0.ini"
  STDERR "small_g0.ini: not a directory, an existing file (--csv-dir needs a directory: a new name makes one) (nothing was run)"
  NOT_STDERR "Permission denied")
# Profile tables: f constant (the wrong column), the unit fix first.
cli_refused(table_constant "[profile] table = ../small_pad_um.txt: profile table: f is constant (1e-06): a flat punch with sharp edges has no bounded contact; f does not vary: check columns in [profile] (column 2 of the file was read as f)")
cli_expect(refused.table_f_unit_first 1 "run|${DIR}/refused/table_f_unit.ini"
  STDERR "table_f_unit.ini: for the size of a contact pad, f looks like um (write f_unit = um) in [profile], which would explain this: line 22: nodes = 60 is too few for this case")
# Key typos: the nearest key, case, comments after any value.
cli_refused(typo_near "line 8: unknown key 'Qstar' in [case] (did you mean Q_star?)")
cli_refused(key_case "line 9: unknown key 'Mu' in [case] (keys are case-sensitive: did you mean mu?)")
cli_refused(comment_hash "line 4: nu = '0.3 # comment': not a number (a comment after a value starts with ' ;', a blank and a semicolon: write the value alone)")
cli_refused(comment_semicolon "line 4: nu = '0.3;comment': not a number (a comment after a value starts with ' ;', a blank and a semicolon: write the value alone)")
cli_refused(comment_word "line 17: scheme = 'bdf2 # the default': expected bdf2 or trapezoid (a comment after a value starts with ' ;', a blank and a semicolon: write the value alone)")
cli_expect(fatigue.comment 1
  "fatigue|${DIR}/refused/comment_fatigue.ini|--N|0|--points|${DIR}/cycle_points_si.csv|--out|${WORK}/x.csv"
  STDERR "line 19: [fatigue] L = '1e-4 # m': not a finite number (a comment after a value starts with ' ;', a blank and a semicolon: write the value alone)")
# stress and fatigue: --N a whole number; fatigue --instants.
foreach(cmd stress fatigue)
  cli_expect(${cmd}.N_whole 2
    "${cmd}|${DIR}/small_fatigue.ini|--N|2.5|--points|${DIR}/cycle_points.csv|--out|${WORK}/x.csv"
    STDERR "--N 2.5: must be a whole number of cycles >= 0 (or inf, the asymptotic state)")
endforeach()
cli_cycle(fatigue.instants 4 ${FATIGUE_HEADER}
  "fatigue|${DIR}/small_fatigue.ini|--N|300|--points|${DIR}/cycle_points.csv|--out|${WORK}/fatigue.instants.csv|--instants|3")
cli_expect(fatigue.instants_bad 2
  "fatigue|${DIR}/small_fatigue.ini|--N|0|--points|${DIR}/cycle_points.csv|--out|${WORK}/x.csv|--instants|1"
  STDERR "--instants 1: a whole number from 2 to 100000")
# The third-body refusal names what can be computed, and that works.
cli_expect(fatigue.third_body_way_out 1
  "fatigue|${DIR}/small_si_third_body.ini|--N|0|--points|${DIR}/cycle_points_si.csv|--out|${WORK}/x.csv"
  STDERR "Give instead gamma = 0, or|--N inf is computed with the third body as given|the case in dimensionless keys with kt_bar = 0 (an SI case cannot say rigid: kt must be a number > 0 Pa")
# The same in a dimensionless case's keys: kt_bar, a compliance.
# Refused before the run to N, so with no warning of points near c* first.
cli_expect(fatigue.third_body_before_run 1
  "fatigue|${DIR}/small_g05_fatigue.ini|--N|100|--points|${DIR}/cstar_points.csv|--out|${WORK}/x.csv"
  STDERR "stress and fatigue cannot be computed with a third body that yields in shear" NOT_STDERR "mesh elements of the stick-slip boundary|warning")
cli_expect(fatigue.third_body_dimensionless 1
  "fatigue|${DIR}/small_g05_fatigue.ini|--N|0|--points|${DIR}/cycle_points.csv|--out|${WORK}/x.csv"
  STDERR "line 11: kt_bar = 0.57 with gamma = 0.5 (line 9): stress and fatigue cannot be computed|kt_bar is the debris layer's shear compliance, pi E*/(2 k_t)|Give instead kt_bar = 0 (a layer rigid in shear) or gamma = 0" NOT_STDERR "superposition")
cli_cycle(stress.rigid_layer 16 ${STRESS_HEADER}
  "stress|${DIR}/small_g05_rigid.ini|--N|100|--points|${DIR}/cycle_points.csv|--out|${WORK}/stress.rigid_layer.csv|--instants|2")
# Help: [fatigue] keys in run --help, --progress and --instants in the usage.
# The CLI's default scheme (bdf2) is not the library's (trapezoid): said
# where the key is listed.
cli_expect(run_help_scheme 0 "run|--help"
  STDOUT "trapezoid (the paper's rule, rings for long blocks; the default of the C, C++ and Fortran library, which thus differs from the CLI's) (default bdf2)")
cli_expect(run_help_fatigue 0 "run|--help" STDOUT "[fatigue]|k_findley|sigma_y|critical distance")
# A profile data file given as the case file.
cli_expect(refused.data_file 1 "run|${PROJECT_SOURCE_DIR}/examples/pad_measured.csv"
  STDERR "no [section] or key = value before it: this is not a fretwear case file")
# The plot: a(0), a_inf and (1-gamma)W_inf as reference lines, named at
# the left, clear of the points near the upper lines at the right; the key
# below the plots; a --p-max far above the pressures.
cli_plot_script(plot_references "${DIR}/history_inf.csv|${DIR}/profile_small.csv|--p-max|1e12"
  SCRIPT "set label 'a(0)' at graph 0.97, first 0.0023244751497085206 right offset 0,0.8|set label 'a_inf' at graph 0.03, first 0.0023947924089467044 left offset 0,-0.8|set label '(1-gamma)W_inf' at graph 0.03, first 5.439557162155823e-11 left offset 0,-0.8|, 0.0023244751497085206 with lines dt 2|set key outside below|title 'fretwear ${PROJECT_VERSION}: history_inf'|title 'fretwear ${PROJECT_VERSION}: profile_small'"
  NOT_SCRIPT "peaks above cut off"
  STDERR "warning: --p-max 1e+12 is 3.46e+03 times the largest pressure of the files plotted, 2.88836e+08")
# The history of an interrupted run is marked as partial in the title;
# without a_inf the a(0) label sits above its line at the left (a(N) grows
# from it), away from the tick labels of the bottom right.
cli_plot_script(plot_partial "${DIR}/plot/history_interrupted.csv"
  SCRIPT "title 'fretwear ${PROJECT_VERSION}: history_interrupted (partial: the run was interrupted after N = 100)'|set label 'a(0)' at graph 0.97, first 0.0023246784388467347 right offset 0,0.8")
# The pressure axis cut below the peaks says so; the x labels unrotated,
# at most 4 intervals between the labels inside the range (x from -0.00279
# to 0.00279 m: every 0.001 m, -0.002 to 0.002).
cli_plot_script(plot_cut "${DIR}/plot/pad_peak_N1000000.csv"
  SCRIPT "peaks above cut off|set xtics 0.001\n" NOT_SCRIPT "rotate")
# A contact under a millimetre (x from -0.41 to 0.41 mm): every 0.2 mm, not
# 0.5 mm, which left the label 0 alone.
cli_plot_script(plot_small_contact "${DIR}/plot/hertz_small_N0.csv|--units|si"
  SCRIPT "set xtics 0.2\n")
# A contact that hardly grows (a from 0.00125 to 0.0012509): labels of 6
# significant digits, which differ; the legend by N, in distinct colours;
# --x-range.
cli_plot_script(plot_narrow_a "${DIR}/plot/history_narrow.csv|--units|si"
  SCRIPT "set format y '%.6g'|set ylabel '(1-gamma)W(N), one side [um^2]'|using (finite($1)):($2*1000)|using (finite($1)):($4*1e+12)|set ylabel 'a(N), contact half-width [mm]'")
# SI profiles in mm, MPa and um; the x range fits the contact (1.2 a(N));
# the N = 0 curve dashed and drawn last, on top of the later ones.
cli_plot_script(plot_si_profiles "${DIR}/plot/pad_N0.csv|${DIR}/plot/pad_N1000000.csv|--units|si"
  SCRIPT "set xrange [-2.789051674:2.789051674]|set xlabel 'x [mm]'|set ylabel 'p, contact pressure [MPa]|set ylabel 'w, wear depth [um]|using ($1*1000):($2*1e-06) with lines lw 2 lc rgb '#D55E00' title 'N = 1e6', '|pad_N0.csv' skip 1 using ($1*1000):($2*1e-06) with lines lw 2 dt 2 lc rgb '#0072B2' title 'N = 0'\n|title 'fretwear ${PROJECT_VERSION}: pad'"
  NOT_SCRIPT "set xrange [-3.48")
# The profile plot has the shear q and the slip s too: p and q above, s
# and w below, each in its unit (SI: q in MPa, s in um; dimensionless: the
# profile CSV's scaling), the shear axis cut as the pressure's.
cli_plot_script(plot_q_s_si "${DIR}/plot/pad_N0.csv|${DIR}/plot/pad_N1000000.csv|--units|si"
  SCRIPT "set multiplot layout 2,2|set ylabel 'q, shear traction at Q = Q* [MPa]|using ($1*1000):($3*1e-06) with lines|set ylabel 's, slip amplitude [um]'|using ($1*1000):($4*1e+06) with lines|set key off\nset yrange|set key on\nset autoscale y\nset ylabel 's, slip")
cli_plot_script(plot_q_s_dimensionless "${DIR}/profile_small.csv|--units|dimensionless"
  SCRIPT "set ylabel 'q, shear traction at Q = Q* [q/(pi mu E*/2)]|set ylabel 's, slip amplitude [s/(mu R)]'|using ($1*1):($3*1) with lines|using ($1*1):($4*1) with lines")
# A history CSV saved again by a spreadsheet (a byte-order mark before
# its header) is still told by its header.
cli_plot_script(plot_bom "${DIR}/plot/history_bom.csv"
  SCRIPT "set ylabel 'a(N), contact half-width|title 'fretwear ${PROJECT_VERSION}: history_bom'")
cli_plot_script(plot_legend "${DIR}/plot/pad_N0.csv|${DIR}/plot/pad_N1000000.csv|${DIR}/plot/pad_inf.csv|--x-range|0.0015:0.0025"
  SCRIPT "set xrange [0.0015:0.0025]|lc rgb '#0072B2' title 'N = 0'|title 'N = 1e6'|title 'N = inf'")
# The steady state's file named as that (its N is not in the file name).
cli_plot_script(plot_legend_steady "${DIR}/plot/pad_N0.csv|${DIR}/plot/pad_steady.csv"
  SCRIPT "title 'N = 0'|title 'steady state'")
# Every N of a legend in one format: 1000 as 1e3, as 1e6.
cli_plot_script(plot_legend_format "${DIR}/plot/pad_N1000.csv|${DIR}/plot/pad_N1000000.csv"
  SCRIPT "title 'N = 1e3'|title 'N = 1e6'")
cli_plot_script(plot_legend_cases "${DIR}/plot/pad_N0.csv|${DIR}/profile_small.csv"
  SCRIPT "title 'pad, N = 0'|title 'profile_small.csv'")
# --x-range outside the files' x (mm given for m): refused, before gnuplot
# runs, with the files' x range and the unit of --x-range.
cli_expect(plot_x_range_outside 1 "plot|${DIR}/plot/pad_N0.csv|--x-range|0.3:0.6|--units|si|--out|${WORK}/x_range_outside"
  STDERR "fretwear: plot: --x-range 0.3:0.6: no data lies in that range: the files' x is from -0.00348671 to 0.00326324 m; --x-range is in m, the unit of the files, not in mm as the axis (for 0.3 to 0.6 mm write --x-range 0.0003:0.0006)"
  NOT_STDERR "gnuplot")
cli_expect(plot_x_range_outside_dimless 1 "plot|${DIR}/profile_small.csv|--x-range|3:4|--units|dimensionless|--out|${WORK}/x_range_outside"
  STDERR "no data lies in that range: the files' x is from |R; --x-range is in R, the unit of the files")
# --p-max far below the pressures (MPa given for Pa): a warning with the
# value in Pa.
cli_plot_script(plot_p_max_below "${DIR}/plot/pad_N0.csv|--p-max|500|--units|si"
  STDERR "warning: --p-max 500 is 1.84e-06 times the 99th percentile of the pressures of the files plotted, 2.71279e+08: nearly every pressure will be above the top of the axis; --p-max is in the case's stress unit (Pa in SI cases, p/(pi E*/2) in dimensionless ones), not in MPa as the axis (for 500 MPa write --p-max 5e+08)")
# gnuplot that fails: its messages, then the failure named as gnuplot's;
# no gnuplot at all: said so, with the package.
cli_expect(plot_gnuplot_failed 1 "plot|${DIR}/plot/pad_N0.csv|--out|${WORK}/gnuplot_failed"
  STDERR "line 0: all points y value undefined!\nfretwear: plot: gnuplot failed (exit status 1) making ${WORK}/gnuplot_failed-profiles.png (gnuplot's messages above)")
cli_expect(plot_no_gnuplot 1 "plot|${DIR}/plot/pad_N0.csv|--out|${WORK}/no_gnuplot"
  STDERR "fretwear: plot: cannot run gnuplot, which makes the plots: is it installed (apt-get install gnuplot-nox)?")
set_tests_properties(cli.plot_gnuplot_failed PROPERTIES ENVIRONMENT
  "OPENBLAS_NUM_THREADS=1;PATH=${DIR}/failing_gnuplot:$ENV{PATH}")
set_tests_properties(cli.plot_no_gnuplot PROPERTIES ENVIRONMENT
  "OPENBLAS_NUM_THREADS=1;PATH=${WORK}/no_such_directory")
cli_expect(usage.plot_x_range 2 "plot|--x-range|3:1"
  STDERR "--x-range needs XMIN:XMAX, XMIN < XMAX, in the unit of x (m in SI cases, R in dimensionless ones), e.g. --x-range 0.0015:0.0025")

# Ctrl-C and SIGTERM during a run: status 130 and 143, no temporary file,
# the profiles and the history up to the last report N kept.
foreach(sig INT TERM)
  if(sig STREQUAL INT)
    set(status 130)
  else()
    set(status 143)
  endif()
  add_test(NAME cli.interrupt.${sig}
    COMMAND sh ${DIR}/check_interrupt.sh ${CLI} ${DIR}/slow_growing.ini
            ${WORK}/interrupt_${sig} ${sig} ${status})
  set_tests_properties(cli.interrupt.${sig} PROPERTIES LABELS cli TIMEOUT 120
    ENVIRONMENT OPENBLAS_NUM_THREADS=1)
endforeach()
# An interrupted run into the outputs of an earlier complete run: the
# earlier files are left as they were, none of the interrupted run's.
add_test(NAME cli.interrupt.earlier_run
  COMMAND sh ${DIR}/check_interrupt.sh ${CLI} ${DIR}/slow_growing.ini
          ${WORK}/interrupt_earlier INT 130 earlier)
set_tests_properties(cli.interrupt.earlier_run PROPERTIES LABELS cli
  TIMEOUT 120 ENVIRONMENT OPENBLAS_NUM_THREADS=1)

# A second Ctrl-C during a long stretch of stepping: the program ends at
# once, the earlier run's files as they were.
add_test(NAME cli.interrupt.twice
  COMMAND sh ${DIR}/check_interrupt_twice.sh ${CLI} ${DIR}/slow_adaptive.ini
          ${WORK}/interrupt_twice)
set_tests_properties(cli.interrupt.twice PROPERTIES LABELS cli TIMEOUT 120
  ENVIRONMENT OPENBLAS_NUM_THREADS=1)

# Ctrl-C during the search of nodes = auto: the program ends at once.
add_test(NAME cli.interrupt.nodes_auto
  COMMAND sh ${DIR}/check_interrupt_auto.sh ${CLI} ${DIR}/auto_unreachable.ini
          ${WORK}/interrupt_auto)
set_tests_properties(cli.interrupt.nodes_auto PROPERTIES LABELS cli TIMEOUT 120
  ENVIRONMENT OPENBLAS_NUM_THREADS=1)

# Ctrl-C during fatigue's points: stops between blocks, writes nothing.
add_test(NAME cli.interrupt.fatigue
  COMMAND sh ${DIR}/check_interrupt_fatigue.sh ${CLI} ${DIR}/small_fatigue.ini
          ${WORK}/interrupt_fatigue)
set_tests_properties(cli.interrupt.fatigue PROPERTIES LABELS cli TIMEOUT 120
  ENVIRONMENT OPENBLAS_NUM_THREADS=1)

# Two outputs of one run that would be the same file: refused before the
# run, both named.
cli_expect(clash.json_history 1
  "run|${DIR}/small_si.ini|--json|${WORK}/clash/a.json|--history|${WORK}/clash/./a.json"
  STDERR "--json ${WORK}/clash/a.json and --history ${WORK}/clash/./a.json are the same file: give them different names (nothing was run)")
cli_expect(clash.csv_history 1
  "run|${DIR}/small_si.ini|--csv-dir|${WORK}/clash|--history|${WORK}/clash/small_si_N100.csv"
  STDERR "--history ${WORK}/clash/small_si_N100.csv and the profile CSV ${WORK}/clash/small_si_N100.csv of --csv-dir ${WORK}/clash are the same file")
# An output that would overwrite an input (the case file, its [profile]
# table, --points): refused before the run, for every command. The inputs
# are copies in the build tree (IN), so that a broken check would
# overwrite only them.
set(IN ${WORK}/clash_inputs)
file(COPY ${DIR}/small_si.ini ${DIR}/small_si_table.ini ${DIR}/small_pad_um.txt
     ${DIR}/small_fatigue.ini ${DIR}/cycle_points.csv ${DIR}/cycle_points_si.csv
     DESTINATION ${IN})
cli_expect(clash.case_file 1 "run|${IN}/small_si.ini|--json|${IN}/small_si.ini"
  STDERR "the case file ${IN}/small_si.ini and --json ${IN}/small_si.ini are the same file")
cli_expect(clash.table_history 1 "run|${IN}/small_si_table.ini|--history|${IN}/small_pad_um.txt"
  STDERR "the [profile] table ${IN}/small_pad_um.txt and --history ${IN}/small_pad_um.txt are the same file: give them different names (nothing was run)")
cli_expect(clash.table_json 1 "run|${IN}/small_si_table.ini|--json|${IN}/./small_pad_um.txt"
  STDERR "the [profile] table ${IN}/small_pad_um.txt and --json ${IN}/./small_pad_um.txt are the same file")
cli_expect(clash.stress_case 1
  "stress|${IN}/small_fatigue.ini|--N|0|--points|${IN}/cycle_points.csv|--out|${IN}/small_fatigue.ini"
  STDERR "the case file ${IN}/small_fatigue.ini and --out ${IN}/small_fatigue.ini are the same file: give them different names (nothing was run)")
cli_expect(clash.stress_points 1
  "stress|${IN}/small_fatigue.ini|--N|0|--points|${IN}/cycle_points.csv|--out|${IN}/./cycle_points.csv"
  STDERR "--points ${IN}/cycle_points.csv and --out ${IN}/./cycle_points.csv are the same file")
cli_expect(clash.fatigue_case 1
  "fatigue|${IN}/small_fatigue.ini|--N|300|--points|${IN}/cycle_points.csv|--out|${IN}/small_fatigue.ini"
  STDERR "the case file ${IN}/small_fatigue.ini and --out ${IN}/small_fatigue.ini are the same file")
cli_expect(clash.fatigue_points 1
  "fatigue|${IN}/small_fatigue.ini|--N|300|--points|${IN}/cycle_points.csv|--out|${IN}/cycle_points.csv"
  STDERR "--points ${IN}/cycle_points.csv and --out ${IN}/cycle_points.csv are the same file")
cli_expect(clash.stress_table 1
  "stress|${IN}/small_si_table.ini|--N|0|--points|${IN}/cycle_points_si.csv|--out|${IN}/small_pad_um.txt"
  STDERR "the [profile] table ${IN}/small_pad_um.txt and --out ${IN}/small_pad_um.txt are the same file")

# symmetrize = yes on a trace of one side of the pad only: refused.
cli_refused(half_trace "[profile] table = ../small_pad_cut.txt: symmetrize = yes folds a trace across the whole pad about its middle, but this one rises at one end only: f = -0.8 um at x = -0.8 mm (an end), -2 um at x = -2 mm (the middle), 11.2 um at x = -3.2 mm (the other end). It looks truncated (it stops inside the pad): export the trace from edge to edge, or, for a trace that starts at the pad's centre, leave out symmetrize")

# A fall in the 8th digit: as many digits as show it.
cli_refused(table_close "[profile] table = table_close.txt, line 6: profile table: point 5 has f = 4.2 um, below f = 4.2000001 um of point 4 (f must not decrease from the centre outwards); a measured trace with noise: monotone = yes in [profile] fits the nearest non-decreasing f")

# mu as a percentage: said before the run, and first in the refusal it
# causes (ahead of any hint on Q_star's unit).
cli_expect(slip.mu_percent 1 "run|${DIR}/slips/mu_percent.ini"
  STDERR "warning: line 9: mu = 50 is above 2, more than the friction coefficient of any metal pair (0.1 to 1.5): if it is a percentage, write mu = 0.5|mu_percent.ini: line 9: mu = 50 is above 2, |write mu = 0.5, which would explain this: line 16: nodes = 30 is too few"
  NOT_STDERR "Q*/(mu P)")
# --strict: a warning refuses the case (status 1, nothing run or written);
# without it the same case runs (status 0, above).
cli_expect(strict.input 1 "run|${DIR}/slips/R_mm.ini|--strict|--json|${WORK}/strict_input/s.json"
  STDERR "warning: line 5: R = 50 m|R_mm.ini: --strict: the warning above is a refusal: fix the value it names, or run without --strict to accept it (nothing was run)"
  NOT_STDOUT " R_mm ")
cli_expect(strict.contact 1 "run|${DIR}/slips/P_large.ini|--strict"
  STDERR "warning: line 5: the contact reaches a(0) - d|P_large.ini: --strict: the warnings above are each a refusal: fix the value each names, or run without --strict to accept them (nothing was run)"
  NOT_STDOUT " P_large ")
cli_expect(strict.clean 0 "run|${DIR}/small_si.ini|--strict" STDOUT " small_si ")
cli_expect(strict.table 1 "table|--strict|${DIR}/small_si.ini|${DIR}/slips/Kw_k.ini"
  STDOUT " small_si " NOT_STDOUT " Kw_k "
  STDERR "Kw_k.ini: --strict: the warning above is a refusal")
cli_expect(strict.fatigue 1
  "fatigue|${DIR}/slips/fatigue_L_mm.ini|--strict|--N|0|--points|${DIR}/cycle_points_si.csv|--out|${WORK}/strict/f.csv|--instants|2"
  STDERR "fatigue_L_mm.ini: --strict: the warning above is a refusal: fix the value it names, or run without --strict to accept it (nothing was run)")
add_test(NAME cli.strict.nothing_written
  COMMAND sh -c "! ls -a '${WORK}/strict' 2>/dev/null | grep -q 'f.csv' && ! test -e '${WORK}/strict_input'")
set_tests_properties(cli.strict.nothing_written PROPERTIES LABELS cli
  DEPENDS "cli.strict.input;cli.strict.fatigue")
# stress and fatigue name the file they wrote.
cli_expect(written.stress 0
  "stress|${DIR}/small_si.ini|--N|0|--points|${DIR}/cycle_points_si.csv|--out|${WORK}/written/s.csv|--instants|2"
  STDERR "small_si.ini: written: ${WORK}/written/s.csv (12 rows: 3 points x 2 branches x 2 instants)")
cli_expect(written.stress_one 0
  "stress|${DIR}/small_si.ini|--N|0|--points|${DIR}/one_point_si.csv|--out|${WORK}/written/s1.csv|--instants|2"
  STDERR "small_si.ini: written: ${WORK}/written/s1.csv (4 rows: 1 point x 2 branches x 2 instants)")
cli_expect(written.fatigue 0
  "fatigue|${DIR}/small_fatigue.ini|--N|0|--points|${DIR}/cycle_points.csv|--out|${WORK}/written/f.csv|--instants|2"
  STDERR "small_fatigue.ini: written: ${WORK}/written/f.csv (4 rows, one a point)")
cli_expect(written.fatigue_one 0
  "fatigue|${DIR}/small_si.ini|--N|0|--points|${DIR}/one_point_si.csv|--out|${WORK}/written/f1.csv|--instants|2"
  STDERR "small_si.ini: written: ${WORK}/written/f1.csv (1 row, one a point)")
# Q_star = 0: SWT and Fatemi-Socie 0 with empty angle cells (every plane
# alike), Findley with its angle.
cli_expect(fatigue.no_cycle 0
  "fatigue|${DIR}/small_si_no_q.ini|--N|100|--points|${DIR}/cycle_points_si.csv|--out|-|--instants|5"
  STDOUT "\n0,0,0,,-|\n-0.002,0.0005,0,,-|,0,,,0,-")
cli_expect(stress.no_points_named 1
  "stress|${DIR}/small_fatigue.ini|--N|0|--points|${DIR}/no_such_points.csv|--out|${WORK}/x.csv"
  STDERR "fretwear: --points ${DIR}/no_such_points.csv: cannot open: No such file or directory")
# A table case's contact metres wide names the table's units, not R.
cli_expect(slip.table_x_m 0 "run|${DIR}/slips/table_x_m.ini"
  STDERR "warning: line 7: the contact half-width a(0) = 2.32444 m is above 0.1 m, wider than any contact pad: check the units of the table (x_unit and f_unit in [profile]: m unless given) and of P (N per metre of contact length, P = 600000 N/m)"
  NOT_STDERR "units of R")

# Profile CSVs: 50 points or more in the slip zone, c* and a among them.
add_test(NAME cli.slip_points
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DCASE=${DIR}/small_si.ini
          -DWORKDIR=${WORK}/slip_points -P ${DIR}/check_slip_points.cmake)
set_tests_properties(cli.slip_points PROPERTIES LABELS cli
  ENVIRONMENT OPENBLAS_NUM_THREADS=1)

# A critical plane found just below 180 degrees is written as 0 degrees,
# the same plane: SWT's at the surface, and Fatemi-Socie's at 179.99718
# degrees below it (within 1e-2 degree of 180). The values to 5 digits
# (SWT below the surface, near 0 there, differs by 2e-5 of itself between
# OpenBLAS kernels).
cli_expect(fatigue.angle_wrap 0
  "fatigue|${DIR}/fatigue_wrap.ini|--N|1e6|--points|${DIR}/wrap_points.csv|--out|-"
  STDOUT "\n-0.00159,0,15490|\n-0.00162,0,16812|\n-0.00125,1e-05,|,0.00066688|,0,\n"
  NOT_STDOUT ",179.99")

# Keys written indented (as many INI files are) are read as keys, also
# key: value, with report still going on over an indented line: the same
# table row and fatigue CSV as the case written flush left. An indented
# value under a key that takes one is named as such.
add_test(NAME cli.indented_keys.table
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI}
          -DCASES=${DIR}/small_si_fatigue.ini,${DIR}/small_si_indented.ini
          -P ${DIR}/check_same_rows.cmake)
add_test(NAME cli.indented_keys.fatigue
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DCMD=fatigue
          -DA=${DIR}/small_si_fatigue.ini -DB=${DIR}/small_si_indented.ini
          -DN=100 -DPOINTS=${DIR}/cycle_points_si.csv
          -DWORKDIR=${WORK}/indented_keys -P ${DIR}/check_same_cases.cmake)
set_tests_properties(cli.indented_keys.table cli.indented_keys.fatigue
  PROPERTIES LABELS cli ENVIRONMENT OPENBLAS_NUM_THREADS=1)
cli_refused(indented_value "line 12: '6e-13' is indented, so it is read as the continuation of Kw on the line before, which takes one value: remove the indentation (only report and [profile] x and f go on over indented lines)")

# At N = inf the third body is nowhere loaded (no pressure in the slip
# zones, no wear in the stick zone): stress and fatigue compute it, the
# same stresses, to the last digit, as the contact with gamma = 0.
foreach(cmd stress fatigue)
  add_test(NAME cli.${cmd}.third_body_inf
    COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DCMD=${cmd}
            -DA=${DIR}/small_si.ini -DB=${DIR}/small_si_third_body.ini
            -DN=inf -DPOINTS=${DIR}/cycle_points_si.csv
            -DWORKDIR=${WORK}/third_body_inf_${cmd}
            -P ${DIR}/check_same_cases.cmake)
  set_tests_properties(cli.${cmd}.third_body_inf PROPERTIES LABELS cli
    ENVIRONMENT OPENBLAS_NUM_THREADS=1)
endforeach()

# N_steady in the table's 5 digits, as every other cell (1.0000e+05, not
# 1e+05).
cli_expect(table_n_steady_digits 0 "table|${DIR}/small_report.ini"
  STDOUT "| 5.2595e-11 | 1.0000e+05 | 0.0023940 |")

# Typos of a command and an option: the nearest named, the usage once;
# a fatigue CSV given to plot: the way to map it.
cli_expect(usage.command_nearest 2 "runn|x.ini"
  STDERR "fretwear: unknown command 'runn' (did you mean run?)\nusage: fretwear run")
cli_expect(usage.command_far 2 "walk" STDERR "unknown command 'walk'\n"
  NOT_STDERR "did you mean")
cli_expect(usage.fatigue_option_once 2 "fatigue|x.ini|--point|p.csv"
  STDERR "fretwear fatigue: unknown option --point (did you mean --points?)\nusage: fretwear fatigue CASE.ini"
  NOT_STDERR "see the usage")
cli_expect(plot_fatigue_csv 1 "plot|${DIR}/plot/fatigue_si.csv"
  STDERR "fretwear: plot: ${DIR}/plot/fatigue_si.csv: a CSV of fretwear fatigue, which fretwear plot does not draw (it draws the history CSV of --history and the profile CSVs of --csv-dir): map it with the gnuplot script examples/swt_map.gp (in share/fretwear/examples once installed): gnuplot -e \"file='${DIR}/plot/fatigue_si.csv'\" examples/swt_map.gp")
# The help gives the bounds of the README's key tables, the upper ones too.
cli_expect(run_help_upper_bounds 0 "run|--help"
  STDOUT "pi mu E* Kw / 2, >= 0 and <= 1e6|flat half-width d/R, >= 0 and <= 1e6|pi E*/(2 kappa), >= 0 and <= 1e12|pi E*/(2 kt), >= 0 and <= 1e12")
# A table case in mm: the contact's a(0) in its warnings in mm and in m,
# as the table messages give lengths.
cli_slip(table_light_mm 0 "warning: line 8: the mean contact pressure P/(2 a(0)) = 1.5e+05 Pa (a(0) = 2.00336 mm = 0.00200336 m) is below 1e-5 E")
